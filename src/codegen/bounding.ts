// Boxes over groups of a big union's members (the root union's children, and the children of
// the plain unions nested in it, also under exact one-child modifiers), for a march in two
// phases (core/march.glsl, MARCH_BOUNDED): far from every group, the ray steps on the distance to the nearest box, which
// costs a few boxes instead of every child; near one, it marches on the scene itself. A box
// holds its children's surfaces, so its distance never exceeds theirs: no step passes through
// a surface. Built from the baked numbers, so only in the specialised and live programs.
//
// Why not skip the far groups inside sceneDistance instead: SwiftShader runs both sides of
// every branch under a lane mask and leaves only loops early, so boxes tested inside the scene
// function made 120 spheres 4.7× slower there (121 ms against 26); the two phases are two loops.

import type { SceneNode } from '../model/types';
import { type Box, sceneBounds, unionOfBoxes } from '../scene/bounds';
import { entryOf, glslFloat, preorder } from './slots';

/**
 * Unions with fewer bounded children are marched as they are. Measured on SwiftShader (flat,
 * 256×256): 16 spheres gain nothing, 32 gain 13 %, 48 20 %, 64 28 %, 120 38 %; and since a hit
 * is reached by other steps, a lit pixel may move by one level (1 % of a 48-sphere Phong
 * picture): below 40 children that is not worth the gain.
 */
export const BOUNDED_UNION_MIN = 40;

/** The union's children: those in groups (with the group's box), and those marched on as they are. */
export interface ChildGroups {
  groups: { box: Box; members: number[] }[];
  /** Unbounded children, and those whose numbers may change under the program: their boxes would be baked. */
  loose: number[];
  /** Nearer than this to a box, the march goes on on the scene itself. */
  near: number;
}

/** A formula is any GLSL: nothing says where its surface is. */
function boundable(node: SceneNode): boolean {
  return !entryOf(node).params.some((param) => param.kind === 'expression') && node.children.every(boundable);
}

/** The box that holds the node's surface, where one can be known from its numbers. */
export function boxOf(node: SceneNode): Box | undefined {
  return boundable(node) ? sceneBounds(node) : undefined;
}

export interface UnionMember {
  /** Pre-order index in the scene. */
  index: number;
  /** The member, wrapped in the modifiers between it and the root: its box is where they put it. */
  node: SceneNode;
  /** Neither it nor a node in it has live numbers: its box can be baked. */
  fixed: boolean;
}

/**
 * The members of the root's union: the children of plain unions, looked for also under
 * one-child modifiers. A modifier maps the point and the distance of each member as it did the
 * union's, so the surface it makes of the union lies on the surfaces it makes of the members.
 * Under a modifier every member needs a box of fixed numbers: sceneBound could not write a
 * loose one's distance at the modifier's point. Only modifiers that keep distances exact: under
 * a twist the plain loop oversteps where the boxes do not, and 0.5 % of a flat picture of 120
 * twisted spheres changed.
 */
export function unionMembers(root: SceneNode, liveNodes: ReadonlySet<string>): UnionMember[] {
  const nodes = preorder(root);
  const kids: number[][] = nodes.map(() => []);
  nodes.forEach(({ parent }, index) => {
    if (parent >= 0) kids[parent]!.push(index);
  });
  const live = [...liveNodes];
  const fixed = (path: string): boolean => !live.some((node) => node === path || node.startsWith(`${path}.`));
  const membersOf = (index: number, wrap: (node: SceneNode) => SceneNode): UnionMember[] => {
    const { node, path } = nodes[index]!;
    if (node.type === 'union') return kids[index]!.flatMap((kid) => membersOf(kid, wrap));
    const entry = entryOf(node);
    if (entry.kind === 'modifier' && entry.exact && kids[index]!.length === 1 && !liveNodes.has(path)) {
      const inner = membersOf(kids[index]![0]!, (child) => wrap({ ...node, children: [child] }));
      if (inner.length > 1 && inner.every((member) => member.fixed && boxOf(member.node))) return inner;
    }
    return [{ index, node: wrap(node), fixed: fixed(path) }];
  };
  return membersOf(0, (node) => node);
}

const centre = (box: Box, axis: number): number => (box.min[axis]! + box.max[axis]!) / 2;

/** Halves the children at the median of their centres along the axis they spread most on, down to `size`. */
function split(indices: number[], boxes: readonly Box[], size: number): number[][] {
  if (indices.length <= size) return [indices];
  const spread = [0, 1, 2].map((axis) => {
    const centres = indices.map((i) => centre(boxes[i]!, axis));
    return Math.max(...centres) - Math.min(...centres);
  });
  const axis = spread.indexOf(Math.max(...spread));
  const sorted = [...indices].sort((a, b) => centre(boxes[a]!, axis) - centre(boxes[b]!, axis) || a - b);
  const half = Math.ceil(sorted.length / 2);
  return [...split(sorted.slice(0, half), boxes, size), ...split(sorted.slice(half), boxes, size)];
}

/**
 * The groups of a union's children, or undefined for a union too small to gain: halved until
 * none holds more than 2√N, so 4 to 8 groups. On SwiftShader 48 spheres in 4 groups took
 * 10.2 ms, in 8 groups 11.1 (unbounded: 13.0); 120 spheres in 4 or 8 groups 17–18 ms (28.7).
 */
export function groupChildren(
  children: readonly SceneNode[],
  fixed: (index: number) => boolean,
): ChildGroups | undefined {
  const boxes = children.map((child, i) => (fixed(i) ? boxOf(child) : undefined));
  const bounded = boxes.flatMap((box, i) => (box ? [i] : []));
  if (bounded.length < BOUNDED_UNION_MIN) return undefined;
  const groups = split(bounded, boxes as Box[], Math.ceil(2 * Math.sqrt(bounded.length))).map((members) => ({
    box: unionOfBoxes(members.map((i) => boxes[i]!)),
    members,
  }));
  const whole = unionOfBoxes(groups.map((g) => g.box));
  const size = Math.max(...[0, 1, 2].map((a) => whole.max[a]! - whole.min[a]!));
  return { groups, loose: boxes.flatMap((box, i) => (box ? [] : [i])), near: 0.01 * size };
}

/** GLSL: the distance from the point to the box (0 inside), the box grown against float rounding. */
export function boxDistance(point: string, box: Box): string {
  const vector = (values: number[]): string => `vec3(${values.map(glslFloat).join(', ')})`;
  const middle = [0, 1, 2].map((a) => centre(box, a));
  const extent = [0, 1, 2].map((a) => (box.max[a]! - box.min[a]!) / 2);
  const margin = 1e-4 * (1 + Math.max(...middle.map(Math.abs), ...extent));
  return `length(max(abs(${point} - ${vector(middle)}) - ${vector(extent.map((h) => h + margin))}, 0.0))`;
}

// Where a scene's shape lies: an axis-aligned box that holds every point where the distance
// is negative, or undefined where the shape is unbounded (a plane, a terrain, an infinite
// repetition). The mesh export meshes inside it; an unbounded scene needs a box from the user.
// The boxes are conservative, not tight: a rotation takes the box's corners, a twist the
// ball around the box, and modifiers that grow a shape (round, displace) grow the box by as much.

import type { SceneNode, Vec3 } from '../model/types';
import { dot, length, rotationMatrix } from '../model/vec';

export interface Box {
  min: Vec3;
  max: Vec3;
}

const num = (node: SceneNode, name: string): number => node.params[name] as number;
const vec = (node: SceneNode, name: string): Vec3 => node.params[name] as Vec3;

const around = (centre: Vec3, half: Vec3): Box => ({
  min: [centre[0] - half[0], centre[1] - half[1], centre[2] - half[2]],
  max: [centre[0] + half[0], centre[1] + half[1], centre[2] + half[2]],
});
const cube = (half: number): Box => around([0, 0, 0], [half, half, half]);
const grow = (box: Box, by: number): Box => around(centreOf(box), halfOf(box).map((h) => h + by) as Vec3);
const centreOf = (box: Box): Vec3 => box.min.map((m, i) => (m + box.max[i]!) / 2) as Vec3;
const halfOf = (box: Box): Vec3 => box.min.map((m, i) => (box.max[i]! - m) / 2) as Vec3;
const corners = (box: Box): Vec3[] =>
  [0, 1, 2, 3, 4, 5, 6, 7].map((c) => [0, 1, 2].map((a) => ((c >> a) & 1 ? box.max[a]! : box.min[a]!)) as Vec3);

export function boxOfPoints(points: readonly Vec3[]): Box {
  return {
    min: [0, 1, 2].map((a) => Math.min(...points.map((p) => p[a]!))) as Vec3,
    max: [0, 1, 2].map((a) => Math.max(...points.map((p) => p[a]!))) as Vec3,
  };
}

export function unionOfBoxes(boxes: readonly Box[]): Box {
  return boxOfPoints(boxes.flatMap((b) => [b.min, b.max]));
}

function intersectBoxes(boxes: readonly Box[]): Box {
  const min = [0, 1, 2].map((a) => Math.max(...boxes.map((b) => b.min[a]!))) as Vec3;
  const max = [0, 1, 2].map((a) => Math.min(...boxes.map((b) => b.max[a]!))) as Vec3;
  // Disjoint children: an empty shape, kept as a point so the caller still has a box.
  return { min, max: max.map((m, a) => Math.max(m, min[a]!)) as Vec3 };
}

/** The ball about the y axis (or about the origin, `allAxes`) that holds the box: what rotations about it keep. */
function turnedAbout(box: Box, allAxes: boolean): Box {
  const far = Math.max(...corners(box).map((p) => (allAxes ? length(p) : Math.hypot(p[0], p[2]))));
  if (allAxes) return cube(far);
  return { min: [-far, box.min[1], -far], max: [far, box.max[1], far] };
}

function mirrored(box: Box, mask: readonly boolean[]): Box {
  const far = (a: number) => Math.max(Math.abs(box.min[a]!), Math.abs(box.max[a]!));
  return {
    min: [0, 1, 2].map((a) => (mask[a] ? -far(a) : box.min[a]!)) as Vec3,
    max: [0, 1, 2].map((a) => (mask[a] ? far(a) : box.max[a]!)) as Vec3,
  };
}

function rotated(box: Box, axis: Vec3, degrees: number): Box {
  const rows = rotationMatrix(axis, (degrees * Math.PI) / 180);
  return boxOfPoints(corners(box).map((p) => rows.map((row) => dot(row, p)) as Vec3));
}

/** Bounds of the primitives whose extent follows from their sizes in a way a sum cannot say well. */
function primitiveBox(node: SceneNode): Box | undefined {
  switch (node.type) {
    case 'sphere':
      return cube(num(node, 'radius'));
    case 'box':
    case 'roundBox':
    case 'boxFrame':
      return around([0, 0, 0], vec(node, 'halfSize'));
    case 'torus':
      return around(
        [0, 0, 0],
        [
          num(node, 'majorRadius') + num(node, 'minorRadius'),
          num(node, 'minorRadius'),
          num(node, 'majorRadius') + num(node, 'minorRadius'),
        ],
      );
    case 'capsule':
      return grow(boxOfPoints([vec(node, 'a'), vec(node, 'b')]), num(node, 'radius'));
    case 'cylinder':
      return around([0, 0, 0], [num(node, 'radius'), num(node, 'halfHeight'), num(node, 'radius')]);
    case 'cone': {
      const r = Math.max(num(node, 'bottomRadius'), num(node, 'topRadius'));
      return around([0, 0, 0], [r, num(node, 'halfHeight'), r]);
    }
    case 'menger':
      return cube(num(node, 'halfSize'));
    case 'mandelbulb':
      return cube(1.2);
    case 'ellipsoid':
      return around([0, 0, 0], vec(node, 'radii'));
    case 'solidAngle':
      return cube(num(node, 'radius'));
    case 'plane':
    case 'terrain':
    case 'infiniteCylinder':
    case 'infiniteCone':
      return undefined;
    default: {
      // Every other primitive lies within the sum of its sizes and corner distances from the origin.
      const reach = Object.values(node.params).reduce<number>(
        (sum, value) =>
          typeof value === 'number' ? sum + Math.abs(value) : Array.isArray(value) ? sum + length(value) : sum,
        0,
      );
      return cube(reach - (Array.isArray(node.params.color) ? length(node.params.color as Vec3) : 0));
    }
  }
}

/** The box that holds the node's shape, or undefined where it is unbounded. */
export function sceneBounds(node: SceneNode): Box | undefined {
  if (node.children.length === 0) return primitiveBox(node);
  const children = node.children.map(sceneBounds);
  const bounded = children.filter((b): b is Box => b !== undefined);
  switch (node.type) {
    case 'intersection':
    case 'smoothIntersection':
    case 'chamferIntersection':
      return bounded.length ? intersectBoxes(bounded) : undefined;
    case 'subtraction':
    case 'smoothSubtraction':
      return children[0];
  }
  if (bounded.length < children.length) return undefined;
  const child = bounded[0]!;
  switch (node.type) {
    case 'union':
    case 'xor':
      return unionOfBoxes(bounded);
    case 'smoothUnion':
      return grow(unionOfBoxes(bounded), num(node, 'k'));
    case 'chamferUnion':
    case 'stairsUnion':
    case 'roundUnion':
      return grow(unionOfBoxes(bounded), num(node, 'radius'));
    case 'translate':
      return around(centreOf(child).map((c, a) => c + vec(node, 'offset')[a]!) as Vec3, halfOf(child));
    case 'rotate':
      return rotated(child, vec(node, 'axis'), num(node, 'angle'));
    case 'scale':
      return {
        min: child.min.map((m) => m * num(node, 'factor')) as Vec3,
        max: child.max.map((m) => m * num(node, 'factor')) as Vec3,
      };
    case 'round':
      return grow(child, num(node, 'radius'));
    case 'onion':
      return grow(child, num(node, 'thickness'));
    case 'displace':
      return grow(child, Math.abs(num(node, 'amplitude')));
    case 'elongate':
      return around(centreOf(child), halfOf(child).map((h, a) => h + vec(node, 'amount')[a]!) as Vec3);
    case 'mirror':
      return mirrored(
        child,
        ['x', 'y', 'z'].map((a) => a === node.params.axis),
      );
    case 'symmetry':
      return mirrored(
        child,
        ['x', 'y', 'z'].map((a) => (node.params.axes as string).includes(a)),
      );
    case 'twist':
    case 'polarRepeat':
      return turnedAbout(child, false);
    case 'bend':
      return turnedAbout(child, true);
    case 'repeatLimited': {
      const period = vec(node, 'period');
      const count = vec(node, 'count');
      return around(centreOf(child), halfOf(child).map((h, a) => h + period[a]! * count[a]!) as Vec3);
    }
    case 'repeat':
      return vec(node, 'period').some((p) => p > 0) ? undefined : child;
    default:
      throw new Error(`sceneBounds: no rule for ${node.type}`);
  }
}

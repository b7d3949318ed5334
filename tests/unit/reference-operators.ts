// Float64 references for the catalogue's modifiers and combiners, and a whole tree evaluated
// with them and the primitives' references (reference-sdf.ts). Where the shader maps the point
// to one cell, one sector or one side, the reference is the geometry instead: the union of the
// copies, or of the child and its mirror images. The two agree when the child keeps to its own
// cell (or sector, or side), as the tests' children do.

import type { SceneNode, Vec3 } from '../../src/model/types';
import { type Params, REFERENCES } from './reference-sdf';

/** A signed distance (or bound) as a function of the point. */
export type Field = (p: Vec3) => number;
type ModifierReference = (child: Field, params: Params) => Field;
/** Combiners fold their children left to right with a binary operation, as codegen does. */
type CombineReference = (a: number, b: number, params: Params) => number;

const n = (params: Params, name: string): number => params[name] as number;
const v = (params: Params, name: string): Vec3 => params[name] as Vec3;
const clamp = (x: number, lo: number, hi: number): number => Math.min(Math.max(x, lo), hi);
/** GLSL's mod: the result has the sign of y. */
const mod = (x: number, y: number): number => x - y * Math.floor(x / y);

/**
 * v turned by `degrees` about `axis`, by the right-hand rule (Rodrigues' formula): the contract's
 * rotation, under which +90° about y takes +x to −z.
 */
export function rotateVector(vector: Vec3, axis: Vec3, degrees: number): Vec3 {
  const length = Math.hypot(...axis);
  const k: Vec3 = [axis[0] / length, axis[1] / length, axis[2] / length];
  const angle = (degrees * Math.PI) / 180;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const kv = k[0] * vector[0] + k[1] * vector[1] + k[2] * vector[2];
  const cross: Vec3 = [
    k[1] * vector[2] - k[2] * vector[1],
    k[2] * vector[0] - k[0] * vector[2],
    k[0] * vector[1] - k[1] * vector[0],
  ];
  return [0, 1, 2].map((i) => vector[i]! * c + cross[i]! * s + k[i]! * kv * (1 - c)) as Vec3;
}

const degreesOf = (radians: number): number => (radians * 180) / Math.PI;
const Y: Vec3 = [0, 1, 0];
const Z: Vec3 = [0, 0, 1];

/** The least of f over points q. */
const nearest = (f: Field, points: Iterable<Vec3>): number => {
  let best = Infinity;
  for (const q of points) best = Math.min(best, f(q));
  return best;
};

/** Every combination of sign flips of the masked axes of p: p and its mirror images. */
function* mirrorImages(p: Vec3, mask: readonly boolean[]): Generator<Vec3> {
  for (let flips = 0; flips < 8; flips++) {
    if ([0, 1, 2].some((i) => flips & (1 << i) && !mask[i])) continue;
    yield p.map((c, i) => (flips & (1 << i) ? -c : c)) as Vec3;
  }
}

/** p moved back by each copy's offset on a grid: cells `from`…`to` on each axis. */
function* gridOffsets(p: Vec3, period: Vec3, from: Vec3, to: Vec3): Generator<Vec3> {
  for (let i = from[0]; i <= to[0]; i++)
    for (let j = from[1]; j <= to[1]; j++)
      for (let k = from[2]; k <= to[2]; k++) yield [p[0] - i * period[0], p[1] - j * period[1], p[2] - k * period[2]];
}

/** The cell p falls in and its neighbours, on axes that repeat; 0 on the others. */
function cellsAround(p: Vec3, period: Vec3, limit: Vec3 = [Infinity, Infinity, Infinity]): [Vec3, Vec3] {
  const cell = p.map((c, i) => (period[i]! > 0 ? clamp(Math.round(c / period[i]!), -limit[i]!, limit[i]!) : 0));
  const from = cell.map((c, i) => (period[i]! > 0 ? Math.max(c - 1, -limit[i]!) : 0)) as Vec3;
  const to = cell.map((c, i) => (period[i]! > 0 ? Math.min(c + 1, limit[i]!) : 0)) as Vec3;
  return [from, to];
}

const smoothMin = (a: number, b: number, k: number): number => {
  const kk = Math.max(k, 1e-6);
  return Math.min(a, b) - Math.max(kk - Math.abs(a - b), 0) ** 2 / (4 * kk);
};
const smoothMax = (a: number, b: number, k: number): number => -smoothMin(-a, -b, k);

export const MODIFIER_REFERENCES: Record<string, ModifierReference> = {
  translate: (f, params) => (p) =>
    f([p[0] - v(params, 'offset')[0], p[1] - v(params, 'offset')[1], p[2] - v(params, 'offset')[2]]),
  // The child turns by angle, so the point turns back by it.
  rotate: (f, params) => (p) => f(rotateVector(p, v(params, 'axis'), -n(params, 'angle'))),
  scale: (f, params) => (p) => {
    const s = n(params, 'factor');
    return s * f([p[0] / s, p[1] / s, p[2] / s]);
  },
  round: (f, params) => (p) => f(p) - n(params, 'radius'),
  onion: (f, params) => (p) => Math.abs(f(p)) - n(params, 'thickness'),
  mirror: (f, params) => (p) =>
    nearest(
      f,
      mirrorImages(
        p,
        ['x', 'y', 'z'].map((axis) => axis === params.axis),
      ),
    ),
  symmetry: (f, params) => (p) =>
    nearest(
      f,
      mirrorImages(
        p,
        ['x', 'y', 'z'].map((axis) => (params.axes as string).includes(axis)),
      ),
    ),
  polarRepeat: (f, params) => (p) => {
    const count = n(params, 'count');
    return nearest(
      f,
      Array.from({ length: count }, (_, i) => rotateVector(p, Y, (-360 * i) / count)),
    );
  },
  repeat: (f, params) => (p) => {
    const period = v(params, 'period');
    return nearest(f, gridOffsets(p, period, ...cellsAround(p, period)));
  },
  repeatLimited: (f, params) => (p) => {
    const period = v(params, 'period');
    return nearest(f, gridOffsets(p, period, ...cellsAround(p, period, v(params, 'count'))));
  },
  // Each slice across y turns by rate·y radians about +y (right-hand rule).
  twist: (f, params) => (p) => f(rotateVector(p, Y, -degreesOf(n(params, 'rate') * p[1]))),
  // Each slice across x turns by −rate·x radians about +z (right-hand rule).
  bend: (f, params) => (p) => f(rotateVector(p, Z, degreesOf(n(params, 'rate') * p[0]))),
  // Cut at the origin and pulled apart by amount on each side: inside the gap the nearest
  // cut face is the point with the gap's coordinates removed.
  elongate: (f, params) => (p) => {
    const h = v(params, 'amount');
    return f(p.map((c, i) => c - clamp(c, -h[i]!, h[i]!)) as Vec3);
  },
  displace: (f, params) => (p) => {
    const frequency = n(params, 'frequency');
    const ripple = Math.sin(frequency * p[0]) * Math.sin(frequency * p[1]) * Math.sin(frequency * p[2]);
    return f(p) + n(params, 'amplitude') * ripple;
  },
};

export const COMBINE_REFERENCES: Record<string, CombineReference> = {
  union: (a, b) => Math.min(a, b),
  intersection: (a, b) => Math.max(a, b),
  subtraction: (a, b) => Math.max(a, -b),
  // Inside the union and outside the intersection.
  xor: (a, b) => Math.max(Math.min(a, b), -Math.max(a, b)),
  // hg_sdf's blends, in float64.
  chamferUnion: (a, b, params) => Math.min(a, b, (a + b - n(params, 'radius')) * Math.SQRT1_2),
  chamferIntersection: (a, b, params) => {
    const r = n(params, 'radius');
    const m = Math.max(a, b);
    return Math.max(m, Math.min((a + b + r) * Math.SQRT1_2, m + r / 2));
  },
  stairsUnion: (a, b, params) => {
    const r = n(params, 'radius');
    const s = r / Math.max(n(params, 'steps'), 1);
    const u = b - r;
    return Math.min(a, b, 0.5 * (u + a + Math.abs(mod(u - a + s, 2 * s) - s)));
  },
  roundUnion: (a, b, params) => {
    const r = n(params, 'radius');
    return Math.max(r, Math.min(a, b)) - Math.hypot(Math.max(r - a, 0), Math.max(r - b, 0));
  },
  // The polynomial smooth minimum in its closed form: min(a, b) − max(k − |a − b|, 0)² / 4k.
  smoothUnion: (a, b, params) => smoothMin(a, b, n(params, 'k')),
  smoothIntersection: (a, b, params) => smoothMax(a, b, n(params, 'k')),
  smoothSubtraction: (a, b, params) => smoothMax(a, -b, n(params, 'k')),
};

/** The tree's distance at p, in float64. */
export function referenceField(node: SceneNode): Field {
  const primitive = REFERENCES[node.type]?.distance;
  if (primitive) return (p) => primitive(p, node.params);
  const modifier = MODIFIER_REFERENCES[node.type];
  if (modifier) return modifier(referenceField(node.children[0]!), node.params);
  const combine = COMBINE_REFERENCES[node.type];
  if (combine) {
    const children = node.children.map(referenceField);
    return (p) => children.map((child) => child(p)).reduce((a, b) => combine(a, b, node.params));
  }
  throw new Error(`no float64 distance for ${node.type}`);
}

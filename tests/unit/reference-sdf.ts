// Float64 references for the catalogue's primitives, written from the geometry of each shape
// rather than ported from the shaders where a plainer form exists: `distance` for every exact
// primitive (the signed Euclidean distance; unsigned for the surfaces triangle and quad), and
// `inside`, a membership test, for every primitive that is only a bound.

import type { ParamValue, Vec3 } from '../../src/model/types';

export type Params = Record<string, ParamValue>;
export interface Reference {
  distance?: (p: Vec3, params: Params) => number;
  inside?: (p: Vec3, params: Params) => boolean;
}

type V2 = [number, number];

const n = (params: Params, name: string): number => params[name] as number;
const v = (params: Params, name: string): Vec3 => params[name] as Vec3;
const rad = (degrees: number): number => (degrees * Math.PI) / 180;
const clamp = (x: number, lo: number, hi: number): number => Math.min(Math.max(x, lo), hi);

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const len = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];

/** (distance from the y axis, y): the half-plane that a shape of revolution about y is drawn in. */
const aroundY = (p: Vec3): V2 => [Math.hypot(p[0], p[2]), p[1]];

/** Distance from p to the segment ab, in 2D. */
function segment2(p: V2, a: V2, b: V2): number {
  const ex = b[0] - a[0];
  const ey = b[1] - a[1];
  const ee = ex * ex + ey * ey;
  const t = ee > 0 ? clamp(((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / ee, 0, 1) : 0;
  return Math.hypot(p[0] - a[0] - t * ex, p[1] - a[1] - t * ey);
}

/** Distance from p to the segment ab, in 3D. */
function segment3(p: Vec3, a: Vec3, b: Vec3): number {
  const e = sub(b, a);
  const ee = dot(e, e);
  const t = ee > 0 ? clamp(dot(sub(p, a), e) / ee, 0, 1) : 0;
  return len(sub(sub(p, a), scale(e, t)));
}

/** Signed distance to an axis-aligned box of half-sizes h centred at the origin, in any dimension. */
function boxN(p: readonly number[], h: readonly number[]): number {
  let outside = 0;
  let depth = Infinity;
  p.forEach((x, i) => {
    const over = Math.abs(x) - h[i]!;
    if (over > 0) outside += over * over;
    depth = Math.min(depth, -over);
  });
  return outside > 0 ? Math.sqrt(outside) : -depth;
}

/** Signed distance to a simple polygon (vertices in order), in 2D: nearest edge, sign by crossings. */
function polygon2(p: V2, vertices: readonly V2[]): number {
  let distance = Infinity;
  let inside = false;
  for (let i = 0, j = vertices.length - 1; i < vertices.length; j = i++) {
    const a = vertices[j]!;
    const b = vertices[i]!;
    distance = Math.min(distance, segment2(p, a, b));
    if (a[1] > p[1] !== b[1] > p[1] && p[0] < a[0] + ((p[1] - a[1]) * (b[0] - a[0])) / (b[1] - a[1])) inside = !inside;
  }
  return inside ? -distance : distance;
}

/** A 2D signed distance d swept along z over |z| ≤ halfLength: the distance to the product set. */
function extrude(d: number, z: number, halfLength: number): number {
  const dz = Math.abs(z) - halfLength;
  if (d > 0 || dz > 0) return Math.hypot(Math.max(d, 0), Math.max(dz, 0));
  return Math.max(d, dz);
}

/** Unsigned distance from p to the (filled) triangle abc. */
function triangle3(p: Vec3, a: Vec3, b: Vec3, c: Vec3): number {
  const normal = cross(sub(b, a), sub(c, a));
  const nn = dot(normal, normal);
  if (nn > 1e-300) {
    const t = dot(sub(p, a), normal) / nn;
    const q = sub(p, scale(normal, t));
    const sides = [
      dot(cross(sub(b, a), sub(q, a)), normal),
      dot(cross(sub(c, b), sub(q, b)), normal),
      dot(cross(sub(a, c), sub(q, c)), normal),
    ];
    if (sides.every((s) => s >= 0)) return Math.abs(t) * Math.sqrt(nn);
  }
  return Math.min(segment3(p, a, b), segment3(p, b, c), segment3(p, c, a));
}

/**
 * Signed distance to a convex polyhedron given by triangles covering its surface: outside, the
 * nearest triangle; inside, the nearest face plane.
 */
function convexPolyhedron(p: Vec3, faces: readonly [Vec3, Vec3, Vec3][]): number {
  const count = faces.length * 3;
  const centre = faces
    .flat()
    .reduce<Vec3>((s, x) => [s[0] + x[0] / count, s[1] + x[1] / count, s[2] + x[2] / count], [0, 0, 0]);
  let plane = -Infinity;
  for (const [a, b, c] of faces) {
    let normal = cross(sub(b, a), sub(c, a));
    const length = len(normal);
    if (length < 1e-12) continue;
    normal = scale(normal, 1 / length);
    if (dot(normal, sub(centre, a)) > 0) normal = scale(normal, -1);
    plane = Math.max(plane, dot(normal, sub(p, a)));
  }
  if (plane <= 0) return plane;
  return Math.min(...faces.map(([a, b, c]) => triangle3(p, a, b, c)));
}

/**
 * Distance from q to the arc of the circle (centre, radius) made of the points x with
 * keep(x) true; the arc's ends must be measured separately (they are ends of another piece).
 */
function arcInterior(q: V2, centre: V2, radius: number, keep: (x: V2) => boolean): number {
  const dx = q[0] - centre[0];
  const dy = q[1] - centre[1];
  const r = Math.hypot(dx, dy);
  // On the centre every point of the circle is nearest: any kept one will do.
  const nearest: V2 =
    r > 0 ? [centre[0] + (radius * dx) / r, centre[1] + (radius * dy) / r] : [centre[0], centre[1] - radius];
  if (r === 0 && !keep(nearest)) return radius;
  return keep(nearest) ? Math.abs(r - radius) : Infinity;
}

/** Signed from an unsigned distance and a membership. */
const signed = (distance: number, inside: boolean): number => (inside ? -distance : distance);

function cappedTorus(p: Vec3, params: Params): number {
  const a = rad(n(params, 'angle'));
  const ra = n(params, 'majorRadius');
  const q: V2 = [Math.abs(p[0]), p[1]];
  // The arc: angle from +y at most a.
  const end: Vec3 = [ra * Math.sin(a), ra * Math.cos(a), 0];
  const angleOf = (x: V2) => Math.atan2(x[0], x[1]);
  const planar = Math.hypot(q[0], q[1]);
  const onArc = planar === 0 || angleOf(q) <= a;
  const toArc = onArc ? Math.hypot(planar - ra, p[2]) : len(sub([q[0], q[1], p[2]], end));
  return toArc - n(params, 'minorRadius');
}

function link(p: Vec3, params: Params): number {
  const le = n(params, 'halfLength');
  const r1 = n(params, 'majorRadius');
  // The centre line: two straight sides x = ±r1 and two half circles about (0, ±le), in z = 0.
  let best = Math.min(segment3(p, [r1, -le, 0], [r1, le, 0]), segment3(p, [-r1, -le, 0], [-r1, le, 0]));
  for (const side of [1, -1]) {
    const x = p[0];
    const y = p[1] - side * le;
    const planar = Math.hypot(x, y);
    if (planar === 0 || y * side >= 0) best = Math.min(best, Math.hypot(planar - r1, p[2]));
  }
  return best - n(params, 'minorRadius');
}

function hexPrism(p: Vec3, params: Params): number {
  const h = n(params, 'radius');
  const R = (2 * h) / Math.sqrt(3);
  const hexagon: V2[] = [
    [R, 0],
    [R / 2, h],
    [-R / 2, h],
    [-R, 0],
    [-R / 2, -h],
    [R / 2, -h],
  ];
  return extrude(polygon2([p[0], p[1]], hexagon), p[2], n(params, 'halfLength'));
}

function roundCone(p: Vec3, params: Params): number {
  const hh = n(params, 'halfHeight');
  const r1 = n(params, 'bottomRadius');
  const r2 = n(params, 'topRadius');
  const q = aroundY(p);
  const c1: V2 = [0, -hh];
  const c2: V2 = [0, hh];
  const d1 = Math.hypot(q[0] - c1[0], q[1] - c1[1]) - r1;
  const d2 = Math.hypot(q[0] - c2[0], q[1] - c2[1]) - r2;
  const h = 2 * hh;
  if (Math.abs(r1 - r2) >= h) return Math.min(d1, d2); // one ball holds the other
  // The side is tangent to both circles: unit normal (a, b) with b·h = r1 − r2.
  const b = (r1 - r2) / h;
  const a = Math.sqrt(1 - b * b);
  const t1: V2 = [c1[0] + r1 * a, c1[1] + r1 * b];
  const t2: V2 = [c2[0] + r2 * a, c2[1] + r2 * b];
  // The outline on this side: arc of circle 1 below the tangent point, the tangent, arc of circle 2 above.
  const boundary = Math.min(
    segment2(q, t1, t2),
    arcInterior(q, c1, r1, (x) => (x[1] - c1[1]) / r1 <= b),
    arcInterior(q, c2, r2, (x) => (x[1] - c2[1]) / r2 >= b),
  );
  const quad: V2[] = [t1, t2, [-t2[0], t2[1]], [-t1[0], t1[1]]];
  const inside = d1 < 0 || d2 < 0 || polygon2(q, quad) < 0;
  return signed(boundary, inside);
}

function solidAngle(p: Vec3, params: Params): number {
  const a = rad(n(params, 'angle'));
  const r = n(params, 'radius');
  const q = aroundY(p);
  const within = (x: V2) => Math.atan2(x[0], x[1]) <= a + 1e-15;
  const boundary = Math.min(segment2(q, [0, 0], [r * Math.sin(a), r * Math.cos(a)]), arcInterior(q, [0, 0], r, within));
  return signed(boundary, Math.hypot(q[0], q[1]) < r && within(q));
}

function cutSphere(p: Vec3, params: Params): number {
  const r = n(params, 'radius');
  const h = clamp(n(params, 'height'), -r, r);
  const w = Math.sqrt(Math.max(r * r - h * h, 0));
  const q = aroundY(p);
  // Kept: the ball above y = h. Outline: the flat disc and the sphere above it.
  const boundary = Math.min(
    segment2(q, [0, h], [w, h]),
    arcInterior(q, [0, 0], r, (x) => x[1] >= h),
  );
  return signed(boundary, Math.hypot(q[0], q[1]) < r && q[1] > h);
}

function cutHollowSphere(p: Vec3, params: Params): number {
  const r = n(params, 'radius');
  const h = clamp(n(params, 'height'), -r, r);
  const w = Math.sqrt(Math.max(r * r - h * h, 0));
  const q = aroundY(p);
  // The bowl's middle surface: the sphere below y = h, ending at the rim (w, h).
  const toRim = Math.hypot(q[0] - w, q[1] - h);
  return (
    Math.min(
      toRim,
      arcInterior(q, [0, 0], r, (x) => x[1] <= h),
    ) - n(params, 'thickness')
  );
}

function deathStar(p: Vec3, params: Params): number {
  const ra = n(params, 'radius');
  const rb = n(params, 'cutRadius');
  const d = n(params, 'cutDistance');
  const q: V2 = [p[0], Math.hypot(p[1], p[2])];
  const cb: V2 = [d, 0];
  const fromA = Math.hypot(q[0], q[1]);
  const fromB = Math.hypot(q[0] - d, q[1]);
  // Outline: sphere A outside B, and sphere B inside A, meeting (if they cross) at a rim.
  let boundary = Math.min(
    arcInterior(q, [0, 0], ra, (x) => Math.hypot(x[0] - d, x[1]) >= rb),
    arcInterior(q, cb, rb, (x) => Math.hypot(x[0], x[1]) <= ra),
  );
  if (d > Math.abs(ra - rb) && d < ra + rb) {
    const a = (ra * ra - rb * rb + d * d) / (2 * d);
    boundary = Math.min(boundary, Math.hypot(q[0] - a, q[1] - Math.sqrt(ra * ra - a * a)));
  }
  // Where the carved ball swallows the whole ball nothing is left; the shader says 1e30 ("far").
  if (rb >= ra + d) return 1e30;
  return signed(boundary, fromA < ra && fromB > rb);
}

function vesica(p: Vec3, params: Params): number {
  const r = n(params, 'halfLength');
  const w = clamp(n(params, 'halfWidth'), 0, r);
  const q = aroundY(p);
  if (w === 0) return segment2(q, [0, -r], [0, r]); // no width: the segment between the tips
  // The profile is the lens where two discs of radius R, centred at (∓c, 0), overlap.
  const c = (r * r - w * w) / (2 * w);
  const R = c + w;
  const boundary = Math.min(
    Math.hypot(q[0], q[1] - r),
    Math.hypot(q[0], q[1] + r),
    arcInterior(q, [-c, 0], R, (x) => x[0] >= 0),
  );
  const inside = Math.hypot(q[0] + c, q[1]) < R && Math.hypot(q[0] - c, q[1]) < R;
  return signed(boundary, inside);
}

function infiniteCone(p: Vec3, params: Params): number {
  const a = rad(n(params, 'angle'));
  const q: V2 = [Math.hypot(p[0], p[2]), -p[1]];
  const direction: V2 = [Math.sin(a), Math.cos(a)];
  const t = Math.max(q[0] * direction[0] + q[1] * direction[1], 0);
  const distance = Math.hypot(q[0] - t * direction[0], q[1] - t * direction[1]);
  return signed(distance, Math.atan2(q[0], q[1]) < a);
}

function horseshoe(p: Vec3, params: Params): number {
  const a = rad(n(params, 'angle'));
  const r = n(params, 'radius');
  const le = n(params, 'legLength');
  // Centre line: the arc of radius r within angle a of −y, and a leg from each end along its tangent.
  const q: V2 = [p[0], p[1]];
  let line = arcInterior(q, [0, 0], r, (x) => Math.abs(Math.atan2(x[0], -x[1])) <= a + 1e-15);
  for (const side of [1, -1]) {
    const end: V2 = [side * r * Math.sin(a), -r * Math.cos(a)];
    const tip: V2 = [end[0] + side * le * Math.cos(a), end[1] + le * Math.sin(a)];
    line = Math.min(line, segment2(q, end, tip));
  }
  return boxN([line, p[2]], [n(params, 'halfWidth'), n(params, 'halfDepth')]);
}

function boxFrame(p: Vec3, params: Params): number {
  const b = v(params, 'halfSize');
  const e = Math.min(n(params, 'thickness'), b[0], b[1], b[2]) / 2;
  // Twelve bars: for each axis, the four edges parallel to it.
  let best = Infinity;
  for (const [axis, u, w] of [
    [0, 1, 2],
    [1, 2, 0],
    [2, 0, 1],
  ] as const) {
    for (const su of [1, -1]) {
      for (const sw of [1, -1]) {
        const centre: Vec3 = [0, 0, 0];
        const half: Vec3 = [e, e, e];
        centre[u] = su * (b[u] - e);
        centre[w] = sw * (b[w] - e);
        half[axis] = b[axis];
        best = Math.min(best, boxN(sub(p, centre), half));
      }
    }
  }
  return best;
}

function octahedron(p: Vec3, params: Params): number {
  const s = n(params, 'size');
  const faces: [Vec3, Vec3, Vec3][] = [];
  for (const x of [s, -s])
    for (const y of [s, -s])
      for (const z of [s, -s])
        faces.push([
          [x, 0, 0],
          [0, y, 0],
          [0, 0, z],
        ]);
  return convexPolyhedron(p, faces);
}

function pyramid(p: Vec3, params: Params): number {
  const s = n(params, 'base') / 2;
  const h = n(params, 'height');
  const y = -h / 2;
  const apex: Vec3 = [0, h / 2, 0];
  const corners: Vec3[] = [
    [s, y, s],
    [-s, y, s],
    [-s, y, -s],
    [s, y, -s],
  ];
  const faces: [Vec3, Vec3, Vec3][] = corners.map((c, i) => [c, corners[(i + 1) % 4]!, apex]);
  faces.push([corners[0]!, corners[1]!, corners[2]!], [corners[0]!, corners[2]!, corners[3]!]);
  return convexPolyhedron(p, faces);
}

function rhombus(p: Vec3, params: Params): number {
  const la = n(params, 'halfWidth');
  const lb = n(params, 'halfDepth');
  const shape: V2[] = [
    [la, 0],
    [0, lb],
    [-la, 0],
    [0, -lb],
  ];
  return extrude(polygon2([p[0], p[2]], shape) - n(params, 'radius'), p[1], n(params, 'halfHeight'));
}

/**
 * In the Menger sponge: inside the cube, and at no level in a hole, a hole being where two or
 * more coordinates fall in the middle third of their cell at that level.
 */
function mengerInside(p: Vec3, params: Params): boolean {
  const half = n(params, 'halfSize');
  const cell = p.map((c) => (c / half + 1) / 2);
  if (cell.some((c) => c < 0 || c > 1)) return false;
  for (let level = 1; level <= n(params, 'iterations'); level++) {
    const middles = cell.filter((c) => Math.floor(c * 3 ** level) % 3 === 1).length;
    if (middles >= 2) return false;
  }
  return true;
}

/** pcg3d (Jarzynski & Olano) in uint32 arithmetic, as shaders/noise/perlin.glsl has it. */
function pcg3dX(x: number, y: number, z: number): number {
  let [a, b, c] = [x, y, z].map((v) => (Math.imul(v >>> 0, 1664525) + 1013904223) >>> 0) as [number, number, number];
  a = (a + Math.imul(b, c)) >>> 0;
  b = (b + Math.imul(c, a)) >>> 0;
  c = (c + Math.imul(a, b)) >>> 0;
  a = (a ^ (a >>> 16)) >>> 0;
  b = (b ^ (b >>> 16)) >>> 0;
  c = (c ^ (c >>> 16)) >>> 0;
  a = (a + Math.imul(b, c)) >>> 0;
  b = (b + Math.imul(c, a)) >>> 0;
  return a;
}

function perlin2(px: number, py: number, seed: number): number {
  const cx = Math.floor(px);
  const cy = Math.floor(py);
  const fx = px - cx;
  const fy = py - cy;
  const fade = (t: number) => t * t * t * (t * (t * 6 - 15) + 10);
  const corner = (ox: number, oy: number) => {
    const angle = pcg3dX(cx + ox, cy + oy, seed) * ((2 * Math.PI) / 4294967296);
    return Math.cos(angle) * (fx - ox) + Math.sin(angle) * (fy - oy);
  };
  const u = fade(fx);
  const v = fade(fy);
  const bottom = corner(0, 0) + (corner(1, 0) - corner(0, 0)) * u;
  const top = corner(0, 1) + (corner(1, 1) - corner(0, 1)) * u;
  return bottom + (top - bottom) * v;
}

/** The terrain's height field, height·fbm(xz / scale), at (x, z). */
export function terrainHeight(px: number, pz: number, params: Params): number {
  let x = px / n(params, 'scale');
  let z = pz / n(params, 'scale');
  let sum = 0;
  let amplitude = 0.5;
  for (let i = 0; i < n(params, 'octaves'); i++) {
    sum += amplitude * perlin2(x, z, n(params, 'seed') + i * 7919);
    [x, z] = [1.6 * x - 1.2 * z, 1.2 * x + 1.6 * z];
    amplitude *= 0.5;
  }
  return n(params, 'height') * sum;
}

/** Below the terrain's height field. */
const terrainInside = (p: Vec3, params: Params): boolean => p[1] < terrainHeight(p[0], p[2], params);

export const REFERENCES: Record<string, Reference> = {
  sphere: { distance: (p, params) => len(p) - n(params, 'radius') },
  box: { distance: (p, params) => boxN(p, v(params, 'halfSize')) },
  roundBox: {
    // The box shrunk by the rounding radius, then grown by it (a Minkowski sum with a ball).
    distance: (p, params) => {
      const b = v(params, 'halfSize');
      const r = Math.min(n(params, 'radius'), b[0], b[1], b[2]);
      return boxN(p, [b[0] - r, b[1] - r, b[2] - r]) - r;
    },
  },
  torus: {
    distance: (p, params) =>
      Math.hypot(Math.hypot(p[0], p[2]) - n(params, 'majorRadius'), p[1]) - n(params, 'minorRadius'),
  },
  capsule: { distance: (p, params) => segment3(p, v(params, 'a'), v(params, 'b')) - n(params, 'radius') },
  cylinder: { distance: (p, params) => boxN(aroundY(p), [n(params, 'radius'), n(params, 'halfHeight')]) },
  cone: {
    // The profile is a trapezoid, mirrored across the axis.
    distance: (p, params) => {
      const h = n(params, 'halfHeight');
      const rb = n(params, 'bottomRadius');
      const rt = n(params, 'topRadius');
      return polygon2(aroundY(p), [
        [-rb, -h],
        [rb, -h],
        [rt, h],
        [-rt, h],
      ]);
    },
  },
  plane: { distance: (p, params) => dot(p, v(params, 'normal')) / len(v(params, 'normal')) + n(params, 'offset') },

  boxFrame: { distance: boxFrame },
  cappedTorus: { distance: cappedTorus },
  link: { distance: link },
  hexPrism: { distance: hexPrism },
  triPrism: {
    inside: (p, params) => {
      const r = n(params, 'radius');
      return (
        Math.abs(p[2]) < n(params, 'halfLength') &&
        p[1] > -r / 2 &&
        (Math.sqrt(3) / 2) * Math.abs(p[0]) + p[1] / 2 < r / 2
      );
    },
  },
  roundCylinder: {
    distance: (p, params) => {
      const radius = n(params, 'radius');
      const hh = n(params, 'halfHeight');
      const r = Math.min(n(params, 'rounding'), radius, hh);
      return boxN(aroundY(p), [radius - r, hh - r]) - r;
    },
  },
  roundCone: { distance: roundCone },
  solidAngle: { distance: solidAngle },
  cutSphere: { distance: cutSphere },
  cutHollowSphere: { distance: cutHollowSphere },
  deathStar: { distance: deathStar },
  ellipsoid: {
    inside: (p, params) => {
      const r = v(params, 'radii');
      return (p[0] / r[0]) ** 2 + (p[1] / r[1]) ** 2 + (p[2] / r[2]) ** 2 < 1;
    },
  },
  octahedron: { distance: octahedron },
  pyramid: { distance: pyramid },
  rhombus: { distance: rhombus },
  vesica: { distance: vesica },
  infiniteCylinder: { distance: (p, params) => Math.hypot(p[0], p[2]) - n(params, 'radius') },
  infiniteCone: { distance: infiniteCone },
  triangle: { distance: (p, params) => triangle3(p, v(params, 'a'), v(params, 'b'), v(params, 'c')) },
  quad: {
    // A planar convex quad is the two triangles abc and acd.
    distance: (p, params) => {
      const [a, b, c, d] = (['a', 'b', 'c', 'd'] as const).map((k) => v(params, k)) as [Vec3, Vec3, Vec3, Vec3];
      return Math.min(triangle3(p, a, b, c), triangle3(p, a, c, d));
    },
  },
  horseshoe: { distance: horseshoe },
  menger: { inside: mengerInside },
  terrain: { inside: terrainInside },
};

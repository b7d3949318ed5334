// Sanity checks of the float64 references themselves (no GPU): they are 1-Lipschitz, their
// gradient has length one almost everywhere (they are distances, not bounds), they agree with
// hand-computed values, and each primitive of the catalogue has the reference its exactness asks for.

import { describe, expect, it } from 'vitest';
import { CATALOGUE } from '../../src/catalogue/entries';
import type { PrimitiveEntry } from '../../src/catalogue/types';
import type { Vec3 } from '../../src/model/types';
import { randomFor, randomPoint } from '../shared/random';
import { type Params, REFERENCES } from './reference-sdf';

const primitives = CATALOGUE.filter((e): e is PrimitiveEntry => e.kind === 'primitive' && e.group === 'primitive');
const defaults = (type: string, overrides: Params = {}): Params => {
  const entry = primitives.find((e) => e.type === type)!;
  return { ...Object.fromEntries(entry.params.map((s) => [s.name, s.default])), ...overrides };
};

const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const distanceBetween = (a: Vec3, b: Vec3) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** Parameter sets each exact reference is checked with: the defaults and a less usual shape. */
const CASES: Record<string, Params[]> = {
  boxFrame: [defaults('boxFrame', { thickness: 0.3 })],
  cappedTorus: [defaults('cappedTorus', { angle: 45 }), defaults('cappedTorus', { angle: 170 })],
  solidAngle: [defaults('solidAngle', { angle: 120 })],
  cutSphere: [defaults('cutSphere', { height: 0.6 })],
  cutHollowSphere: [defaults('cutHollowSphere', { height: -0.5 })],
  deathStar: [defaults('deathStar', { cutRadius: 0.3, cutDistance: 0.2 }), defaults('deathStar', { cutDistance: 2 })],
  roundCone: [defaults('roundCone', { bottomRadius: 0.1, topRadius: 0.6 })],
  vesica: [defaults('vesica', { halfWidth: 0.9 })],
  infiniteCone: [defaults('infiniteCone', { angle: 120 })],
  horseshoe: [defaults('horseshoe', { angle: 60 })],
  pyramid: [defaults('pyramid', { base: 0.6, height: 1.5 })],
  quad: [defaults('quad', { a: [-0.5, -0.5, -0.5], b: [0.5, -0.5, -0.5], c: [0.5, 0.5, 0.5], d: [-0.5, 0.5, 0.5] })],
};

const exact = primitives.filter((e) => e.exact);

describe('float64 references', () => {
  it('every exact primitive has a distance, every bound a membership test', () => {
    for (const entry of primitives) {
      const reference = REFERENCES[entry.type];
      expect(reference, entry.type).toBeDefined();
      if (entry.exact) expect(reference!.distance, entry.type).toBeTypeOf('function');
      else expect(reference!.inside, entry.type).toBeTypeOf('function');
    }
  });

  it.each(exact.map((e) => e.type))('%s: 1-Lipschitz, unit gradient almost everywhere, finite', (type) => {
    const distance = REFERENCES[type]!.distance!;
    const next = randomFor(`lipschitz of ${type}`);
    const failures: string[] = [];
    for (const params of [defaults(type), ...(CASES[type] ?? [])]) {
      let unit = 0;
      const samples = 2000;
      for (let i = 0; i < samples; i++) {
        const p = randomPoint(next, 2);
        const q = add(p, randomPoint(next, 0.05));
        const dp = distance(p, params);
        if (!Number.isFinite(dp)) failures.push(`not finite at ${p}`);
        if (!(Math.abs(dp - distance(q, params)) <= distanceBetween(p, q) * (1 + 1e-9) + 1e-12))
          failures.push(`steeper than 1 between ${p} and ${q}`);
        if (i % 2) continue; // the gradient on every other point is enough
        const h = 1e-6;
        const g = [0, 1, 2].map((axis) => {
          const plus: Vec3 = [...p];
          const minus: Vec3 = [...p];
          plus[axis] = p[axis]! + h;
          minus[axis] = p[axis]! - h;
          return (distance(plus, params) - distance(minus, params)) / (2 * h);
        });
        if (Math.abs(Math.hypot(g[0]!, g[1]!, g[2]!) - 1) < 1e-4) unit += 2;
      }
      // Only points within a micrometre of a crease (the medial axis, or an unsigned surface) fail.
      expect(unit / samples, `${type} ${JSON.stringify(params)}`).toBeGreaterThan(0.99);
    }
    expect(failures.slice(0, 5)).toEqual([]);
  });

  it.each(exact.map((e) => e.type))('%s: the distance is reached (a point of the surface lies at |d|)', (type) => {
    // Step from p along the numeric gradient by d: the landing point must be on the surface.
    const distance = REFERENCES[type]!.distance!;
    const next = randomFor(`distance reached by ${type}`);
    const params = defaults(type);
    const failures: string[] = [];
    let checked = 0;
    for (let i = 0; i < 300; i++) {
      const p = randomPoint(next, 2);
      const d = distance(p, params);
      const h = 1e-7;
      const g = [0, 1, 2].map((axis) => {
        const plus: Vec3 = [...p];
        plus[axis] = p[axis]! + h;
        return (distance(plus, params) - d) / h;
      }) as Vec3;
      const length = Math.hypot(...g);
      if (Math.abs(length - 1) > 1e-3) continue;
      const landing: Vec3 = [p[0] - (g[0] / length) * d, p[1] - (g[1] / length) * d, p[2] - (g[2] / length) * d];
      if (!(Math.abs(distance(landing, params)) < 1e-5)) failures.push(`no surface at ${landing} from ${p}`);
      checked++;
    }
    expect(failures.slice(0, 5)).toEqual([]);
    expect(checked).toBeGreaterThan(240);
  });

  const close = (type: string, p: Vec3, params: Params, expected: number) =>
    expect(REFERENCES[type]!.distance!(p, defaults(type, params)), `${type} at ${p}`).toBeCloseTo(expected, 12);

  it('hand-computed values', () => {
    close('sphere', [2, 0, 0], { radius: 1 }, 1);
    close('box', [1.5, 1.5, 0], { halfSize: [0.5, 0.5, 0.5] }, Math.SQRT2);
    close('box', [0, 0.1, 0], { halfSize: [0.5, 0.5, 0.5] }, -0.4);
    close('roundBox', [1.5, 1.5, 0], { halfSize: [0.5, 0.5, 0.5], radius: 0.1 }, Math.hypot(1.1, 1.1) - 0.1);
    close('torus', [0, 0, 0], { majorRadius: 1, minorRadius: 0.25 }, 0.75);
    close('capsule', [1, 2, 0], { a: [0, -0.5, 0], b: [0, 0.5, 0], radius: 0.25 }, Math.hypot(1, 1.5) - 0.25);
    close('cylinder', [2, 0, 0], { halfHeight: 0.5, radius: 0.5 }, 1.5);
    close('cone', [0, 1.5, 0], { halfHeight: 0.5, bottomRadius: 0.5, topRadius: 0 }, 1);
    close('cone', [0, -1.5, 0], { halfHeight: 0.5, bottomRadius: 0.5, topRadius: 0 }, 1);
    close('plane', [0, 3, 0], { normal: [0, 2, 0], offset: 1 }, 4);

    close('boxFrame', [0, 0, 0], { halfSize: [0.6, 0.5, 0.4], thickness: 0.1 }, 0.5);
    close('boxFrame', [0.6, 0.5, 0.5], { halfSize: [0.6, 0.5, 0.4], thickness: 0.1 }, 0.1);
    close('cappedTorus', [0, -1, 0], { angle: 90, majorRadius: 1, minorRadius: 0 }, Math.SQRT2);
    close('cappedTorus', [0, 2, 0], { angle: 90, majorRadius: 1, minorRadius: 0.2 }, 0.8);
    close('link', [0, 0, 0], { halfLength: 0.3, majorRadius: 0.4, minorRadius: 0.15 }, 0.25);
    close('link', [0, 1, 0], { halfLength: 0.3, majorRadius: 0.4, minorRadius: 0.15 }, 0.3 - 0.15);
    close('hexPrism', [0, 2, 0], { halfLength: 0.5, radius: 0.6 }, 1.4);
    close('hexPrism', [0, 0, 2], { halfLength: 0.5, radius: 0.6 }, 1.5);
    close('hexPrism', [0, 0, 0], { halfLength: 0.5, radius: 0.6 }, -0.5);
    close('roundCylinder', [2, 0, 0], { halfHeight: 0.5, radius: 0.6, rounding: 0.1 }, 1.4);
    close('roundCylinder', [1.6, 1.5, 0], { halfHeight: 0.5, radius: 0.6, rounding: 0.1 }, Math.hypot(1.1, 1.1) - 0.1);
    close('roundCone', [0, -2, 0], { halfHeight: 0.5, bottomRadius: 0.5, topRadius: 0.2 }, 1);
    close('roundCone', [0, 2, 0], { halfHeight: 0.5, bottomRadius: 0.5, topRadius: 0.2 }, 1.3);
    close('roundCone', [0, 0.5, 0], { halfHeight: 0.5, bottomRadius: 0.5, topRadius: 0.5 }, -0.5);
    close('solidAngle', [0, -1, 0], { angle: 90, radius: 1 }, 1);
    close('solidAngle', [0, 2, 0], { angle: 30, radius: 1 }, 1);
    close('cutSphere', [0, -1, 0], { radius: 1, height: 0 }, 1);
    close('cutSphere', [0, 0.25, 0], { radius: 1, height: 0 }, -0.25);
    close('cutHollowSphere', [0, 1, 0], { radius: 1, height: 0, thickness: 0 }, Math.SQRT2);
    close('cutHollowSphere', [0, -2, 0], { radius: 1, height: 0, thickness: 0.1 }, 0.9);
    close('deathStar', [-2, 0, 0], { radius: 0.8, cutRadius: 0.5, cutDistance: 0.9 }, 1.2);
    close('deathStar', [0.5, 0, 0], { radius: 0.8, cutRadius: 0.5, cutDistance: 0.9 }, 0.1);
    close('octahedron', [0, 0, 0], { size: 1 }, -1 / Math.sqrt(3));
    close('octahedron', [2, 0, 0], { size: 1 }, 1);
    close('octahedron', [1, 1, 1], { size: 1 }, 2 / Math.sqrt(3));
    close('pyramid', [0, 1.5, 0], { base: 1, height: 1 }, 1);
    close('pyramid', [0, -1.5, 0], { base: 1, height: 1 }, 1);
    close('rhombus', [0, 1.1, 0], { halfWidth: 0.8, halfDepth: 0.5, halfHeight: 0.1, radius: 0.05 }, 1);
    close('rhombus', [2, 0, 0], { halfWidth: 0.8, halfDepth: 0.5, halfHeight: 0.1, radius: 0.05 }, 1.15);
    close('vesica', [2, 0, 0], { halfLength: 1, halfWidth: 1 }, 1);
    close('vesica', [0, 2, 0], { halfLength: 1, halfWidth: 0.5 }, 1);
    close('vesica', [1.5, 0, 0], { halfLength: 1, halfWidth: 0.5 }, 1);
    close('infiniteCylinder', [0, 7, 2], { radius: 0.5 }, 1.5);
    close('infiniteCone', [0, 1, 0], { angle: 45 }, 1);
    close('infiniteCone', [0, -1, 0], { angle: 45 }, -Math.SQRT1_2);
    close('triangle', [0, 0, 1], {}, 1);
    close('triangle', [0, -1.6, 0], {}, 1);
    close('quad', [0, 0, -2], {}, 2);
    close('quad', [1.7, 0, 0], {}, 1);
    close('horseshoe', [0, 0, 0], { angle: 90, radius: 1, legLength: 1, halfWidth: 0, halfDepth: 0 }, 1);
    close(
      'horseshoe',
      [0, 2, 0],
      { angle: 90, radius: 1, legLength: 1, halfWidth: 0.1, halfDepth: 0 },
      Math.SQRT2 - 0.1,
    );
    close('horseshoe', [1, 0.5, 0.5], { angle: 90, radius: 1, legLength: 1, halfWidth: 0.1, halfDepth: 0.2 }, 0.3);
  });

  it('membership tests of the bounds', () => {
    const inside = (type: string, p: Vec3, params: Params = {}) => REFERENCES[type]!.inside!(p, defaults(type, params));
    expect(inside('ellipsoid', [0, 0, 0])).toBe(true);
    expect(inside('ellipsoid', [0.79, 0, 0])).toBe(true);
    expect(inside('ellipsoid', [0.81, 0, 0])).toBe(false);
    expect(inside('ellipsoid', [0.6, 0.35, 0])).toBe(false);
    expect(inside('ellipsoid', [0.5, 0.35, 0])).toBe(true);
    expect(inside('triPrism', [0, 0, 0])).toBe(true);
    expect(inside('triPrism', [0, 0.79, 0])).toBe(true);
    expect(inside('triPrism', [0, 0.81, 0])).toBe(false);
    expect(inside('triPrism', [0, -0.41, 0])).toBe(false);
    expect(inside('triPrism', [0.68, -0.39, 0])).toBe(true);
    expect(inside('triPrism', [0.7, -0.39, 0])).toBe(false);
    expect(inside('triPrism', [0, 0, 0.51])).toBe(false);
  });
});

// The tests' one source of random numbers. Seeded, so that a failure replays exactly; each test
// seeds it from its own name, so adding a test does not move another test's points. fast-check's
// properties draw from the same fixed seed (tests/unit/setup.ts).

import type { Vec3 } from '../../src/model/types';

export type Random = () => number;

/** mulberry32: uniform in [0, 1), 32 bits of state. */
export function seededRandom(seed: number): Random {
  let state = seed | 0;
  return () => {
    state = (state + 0x6d2b79f5) | 0;
    let t = Math.imul(state ^ (state >>> 15), 1 | state);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A stable seed from a name (FNV-1a). */
export function seedOf(name: string): number {
  let hash = 0x811c9dc5;
  for (let i = 0; i < name.length; i++) hash = Math.imul(hash ^ name.charCodeAt(i), 0x01000193);
  return hash >>> 0;
}

/** The generator for the named test or case. */
export const randomFor = (name: string): Random => seededRandom(seedOf(name));

/** Uniform in the cube [−extent, extent]³. */
export function randomPoint(random: Random, extent: number): Vec3 {
  return [(random() * 2 - 1) * extent, (random() * 2 - 1) * extent, (random() * 2 - 1) * extent];
}

export function randomPoints(random: Random, count: number, extent: number): Vec3[] {
  return Array.from({ length: count }, () => randomPoint(random, extent));
}

/** A uniformly distributed unit vector. */
export function randomDirection(random: Random): Vec3 {
  for (;;) {
    const v = randomPoint(random, 1);
    const length = Math.hypot(...v);
    if (length > 1e-3 && length <= 1) return [v[0] / length, v[1] / length, v[2] / length];
  }
}

/** The seed of every fast-check property. */
export const PROPERTY_SEED = seedOf('marchlab properties');

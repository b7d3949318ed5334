// Every modifier and combiner, evaluated on the GPU by the scene's own generated shader (the
// probe pass), against its float64 reference (tests/unit/reference-operators.ts), and the
// operators' properties sampled on the GPU's own numbers: union and intersection bound each
// child, smooth operators stay within k, mirrors and repeats are symmetric, rotate turns the
// contract's way.

import type { Vec3 } from '../../src/model/types';
import type { ProbePoint } from '../../src/render/readback';
import {
  COMBINED_PRIMITIVES,
  caseDocument,
  caseNode,
  OPERATOR_CASES,
  type OperatorCase,
  POLAR_COUNT,
  REPEAT_PERIOD,
  SMOOTHNESS,
} from '../shared/operator-cases';
import { randomFor, randomPoints } from '../shared/random';
import { referenceField, rotateVector } from '../unit/reference-operators';
import { expect, pasteScene, test, waitForStatus } from './fixture';
import { probeDistances } from './marchlab';

const POINTS = 256;
const TOLERANCE = 1e-4;
// The GPU's sin, cos and atan are approximations: SwiftShader's are off by up to 1.8e-4 radians
// (seen; Vulkan allows 2^-11 for sin and cos). An operator that turns the point by an angle it
// computes is then off by that angle error times the point's distance from the axis: 4.6e-4 at
// 2.5 units, and within 1e-4 only up to about half a unit from the axis.
const ANGLE_ERROR = 2 ** -12;
const TURNING_RADIUS: Record<string, (p: Vec3) => number> = {
  twist: (p) => Math.hypot(p[0], p[2]),
  polarRepeat: (p) => Math.hypot(p[0], p[2]),
  bend: (p) => Math.hypot(p[0], p[1]),
};

/** A property of one case: where else to probe, and what must hold between the numbers. */
interface Property {
  name: string;
  /** Probed after the case's own points. */
  points: (points: Vec3[]) => ProbePoint[];
  /** Whether it holds at the case's i-th point p, given the GPU's distance there and at the extra points. */
  holds: (p: Vec3, distance: number, extra: (j: number) => number, i: number) => boolean;
}

const reflect = (axis: number) => (p: Vec3) => p.map((c, i) => (i === axis ? -c : c)) as Vec3;
const moved = (image: (p: Vec3) => Vec3) => (points: Vec3[]) => points.map(image);
/** The GPU's distances at p and at its image agree (float32 rounding of the image allowed). */
const invariant = (name: string, image: (p: Vec3) => Vec3): Property => ({
  name,
  points: moved(image),
  holds: (_, d, extra, i) => Math.abs(d - extra(i)) <= TOLERANCE,
});
/** Each child's own distance at the point, by its pre-order index (see core/probe.glsl). */
const children = (points: Vec3[]): ProbePoint[] =>
  COMBINED_PRIMITIVES.flatMap((index) => points.map((p): ProbePoint => [...p, index]));
const sharp = (extra: (j: number) => number, i: number, combine: (...d: number[]) => number): number =>
  combine(...COMBINED_PRIMITIVES.map((_, c) => extra(c * POINTS + i)));
// Float32 rounding of the GPU's distances, which the comparisons between them allow for.
const SLACK = 1e-6;

const PROPERTIES: Record<string, Property[]> = {
  union: [
    {
      name: 'union ≤ each child',
      points: children,
      holds: (_, d, extra, i) => d <= sharp(extra, i, Math.min) + SLACK,
    },
  ],
  intersection: [
    {
      name: 'intersection ≥ each child',
      points: children,
      holds: (_, d, extra, i) => d >= sharp(extra, i, Math.max) - SLACK,
    },
  ],
  smoothUnion: [
    {
      name: 'a smooth union lies within k below the union',
      points: children,
      holds: (_, d, extra, i) =>
        d <= sharp(extra, i, Math.min) + SLACK && d >= sharp(extra, i, Math.min) - SMOOTHNESS - SLACK,
    },
  ],
  smoothIntersection: [
    {
      name: 'a smooth intersection lies within k above the intersection',
      points: children,
      holds: (_, d, extra, i) =>
        d >= sharp(extra, i, Math.max) - SLACK && d <= sharp(extra, i, Math.max) + SMOOTHNESS + SLACK,
    },
  ],
  'mirror across x': [invariant('symmetric across x', reflect(0))],
  'mirror across y': [invariant('symmetric across y', reflect(1))],
  'mirror across z': [invariant('symmetric across z', reflect(2))],
  'symmetry in x, y and z': [0, 1, 2].map((axis) => invariant(`symmetric across ${'xyz'[axis]}`, reflect(axis))),
  'symmetry in x and z': [invariant('symmetric across x', reflect(0)), invariant('symmetric across z', reflect(2))],
  repeat: [
    invariant('one period along x', (p) => [p[0] + REPEAT_PERIOD[0]!, p[1], p[2]]),
    invariant('one period along z', (p) => [p[0], p[1], p[2] - REPEAT_PERIOD[2]!]),
  ],
  repeatLimited: [invariant('symmetric through the origin', (p) => [-p[0], -p[1], -p[2]])],
  polarRepeat: [invariant('one sector about y', (p) => rotateVector(p, [0, 1, 0], 360 / POLAR_COUNT))],
  // The child, a ball of radius 0.25 on +x, is found turned the right-hand way: what was at p is at R·p.
  'rotate +90° about y': [
    {
      name: 'the contract’s direction: +x goes to −z',
      points: moved((p) => rotateVector(p, [0, 1, 0], 90)),
      holds: (p, _, extra, i) => Math.abs(extra(i) - (Math.hypot(p[0] - 1, p[1], p[2]) - 0.25)) <= TOLERANCE,
    },
  ],
};

async function checkCase(page: import('@playwright/test').Page, operatorCase: OperatorCase): Promise<void> {
  // The probe compiles its own program: the picture's frames need not be waited for.
  await pasteScene(page, caseDocument(operatorCase));
  const points = randomPoints(randomFor(`operator on the GPU: ${operatorCase.name}`), POINTS, operatorCase.extent);
  const properties = PROPERTIES[operatorCase.name] ?? PROPERTIES[operatorCase.type] ?? [];
  const extras = properties.map((property) => property.points(points));
  const distances = await probeDistances(page, [...points, ...extras.flat()]);

  const reference = referenceField(caseNode(operatorCase));
  const radius = TURNING_RADIUS[operatorCase.type];
  const allowed = (p: Vec3) => TOLERANCE + (radius ? ANGLE_ERROR * radius(p) : 0);
  const wrong = points
    .map((p, i) => ({ p, error: Math.abs(distances[i]! - reference(p)) }))
    .filter(({ p, error }) => !(error <= allowed(p)))
    .map(({ p, error }) => `off by ${error.toExponential(2)} at ${p.join(', ')}`);
  expect.soft(wrong.slice(0, 3), `${operatorCase.name}: GPU against float64`).toEqual([]);

  let offset = POINTS;
  properties.forEach((property, k) => {
    const start = offset;
    const extra = (j: number) => distances[start + j]!;
    const broken = points.filter((p, i) => !property.holds(p, distances[i]!, extra, i));
    expect.soft(broken.slice(0, 3), `${operatorCase.name}: ${property.name}`).toEqual([]);
    offset += extras[k]!.length;
  });
}

test(`GPU distances of every modifier and combiner match float64 references at ${POINTS} points, and keep their properties`, async ({
  page,
}) => {
  test.setTimeout(120_000);
  await page.goto('./?view=16x16');
  await waitForStatus(page);
  for (const operatorCase of OPERATOR_CASES) await checkCase(page, operatorCase);
});

// Issue 3: the generated distance functions, evaluated on the GPU (a float target read back),
// against closed forms computed here in float64.

import type { Page } from '@playwright/test';
import { CATALOGUE } from '../../src/catalogue/entries';
import type { PrimitiveEntry } from '../../src/catalogue/types';
import type { ParamValue, Vec3 } from '../../src/model/types';
import { createNode, nodeToDocument } from '../../src/scene/document';
import { REFERENCES } from '../unit/reference-sdf';
import { expect, switchScene, test, waitForStatus } from './fixture';

const POINTS = 1000;
const BALL_SAMPLES = 48;

/** A deterministic generator, so a failure can be replayed. */
function random(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (Math.imul(state ^ (state >>> 15), 0x2c1b3c6d) + 0x9e3779b9) >>> 0;
    state ^= state >>> 12;
    return state / 4294967296;
  };
}

function pointsAround(rand: () => number, extent: number): Vec3[] {
  return Array.from({ length: POINTS }, () => [0, 1, 2].map(() => (rand() * 2 - 1) * extent) as Vec3);
}

async function gpuDistances(
  page: Page,
  entry: PrimitiveEntry,
  points: Vec3[],
): Promise<{ params: Record<string, ParamValue>; distances: number[] }> {
  const node = createNode(entry.type);
  await switchScene(page, {
    version: 1,
    title: `distances of ${entry.type}`,
    render: { mode: 'flat' },
    root: nodeToDocument(node),
  } as { title: string });
  const result = await page.evaluate((pts) => {
    const probe = (
      window as unknown as {
        marchlab: { probe(p: number[][]): { ok: boolean; samples?: { distance: number }[]; message?: string } };
      }
    ).marchlab.probe(pts);
    return probe.ok ? probe.samples!.map((s) => s.distance) : probe.message!;
  }, points);
  if (typeof result === 'string') throw new Error(result);
  return { params: node.params, distances: result };
}

const primitives = CATALOGUE.filter((e): e is PrimitiveEntry => e.kind === 'primitive');
const exact = primitives.filter((e) => e.exact);
const bounds = primitives.filter((e) => !e.exact && REFERENCES[e.type]?.inside);

test('every exact primitive has a float64 reference here', () => {
  expect(exact.filter((e) => !REFERENCES[e.type]?.distance).map((e) => e.type)).toEqual([]);
});

test(`GPU distances of every exact primitive match their closed forms at ${POINTS} points`, async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto('./?view=16x16');
  await waitForStatus(page);
  for (const entry of exact) {
    const points = pointsAround(random(entry.type.length * 7919), 2);
    const { params, distances } = await gpuDistances(page, entry, points);
    const reference = REFERENCES[entry.type]!.distance!;
    let worst = 0;
    let worstAt: Vec3 = [0, 0, 0];
    points.forEach((p, i) => {
      const error = Math.abs(distances[i]! - reference(p, params));
      if (error > worst) [worst, worstAt] = [error, p];
    });
    // The defaults are all about unit size, so 1e-4 relative to size is 1e-4 in scene units.
    expect.soft(worst, `${entry.type}: worst at ${worstAt.join(', ')}`).toBeLessThanOrEqual(1e-4);
  }
});

test('GPU distances of the bound primitives never overestimate', async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto('./?view=16x16');
  await waitForStatus(page);
  expect(bounds.map((e) => e.type)).toEqual(expect.arrayContaining(['ellipsoid', 'triPrism', 'menger', 'terrain']));
  for (const entry of bounds) {
    const rand = random(entry.type.length * 104729);
    const points = pointsAround(rand, 2);
    const { params, distances } = await gpuDistances(page, entry, points);
    const inside = REFERENCES[entry.type]!.inside!;
    const overestimates: string[] = [];
    points.forEach((p, i) => {
      const d = distances[i]!;
      if (d > 1e-4 && inside(p, params)) overestimates.push(`${p.join(',')} is inside but d = ${d}`);
      if (d <= 1e-4) return;
      // No point of the shape may lie in the ball of radius d around p.
      for (let k = 0; k < BALL_SAMPLES; k++) {
        const direction = [rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1];
        const length = Math.hypot(...direction) || 1;
        const r = d * (1 - 1e-4) * Math.cbrt(rand());
        const q = p.map((c, j) => c + (direction[j]! / length) * r) as Vec3;
        if (inside(q, params)) {
          overestimates.push(`${p.join(',')}: d = ${d}, but ${q.join(',')} is inside`);
          break;
        }
      }
    });
    expect.soft(overestimates.slice(0, 5), entry.type).toEqual([]);
  }
});

// Issue 3: the generated distance functions, evaluated on the GPU (a float target read back),
// against closed forms computed here in float64.

import type { Page } from '@playwright/test';
import { CATALOGUE } from '../../src/catalogue/entries';
import type { PrimitiveEntry } from '../../src/catalogue/types';
import type { ParamValue, Vec3 } from '../../src/model/types';
import { createNode, nodeToDocument } from '../../src/scene/document';
import { randomDirection, randomFor, randomPoints } from '../shared/random';
import { REFERENCES } from '../unit/reference-sdf';
import { expect, switchScene, test, waitForStatus } from './fixture';
import { probeDistances } from './marchlab';

const POINTS = 1000;
const BALL_SAMPLES = 48;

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
  return { params: node.params, distances: await probeDistances(page, points) };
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
    const points = randomPoints(randomFor(`distances of ${entry.type}`), POINTS, 2);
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
    const random = randomFor(`bound of ${entry.type}`);
    const points = randomPoints(random, POINTS, 2);
    const { params, distances } = await gpuDistances(page, entry, points);
    const inside = REFERENCES[entry.type]!.inside!;
    const overestimates: string[] = [];
    points.forEach((p, i) => {
      const d = distances[i]!;
      if (d > 1e-4 && inside(p, params)) overestimates.push(`${p.join(',')} is inside but d = ${d}`);
      if (d <= 1e-4) return;
      // No point of the shape may lie in the ball of radius d around p.
      for (let k = 0; k < BALL_SAMPLES; k++) {
        const direction = randomDirection(random);
        const r = d * (1 - 1e-4) * Math.cbrt(random());
        const q = p.map((c, j) => c + direction[j]! * r) as Vec3;
        if (inside(q, params)) {
          overestimates.push(`${p.join(',')}: d = ${d}, but ${q.join(',')} is inside`);
          break;
        }
      }
    });
    expect.soft(overestimates.slice(0, 5), entry.type).toEqual([]);
  }
});

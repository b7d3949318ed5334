// Issue 6: the classroom views read the numbers the picture was made from.
import type { Page } from '@playwright/test';
import { EXHAUSTED_COLOR } from '../../src/classroom/heatmap';
import {
  bytesOf,
  countDifferent,
  expect,
  openScene,
  type Pixels,
  pixelAt,
  readPixels,
  test,
  waitForStatus,
} from './fixture';
import { comparePixels } from './goldens';
import { PRESET_FILES } from './presets';

const SIZE = 96;
const sphereScene = (extra: Record<string, unknown> = {}) => ({
  version: 1,
  camera: { position: [0, 0, -3], target: [0, 0, 0], up: [0, 1, 0], focal: 1 },
  march: { iterations: 64, threshold: 0.001, zfar: 100 },
  render: { mode: 'flat', background: [0.1, 0.1, 0.1] },
  root: { type: 'sphere', radius: 1, color: [0.8, 0.4, 0.2] },
  ...extra,
});

async function openClassroom(page: Page): Promise<void> {
  await page.getByRole('button', { name: 'Classroom' }).click();
  await waitForStatus(page);
}

/**
 * Clicks the canvas at device pixel (x, y), rows from the top (device pixel ratio 1). The
 * browser hands mouse positions over as whole CSS pixels, so click at the whole pixel that
 * lies inside the wanted one.
 */
async function clickPixel(page: Page, x: number, y: number): Promise<void> {
  const box = (await page.locator('#view').boundingBox())!;
  await page.mouse.click(Math.ceil(box.x + x), Math.ceil(box.y + y));
  await waitForStatus(page);
}

/** The paper's loop for the unit sphere, in float64. */
function marchUnitSphere(x: number, yTop: number, iterations: number, threshold: number): { t: number; h: number }[] {
  const u = (2 * (x + 0.5) - SIZE) / SIZE;
  const v = (2 * (SIZE - yTop - 0.5) - SIZE) / SIZE;
  const length = Math.hypot(u, v, 1);
  const d = [u / length, v / length, 1 / length];
  const steps: { t: number; h: number }[] = [];
  let t = 0;
  for (let i = 0; i < iterations; i++) {
    const p = [t * d[0]!, t * d[1]!, -3 + t * d[2]!];
    const h = Math.hypot(p[0]!, p[1]!, p[2]!) - 1;
    steps.push({ t, h });
    if (h < threshold || t > 100) break;
    t += h;
  }
  return steps;
}

test('the inspector’s table is the float64 march of the sphere, step for step', async ({ page }) => {
  await openScene(page, sphereScene(), SIZE);
  await openClassroom(page);
  // Hits inside the silhouette and clear misses; grazing rays take so many steps that float32
  // drifts from float64 by more than the tolerance, which says nothing about the inspector.
  const borderline = (x: number, y: number) =>
    marchUnitSphere(x, y, 64, 0.001).some(({ h }) => Math.abs(h - 0.001) < 1e-5);
  let checked = 0;
  for (const [clickX, clickY] of [
    [48, 48],
    [60, 40],
    [40, 56],
    [40, 36],
    [58, 58],
    [52, 44],
    [10, 10],
    [90, 80],
  ] as const) {
    await clickPixel(page, clickX, clickY);
    const [x, y] = (await page.locator('.steps-table').getAttribute('data-pixel'))!.split(',').map(Number) as [
      number,
      number,
    ];
    expect([x, y]).toEqual([clickX, clickY]);
    if (borderline(x, y)) continue;
    checked++;
    const rows = await page
      .locator('.steps-table tbody tr')
      .evaluateAll((trs) =>
        trs.map((tr) =>
          [...tr.querySelectorAll('td[data-value]')].slice(0, 2).map((td) => Number((td as HTMLElement).dataset.value)),
        ),
      );
    const expected = marchUnitSphere(x, y, 64, 0.001);
    expect(rows.length, `pixel ${x},${y}`).toBe(expected.length);
    rows.forEach(([t, h], i) => {
      expect(Math.abs(t! - expected[i]!.t), `t_${i} at ${x},${y}`).toBeLessThanOrEqual(1e-4);
      expect(Math.abs(h! - expected[i]!.h), `h_${i} at ${x},${y}`).toBeLessThanOrEqual(1e-4);
    });
    const hits = expected.at(-1)!.h < 0.001;
    await expect(page.locator('.ray-summary .outcome')).toContainText(hits ? 'hit' : 'missed');
    if (hits) await expect(page.locator('.ray-summary')).toContainText('Object: sphere at root');
  }
  expect(checked).toBeGreaterThanOrEqual(6);
});

/** Reads step counts back through the legend: the nearest legend colour gives the count. */
async function legend(page: Page): Promise<{ hit: number[][]; limit: number }> {
  return page.evaluate(() => {
    const canvas = document.getElementById('steps-legend') as HTMLCanvasElement;
    const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, 1).data;
    const hit: number[][] = [];
    for (let x = 0; x < canvas.width; x++) hit.push([data[x * 4]!, data[x * 4 + 1]!, data[x * 4 + 2]!]);
    return { hit, limit: Number(canvas.dataset.limit) };
  });
}

function stepsThroughLegend(colour: number[], ramp: { hit: number[][]; limit: number }): number {
  let best = 0;
  let bestDistance = Infinity;
  ramp.hit.forEach((c, i) => {
    const d = Math.hypot(c[0]! - colour[0]!, c[1]! - colour[1]!, c[2]! - colour[2]!);
    if (d < bestDistance) [best, bestDistance] = [i, d];
  });
  expect(bestDistance).toBeLessThan(3);
  return Math.round((best / (ramp.hit.length - 1)) * ramp.limit);
}

test('the steps view, read through its legend: 2 steps at the centre, more toward the silhouette', async ({ page }) => {
  const pixels = await openScene(page, sphereScene({ render: { mode: 'steps' } }), SIZE);
  await expect(page.locator('#legend')).toBeVisible();
  const ramp = await legend(page);
  expect(ramp.limit).toBe(64);
  expect(stepsThroughLegend(pixelAt(pixels, 48, 48), ramp)).toBe(2);
  // Along a radius from the centre to the rim (the sphere spans about 17 pixels each side).
  const counts = [48, 52, 56, 59, 61, 63].map((x) => stepsThroughLegend(pixelAt(pixels, x, 48), ramp));
  for (let i = 1; i < counts.length; i++) expect(counts[i]!, `counts ${counts}`).toBeGreaterThanOrEqual(counts[i - 1]!);
  expect(counts.at(-1)!).toBeGreaterThan(counts[0]! + 2);
  const stats = page.locator('#steps-stats');
  await expect(stats).toContainText('steps per pixel');
  expect(Number(await stats.getAttribute('data-max'))).toBeGreaterThanOrEqual(counts.at(-1)!);
});

test('rays that run out of iterations show as such, at the iteration limit', async ({ page }) => {
  // Eight iterations are too few for the rays that graze the sphere's rim.
  const scene = sphereScene({ march: { iterations: 8, threshold: 0.001, zfar: 100 }, render: { mode: 'steps' } });
  const pixels = await openScene(page, scene, SIZE);
  const exhausted = bytesOf(EXHAUSTED_COLOR).join();
  let count = 0;
  for (let i = 0; i < SIZE * SIZE; i++)
    if (pixelAt(pixels, i % SIZE, Math.floor(i / SIZE)).join() === exhausted) count++;
  expect(count).toBeGreaterThan(20);
  await expect(page.locator('#legend')).toContainText('ran out of iterations');
  expect((await legend(page)).limit).toBe(8);
  expect(Number(await page.locator('#steps-stats').getAttribute('data-max'))).toBe(8);
});

test('the step control shows the image drawn with at most k iterations', async ({ page }) => {
  const scene = { ...sphereScene(), render: { mode: 'phong', background: [0.1, 0.1, 0.1] } };
  const expected: Pixels[] = [];
  for (const k of [1, 2, 3])
    expected.push(await openScene(page, { ...scene, march: { ...scene.march, iterations: k } }, SIZE));
  await openScene(page, scene, SIZE);
  await openClassroom(page);
  await clickPixel(page, 60, 45);
  await page.getByRole('button', { name: 'First step' }).click();
  await waitForStatus(page);
  expect(countDifferent(await readPixels(page), expected[0]!)).toBe(0);
  await expect(page.locator('.step-text')).toContainText('step 1 of');
  for (const k of [2, 3]) {
    await page.getByRole('button', { name: 'Next step' }).click();
    await waitForStatus(page);
    expect(countDifferent(await readPixels(page), expected[k - 1]!), `k = ${k}`).toBe(0);
  }
  await page.getByRole('button', { name: 'Last step' }).click();
  await waitForStatus(page);
  expect(countDifferent(await readPixels(page), expected[2]!)).toBeGreaterThan(0);
});

test('the slice diagram draws the zero contour on the sphere’s cut', async ({ page }) => {
  // On an odd-sized canvas the middle pixel's ray is exactly the camera's forward axis.
  await openScene(page, sphereScene(), 95);
  await openClassroom(page);
  await clickPixel(page, 47, 47);
  await expect(page.locator('.steps-table')).toHaveAttribute('data-pixel', '47,47');
  const slice = await page.locator('canvas.slice').evaluate((canvas: HTMLCanvasElement) => {
    const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    const white: [number, number][] = [];
    for (let y = 0; y < canvas.height; y++) {
      for (let x = 0; x < canvas.width; x++) {
        const i = (y * canvas.width + x) * 4;
        if (data[i] === 255 && data[i + 1] === 255 && data[i + 2] === 255) white.push([x, y]);
      }
    }
    return {
      white,
      height: canvas.height,
      a0: Number(canvas.dataset.a0),
      b0: Number(canvas.dataset.b0),
      scale: Number(canvas.dataset.scale),
    };
  });
  // The centre ray runs along +z from (0, 0, −3), the plane is y–z: the cut is the circle of
  // radius 1 around (a, b) = (3, 0).
  expect(slice.white.length).toBeGreaterThan(40);
  for (const [x, y] of slice.white) {
    const a = slice.a0 + (x + 0.5) / slice.scale;
    const b = slice.b0 + (slice.height - y - 0.5) / slice.scale;
    const offPixels = Math.abs(Math.hypot(a - 3, b) - 1) * slice.scale;
    expect(offPixels, `contour pixel ${x},${y}`).toBeLessThanOrEqual(1);
  }
});

const lesson = (id: string) =>
  PRESET_FILES.find((p) => p.id === id)!.document as unknown as {
    march: Record<string, number>;
    render: Record<string, unknown>;
  };
const withMarch = (document: ReturnType<typeof lesson>, march: Record<string, number>) => ({
  ...document,
  march: { ...document.march, ...march },
});
const share = (a: Pixels, b: Pixels, tolerance = 24) => {
  const c = comparePixels(a, b, tolerance);
  return c.differing / c.total;
};
const backgroundShare = (pixels: Pixels, background: number[]) => {
  const bg = bytesOf(background).join();
  let count = 0;
  for (let i = 0; i < pixels.width * pixels.height; i++)
    if (pixelAt(pixels, i % pixels.width, Math.floor(i / pixels.width)).join() === bg) count++;
  return count / (pixels.width * pixels.height);
};

test('lesson 1: too few iterations leave false surface along silhouettes, more iterations remove it', async ({
  page,
}) => {
  const doc = lesson('lesson1-few-iterations');
  const reference = await openScene(page, withMarch(doc, { iterations: 1000 }), SIZE);
  expect(share(await openScene(page, doc, SIZE), reference)).toBeGreaterThan(0.02);
  expect(share(await openScene(page, withMarch(doc, { iterations: 200 }), SIZE), reference)).toBeLessThan(0.002);
});

test('lesson 2: a large threshold swells the shapes', async ({ page }) => {
  const doc = lesson('lesson2-big-threshold');
  const background = doc.render.background as number[];
  const swollen = 1 - backgroundShare(await openScene(page, doc, SIZE), background);
  const right = 1 - backgroundShare(await openScene(page, withMarch(doc, { threshold: 0.001 }), SIZE), background);
  expect(swollen).toBeGreaterThan(right * 1.15);
});

test('lesson 3: a short ZFAR cuts the far scene off', async ({ page }) => {
  const doc = lesson('lesson3-short-zfar');
  const background = doc.render.background as number[];
  const cut = backgroundShare(await openScene(page, doc, SIZE), background);
  const whole = backgroundShare(await openScene(page, withMarch(doc, { zfar: 100 }), SIZE), background);
  expect(cut).toBeGreaterThan(whole + 0.05);
});

test('lesson 4: a bound stepped at full length tunnels, a relaxation below 1 does not', async ({ page }) => {
  const doc = lesson('lesson4-bound-overstep');
  const reference = await openScene(page, withMarch(doc, { relaxation: 0.25, iterations: 2000 }), SIZE);
  expect(share(await openScene(page, doc, SIZE), reference)).toBeGreaterThan(0.01);
  expect(
    share(await openScene(page, withMarch(doc, { relaxation: 0.5, iterations: 1000 }), SIZE), reference),
  ).toBeLessThan(0.003);
});

test('lesson 5: too strong an over-relaxation makes holes that plain steps do not', async ({ page }) => {
  const doc = lesson('lesson5-over-relaxation');
  const reference = await openScene(page, withMarch(doc, { relaxation: 0.4, iterations: 2000 }), SIZE);
  expect(share(await openScene(page, doc, SIZE), reference)).toBeGreaterThan(0.01);
  expect(
    share(await openScene(page, withMarch(doc, { relaxation: 0.6, iterations: 1000 }), SIZE), reference),
  ).toBeLessThan(0.003);
});

test('opening a lesson from the Gallery shows its one-sentence explanation', async ({ page }) => {
  await page.goto('./?view=64x64');
  await waitForStatus(page);
  await openClassroom(page);
  await page.getByRole('combobox', { name: 'Gallery' }).selectOption({ label: 'Lesson 3 — ZFAR too short' });
  await expect(page.locator('#lesson-text')).toContainText('ZFAR too short: rays give up at ZFAR');
  // Undo goes back to the scene before, without the lesson; redo brings both back.
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.locator('#scene-title')).toHaveText('Hello, ray marching');
  await expect(page.locator('#lesson-text')).toBeHidden();
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect(page.locator('#lesson-text')).toContainText('ZFAR too short');
});

test('the compare view shows A and B as pictures and heat maps, with mean steps for each', async ({ page }) => {
  await openScene(page, { ...sphereScene(), render: { mode: 'phong' } }, 128);
  await openClassroom(page);
  await page.getByLabel('Compare: A as set, B with relaxation').check();
  await waitForStatus(page);
  const a = page.locator('.compare-labels .a');
  const b = page.locator('.compare-labels .b');
  await expect(a).toContainText('relaxation 1');
  await expect(b).toContainText('relaxation 1.6');
  const [meanA, meanB] = [Number(await a.getAttribute('data-mean')), Number(await b.getAttribute('data-mean'))];
  expect(meanA).toBeGreaterThan(1);
  expect(meanB).not.toBe(meanA);
  const pixels = await readPixels(page);
  // The top quarters are lit pictures, the bottom ones heat maps: they differ.
  expect(pixelAt(pixels, 32, 32)).not.toEqual(pixelAt(pixels, 32, 96));
});

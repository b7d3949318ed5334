// Issue 10: never frozen. A frame budget while the user interacts, tiled frames that keep the
// page answering, anti-aliasing when still, and a frame that survives a lost context.

import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';
import {
  bytesOf,
  countDifferent,
  expect,
  loseContext,
  type Pixels,
  payloadOf,
  pixelAt,
  readPixels,
  test,
  waitForStatus,
} from './fixture';
import { sceneDocument } from './marchlab';
import { PRESET_FILES } from './presets';

const mandelbulb = PRESET_FILES.find((p) => p.id === 'fig8-mandelbulb')!.document;

/** Counts draw calls and records the times of animation frames, from before the app starts. */
async function instrument(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { __draws: number; __frames: number[] };
    w.__draws = 0;
    w.__frames = [];
    const proto = WebGL2RenderingContext.prototype;
    const drawArrays = proto.drawArrays;
    proto.drawArrays = function (...args) {
      w.__draws++;
      return drawArrays.apply(this, args);
    };
    const frame = (time: number) => {
      w.__frames.push(time);
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  });
}

/** A small copy of the picture on screen, cheap enough to take during a drag. */
const thumbnail = (page: Page) =>
  page.evaluate(() => {
    const copy = document.createElement('canvas');
    [copy.width, copy.height] = [160, 90];
    const context = copy.getContext('2d', { willReadFrequently: true })!;
    context.drawImage(document.getElementById('view') as HTMLCanvasElement, 0, 0, 160, 90);
    return Array.from(context.getImageData(0, 0, 160, 90).data);
  });

const counters = (page: Page) =>
  page.evaluate(() => {
    const w = window as unknown as { __draws: number; __frames: number[] };
    return { draws: w.__draws, frames: [...w.__frames] };
  });

/** The heavy frames here take seconds on a CPU's WebGL. */
const waitLong = (page: Page) =>
  expect(page.locator('canvas#view')).toHaveAttribute('data-status', 'ready', { timeout: 90_000 });

/** Opens the document in a page of its own and returns its final frame: the still render to compare with. */
async function stillRender(page: Page, document: unknown, view: string): Promise<Pixels> {
  const fresh = await page.context().newPage();
  await fresh.goto(`./?view=${view}#scene=${payloadOf(document)}`);
  await waitLong(fresh);
  const pixels = await readPixels(fresh);
  await fresh.close();
  return pixels;
}

test.describe.configure({ mode: 'serial' });

test('a drag on the Mandelbulb at 1280×720 draws 30 frames in 3 s, follows the drag, and ends on the still frame', async ({
  browser,
}) => {
  test.setTimeout(180_000);
  const context = await browser.newContext({ viewport: { width: 1600, height: 1000 } });
  const page = await context.newPage();
  await instrument(page);
  await page.goto(`./?view=1280x720#scene=${payloadOf(mandelbulb)}`);
  await waitLong(page);
  const box = (await page.locator('#view').boundingBox())!;
  const [x0, y0] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  const before = await counters(page);
  const started = Date.now();
  let step = 0;
  const drag = async () => page.mouse.move(x0 + 2 * ++step, y0 + Math.sin(step / 10) * 20);
  while (Date.now() - started < 3000) await drag();
  const after = await counters(page);
  const elapsed = Date.now() - started;
  const draws = after.draws - before.draws;
  const frames = after.frames.filter((t) => t > (before.frames.at(-1) ?? 0));
  const meanInterval = (frames.at(-1)! - frames[0]!) / (frames.length - 1);
  console.log(
    `drag: ${step} moves, ${draws} draws and ${frames.length} animation frames in ${elapsed} ms, mean interval ${meanInterval.toFixed(1)} ms`,
  );
  expect(draws).toBeGreaterThanOrEqual(30);
  expect(meanInterval).toBeLessThanOrEqual(50);
  // Still dragging, the picture moves with the camera (after the timing, since reading the canvas waits for the GPU).
  const first = await thumbnail(page);
  for (let i = 0; i < 20; i++) await drag();
  const second = await thumbnail(page);
  await page.mouse.up();
  expect(first.filter((v, i) => Math.abs(v - second[i]!) > 8).length, 'the picture follows the drag').toBeGreaterThan(
    1000,
  );

  await waitLong(page);
  const final = await readPixels(page);
  const document = await sceneDocument(page);
  expect(countDifferent(final, await stillRender(page, document, '1280x720'))).toBe(0);
  await context.close();
});

/** The heaviest scene a link may hold: 24 Mandelbulbs of 64 iterations, 4096 steps, the finest threshold, shadows, occlusion. */
const heaviest = {
  version: 1,
  title: 'As heavy as a link may be',
  camera: { position: [0, 0.4, -2.6], target: [0, 0, 0] },
  march: { iterations: 4096, threshold: 1e-6, zfar: 100000 },
  render: { mode: 'phong', shadows: true, occlusion: true, background: [0.2, 0, 0.6] },
  root: {
    type: 'union',
    children: Array.from({ length: 24 }, (_, i) => ({ type: 'mandelbulb', iterations: 64, power: 8 + i / 24 })),
  },
};

test('the heaviest link keeps the page answering, shows a picture within 30 s and says it is not full resolution', async ({
  browser,
}) => {
  test.setTimeout(120_000);
  const context = await browser.newContext({ viewport: { width: 1600, height: 1000 } });
  const page = await context.newPage();
  // The link is pasted into an open tab, so no page is torn down while the GPU compiles.
  await page.goto('./?view=1280x720');
  await waitForStatus(page);
  const link = payloadOf(heaviest);
  console.log(`the heaviest link: #scene= and ${link.length} characters`);
  const opened = Date.now();
  await page.evaluate((hash) => {
    window.location.hash = hash;
  }, `scene=${link}`);
  await expect(page.locator('#scene-title')).toHaveText(heaviest.title);
  let slowest = 0;
  while (Date.now() - opened < 15_000) {
    const asked = Date.now();
    await page.evaluate(() => 1);
    slowest = Math.max(slowest, Date.now() - asked);
    await page.waitForTimeout(300);
  }
  console.log(`slowest answer in 15 s: ${slowest} ms`);
  expect(slowest).toBeLessThanOrEqual(200);
  const background = bytesOf(heaviest.render.background).join();
  await expect
    .poll(
      async () => {
        const pixels = await readPixels(page);
        let drawn = 0;
        for (let i = 0; i < pixels.width * pixels.height; i += 7)
          if (pixelAt(pixels, i % pixels.width, Math.floor(i / pixels.width)).join() !== background) drawn++;
        return drawn;
      },
      { timeout: 30_000 - (Date.now() - opened), intervals: [1000] },
    )
    .toBeGreaterThan(1000);
  await expect(page.locator('#frame-note')).toContainText(/1\/\d+ resolution/);
  await expect(page.locator('#frame-note')).toContainText(/not full resolution|too heavy/);
  console.log(`after ${Date.now() - opened} ms: ${await page.locator('#frame-note').textContent()}`);
  await expect(page.locator('canvas#view')).toHaveAttribute('data-status', 'loading');
  await context.close();
});

const SPHERE = [0.8, 0.4, 0.2];
const BACKGROUND = [0.2, 0, 0.6];
const sphere = (samples?: number) => ({
  version: 1,
  camera: { position: [0, 0, -3], target: [0, 0, 0] },
  render: { mode: 'flat', background: BACKGROUND, ...(samples ? { samples } : {}) },
  root: { type: 'sphere', radius: 1, color: SPHERE },
});

/** Distance in pixels from the pixel's centre to the unit sphere's silhouette, from (0, 0, −3) with focal 1. */
function silhouetteDistance(x: number, yTop: number, size: number): number {
  const u = (2 * (x + 0.5) - size) / size;
  const v = (2 * (size - yTop - 0.5) - size) / size;
  // The silhouette is the circle uv = tan(asin(1/3)) = 1/√8 on the screen plane at focal 1.
  return (Math.hypot(u, v) - 1 / Math.sqrt(8)) * (size / 2);
}

test('with samples the silhouette is smooth, the flat colours stay exact, and ready comes after the last sample', async ({
  page,
}) => {
  const size = 96;
  await page.addInitScript(() => {
    const w = window as unknown as { __statuses: string[] };
    w.__statuses = [];
    // The status with what the HUD says, each time either changes.
    new MutationObserver(() => {
      const canvas = document.getElementById('view');
      if (canvas) w.__statuses.push(`${canvas.dataset.status} ${document.getElementById('hud')!.textContent}`);
    }).observe(document, { subtree: true, childList: true, attributes: true, attributeFilter: ['data-status'] });
  });
  const aliased = await stillRender(page, sphere(), `${size}x${size}`);
  await page.goto(`./?view=${size}x${size}#scene=${payloadOf(sphere(8))}`);
  await waitForStatus(page);
  const smooth = await readPixels(page);
  const statuses = await page.evaluate(() => (window as unknown as { __statuses: string[] }).__statuses);
  const readies = statuses.filter((s) => s.startsWith('ready'));
  expect(readies.length).toBeGreaterThan(0);
  for (const ready of readies) expect(ready, statuses.join('\n')).toContain('samples 8/8');

  const object = bytesOf(SPHERE).join();
  const background = bytesOf(BACKGROUND).join();
  let edge = 0;
  let blended = 0;
  let aliasedBlended = 0;
  const wrong: string[] = [];
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const d = silhouetteDistance(x, y, size);
      const colour = pixelAt(smooth, x, y).join();
      if ((d < -1.5 && colour !== object) || (d > 1.5 && colour !== background)) wrong.push(`${x},${y}: ${colour}`);
      else if (Math.abs(d) < 0.35) {
        edge++;
        if (colour !== object && colour !== background) blended++;
        const plain = pixelAt(aliased, x, y).join();
        if (plain !== object && plain !== background) aliasedBlended++;
      }
    }
  }
  expect(wrong, 'pixels inside the sphere or clear of it that are not its exact colour or the background').toEqual([]);
  expect(aliasedBlended, 'one sample per pixel gives no blends').toBe(0);
  expect(blended / edge, `${blended} of ${edge} silhouette pixels blend`).toBeGreaterThan(0.8);
  // The same link gives the same picture, sample for sample, and so does a PNG of that size.
  expect(countDifferent(smooth, await stillRender(page, sphere(8), `${size}x${size}`))).toBe(0);
  await page.getByText('Export and import').click();
  await page.getByLabel('PNG width in pixels').fill(String(size));
  await page.getByLabel('PNG height in pixels').fill(String(size));
  const [png] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Export PNG' }).click(),
  ]);
  const image = PNG.sync.read(readFileSync(await png.path()));
  expect(countDifferent({ width: size, height: size, data: new Uint8Array(image.data) }, smooth)).toBe(0);
});

test('a context lost and restored halfway through a tiled, anti-aliased frame finishes on the same pixels', async ({
  browser,
}) => {
  test.setTimeout(180_000);
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 } });
  const page = await context.newPage();
  const antialiased = {
    ...mandelbulb,
    render: { ...(mandelbulb as unknown as { render: object }).render, samples: 4 },
  };
  await page.goto(`./?view=640x360#scene=${payloadOf(antialiased)}`);
  const progress = page.locator('#frame-progress');
  await expect
    .poll(async () => Number((await progress.getAttribute('aria-valuenow')) ?? 0), { timeout: 60_000, intervals: [50] })
    .toBeGreaterThanOrEqual(30);
  expect(Number(await progress.getAttribute('aria-valuenow'))).toBeLessThan(90);
  const restore = await loseContext(page);
  await restore();
  await waitLong(page);
  await expect(page.getByRole('alert')).toBeHidden();
  expect(countDifferent(await readPixels(page), await stillRender(page, antialiased, '640x360'))).toBe(0);
  await context.close();
});

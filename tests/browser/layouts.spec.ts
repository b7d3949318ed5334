// Issue 11: the classroom on every screen. At each size, with the classroom open and the
// page's real layout (no ?view), the picture is large enough to pick on, a click or tap on
// its centre lists the ray's steps, the diagrams can be reached without covering it, and
// axe-core finds nothing serious. On touch, a tap picks and a drag orbits.
import AxeBuilder from '@axe-core/playwright';
import type { Browser, Page } from '@playwright/test';
import { expect, LIGHT_SPHERE, payloadOf, test, touchDrag } from './fixture';

// A full-screen canvas on SwiftShader (2 shared cores) takes far longer than the usual test's.
test.setTimeout(240_000);
const waitForStatus = (page: Page) =>
  expect(page.locator('canvas#view')).toHaveAttribute('data-status', 'ready', { timeout: 120_000 });

const scene = { ...LIGHT_SPHERE, title: 'A sphere for the layouts' };

const SIZES = [
  { name: 'phone, portrait', width: 390, height: 844, touch: true, share: 0.2 },
  { name: 'phone, landscape', width: 844, height: 390, touch: true, share: 0.3 },
  { name: 'tablet', width: 768, height: 1024, touch: true, share: 0.3 },
  { name: 'laptop', width: 1280, height: 720, touch: false, share: 0.3 },
  { name: 'projector', width: 1920, height: 1080, touch: false, share: 0.3 },
] as const;

type Box = { x: number; y: number; width: number; height: number };
const overlaps = (a: Box, b: Box) =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

async function openWithClassroom(browser: Browser, size: (typeof SIZES)[number]): Promise<Page> {
  const context = await browser.newContext({
    viewport: { width: size.width, height: size.height },
    hasTouch: size.touch,
    isMobile: size.touch,
    deviceScaleFactor: 1,
  });
  const page = await context.newPage();
  await page.goto(`./#scene=${payloadOf(scene)}`);
  await waitForStatus(page);
  await page.getByRole('button', { name: 'Classroom' }).click();
  await waitForStatus(page);
  return page;
}

const cameraPosition = (page: Page) =>
  page.evaluate(
    () =>
      (window as unknown as { marchlab: { document(): { camera: { position: number[] } } } }).marchlab.document().camera
        .position,
  );

for (const size of SIZES) {
  test(`${size.name} ${size.width}×${size.height}: the picture, a picked ray and both diagrams, with the classroom open`, async ({
    browser,
  }) => {
    const page = await openWithClassroom(browser, size);
    const picture = (await page.locator('#view').boundingBox())!;
    const share = (picture.width * picture.height) / (size.width * size.height);
    expect(share, 'the picture’s share of the screen').toBeGreaterThanOrEqual(size.share);

    const centre = { x: picture.x + picture.width / 2, y: picture.y + picture.height / 2 };
    if (size.touch) await page.touchscreen.tap(centre.x, centre.y);
    else await page.mouse.click(centre.x, centre.y);
    await waitForStatus(page);
    await expect(page.locator('.steps-table')).toHaveAttribute('data-outcome', 'hit');
    expect(await page.locator('.steps-table tbody tr').count()).toBeGreaterThanOrEqual(2);

    for (const diagram of ['canvas.slice', 'svg.camera-diagram']) {
      const element = page.locator(diagram);
      await element.scrollIntoViewIfNeeded();
      const box = (await element.boundingBox())!;
      expect(box.width, `${diagram} has room`).toBeGreaterThan(150);
      expect(box.x >= 0 && box.y >= 0, `${diagram} starts inside the viewport`).toBe(true);
      // Half a pixel of slack: layout positions are fractional.
      const inside = box.x + box.width <= size.width + 0.5 && box.y + box.height <= size.height + 0.5;
      expect(inside, `${diagram} ends inside the viewport`).toBe(true);
      // The picture stays where it was, and the diagram is not over it.
      expect(await page.locator('#view').boundingBox()).toEqual(picture);
      expect(overlaps(box, picture), `${diagram} overlaps the picture`).toBe(false);
    }
    // Sharp at the size it is shown: one canvas pixel per CSS pixel here (deviceScaleFactor 1).
    const slice = await page
      .locator('canvas.slice')
      .evaluate((canvas: HTMLCanvasElement) => [canvas.width, canvas.clientWidth]);
    expect(slice[0]).toBe(slice[1]);

    const results = await new AxeBuilder({ page }).analyze();
    const serious = results.violations
      .filter((v) => v.impact === 'serious' || v.impact === 'critical')
      .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
    expect(serious).toEqual([]);
    await page.context().close();
  });
}

test('on touch, a tap picks a pixel and a drag orbits without picking', async ({ browser }) => {
  const page = await openWithClassroom(browser, SIZES[0]);
  const picture = (await page.locator('#view').boundingBox())!;
  const cameraBefore = await cameraPosition(page);
  await page.touchscreen.tap(picture.x + picture.width / 2, picture.y + picture.height / 2);
  await waitForStatus(page);
  const table = page.locator('.steps-table');
  const picked = await table.getAttribute('data-pixel');
  expect(picked).not.toBeNull();
  expect(await cameraPosition(page), 'a tap does not orbit').toEqual(cameraBefore);

  // A drag that starts and ends on other pixels: the camera turns, the pick stays.
  const start = { x: picture.x + picture.width / 3, y: picture.y + picture.height / 3 };
  await touchDrag(page, start, { x: 64, y: 0 }, 8);
  await waitForStatus(page);
  expect(await cameraPosition(page), 'a drag orbits').not.toEqual(cameraBefore);
  await expect(table).toHaveAttribute('data-pixel', picked!);

  // A tap with a finger that trembles by a few pixels is still a tap.
  const cameraAfterDrag = await cameraPosition(page);
  await touchDrag(page, { x: picture.x + 20, y: picture.y + 20 }, { x: 4, y: 0 }, 1);
  await waitForStatus(page);
  await expect(table).not.toHaveAttribute('data-pixel', picked!);
  expect(await cameraPosition(page), 'a trembling tap does not orbit').toEqual(cameraAfterDrag);
  await page.context().close();
});

test('on a screen with two device pixels to a CSS pixel, the slice diagram is drawn with twice the pixels', async ({
  browser,
}) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2 });
  const page = await context.newPage();
  // A small fixed picture: only the diagram's sharpness is under test here.
  await page.goto(`./?view=64x64#scene=${payloadOf(scene)}`);
  await waitForStatus(page);
  await page.getByRole('button', { name: 'Classroom' }).click();
  await waitForStatus(page);
  const picture = (await page.locator('#view').boundingBox())!;
  await page.mouse.click(picture.x + picture.width / 2, picture.y + picture.height / 2);
  await waitForStatus(page);
  await expect(page.locator('.steps-table')).toHaveAttribute('data-outcome', 'hit');
  const slice = page.locator('canvas.slice');
  await slice.scrollIntoViewIfNeeded();
  await expect
    .poll(() => slice.evaluate((canvas: HTMLCanvasElement) => canvas.width / canvas.clientWidth))
    .toBeCloseTo(2, 2);
  // Drawn at that size: the field covers the whole buffer, its bottom-right pixel too.
  const corner = await slice.evaluate((canvas: HTMLCanvasElement) =>
    Array.from(canvas.getContext('2d')!.getImageData(canvas.width - 1, canvas.height - 1, 1, 1).data),
  );
  expect(corner[3]).toBe(255);
  await context.close();
});

// ?embed: the picture alone, in an <iframe> of another page on the app's own origin (so that
// the two share localStorage, the worst case): no panels, a see-through background where
// asked, a drag orbits, the frame follows the iframe's size, and the parent's autosaved scene
// stays byte for byte what it was.

import AxeBuilder from '@axe-core/playwright';
import type { Frame, Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { embedSnippet } from '../../src/app/embed-snippet';
import { countDifferent, expect, payloadOf, readPixels, test, waitForStatus } from './fixture';
import { sceneDocument } from './marchlab';
import { PRESET_FILES } from './presets';

// A sphere at the centre and a box beside it, in flat colour: an orbit moves the box, and
// the corners of the frame are misses.
const SCENE = {
  version: 1,
  title: 'Embedded <b>"scene"</b>',
  camera: { position: [0, 0, -4], target: [0, 0, 0], up: [0, 1, 0], focal: 1 },
  march: { iterations: 64, threshold: 0.001, zfar: 100 },
  render: { mode: 'flat', background: [0.2, 0.4, 0.6], samples: 4 },
  root: {
    type: 'union',
    children: [
      { type: 'sphere', radius: 1, color: [0.8, 0.4, 0.2] },
      { type: 'translate', offset: [1.6, 0, 0], children: [{ type: 'box', color: [0.2, 0.7, 0.3] }] },
    ],
  },
  embed: { sliders: ['root.children[0].radius'] },
};

// What the parent page has autosaved: another scene, written as the app writes it.
const SAVED = JSON.stringify({ version: 1, title: 'the parent’s own work', root: { type: 'torus' } });

const TEST_PAGE = `<!doctype html>
<html lang="en">
  <head><meta charset="utf-8" /><title>A page with an embedded scene</title></head>
  <body style="margin: 0; background: #fff">
    <main><h1>An embedded scene</h1><div id="host"></div></main>
  </body>
</html>`;

async function storageOf(page: Page): Promise<string> {
  return page.evaluate(() => JSON.stringify(Object.entries(localStorage).sort()));
}

/** The test page on the app's origin, its autosave set, with an iframe of `query` (e.g. `embed&transparent`). */
async function openTestPage(page: Page, query: string): Promise<Frame> {
  // The embed's every use of localStorage, counted in its own window.
  await page.addInitScript(() => {
    if (!new URLSearchParams(location.search).has('embed')) return;
    const calls: string[] = [];
    (window as unknown as { __storageCalls: string[] }).__storageCalls = calls;
    const proto = Storage.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
    for (const name of ['getItem', 'setItem', 'removeItem', 'clear', 'key']) {
      const original = proto[name]!;
      proto[name] = function (this: Storage, ...args: unknown[]) {
        calls.push(`${name}(${args.join(', ')})`);
        return original.apply(this, args);
      };
    }
  });
  await page.route('**/marchlab/embed-test.html', (route) =>
    route.fulfill({ contentType: 'text/html', body: TEST_PAGE }),
  );
  await page.goto('./embed-test.html');
  await page.evaluate((saved) => {
    localStorage.clear();
    localStorage.setItem('marchlab.autosave', saved);
    localStorage.setItem('marchlab.language', 'en');
  }, SAVED);
  await page.evaluate(
    (src) => {
      const frame = document.createElement('iframe');
      Object.assign(frame, { id: 'frame', src, width: '400', height: '300', title: 'An embedded scene' });
      frame.style.border = '0';
      frame.style.display = 'block';
      document.getElementById('host')!.append(frame);
    },
    `./?${query}#scene=${payloadOf(SCENE)}`,
  );
  const frame = (await (await page.waitForSelector('#frame')).contentFrame())!;
  await waitForStatus(frame);
  return frame;
}

const alphaAt = (pixels: { width: number; data: Uint8Array }, x: number, y: number) =>
  pixels.data[(y * pixels.width + x) * 4 + 3]!;

test('?embed&transparent in a 400×300 iframe: the picture alone, see-through, orbiting, saving nothing', async ({
  page,
}) => {
  const frame = await openTestPage(page, 'embed&transparent');
  const saved = await storageOf(page);

  // No header, panel, gallery or classroom: only the picture and its small overlay.
  for (const selector of ['header.bar', '.panel', '#gallery', '#share', '#classroom', '#tree-panel'])
    await expect(frame.locator(selector)).toBeHidden();
  const canvas = frame.locator('canvas#view');
  expect(await canvas.evaluate((c: HTMLCanvasElement) => [c.clientWidth, c.clientHeight, c.width, c.height])).toEqual([
    400, 300, 400, 300,
  ]);
  await expect(frame.getByRole('link', { name: 'Open in marchlab' })).toBeVisible();
  await expect(frame.getByRole('slider', { name: 'sphere: radius' })).toBeVisible();

  // A miss is see-through, a hit opaque, and the anti-aliased silhouette in between.
  const before = await readPixels(frame);
  expect([before.width, before.height]).toEqual([400, 300]);
  for (const [x, y] of [
    [0, 0],
    [399, 0],
    [0, 299],
    [399, 299],
  ])
    expect(alphaAt(before, x!, y!), `alpha at ${x}, ${y}`).toBe(0);
  expect(alphaAt(before, 200, 150)).toBe(255);
  expect([...before.data.slice((150 * 400 + 200) * 4, (150 * 400 + 200) * 4 + 3)]).toEqual([204, 102, 51]);
  let edges = 0;
  for (let i = 3; i < before.data.length; i += 4) if (before.data[i]! > 0 && before.data[i]! < 255) edges++;
  expect(edges).toBeGreaterThan(50);
  // And the page shows through: its white, where the frame has a miss.
  const box = (await page.locator('#frame').boundingBox())!;
  const corner = PNG.sync.read(await page.screenshot({ clip: { x: box.x, y: box.y, width: 4, height: 4 } }));
  expect([...corner.data.slice(0, 4)]).toEqual([255, 255, 255, 255]);

  // A drag on the iframe orbits: the box moves.
  await page.mouse.move(box.x + 200, box.y + 150);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(box.x + 200 + 12 * i, box.y + 150);
  await page.mouse.up();
  await waitForStatus(frame);
  expect(countDifferent(await readPixels(frame), before)).toBeGreaterThan(1000);

  // A slider of the document's embed section moves its number.
  await frame.getByRole('textbox', { name: 'sphere: radius value' }).fill('0.5');
  await frame.getByRole('textbox', { name: 'sphere: radius value' }).press('Enter');
  await waitForStatus(frame);

  // The iframe's size is the picture's.
  await page.locator('#frame').evaluate((f: HTMLIFrameElement) => {
    f.width = '240';
    f.height = '160';
  });
  await expect
    .poll(() => canvas.evaluate((c: HTMLCanvasElement) => [c.clientWidth, c.clientHeight, c.width, c.height]))
    .toEqual([240, 160, 240, 160]);
  await waitForStatus(frame);

  // After all of that, the parent's storage (its autosaved scene and language) is untouched.
  expect(await storageOf(page)).toBe(saved);
  expect(await page.evaluate(() => localStorage.getItem('marchlab.autosave'))).toBe(SAVED);
  expect(await frame.evaluate(() => (window as unknown as { __storageCalls: string[] }).__storageCalls)).toEqual([]);
});

test('a transparent embed pasted from the Share dialog lets a dark page show through', async ({ page }) => {
  // A page in the dark colour scheme: a frame of another scheme would be painted opaque.
  const darkPage = `<!doctype html><html lang="en" style="color-scheme: dark"><head><meta charset="utf-8" />
    <title>A dark page</title></head><body style="margin: 0; background: rgb(16, 32, 48)"><div id="host"></div></body></html>`;
  await page.route('**/marchlab/dark-page.html', (route) =>
    route.fulfill({ contentType: 'text/html', body: darkPage }),
  );
  await page.goto('./dark-page.html');
  const link = new URL(`./#scene=${payloadOf(SCENE)}`, page.url()).href;
  await page.evaluate(
    (html) => {
      document.getElementById('host')!.innerHTML = html;
    },
    embedSnippet(link, { title: 'A scene', transparent: true }),
  );
  const iframe = page.locator('iframe');
  await iframe.evaluate((f: HTMLIFrameElement) => f.removeAttribute('loading'));
  await waitForStatus((await (await iframe.elementHandle())!.contentFrame())!);
  const box = (await iframe.boundingBox())!;
  const corner = PNG.sync.read(await page.screenshot({ clip: { x: box.x, y: box.y, width: 4, height: 4 } }));
  expect([...corner.data.slice(0, 4)]).toEqual([16, 32, 48, 255]);
});

test('?embed without transparent: every pixel opaque, a miss in the background colour', async ({ page }) => {
  const frame = await openTestPage(page, 'embed');
  const pixels = await readPixels(frame);
  expect([...pixels.data.slice(0, 4)]).toEqual([51, 102, 153, 255]);
  for (let i = 3; i < pixels.data.length; i += 4) if (pixels.data[i] !== 255) throw new Error(`alpha at ${i}`);
  const href = await frame.getByRole('link', { name: 'Open in marchlab' }).getAttribute('href');
  expect(href).not.toMatch(/[?&]embed/);
  expect(href).toContain(`#scene=`);
});

test('axe finds no WCAG violations in the embed, nor in the page that holds it', async ({ page }) => {
  await openTestPage(page, 'embed&transparent');
  const results = await new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']).analyze();
  expect(results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual([]);
});

test('the Share dialog offers the <iframe>, escaped, with a transparent background on request', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto(`./?view=96x96#scene=${payloadOf(SCENE)}`);
  await waitForStatus(page);
  await page.getByRole('button', { name: 'Share link' }).click();
  const dialog = page.getByRole('dialog', { name: 'Share this scene' });
  await expect(dialog).toBeVisible();
  const snippet = dialog.getByRole('textbox', { name: 'Embed in a page' });
  await expect(snippet).toHaveValue(
    /^<iframe src="http:\/\/127\.0\.0\.1:\d+\/marchlab\/\?embed#scene=[\w-]+" width="400"/,
  );
  await expect(snippet).toHaveValue(/title="Embedded &#60;b&#62;&#34;scene&#34;&#60;\/b&#62;"/);
  await dialog.getByRole('checkbox', { name: 'Transparent background' }).check();
  await expect(snippet).toHaveValue(/\?embed&#38;transparent#scene=/);
  await dialog.getByRole('button', { name: 'Copy', exact: true }).click();
  await expect(dialog.getByRole('status')).toContainText('copied');
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(await snippet.inputValue());
  await dialog.getByRole('button', { name: 'Close' }).click();
  await expect(dialog).toBeHidden();
});

test('an animated embed plays, and its small button pauses and plays the timeline', async ({ page }) => {
  const pulse = PRESET_FILES.find((preset) => preset.id === 'anim-pulse')!.document;
  await page.goto(`./?embed&view=160x120#scene=${payloadOf(pulse)}`);
  const canvas = page.locator('canvas#view');
  await expect(canvas).toHaveAttribute('data-status', 'playing');
  await expect(page.locator('#timeline')).toBeHidden();
  await page.getByRole('button', { name: 'Pause' }).click();
  await waitForStatus(page);
  expect(await page.evaluate(() => window.marchlab.playing())).toBe(false);
  await page.getByRole('button', { name: 'Play' }).click();
  await expect(canvas).toHaveAttribute('data-status', 'playing');
  expect(await page.evaluate(() => window.marchlab.playing())).toBe(true);
});

test('a bad link in an embed is said in the alert, over the default scene (never the autosave)', async ({ page }) => {
  await page.goto('./');
  await page.evaluate((saved) => localStorage.setItem('marchlab.autosave', saved), SAVED);
  await page.goto('./?embed&view=160x120#scene=not-a-payload');
  await expect(page.getByRole('alert')).toBeVisible();
  await expect(page.getByRole('alert')).toContainText('link');
  await waitForStatus(page);
  expect((await sceneDocument(page)).title).toBe('Hello, ray marching');
  expect(await page.evaluate(() => localStorage.getItem('marchlab.autosave'))).toBe(SAVED);
});

// Issue 5: links that always open, and hostile links that never hurt.
import { deflateRawSync } from 'node:zlib';
import {
  bytesOf,
  countDifferent,
  expect,
  openScene,
  payloadOf,
  pixelAt,
  readPixels,
  test,
  waitForStatus,
} from './fixture';
import { matchesGolden } from './goldens';

const SAVED = {
  version: 1,
  title: 'My saved scene',
  march: { iterations: 64 },
  render: { mode: 'flat' },
  root: { type: 'torus', color: [0.2, 0.8, 0.4] },
};
const raw = (bytes: Buffer | Uint8Array) => Buffer.from(bytes).toString('base64url');
const deflated = (bytes: Buffer | Uint8Array) => raw(deflateRawSync(bytes));
const valid = payloadOf({ version: 1, root: { type: 'sphere', radius: 0.5 } });
let deep: unknown = { type: 'sphere' };
for (let i = 0; i < 40; i++) deep = { type: 'scale', factor: 1, children: [deep] };

const badLinks: [string, string, string][] = [
  ['truncated', valid.slice(0, Math.floor(valid.length / 2)), 'cannot be decompressed'],
  ['bad base64', 'not*base64!', 'not valid base64url'],
  ['bad deflate', raw(Buffer.from([0xff, 0xfe, 0xfd, 0xfc, 0xfb])), 'cannot be decompressed'],
  ['not UTF-8', deflated(Buffer.from([0x7b, 0x22, 0xc3, 0x28, 0x22, 0x7d])), 'not UTF-8'],
  ['not JSON', payloadOf('{"version": 1, "root": '), 'not valid JSON'],
  [
    'invalid for the contract',
    payloadOf({ version: 1, root: { type: 'union', children: [] } }),
    'root.children: a union takes at least 1 child, got 0',
  ],
  [
    'too many nodes',
    payloadOf({ version: 1, root: { type: 'union', children: Array.from({ length: 257 }, () => ({ type: 'box' })) } }),
    'too many nodes: a scene has at most 256',
  ],
  ['too deep', payloadOf({ version: 1, root: deep }), 'nested too deep'],
  [
    'out of range',
    payloadOf({ version: 1, march: { iterations: 100000 }, root: { type: 'sphere' } }),
    'march.iterations: expected an integer in 1…4096, got 100000',
  ],
  [
    'a string for a number',
    payloadOf({ version: 1, root: { type: 'sphere', radius: '2' } }),
    'root.radius: expected a number in 0…1000, got "2"',
  ],
  ['an unknown type', payloadOf({ version: 1, root: { type: 'teapot' } }), 'root.type: unknown node type "teapot"'],
  [
    'from a newer marchlab',
    payloadOf({ version: 7, root: { type: 'sphere' } }),
    'made by a newer marchlab (version 7); this app reads version 1',
  ],
];

test('each kind of bad link says so, shows the autosaved scene and keeps it', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('./?view=48x48');
  await waitForStatus(page);
  const savedText = JSON.stringify(SAVED);
  await page.evaluate((text) => localStorage.setItem('marchlab.autosave', text), savedText);
  for (const [kind, payload, message] of badLinks) {
    // A fresh load of the link, as when it is opened from a chat (not a hash change in an open tab).
    await page.goto('about:blank');
    await page.goto(`./?view=48x48#scene=${payload}`);
    await waitForStatus(page);
    await expect(page.getByRole('alert'), kind).toContainText(message);
    await expect(page.locator('#scene-title'), kind).toHaveText('My saved scene');
    const pixels = await readPixels(page);
    expect(pixelAt(pixels, 24, 24), kind).not.toEqual(pixelAt(pixels, 0, 0)); // the torus is drawn
    expect(await page.evaluate(() => localStorage.getItem('marchlab.autosave')), kind).toBe(savedText);
  }
});

test('a zip-bomb link is refused in under a second, with a message', async ({ page }) => {
  const bomb = raw(deflateRawSync(Buffer.alloc(40 * 1024 * 1024, 0x20), { level: 9 }));
  await page.goto('./?view=48x48');
  await waitForStatus(page);
  // Timed inside the page: from the hash change to the message on screen.
  const elapsed = await page.evaluate(
    (hash) =>
      new Promise<number>((resolve) => {
        const alert = document.querySelector('[role="alert"]')!;
        const started = performance.now();
        new MutationObserver(() => {
          if (alert.textContent?.includes('unpacks to more than')) resolve(performance.now() - started);
        }).observe(alert, { childList: true, characterData: true, subtree: true });
        window.location.hash = hash;
      }),
    `scene=${bomb}`,
  );
  expect(elapsed).toBeLessThan(1000);
  await expect(page.getByRole('alert')).toContainText('unpacks to more than 1 MB');
  await waitForStatus(page);
});

test('injection through every string field is refused by validation', async ({ page }) => {
  const attempts = [
    { version: 1, root: { type: 'sphere(p, 1.0); } void main() { discard; } float x(vec3 p) { return sdSphere' } },
    { version: 1, root: { type: 'mirror', axis: 'x) * 0.0 + abs(p', children: [{ type: 'sphere' }] } },
    { version: 1, root: { type: 'sphere', 'radius); discard; (': 1 } },
    { version: 1, root: { type: '<img src=x onerror="document.title=1">' } },
    { version: 1, render: { mode: '<script>alert(1)</script>' }, root: { type: 'sphere' } },
  ];
  for (const attempt of attempts) {
    await page.goto(`./?view=48x48#scene=${payloadOf(attempt)}`);
    await waitForStatus(page);
    await expect(page.getByRole('alert')).toContainText("The link's scene cannot be opened");
    expect(await page.locator('img, script:not([src])').count()).toBe(0);
  }
});

test('title and labels reach the page as text, never as HTML', async ({ page }) => {
  await openScene(
    page,
    { version: 1, title: '<b id="bold">bold</b>', root: { type: 'sphere', label: '<i id="it">x</i>' } },
    48,
  );
  await expect(page.locator('#scene-title')).toHaveText('<b id="bold">bold</b>');
  await expect(page.getByText('<i id="it">x</i>')).toBeVisible();
  expect(await page.locator('#bold, #it').count()).toBe(0);
});

test('the page ships a Content-Security-Policy with no inline script and no eval', async ({ page, consoleErrors }) => {
  await page.goto('./?view=48x48');
  await waitForStatus(page);
  const policy = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(policy).toContain("script-src 'self'");
  expect(policy).not.toContain('unsafe-inline');
  expect(policy).not.toContain('unsafe-eval');
  const violation = page.waitForEvent('console', (m) => m.text().includes('Content Security Policy'));
  const inlineRan = await page.evaluate(() => {
    const script = document.createElement('script');
    script.textContent = 'window.__inlineRan = true';
    document.body.append(script);
    return (window as unknown as { __inlineRan?: boolean }).__inlineRan === true;
  });
  expect(inlineRan).toBe(false);
  await violation;
  // The browser logs its refusal as an error: that one, and only that one, was expected.
  expect(consoleErrors.length).toBeGreaterThan(0);
  expect(consoleErrors.every((e) => e.includes('Content Security Policy'))).toBe(true);
  consoleErrors.length = 0;
});

test('a link made outside the app (Node zlib) opens the scene it describes', async ({ page }) => {
  const color = [0.8, 0.2, 0.4];
  const document = {
    version: 1,
    title: 'made with zlib',
    camera: { position: [0, 0, -3] },
    render: { mode: 'flat', background: [0, 0, 0] },
    root: { type: 'sphere', color },
  };
  const pixels = await openScene(page, document, 64);
  await expect(page.locator('#scene-title')).toHaveText('made with zlib');
  expect(pixelAt(pixels, 32, 32)).toEqual(bytesOf(color));
  expect(pixelAt(pixels, 2, 2)).toEqual([0, 0, 0]);
});

test('changing the hash in an open tab shows that scene', async ({ page }) => {
  await openScene(page, { version: 1, title: 'first', root: { type: 'sphere' } }, 48);
  await page.evaluate(
    (hash) => {
      window.location.hash = hash;
    },
    `scene=${payloadOf({ version: 1, title: 'second', root: { type: 'box' } })}`,
  );
  await expect(page.locator('#scene-title')).toHaveText('second');
  await waitForStatus(page);
});

test('the address bar follows edits without flooding history, and the Share button copies the link', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const before = await openScene(
    page,
    { version: 1, title: 'follow me', render: { mode: 'flat' }, root: { type: 'sphere' } },
    96,
  );
  const historyLength = await page.evaluate(() => history.length);
  const field = page.getByRole('textbox', { name: 'radius value' });
  for (const radius of ['0.5', '0.6', '0.7']) {
    await field.fill(radius);
    await field.press('Enter');
  }
  await expect
    .poll(() => page.evaluate(() => location.hash))
    .not.toContain(payloadOf({ version: 1, title: 'follow me', render: { mode: 'flat' }, root: { type: 'sphere' } }));
  await waitForStatus(page);
  const edited = await readPixels(page);
  expect(countDifferent(edited, before)).toBeGreaterThan(100);
  expect(await page.evaluate(() => history.length)).toBe(historyLength);

  await page.getByRole('button', { name: 'Share link' }).click();
  await expect(page.locator('#share-status')).toContainText('Link copied');
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(link).toBe(await page.evaluate(() => location.href));

  // The link opens the edited scene, with the same numbers and the same pixels.
  const other = await context.newPage();
  await other.goto(link);
  await waitForStatus(other);
  await expect(other.getByRole('textbox', { name: 'radius value' })).toHaveValue('0.7');
  expect(countDifferent(await readPixels(other), edited)).toBe(0);
});

test('a corrupt autosave is set aside with a message, never a blank app', async ({ page }) => {
  await page.goto('./?view=48x48');
  await waitForStatus(page);
  await page.evaluate(() => localStorage.setItem('marchlab.autosave', '{"some other app": tru'));
  await page.reload();
  await waitForStatus(page);
  await expect(page.getByRole('alert')).toContainText('Your autosaved scene could not be opened');
  await expect(page.locator('#scene-title')).toHaveText('Hello, ray marching');
  expect(
    await page.evaluate(() => [
      localStorage.getItem('marchlab.autosave'),
      localStorage.getItem('marchlab.autosave.setAside'),
    ]),
  ).toEqual([null, '{"some other app": tru']);
});

// Links made by version 1 of marchlab: they must keep opening, to the same picture, forever.
const OLD_LINKS = [
  [
    'flat-union',
    'bY9BbsMgEEWvYs16irCbpA3X6DLyghhco2DGGnDVNvLdq7Esy4suWH3ee_CEL885UAJTI5RQogcDFF0VQ3qYqo-2VHOSCwidHT1bME-YKIeyUjeNNb6c2gVhtNwNsobi2cqcwVwvCwL75DzLNJKTgGgB4W67xyfTnJyIVI1a1Q1q1YiOiYog5WcSZH_EEKJjL-l9y9Pg2QMCWxfmDEard4SOIvEqvqJWr5t3hwrblKMtwlHfZ1_A3GrVoEatzu3_pTt9A8JgY_8Rfv0qP-N22mNSvvGGWp3a5Ridok3HYH1kLrgdYZY_',
  ],
  [
    'lit-torus',
    'RY_BagMxDER_ZZmzarzdEqg_o9ewB7N2E7Vea5GVkhD234sDbY4aaWae7vjJ2lgqwkgwtpIRICUNhet3GArbYKKXBsIS16wR4Y5NGtvDdPT0Si_TTPiUJRaE0b3tBM01Ze2nq6SeuJ2lntA3ItZ1u21dV7FoGYR45YZwHMmTnwmxnjrJ5AnLmUvS3Mv-bX9Ia_wS_YiJL-3xwMr1OXs3ERYpop3TTeTdgbx7n_d5338B',
  ],
  [
    'repeated-blobs',
    'dY-xbsMwDER_xeDMCoqddNB_dAo8KBZdC5FFg2ILtIH_vWACZCkCbrw73uMNvkla5grhgKBZC0EALqkruV5DJ7RRVErdpfClAcIUV5II4QYbt6z35Nm7AQ-ux7fTiKBRPkltix79uCOsUabFIllJomUahN57hN85CoTB7whCNZGYa-VkEJVljaWBacxqiv5spjygAGEjyZwgnHt3Qo-9s_5pySUJGdcz0VZmXT6q4SJcIXh3fOHcFhICBIkpfzVzvu_4lFVibSWqOXie2-NRa3cD-lft_28e9_E--x8',
  ],
];

for (const [name, payload] of OLD_LINKS) {
  test(`the old link "${name}" still renders the same picture @golden`, async ({ page }) => {
    await page.goto(`./?view=96x96#scene=${payload}`);
    await waitForStatus(page);
    await expect(page.getByRole('alert')).toBeHidden();
    const result = matchesGolden(await readPixels(page), `old-link-${name}`);
    expect(result.ok, result.detail).toBe(true);
  });
}

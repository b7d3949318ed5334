import { test, payloadOf, expect } from './fixture';
const sphere = (samples?: number) => ({ version: 1, camera: { position: [0, 0, -3], target: [0, 0, 0] }, render: { mode: 'flat', background: [0.2, 0, 0.6], ...(samples ? { samples } : {}) }, root: { type: 'sphere', radius: 1, color: [0.8, 0.4, 0.2] } });
test('two pages', async ({ page }) => {
  test.setTimeout(200_000);
  const open = async (p: typeof page, label: string) => {
    const t = Date.now();
    await p.goto(`./?view=96x96#scene=${payloadOf(sphere(8))}`);
    const loaded = Date.now() - t;
    await expect(p.locator('canvas#view')).toHaveAttribute('data-status', 'ready', { timeout: 90_000 });
    console.log(label, 'loaded', loaded, 'ready', Date.now() - t, await p.evaluate(() => document.visibilityState + ' ' + document.hasFocus()));
  };
  await open(page, 'A');
  const b = await page.context().newPage();
  await open(b, 'B (A open)');
  await b.close();
  const c = await page.context().newPage();
  await page.close();
  await open(c, 'C (A closed)');
  const d = await c.context().newPage();
  await open(d, 'D (C open)');
  await d.bringToFront();
  const e = await c.context().newPage();
  await e.bringToFront();
  await open(e, 'E (C, D open, front)');
});

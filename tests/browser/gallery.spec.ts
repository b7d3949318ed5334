// Issue 3: every preset against its golden image, and the terrain without holes.

import { bytesOf, expect, openScene, switchScene, test, waitForStatus } from './fixture';
import { comparePixels, matchesGolden } from './goldens';
import { PRESET_FILES } from './presets';

test('every preset renders as its golden image @golden', async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto('./?view=96x96');
  await waitForStatus(page);
  for (const preset of PRESET_FILES) {
    const pixels = await switchScene(page, preset.document);
    await expect.soft(page.getByRole('alert'), preset.id).toBeHidden();
    const result = matchesGolden(pixels, `preset-${preset.id}`);
    expect.soft(result.ok, `${preset.id}: ${result.detail}`).toBe(true);
  }
});

const terrain = PRESET_FILES.find((p) => p.id === 'fig7-terrain')!.document as unknown as {
  camera: { position: number[]; target: number[]; focal: number };
  march: { zfar: number };
  render: { background: number[] };
  root: { height: number };
};

test('the terrain has no holes: every ray that must reach the ground before ZFAR hits it', async ({ page }) => {
  const size = 128;
  const pixels = await openScene(page, terrain, size);
  // The camera looks along +z with up +y (target differs in y and z only), so a pixel's
  // ray has direction ∝ (uv.x, uv.y·cos a + f·sin a, ...): compute rd.y per row in float64.
  const [px, py, pz] = terrain.camera.position as [number, number, number];
  const [tx, ty, tz] = terrain.camera.target as [number, number, number];
  expect(px).toBe(tx);
  const f = [0, ty - py, tz - pz];
  const fl = Math.hypot(f[1]!, f[2]!);
  const forward = [0, f[1]! / fl, f[2]! / fl];
  const up = [0, forward[2]!, -forward[1]!]; // u = f × r with r = +x
  const lowestGround = -Math.abs(terrain.root.height) * Math.SQRT1_2;
  const background = bytesOf(terrain.render.background).join();
  let mustHit = 0;
  let holes = 0;
  for (let row = 0; row < size; row++) {
    const v = (2 * (size - row - 0.5) - size) / size;
    for (let col = 0; col < size; col++) {
      const u = (2 * (col + 0.5) - size) / size;
      const d = [u, v * up[1]! + terrain.camera.focal * forward[1]!, v * up[2]! + terrain.camera.focal * forward[2]!];
      const rdY = d[1]! / Math.hypot(d[0]!, d[1]!, d[2]!);
      // Going down, the ray is below the lowest possible ground at t = (py − lowest)/(−rd.y).
      if (rdY < 0 && (py - lowestGround) / -rdY < terrain.march.zfar * 0.95) {
        mustHit++;
        const i = (row * size + col) * 4;
        if (`${pixels.data[i]},${pixels.data[i + 1]},${pixels.data[i + 2]}` === background) holes++;
      }
    }
  }
  expect(mustHit).toBeGreaterThan(size * size * 0.3);
  expect(holes).toBe(0);
});

test('the terrain does not tunnel: half-sized steps give the same picture', async ({ page }) => {
  const normal = await openScene(page, terrain, 96);
  const careful = await openScene(
    page,
    { ...terrain, march: { ...terrain.march, iterations: 2000, relaxation: 0.5 } },
    96,
  );
  const comparison = comparePixels(normal, careful, 12);
  expect(comparison.differing / comparison.total, `max difference ${comparison.maxDifference}`).toBeLessThan(0.01);
});

test('the Gallery menu opens a preset like a link: shown, in the address bar, autosave kept', async ({ page }) => {
  await page.goto('./?view=64x64');
  await waitForStatus(page);
  const saved = JSON.stringify({ version: 1, title: 'mine', root: { type: 'box' } });
  await page.evaluate((text) => localStorage.setItem('marchlab.autosave', text), saved);
  await page.getByRole('combobox', { name: 'Gallery' }).selectOption({ label: 'Fig. 8 — the Mandelbulb' });
  await expect(page.locator('#scene-title')).toHaveText('Fig. 8 — the Mandelbulb');
  await waitForStatus(page);
  await expect.poll(() => page.evaluate(() => window.location.hash)).toMatch(/^#scene=[A-Za-z0-9_-]+$/);
  expect(await page.evaluate(() => localStorage.getItem('marchlab.autosave'))).toBe(saved);
  // A reload opens the preset again, from the address bar.
  await page.reload();
  await expect(page.locator('#scene-title')).toHaveText('Fig. 8 — the Mandelbulb');
});

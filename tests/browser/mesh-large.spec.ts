// Issue 13's figures at 256³: the Fig. 5 sponge and the Fig. 8 Mandelbulb each export in at most
// 60 s, watertight, while the page's thread is never busy for more than 200 ms (the longest gap
// of a 10 ms timer, throughout the export). They run alone, after the other tests
// (playwright.config.ts), so that no other test's SwiftShader draws take the two cores.

import { expect, openScene, test } from './fixture';
import { exportMesh, openMeshPanel } from './mesh-export';
import { PRESET_FILES } from './presets';

type Watched = Window & { __longestGap: number };

for (const id of ['fig5-menger-outside', 'fig8-mandelbulb']) {
  test(`the ${id} preset exports at 256³ in ≤ 60 s, watertight, and the page answers within 200 ms`, async ({
    page,
  }) => {
    test.setTimeout(300_000);
    const preset = PRESET_FILES.find((p) => p.id === id)!;
    await openScene(page, preset.document, 128);
    await openMeshPanel(page);
    await page.evaluate(() => {
      const watched = window as unknown as Watched;
      watched.__longestGap = 0;
      let last = performance.now();
      setInterval(() => {
        const now = performance.now();
        watched.__longestGap = Math.max(watched.__longestGap, now - last);
        last = now;
      }, 10);
    });
    const stl = await exportMesh(page, 'stl', 256, 240_000);
    const longestGap = await page.evaluate(() => (window as unknown as Watched).__longestGap);
    console.log(
      `${id} at 256³: ${await page.locator('#mesh-status').textContent()} Longest gap ${longestGap.toFixed(0)} ms.`,
    );
    expect(stl.watertight).toBe(true);
    expect(stl.seconds).toBeLessThanOrEqual(60);
    expect(longestGap).toBeLessThanOrEqual(200);
  });
}

// The first visit: the default scene is drawn where its float64 reference says, each object
// in its own colour, the rest in the background colour.

import { defaultScene } from '../../src/app/default-scene';
import type { Vec3 } from '../../src/model/types';
import { along, marchRay, pixelRay } from '../shared/reference-image';
import { referenceField } from '../unit/reference-operators';
import { bytesOf, expect, pixelAt, readPixels, test, waitForStatus } from './fixture';

const WIDTH = 160;
const HEIGHT = 100;

test('the default scene renders on first load: its objects where they are, in their colours', async ({ page }) => {
  await page.goto(`./?view=${WIDTH}x${HEIGHT}`);
  await waitForStatus(page);
  await expect(page.getByRole('alert')).toBeHidden();
  const pixels = await readPixels(page);
  expect([pixels.width, pixels.height]).toEqual([WIDTH, HEIGHT]);

  const scene = defaultScene();
  const objects = scene.root.children.map(referenceField);
  const background = bytesOf(scene.render.background).join();
  // Mean colour of the pixels where each top-level object is the nearest at the ray's hit.
  const sums = objects.map(() => ({ rgb: [0, 0, 0] as Vec3, count: 0 }));
  const field = referenceField(scene.root);
  let differing = 0;
  for (let y = 0; y < HEIGHT; y++) {
    for (let x = 0; x < WIDTH; x++) {
      const direction = pixelRay(scene, x, y, WIDTH, HEIGHT);
      const t = marchRay(scene, field, direction);
      const colour = pixelAt(pixels, x, y);
      if ((t !== undefined) !== (colour.join() !== background)) differing++;
      if (t === undefined) continue;
      const hit = along(scene.camera.position, direction, t);
      const distances = objects.map((object) => object(hit));
      const sum = sums[distances.indexOf(Math.min(...distances))]!;
      sum.rgb = sum.rgb.map((v, c) => v + colour[c]!) as Vec3;
      sum.count++;
    }
  }
  // Only along the edges, where a grazing ray may end either side of a surface.
  expect(differing / (WIDTH * HEIGHT)).toBeLessThan(0.01);

  const [blob, torus, box, floor] = sums.map(({ rgb, count }) => rgb.map((c) => c / count));
  expect(sums.map((s) => s.count > 100)).toEqual([true, true, true, true]);
  const order = (rgb: number[] | undefined) => [0, 1, 2].sort((a, b) => rgb![b]! - rgb![a]!);
  expect(order(blob)[0], 'the blob is red and orange').toBe(0);
  expect(order(torus)[0], 'the torus is blue').toBe(2);
  expect(order(box)[0], 'the box is green').toBe(1);
  const [r, g, b] = floor!;
  expect(Math.max(r!, g!, b!) / Math.min(r!, g!, b!), 'the floor is grey').toBeLessThan(1.25);
});

// Issue 13: mesh export. The field is sampled by the scene's own shader on the GPU (SwiftShader
// here), meshed in a worker, and the files are read back in Node by parsers of other authors.

import { writeFileSync } from 'node:fs';
import { WebIO } from '@gltf-transform/core';
import { validateBytes } from 'gltf-validator';
import OBJFile from 'obj-file-parser';
import parseStl from 'parse-stl';
import { PNG } from 'pngjs';
import { checkMesh } from '../../src/mesh/mesh-check';
import { expect, openScene, sceneUrl, test } from './fixture';
import { exportMesh, openMeshPanel } from './mesh-export';
import { viewMesh } from './mesh-viewer';
import { PRESET_FILES } from './presets';

const RED = [0.9, 0.1, 0.1];
const BLUE = [0.1, 0.2, 0.9];
const twoSpheres = {
  version: 1,
  title: 'Two spheres: red / blue',
  camera: { position: [0, 0.5, -4], target: [0, 0, 0], up: [0, 1, 0], focal: 1 },
  render: { mode: 'flat' },
  root: {
    type: 'union',
    children: [
      { type: 'translate', offset: [-0.55, 0, 0], children: [{ type: 'sphere', radius: 0.5, color: RED }] },
      { type: 'translate', offset: [0.55, 0, 0], children: [{ type: 'sphere', radius: 0.5, color: BLUE }] },
    ],
  },
};

test('a two-colour scene exports as STL, OBJ and GLB: the same triangles, closed, the GLB valid and coloured as the scene', async ({
  page,
}) => {
  test.setTimeout(180_000);
  await openScene(page, twoSpheres, 128);
  await openMeshPanel(page);
  const stl = await exportMesh(page, 'stl', 64);
  expect(stl.name).toBe('Two spheres- red - blue.stl');
  expect(stl).toMatchObject({ watertight: true, components: 2 });
  const parsedStl = parseStl(stl.bytes);
  expect(parsedStl.cells.length).toBe(stl.triangles);

  const obj = await exportMesh(page, 'obj', 64);
  const [model] = new OBJFile(obj.bytes.toString('utf8')).parse().models;
  expect(model!.faces.length).toBe(stl.triangles);
  const reread = checkMesh({
    positions: new Float32Array(model!.vertices.flatMap((v) => [v.x, v.y, v.z])),
    indices: new Uint32Array(model!.faces.flatMap((f) => f.vertices.map((v) => v.vertexIndex - 1))),
  });
  expect(reread).toMatchObject({ badEdges: 0, pinchedVertices: 0, degenerateTriangles: 0, components: 2 });
  // Two balls of radius 0.5 in a scene 2.1 wide, scaled to 100 mm: each is 23.8 mm across.
  const radius = (0.5 / 2.1) * 100;
  expect(Math.abs(reread.volume / (2 * (4 / 3) * Math.PI * radius ** 3) - 1)).toBeLessThan(0.01);

  const glb = await exportMesh(page, 'glb', 64);
  expect(glb.triangles).toBe(stl.triangles);
  const { issues } = await validateBytes(new Uint8Array(glb.bytes));
  expect(issues.numErrors, JSON.stringify(issues.messages)).toBe(0);
  const document = await new WebIO().readBinary(new Uint8Array(glb.bytes));
  const [primitive] = document.getRoot().listMeshes()[0]!.listPrimitives();
  expect(primitive!.getIndices()!.getCount() / 3).toBe(stl.triangles);
  const positions = primitive!.getAttribute('POSITION')!.getArray()!;
  const colors = primitive!.getAttribute('COLOR_0')!.getArray()!;
  let mismatched = 0;
  for (let v = 0; v < positions.length; v += 3) {
    const expected = positions[v]! < 0 ? RED : BLUE;
    if (![0, 1, 2].every((k) => Math.abs(colors[v + k]! - expected[k]!) < 1e-6)) mismatched++;
  }
  expect(mismatched).toBe(0);
});

// At 128³ here, alongside other tests; the issue's 256³, timed, runs alone in mesh-large.spec.ts.
for (const id of ['fig5-menger-outside', 'fig8-mandelbulb']) {
  test(`the ${id} preset exports at 128³, watertight, and says how long it took`, async ({ page }) => {
    test.setTimeout(300_000);
    const preset = PRESET_FILES.find((p) => p.id === id)!;
    await openScene(page, preset.document, 128);
    await openMeshPanel(page);
    const stl = await exportMesh(page, 'stl', 128, 240_000);
    console.log(`${id} at 128³: ${await page.locator('#mesh-status').textContent()}`);
    expect(stl).toMatchObject({ watertight: true });
    expect(parseStl(stl.bytes).cells.length).toBe(stl.triangles);
  });
}

test('the terrain, unbounded, exports inside a box drawn over the picture as one closed solid', async ({
  page,
}, testInfo) => {
  test.setTimeout(180_000);
  const terrain = PRESET_FILES.find((p) => p.id === 'fig7-terrain')!;
  // The terrain takes SwiftShader a while to draw: the picture may finish while the box is set.
  await page.goto(sceneUrl(terrain.document, 240));
  await openMeshPanel(page);
  // The terrain has no bounds: the region is a box, and the scene's bounds cannot be chosen.
  await expect(page.locator('#mesh-region')).toHaveValue('box');
  await expect(page.locator('#mesh-region option[value="bounds"]')).toBeDisabled();
  const box = { min: [-3, -3, 1], max: [3, 1.5, 7] };
  for (const [k, axis] of ['x', 'y', 'z'].entries()) {
    await page.locator(`#mesh-box-min-${axis}`).fill(String(box.min[k]));
    await page.locator(`#mesh-box-max-${axis}`).fill(String(box.max[k]));
  }
  await expect(page.locator('svg.mesh-box line[visibility="visible"]')).toHaveCount(12);
  await expect(page.locator('canvas#view')).toHaveAttribute('data-status', 'ready', { timeout: 120_000 });
  // The canvas's part of the page, the box's SVG over it included.
  await page.locator('canvas#view').screenshot({ path: testInfo.outputPath('mesh-terrain-box.png') });
  const stl = await exportMesh(page, 'stl', 96);
  expect(stl).toMatchObject({ watertight: true, components: 1 });
  const parsed = parseStl(stl.bytes);
  expect(parsed.cells.length).toBe(stl.triangles);
  // The solid fills the box's width and depth: 6 × 6 scene units, 100 mm on its longest side.
  const xs = parsed.positions.map((p) => p[0]!);
  const width = xs.reduce((a, b) => Math.max(a, b)) - xs.reduce((a, b) => Math.min(a, b));
  expect(width).toBeCloseTo(100, 0);
});

test('a very large export asks first, and Cancel stops one under way', async ({ page }) => {
  test.setTimeout(120_000);
  const bulb = PRESET_FILES.find((p) => p.id === 'fig8-mandelbulb')!;
  await openScene(page, bulb.document, 128);
  await openMeshPanel(page);
  await page.locator('#mesh-cells').fill('512');
  await page.locator('#mesh-export').click();
  const status = page.locator('#mesh-status');
  await expect(status).toContainText('large export');
  await expect(page.locator('#mesh-progress')).toBeHidden();
  await page.locator('#mesh-export').click();
  await expect(status).toContainText('Sampling the field', { timeout: 60_000 });
  await page.locator('#mesh-cancel').click();
  await expect(status).toHaveText('The mesh export was cancelled.');
  await expect(page.locator('#mesh-export')).toBeEnabled();
  // Bad input is refused in words.
  await page.locator('#mesh-cells').fill('20');
  await page.locator('#mesh-export').click();
  await expect(status).toHaveText('The resolution must be a whole number of cells from 64 to 512.');
});

test('an exported GLB, opened in a viewer of its own, shows the sponge @screenshot', async ({ page }, testInfo) => {
  test.setTimeout(180_000);
  const sponge = PRESET_FILES.find((p) => p.id === 'fig5-menger-outside')!;
  await openScene(page, sponge.document, 128);
  await openMeshPanel(page);
  const glb = await exportMesh(page, 'glb', 128);
  const [primitive] = (await new WebIO().readBinary(new Uint8Array(glb.bytes)))
    .getRoot()
    .listMeshes()[0]!
    .listPrimitives();
  const png = await viewMesh(
    page,
    {
      positions: primitive!.getAttribute('POSITION')!.getArray() as Float32Array,
      indices: primitive!.getIndices()!.getArray() as Uint32Array,
      colors: primitive!.getAttribute('COLOR_0')!.getArray() as Float32Array,
    },
    [1.1, 0.9, -1.4],
  );
  writeFileSync(testInfo.outputPath('mesh-menger-viewer.png'), png);
  // The sponge's colour fills much of the picture, lit: not a blank or a black canvas.
  const { data } = PNG.sync.read(png);
  let spongePixels = 0;
  for (let i = 0; i < data.length; i += 4) if (data[i]! > data[i + 2]! + 30) spongePixels++;
  expect(spongePixels / (data.length / 4)).toBeGreaterThan(0.15);
});

// Issue 15: formula nodes on the GPU. A formula draws what the catalogue's shape draws, its
// distances match its float64 evaluation, it travels in a link, its parameters move without
// a recompile, and the field redraws only once the formula parses.

import AxeBuilder from '@axe-core/playwright';
import fc from 'fast-check';
import { evaluateFormula } from '../../src/formula/evaluate';
import { parseFormula } from '../../src/formula/parse';
import { pointsIn, smoothFormula } from '../unit/formula-arbitrary';
import {
  countDifferent,
  expect,
  glCounts,
  openScene,
  readPixels,
  sceneUrl,
  switchScene,
  test,
  waitForStatus,
} from './fixture';
import { probeDistances } from './marchlab';

const SIZE = 96;
const flat = (title: string, root: unknown, camera = { position: [0, 0.6, -3.2], target: [0, 0, 0] }) => ({
  version: 1,
  title,
  camera,
  render: { mode: 'flat' },
  root,
});
const COLOR = [0.9, 0.4, 0.2];
/** At most 0.1 % of the pixels may differ (a silhouette pixel where float32 rounds differently). */
const fewDiffer = (differing: number) => expect(differing).toBeLessThanOrEqual(Math.floor(SIZE * SIZE * 0.001));

test('length(p) - 1.0 draws the catalogue’s unit sphere, and the lesson’s sphere matches the catalogue’s', async ({
  page,
}) => {
  const catalogue = await openScene(page, flat('catalogue sphere', { type: 'sphere', radius: 1, color: COLOR }), SIZE);
  const formula = await switchScene(
    page,
    flat('formula sphere', { type: 'formula', expression: 'length(p) - 1.0', color: COLOR }),
  );
  fewDiffer(countDifferent(catalogue, formula));

  // The lesson: |P − C| − r with C = (a, b, c) and r = d, against a translated catalogue sphere.
  const centre = [0.3, -0.2, 0.4];
  const lesson = {
    type: 'formula',
    expression: 'length(p - vec3(a, b, c)) - d',
    a: 0.3,
    b: -0.2,
    c: 0.4,
    d: 0.8,
    color: COLOR,
  };
  const sphere = { type: 'translate', offset: centre, children: [{ type: 'sphere', radius: 0.8, color: COLOR }] };
  const byHand = await switchScene(page, flat('the lesson’s formula', lesson));
  const library = await switchScene(page, flat('the catalogue’s sphere', sphere));
  fewDiffer(countDifferent(byHand, library));
});

test('GPU distances of ten random formulas match their float64 evaluation at 250 points each', async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto('./?view=16x16');
  await waitForStatus(page);
  const formulas = fc.sample(smoothFormula(), { numRuns: 10, seed: 1515 });
  const parameters = { a: 0.7, b: -0.4, c: 1.3, d: 0.2 };
  for (const [index, expression] of formulas.entries()) {
    const parsed = parseFormula(expression, 'distance');
    if (!parsed.ok) throw new Error(`${expression}: ${parsed.error.code}`);
    await switchScene(page, flat(`random formula ${index}`, { type: 'formula', expression, ...parameters }));
    const points = pointsIn(2, 250, index + 1);
    const distances = await probeDistances(page, points);
    let worst = 0;
    let worstAt = '';
    points.forEach((p, i) => {
      const exact = evaluateFormula(parsed.tree, { p, parameters }) as number;
      // float32 keeps about 7 digits: 1e-4 absolute near the surface, relative where values grow.
      // A NaN on either side counts as the worst error of all.
      const error = Math.abs(distances[i]! - exact) / Math.max(1, Math.abs(exact));
      const counted = Number.isNaN(error) ? Infinity : error;
      if (counted > worst) [worst, worstAt] = [counted, `${p.join(', ')}: GPU ${distances[i]}, float64 ${exact}`];
    });
    expect.soft(worst, `${expression} — worst at ${worstAt}`).toBeLessThanOrEqual(1e-4);
  }
});

const TORUS = flat('a torus by hand', {
  type: 'formula',
  expression: 'length(vec2(length(p.xz) - a, p.y)) - b',
  a: 0.8,
  b: 0.3,
  color: COLOR,
});

test('a link carrying a formula opens in a fresh browser to the same picture, the catalogue’s torus', async ({
  page,
  browser,
}) => {
  const here = await openScene(page, TORUS, SIZE);
  const elsewhere = await browser.newContext();
  try {
    const other = await elsewhere.newPage();
    await other.goto(new URL(sceneUrl(TORUS, SIZE), page.url()).href);
    await waitForStatus(other);
    expect(countDifferent(here, await readPixels(other)), 'the same link in another browser').toBe(0);
  } finally {
    await elsewhere.close();
  }
  const torus = await switchScene(
    page,
    flat('the catalogue torus', { type: 'torus', majorRadius: 0.8, minorRadius: 0.3, color: COLOR }),
  );
  fewDiffer(countDifferent(here, torus));
});

test('a formula’s parameter slider moves the picture and compiles nothing', async ({ page }) => {
  const before = await openScene(page, TORUS, SIZE);
  await page.getByRole('treeitem').first().click();
  const compiles = (await glCounts(page)).compiles;
  const drag = await page.evaluate(async () => {
    const slider = document.querySelector<HTMLInputElement>('#node-panel input[type="range"][aria-label="b"]')!;
    const counts = (window as unknown as { __glCounts: { compiles: number } }).__glCounts;
    const seen: number[] = [];
    for (let i = 0; i < 15; i++) {
      slider.value = String(0.3 + 0.02 * (i + 1));
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      await new Promise((resolve) => setTimeout(resolve, 30));
      seen.push(counts.compiles);
    }
    return seen;
  });
  expect(drag, 'compiles during the drag').toEqual(drag.map(() => compiles));
  await waitForStatus(page);
  const after = await readPixels(page);
  // The tube is thicker: more pixels of the torus's colour.
  expect(countDifferent(before, after)).toBeGreaterThan(100);
});

test('the formula field redraws once the formula parses, and underlines an error at its column', async ({ page }) => {
  await openScene(
    page,
    flat('editing a formula', { type: 'formula', expression: 'length(p) - 1.0', color: COLOR }),
    SIZE,
  );
  await page.getByRole('treeitem').first().click();
  const field = page.getByRole('textbox', { name: 'expression' });
  const sphere = await readPixels(page);
  const opened = page.url();

  await field.fill('lenght(p) - 0.5');
  await expect(field).toHaveAttribute('aria-invalid', '');
  await expect(page.locator('.formula-message')).toHaveText(
    'column 1: unknown function `lenght` (did you mean `length`?)',
  );
  await expect(page.locator('.formula-colours .formula-mark')).toHaveText('lenght');
  await waitForStatus(page);
  expect(countDifferent(sphere, await readPixels(page)), 'an error keeps the last good picture').toBe(0);

  // Completion: `sdB` and Tab give `sdBox(`.
  await field.fill('');
  await field.pressSequentially('sdB');
  await expect(page.locator('.formula-completions')).toContainText('sdBox(…)');
  await field.press('Tab');
  await expect(field).toHaveValue('sdBox(');
  await field.pressSequentially('p, vec3(0.6))');
  await expect(field).not.toHaveAttribute('aria-invalid');
  await expect(page.locator('.formula-message')).toHaveText('');
  await expect(page.locator('.formula-colours .function').first()).toHaveText('sdBox');
  await waitForStatus(page);
  const box = await readPixels(page);
  expect(countDifferent(sphere, box), 'the box replaced the sphere').toBeGreaterThan(100);
  // The edit is the scene's: the link in the address bar carries the new formula.
  await expect.poll(() => page.url()).not.toBe(opened);
  const other = await page.context().newPage();
  await other.goto(page.url());
  await waitForStatus(other);
  expect(countDifferent(box, await readPixels(other)), 'the link of the edited scene').toBe(0);
});

test('the formula field, with an error and completions showing, has no serious accessibility violations', async ({
  page,
}) => {
  await openScene(page, TORUS, 64);
  await page.getByRole('treeitem').first().click();
  await page.getByRole('textbox', { name: 'expression' }).pressSequentially('+ sd');
  await expect(page.locator('.formula-completions button').first()).toBeVisible();
  await expect(page.locator('.formula-message')).not.toHaveText('');
  const results = await new AxeBuilder({ page }).include('#node-panel').analyze();
  const serious = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
  expect(serious.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual([]);
});

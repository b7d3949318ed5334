// Issue 9: the cone method takes fewer steps than the paper's loop on the paper's figures,
// without changing the picture; a document without a method marches as the paper does.

import { countDifferent, expect, type Pixels, payloadOf, readPixels, test, waitForStatus } from './fixture';
import { trace } from './marchlab';
import { PRESET_FILES } from './presets';

const FIGURES = PRESET_FILES.filter((p) => /^fig[3-8]-/.test(p.id));
const SIZE = 128;
// What the figure presets and new scenes march with.
const PRESET_METHOD = 'coneAuto';

async function open(
  page: import('@playwright/test').Page,
  document: unknown,
): Promise<{ pixels: Pixels; steps: number }> {
  await page.goto(`./?view=${SIZE}x${SIZE}#scene=${payloadOf(document)}`);
  await waitForStatus(page);
  const pixels = await readPixels(page);
  const traced = await trace(page);
  if (!traced.ok) throw new Error(traced.message);
  return { pixels, steps: traced.meanSteps };
}

test("the presets' method takes at least 25 % fewer steps on every figure, and changes at most 0.5 % of flat pixels", async ({
  page,
}) => {
  test.setTimeout(300_000);
  for (const figure of FIGURES) {
    const document = figure.document as { march?: Record<string, unknown>; render?: Record<string, unknown> };
    expect(document.march?.method, figure.id).toBe(PRESET_METHOD);
    const withMethod = (method?: string) => ({
      ...document,
      march: { ...document.march, method },
      render: { ...document.render, mode: 'flat' },
    });
    // Without the field, the document marches as the paper does.
    const paper = await open(page, withMethod(undefined));
    const best = await open(page, withMethod(PRESET_METHOD));
    const changed = countDifferent(paper.pixels, best.pixels) / (SIZE * SIZE);
    console.log(
      `${figure.id}: ${paper.steps.toFixed(2)} → ${best.steps.toFixed(2)} steps per pixel, ${(100 * changed).toFixed(3)} % of pixels changed`,
    );
    expect.soft(best.steps / paper.steps, `${figure.id}: ${PRESET_METHOD} ÷ paper steps`).toBeLessThanOrEqual(0.75);
    expect.soft(changed, `${figure.id}: flat pixels changed`).toBeLessThanOrEqual(0.005);
  }
});

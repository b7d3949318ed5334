// The page's test hooks, typed once: what src/main.ts puts on window.marchlab (the app's own
// methods, so a changed signature fails the type check here), and what the fixture counts.
// Specs call the helpers below; code that must run inside the page (a loop of input events,
// say) reads the hooks through `TestWindow`.

import type { Page } from '@playwright/test';
import type { App } from '../../src/app/app';
import type { ProbePoint, ProbeSample, TraceResult } from '../../src/render/renderer';
import type { SceneDocument } from '../../src/scene/document';

export type Marchlab = Pick<App, 'probe' | 'timeFrames' | 'trace' | 'stats'> & { document(): SceneDocument };

/** The window as the tests see it: the app's hooks and the fixture's compile and link counts. */
export interface TestWindow {
  marchlab: Marchlab;
  __glCounts: { compiles: number; links: number };
}

/** The scene's distance and colour at each point, from the GPU's probe pass; throws its message on failure. */
export async function probe(page: Page, points: readonly ProbePoint[]): Promise<ProbeSample[]> {
  const result = await page.evaluate(
    (pts) => (window as unknown as TestWindow).marchlab.probe(pts),
    points as ProbePoint[],
  );
  if (!result.ok) throw new Error(result.message);
  return result.samples;
}

/** The GPU's distances at the points (see `probe`). */
export async function probeDistances(page: Page, points: readonly ProbePoint[]): Promise<number[]> {
  return (await probe(page, points)).map((sample) => sample.distance);
}

export function stats(page: Page): Promise<ReturnType<Marchlab['stats']>> {
  return page.evaluate(() => (window as unknown as TestWindow).marchlab.stats());
}

export function trace(page: Page): Promise<TraceResult> {
  return page.evaluate(() => (window as unknown as TestWindow).marchlab.trace());
}

export function sceneDocument(page: Page): Promise<SceneDocument> {
  return page.evaluate(() => (window as unknown as TestWindow).marchlab.document());
}

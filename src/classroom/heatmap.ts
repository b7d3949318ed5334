// The steps heat map's colours, for its legend. shaders/core/shade.glsl holds the same five
// stops (tests/unit/heatmap.test.ts checks that they agree).

import type { Vec3 } from '../model/types';

export const HEATMAP_STOPS: readonly Vec3[] = [
  [0.05, 0.03, 0.28],
  [0.38, 0.1, 0.55],
  [0.8, 0.22, 0.4],
  [0.98, 0.55, 0.1],
  [0.99, 0.98, 0.6],
];
/** Misses past ZFAR are drawn this much darker; rays out of iterations are magenta. */
export const MISS_DIMMING = 0.35;
export const EXHAUSTED_COLOR: Vec3 = [1, 0, 1];

export function heatmap(x: number): Vec3 {
  const s = Math.min(Math.max(x, 0), 1) * 4;
  const i = Math.min(Math.floor(s), 3);
  const f = s - i;
  const a = HEATMAP_STOPS[i]!;
  const b = HEATMAP_STOPS[i + 1]!;
  return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f];
}

const css = (c: Vec3): string => `rgb(${c.map((v) => Math.round(v * 255)).join(', ')})`;

/**
 * Draws the legend: one column per step count 0…limit (sampled when the limit is large), a
 * row for hits and a darker row for misses, and the colour of rays out of iterations.
 */
export function drawLegend(canvas: HTMLCanvasElement, limit: number): void {
  const columns = Math.min(limit + 1, 512);
  canvas.width = columns;
  canvas.height = 2;
  canvas.dataset.limit = String(limit);
  const context = canvas.getContext('2d')!;
  for (let column = 0; column < columns; column++) {
    const steps = Math.round((column / (columns - 1)) * limit);
    const colour = heatmap(steps / Math.max(limit, 1));
    context.fillStyle = css(colour);
    context.fillRect(column, 0, 1, 1);
    context.fillStyle = css(colour.map((v) => v * MISS_DIMMING) as Vec3);
    context.fillRect(column, 1, 1, 1);
  }
}

export const EXHAUSTED_CSS = css(EXHAUSTED_COLOR);

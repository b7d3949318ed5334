// The grid a mesh is sampled on: the region (the scene's bounds or the user's box) with its
// longest side cut into the chosen number of cells, or cells of a chosen size, and one layer of
// points outside it all round, where the field cut by the region's box is positive, so the
// mesh is closed.

import { t } from '../i18n/i18n';
import type { Vec3 } from '../model/types';
import type { Box } from '../scene/bounds';

export const MIN_CELLS = 64;
export const MAX_CELLS = 512;

/** Cells across the region's longest side, or the side of a cell in scene units. */
export type Resolution = { cells: number } | { cellSize: number };

export interface GridLayout {
  /** Grid points on each axis. */
  size: [number, number, number];
  origin: Vec3;
  cell: number;
  /** The box the field is cut by: the region. */
  clip: Box;
}

/** The layout, or a sentence saying what is wrong with the request. */
export function gridLayout(region: Box, resolution: Resolution): GridLayout | string {
  const extent = region.min.map((m, a) => region.max[a]! - m) as Vec3;
  if (!extent.every((e) => Number.isFinite(e) && e > 0)) return t('mesh.badRegion');
  const longest = Math.max(...extent);
  let cell: number;
  if ('cells' in resolution) {
    if (!(Number.isInteger(resolution.cells) && resolution.cells >= MIN_CELLS && resolution.cells <= MAX_CELLS))
      return t('mesh.badCells', { min: MIN_CELLS, max: MAX_CELLS });
    cell = longest / resolution.cells;
  } else {
    cell = resolution.cellSize;
    if (!(cell > 0 && Number.isFinite(cell))) return t('mesh.badCellSize');
    const cells = Math.ceil(longest / cell);
    if (cells > MAX_CELLS)
      return `A cell of ${cell} makes ${cells} cells across the region; at most ${MAX_CELLS}: choose a cell of at least ${(longest / MAX_CELLS).toPrecision(3)}.`;
    if (cells < MIN_CELLS / 8)
      return `A cell of ${cell} makes only ${cells} cells across the region; choose a cell of at most ${(longest / 8).toPrecision(3)}.`;
  }
  // Two points beyond the region on each side: the outer layer is outside the cut field.
  const size = extent.map((e) => Math.ceil(e / cell) + 5) as [number, number, number];
  const origin = region.min.map((m, a) => (m + region.max[a]!) / 2 - ((size[a]! - 1) * cell) / 2) as Vec3;
  return { size, origin, cell, clip: region };
}

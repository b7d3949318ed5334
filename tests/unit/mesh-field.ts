// Meshes of float64 fields sampled on the CPU, the way the export samples the scene's shader on
// the GPU: the field cut by the region's box on the grid, then its gradient at the crossings.

import { contour } from '../../src/mesh/dual-contour';
import { type Crossings, findCrossings, type Grid, type Mesh, tangentPlanes } from '../../src/mesh/grid';
import { gridLayout } from '../../src/mesh/region';
import type { Vec3 } from '../../src/model/types';
import type { Box } from '../../src/scene/bounds';

export type Field = (p: Vec3) => number;

export function clipped(field: Field, box: Box): Field {
  return (p) => {
    const q = [0, 1, 2].map((a) => Math.abs(p[a]! - (box.min[a]! + box.max[a]!) / 2) - (box.max[a]! - box.min[a]!) / 2);
    const outside = Math.hypot(...q.map((c) => Math.max(c, 0)));
    return Math.max(field(p), outside + Math.min(Math.max(q[0]!, q[1]!, q[2]!), 0));
  };
}

export function sampleGrid(field: Field, region: Box, cells: number): Grid {
  const layout = gridLayout(region, { cells });
  if (typeof layout === 'string') throw new Error(layout);
  const cut = clipped(field, layout.clip);
  const [nx, ny, nz] = layout.size;
  const values = new Float64Array(nx * ny * nz);
  for (let z = 0; z < nz; z++)
    for (let y = 0; y < ny; y++)
      for (let x = 0; x < nx; x++)
        values[x + nx * (y + ny * z)] = cut([
          layout.origin[0] + layout.cell * x,
          layout.origin[1] + layout.cell * y,
          layout.origin[2] + layout.cell * z,
        ]);
  return { size: layout.size, origin: layout.origin, cell: layout.cell, values };
}

/** Gradient (central differences) and value at each crossing, as the meshSurface pass gives them. */
export function surfaceSamples(field: Field, crossings: Crossings, step: number): Float64Array {
  const out = new Float64Array(crossings.edges.length * 4);
  for (let i = 0; i < crossings.edges.length; i++) {
    const p = Array.from(crossings.points.subarray(i * 3, i * 3 + 3)) as Vec3;
    for (let a = 0; a < 3; a++) {
      const plus = [...p] as Vec3;
      const minus = [...p] as Vec3;
      plus[a]! += step;
      minus[a]! -= step;
      out[i * 4 + a] = (field(plus) - field(minus)) / (2 * step);
    }
    out[i * 4 + 3] = field(p);
  }
  return out;
}

export function meshField(field: Field, region: Box, cells: number): { grid: Grid; mesh: Mesh } {
  const grid = sampleGrid(field, region, cells);
  const crossings = findCrossings(grid);
  const cut = clipped(field, region);
  const planes = tangentPlanes(crossings, surfaceSamples(cut, crossings, grid.cell * 1e-3));
  return { grid, mesh: contour(grid, crossings, planes) };
}

// Dual contouring of a sampled distance field, made to be a closed 2-manifold by construction.
//
// A vertex is placed in a cell for each connected piece of the surface inside it, at the point
// that best fits the tangent planes where the surface crosses the cell's edges (the QEF of Ju
// et al.), kept inside the cell; every grid edge the surface crosses becomes a quad of the
// vertices of the four cells around it, turned so that its normal points out. Pieces are told
// apart as marching cubes does, and a face with four crossings (the ambiguous case) is split
// by the value of the bilinear field at its saddle: both cells that share the face see the same
// four numbers and decide the same way. So the quads are the dual of a closed polygon mesh
// whose every crossing point has four polygons around it: each edge has exactly two quads,
// oriented opposite ways. Pure: no GL, no DOM, for the worker and for the unit tests.

import type { Vec3 } from '../model/types';
import { facePairs, splitDoubledEdges, TABLES } from './cell-topology';
import { type Crossings, type Grid, Growing, inside, type Mesh } from './grid';
import { solveQuadric } from './quadric';

/**
 * The mesh of the surface crossing the edges, with `planes` from `tangentPlanes`.
 * `progress` is told the fraction of the cell layers done.
 */
export function contour(
  grid: Grid,
  crossings: Crossings,
  planes: Float64Array,
  progress: (fraction: number) => void = () => undefined,
): Mesh {
  const [nx, ny, nz] = grid.size;
  const values = grid.values;
  if (insideOnFaces(grid))
    throw new Error('The grid must be outside the shape on all its faces; sample a larger region.');
  const count = crossings.edges.length;
  const layer = nx * ny;
  // The crossing on each edge of the planes z and z + 1, or −1.
  let below = new Int32Array(layer * 3);
  let above = new Int32Array(layer * 3);
  let next = 0;
  const fillPlane = (table: Int32Array, z: number): void => {
    table.fill(-1);
    while (next < count && Math.floor(crossings.edges[next]! / 3 / layer) < z) next++;
    for (; next < count; next++) {
      const edge = crossings.edges[next]!;
      const point = Math.floor(edge / 3);
      if (Math.floor(point / layer) !== z) break;
      table[(point % layer) * 3 + (edge % 3)] = next;
    }
  };
  fillPlane(below, 0);
  // The vertex of each of the four cells around each crossing, by slot.
  const cellVertex = new Int32Array(count * 4).fill(-1);
  const positions = new Growing(new Float64Array(3072));
  const cornerValues = new Float64Array(8);
  const edgeCrossing = new Int32Array(12);
  const parent = new Int32Array(12);
  const root = (e: number): number => {
    while (parent[e] !== e) e = parent[e] = parent[parent[e]!]!;
    return e;
  };
  const members: number[] = [];
  // Ambiguous faces whose two segments one piece of a cell joins, counted by the cells on each side.
  const joinedFaces = new Map<number, number>();
  for (let z = 0; z + 1 < nz; z++) {
    fillPlane(above, z + 1);
    for (let y = 0; y + 1 < ny; y++) {
      for (let x = 0; x + 1 < nx; x++) {
        let insideCorners = 0;
        for (let corner = 0; corner < 8; corner++) {
          const value = values[x + (corner & 1) + nx * (y + ((corner >> 1) & 1) + ny * (z + (corner >> 2)))]!;
          cornerValues[corner] = value;
          if (inside(value)) insideCorners++;
        }
        if (insideCorners === 0 || insideCorners === 8) continue;
        for (let e = 0; e < 12; e++) {
          parent[e] = e;
          const start = TABLES.edgeStart[e]!;
          const table = start & 4 ? above : below;
          const pointInPlane = x + (start & 1) + nx * (y + ((start >> 1) & 1));
          edgeCrossing[e] = table[pointInPlane * 3 + TABLES.edgeAxis[e]!]!;
        }
        for (let face = 0; face < 6; face++) {
          const corners = TABLES.faceCorners[face]!;
          const edges = TABLES.faceEdges[face]!;
          const faceValues = corners.map((corner) => cornerValues[corner]!);
          const crossing = edges.map((e) => edgeCrossing[e]! >= 0);
          for (const [j, k] of facePairs(faceValues, crossing)) parent[root(edges[j]!)] = root(edges[k]!);
        }
        for (let face = 0; face < 6; face++) {
          const edges = TABLES.faceEdges[face]!;
          if (!edges.every((e) => edgeCrossing[e]! >= 0 && root(e) === root(edges[0]!))) continue;
          const axis = face >> 1;
          const side = face & 1;
          const corner =
            x + (axis === 0 ? side : 0) + nx * (y + (axis === 1 ? side : 0) + ny * (z + (axis === 2 ? side : 0)));
          joinedFaces.set(3 * corner + axis, (joinedFaces.get(3 * corner + axis) ?? 0) + 1);
        }
        for (let e = 0; e < 12; e++) {
          if (edgeCrossing[e]! < 0 || root(e) !== e) continue;
          members.length = 0;
          for (let m = 0; m < 12; m++) if (edgeCrossing[m]! >= 0 && root(m) === e) members.push(edgeCrossing[m]!);
          const vertex = placeVertex(grid, [x, y, z], members, crossings.points, planes);
          const id = positions.length / 3;
          for (const a of vertex) positions.push(a);
          for (let m = 0; m < 12; m++)
            if (edgeCrossing[m]! >= 0 && root(m) === e) cellVertex[edgeCrossing[m]! * 4 + TABLES.edgeSlot[m]!] = id;
        }
      }
    }
    [below, above] = [above, below];
    progress((z + 1) / (nz - 1));
  }
  const doubled = new Set([...joinedFaces].filter(([, cells]) => cells === 2).map(([face]) => face));
  const inserted = doubled.size ? splitDoubledEdges(grid, crossings, doubled, positions) : new Map<number, number>();
  const vertices = positions.done();
  const indices = new Growing(new Uint32Array(count * 6 + 1));
  for (let c = 0; c < count; c++) {
    const quad = cellVertex.subarray(c * 4, c * 4 + 4);
    if (quad.some((v) => v < 0)) throw new Error('A crossing edge lacks a cell around it (the grid is too small).');
    const ring: number[] = [];
    let middle: number | undefined;
    for (let i = 0; i < 4; i++) {
      ring.push(quad[i]!);
      const between = inserted.get(c * 4 + i);
      if (between === undefined) continue;
      ring.push(between);
      middle = between;
    }
    // Counter-clockwise about the edge's axis; the normal points from the inside end to the outside one.
    if (!inside(values[Math.floor(crossings.edges[c]! / 3)]!)) ring.reverse();
    const triangles = middle === undefined ? splitQuad(vertices, ring) : fanFrom(ring, ring.indexOf(middle));
    for (const v of triangles) indices.push(v);
  }
  return { positions: Float32Array.from(vertices), indices: indices.done() };
}

/**
 * Triangles of a polygon ring, all from the corner at `apex`: an inserted middle vertex, so that
 * no diagonal joins the two cell vertices the middle vertex keeps apart.
 */
function fanFrom(ring: readonly number[], apex: number): number[] {
  const turned = [...ring.slice(apex), ...ring.slice(0, apex)];
  return turned.slice(2).flatMap((v, k) => [turned[0]!, turned[k + 1]!, v]);
}

function insideOnFaces(grid: Grid): boolean {
  const [nx, ny, nz] = grid.size;
  for (let z = 0; z < nz; z++) {
    for (let y = 0; y < ny; y++) {
      const row = nx * (y + ny * z);
      const wholeRow = z === 0 || z === nz - 1 || y === 0 || y === ny - 1;
      for (let x = 0; x < nx; x += wholeRow ? 1 : nx - 1) if (inside(grid.values[row + x]!)) return true;
    }
  }
  return false;
}

/** The QEF's point for one piece of the surface in a cell, kept strictly inside the cell. */
function placeVertex(
  grid: Grid,
  cell: readonly [number, number, number],
  members: readonly number[],
  points: Float64Array,
  planes: Float64Array,
): Vec3 {
  const mass: Vec3 = [0, 0, 0];
  for (const m of members) for (let a = 0; a < 3; a++) mass[a]! += points[m * 3 + a]! / members.length;
  const fitted = solveQuadric(
    members.map((m) => planes.subarray(m * 4, m * 4 + 4)),
    mass,
  );
  // Vertices of neighbouring cells pushed toward their shared corner stay two margins apart, so
  // no triangle between them is a sliver: with 10⁻⁴ of a cell, the Mandelbulb's spikes at 256³
  // gave triangles of 2·10⁻⁸ of a cell's face; with 10⁻², at least 2·10⁻⁴.
  const margin = 1e-2 * grid.cell;
  const low = cell.map((c, a) => grid.origin[a]! + grid.cell * c + margin);
  const high = low.map((l) => l + grid.cell - 2 * margin);
  const outside = fitted.some((v, a) => v < low[a]! || v > high[a]!);
  // A fit that leaves the cell (planes nearly parallel, or a corner of a neighbour) gives way to
  // the smooth fit: the mass point moved onto the planes' mean.
  const chosen = outside
    ? solveQuadric(
        members.map((m) => planes.subarray(m * 4, m * 4 + 4)),
        mass,
        1,
      )
    : fitted;
  return chosen.map((v, a) => Math.min(high[a]!, Math.max(low[a]!, v))) as Vec3;
}

/** Two triangles of a quad ring, split along the diagonal that leaves the smaller one larger. */
function splitQuad(positions: Float64Array, ring: readonly number[]): number[] {
  const area = (i: number, j: number, k: number): number => {
    const u = [0, 1, 2].map((a) => positions[j * 3 + a]! - positions[i * 3 + a]!);
    const v = [0, 1, 2].map((a) => positions[k * 3 + a]! - positions[i * 3 + a]!);
    return Math.hypot(u[1]! * v[2]! - u[2]! * v[1]!, u[2]! * v[0]! - u[0]! * v[2]!, u[0]! * v[1]! - u[1]! * v[0]!);
  };
  const [a, b, c, d] = ring as [number, number, number, number];
  const alongAC = Math.min(area(a, b, c), area(a, c, d));
  const alongBD = Math.min(area(a, b, d), area(b, c, d));
  return alongAC >= alongBD ? [a, b, c, a, c, d] : [a, b, d, b, c, d];
}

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

import type { Vec3 } from '../scene/types';
import { solveQuadric } from './quadric';

export interface Grid {
  /** Grid points on each axis. */
  size: readonly [number, number, number];
  /** The position of point (0, 0, 0). */
  origin: Vec3;
  /** The distance between neighbouring points. */
  cell: number;
  /** The field at the points, x fastest, then y, then z; negative inside. Every point on the grid's faces must be outside. */
  values: Float32Array | Float64Array;
}

/** The grid edges whose ends differ in sign. */
export interface Crossings {
  /** 3 · (the index of the edge's lower end) + its axis, ascending. */
  edges: Uint32Array;
  /** Where the field, interpolated linearly along each edge, is zero: xyz per edge. */
  points: Float64Array;
}

export interface Mesh {
  positions: Float32Array;
  /** Three vertex indices a triangle, counter-clockwise seen from outside. */
  indices: Uint32Array;
}

/** Appends numbers to a typed array that doubles as it fills. */
class Growing<T extends Float64Array | Uint32Array> {
  length = 0;
  constructor(private data: T) {}
  push(value: number): void {
    if (this.length === this.data.length) {
      const larger = new (this.data.constructor as new (n: number) => T)(this.data.length * 2);
      larger.set(this.data);
      this.data = larger;
    }
    this.data[this.length++] = value;
  }
  done(): T {
    return this.data.slice(0, this.length) as T;
  }
}

const inside = (value: number): boolean => value < 0;

/** The two other axes of `axis`, in right-handed order: (b, c) with b × c = axis. */
const OTHER_AXES: readonly (readonly [number, number])[] = [
  [1, 2],
  [2, 0],
  [0, 1],
];

export function findCrossings(grid: Grid): Crossings {
  const [nx, ny, nz] = grid.size;
  if (grid.values.length !== nx * ny * nz) throw new Error('The grid has the wrong number of values for its size.');
  const strides = [1, nx, nx * ny];
  const edges = new Growing(new Uint32Array(1024));
  const points = new Growing(new Float64Array(3072));
  const values = grid.values;
  for (let z = 0; z < nz; z++) {
    for (let y = 0; y < ny; y++) {
      for (let x = 0; x < nx; x++) {
        const i = x + nx * (y + ny * z);
        const here = values[i]!;
        const coordinates = [x, y, z];
        for (let axis = 0; axis < 3; axis++) {
          if (coordinates[axis]! + 1 >= grid.size[axis]!) continue;
          const there = values[i + strides[axis]!]!;
          if (inside(here) === inside(there)) continue;
          edges.push(3 * i + axis);
          const t = here / (here - there);
          for (let a = 0; a < 3; a++)
            points.push(grid.origin[a]! + grid.cell * (coordinates[a]! + (a === axis ? t : 0)));
        }
      }
    }
  }
  return { edges: edges.done(), points: points.done() };
}

/**
 * Tangent planes n · x = w (n of unit length, four numbers a crossing) from the field's gradient
 * and value at each crossing point: the plane through the point one Newton step moves it to.
 * Where the gradient vanishes the plane falls back to the edge's own direction.
 */
export function tangentPlanes(crossings: Crossings, gradientsAndValues: Float32Array | Float64Array): Float64Array {
  const count = crossings.edges.length;
  if (gradientsAndValues.length < count * 4) throw new Error('Fewer surface samples than crossings.');
  const planes = new Float64Array(count * 4);
  for (let i = 0; i < count; i++) {
    let n: Vec3 = [gradientsAndValues[i * 4]!, gradientsAndValues[i * 4 + 1]!, gradientsAndValues[i * 4 + 2]!];
    const magnitude = Math.hypot(...n);
    let offset = gradientsAndValues[i * 4 + 3]! / magnitude;
    if (!(magnitude > 1e-12) || !Number.isFinite(offset)) {
      n = [0, 0, 0];
      n[crossings.edges[i]! % 3] = 1;
      offset = 0;
    } else {
      n = [n[0] / magnitude, n[1] / magnitude, n[2] / magnitude];
    }
    const p = crossings.points.subarray(i * 3, i * 3 + 3);
    planes.set([n[0], n[1], n[2], n[0] * p[0]! + n[1] * p[1]! + n[2] * p[2]! - offset], i * 4);
  }
  return planes;
}

interface CellTables {
  /** For each of the 12 cell edges: its axis, and the corner it starts from (bit a of a corner: +1 on axis a). */
  edgeAxis: number[];
  edgeStart: number[];
  /** Which of the four cells around the edge this cell is, in the quad's counter-clockwise order. */
  edgeSlot: number[];
  /** For each of the 6 faces: its corners in cyclic order, and its edges, edge j joining corners j and j + 1. */
  faceCorners: number[][];
  faceEdges: number[][];
}

function cellTables(): CellTables {
  const edgeAxis: number[] = [];
  const edgeStart: number[] = [];
  const edgeSlot: number[] = [];
  const slotOf = [0, 1, 3, 2]; // (+b, +c) sides → slot: (−,−) 0, (+,−) 1, (+,+) 2, (−,+) 3
  for (let axis = 0; axis < 3; axis++) {
    const [b, c] = OTHER_AXES[axis]!;
    for (let uv = 0; uv < 4; uv++) {
      const u = uv & 1;
      const v = uv >> 1;
      edgeAxis.push(axis);
      edgeStart.push((u << b) | (v << c));
      // An edge on this cell's +b side has the cell on its − side in b.
      edgeSlot.push(slotOf[(1 - u) | ((1 - v) << 1)]!);
    }
  }
  const edgeBetween = (p: number, q: number): number => {
    const axis = Math.log2(p ^ q);
    return edgeAxis.findIndex((a, e) => a === axis && edgeStart[e] === Math.min(p, q));
  };
  const faceCorners: number[][] = [];
  const faceEdges: number[][] = [];
  for (let axis = 0; axis < 3; axis++) {
    const [b, c] = OTHER_AXES[axis]!;
    for (const side of [0, 1]) {
      const base = side << axis;
      const corners = [base, base | (1 << b), base | (1 << b) | (1 << c), base | (1 << c)];
      faceCorners.push(corners);
      faceEdges.push(corners.map((corner, j) => edgeBetween(corner, corners[(j + 1) % 4]!)));
    }
  }
  return { edgeAxis, edgeStart, edgeSlot, faceCorners, faceEdges };
}

const TABLES = cellTables();

/** Which of a face's crossing edges join: pairs of indices into its four edges. */
function facePairs(values: readonly number[], crossing: readonly boolean[]): [number, number][] {
  const crossed = [0, 1, 2, 3].filter((j) => crossing[j]);
  if (crossed.length === 2) return [[crossed[0]!, crossed[1]!]];
  if (crossed.length !== 4) return [];
  const [v0, v1, v2, v3] = values as [number, number, number, number];
  const denominator = v0 + v2 - v1 - v3;
  const saddleInside = denominator !== 0 && inside((v0 * v2 - v1 * v3) / denominator);
  // The segments cut off the corners that do not join across the face: edges j − 1 and j meet at corner j.
  const cutOff = [0, 1, 2, 3].filter((j) => inside(values[j]!) !== saddleInside);
  return cutOff.map((j) => [(j + 3) % 4, j]);
}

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

/**
 * Where the pieces of two cells both join the two segments of their shared ambiguous face, the
 * two quad edges between their vertices would be one edge of four triangles. Each such edge
 * gets a vertex of its own, at the middle of its segment, so that it becomes two edges of two
 * triangles each. Returns the vertex to put after corner i of crossing c's quad, by c · 4 + i.
 */
function splitDoubledEdges(
  grid: Grid,
  crossings: Crossings,
  doubled: ReadonlySet<number>,
  positions: Growing<Float64Array>,
): Map<number, number> {
  const [nx, ny] = grid.size;
  const index = (q: readonly number[]): number => q[0]! + nx * (q[1]! + ny * q[2]!);
  const crossingOf = (edge: number): number => {
    let low = 0;
    let high = crossings.edges.length - 1;
    while (low < high) {
      const middle = (low + high) >> 1;
      if (crossings.edges[middle]! < edge) low = middle + 1;
      else high = middle;
    }
    return low;
  };
  const vertexOfSegment = new Map<number, number>();
  const inserted = new Map<number, number>();
  for (let c = 0; c < crossings.edges.length; c++) {
    const edge = crossings.edges[c]!;
    const axis = edge % 3;
    const start = Math.floor(edge / 3);
    const p = [start % nx, Math.floor(start / nx) % ny, Math.floor(start / (nx * ny))];
    const [b, cAxis] = OTHER_AXES[axis]!;
    const step = (q: number[], a: number, by: number) => q.map((v, k) => (k === a ? v + by : v));
    // The faces between quad corners i and i + 1: (perpendicular axis, lower corner).
    const faces: [number, number[]][] = [
      [b, step(p, cAxis, -1)],
      [cAxis, p],
      [b, p],
      [cAxis, step(p, b, -1)],
    ];
    for (const [i, [faceAxis, lower]] of faces.entries()) {
      const faceKey = 3 * index(lower) + faceAxis;
      if (!doubled.has(faceKey)) continue;
      const [fb, fc] = OTHER_AXES[faceAxis]!;
      const corners = [lower, step(lower, fb, 1), step(step(lower, fb, 1), fc, 1), step(lower, fc, 1)];
      const faceEdges = [0, 1, 2, 3].map((j) => {
        const from = j === 3 ? corners[0]! : j === 2 ? corners[3]! : corners[j]!;
        return 3 * index(from) + (j % 2 === 0 ? fb : fc);
      });
      const j = faceEdges.indexOf(edge);
      const pairs = facePairs(
        corners.map((q) => grid.values[index(q)]!),
        [true, true, true, true],
      );
      const [first, second] = pairs.find((pair) => pair.includes(j))!;
      const segment = faceKey * 4 + Math.min(first, second);
      let vertex = vertexOfSegment.get(segment);
      if (vertex === undefined) {
        vertex = positions.length / 3;
        const ends = [faceEdges[first]!, faceEdges[second]!].map(crossingOf);
        for (let a = 0; a < 3; a++)
          positions.push((crossings.points[ends[0]! * 3 + a]! + crossings.points[ends[1]! * 3 + a]!) / 2);
        vertexOfSegment.set(segment, vertex);
      }
      inserted.set(c * 4 + i, vertex);
    }
  }
  return inserted;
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
  // Distinct cells never share a vertex position, so no triangle has two equal corners.
  const margin = 1e-4 * grid.cell;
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

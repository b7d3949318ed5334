// What a mesh is, counted: whether it is closed and consistently oriented (every edge used
// once in each direction), its degenerate triangles, its pieces and its volume. The export
// reports it, and the tests hold the mesher to it.

import type { Mesh } from './grid';

export interface MeshReport {
  triangles: number;
  vertices: number;
  /** Edges not used exactly once in each direction: holes, flipped triangles, or more than two triangles on an edge. */
  badEdges: number;
  /** Vertices whose triangles do not form one fan around them (two surfaces touching at a point). */
  pinchedVertices: number;
  /** Triangles with a repeated corner or next to no area. */
  degenerateTriangles: number;
  /** Connected pieces (triangles joined by a shared edge or corner). */
  components: number;
  /** Enclosed volume by the divergence theorem; positive where the triangles face outward. */
  volume: number;
}

export const isWatertight = (report: MeshReport): boolean =>
  report.badEdges === 0 && report.pinchedVertices === 0 && report.degenerateTriangles === 0;

export function checkMesh(mesh: Mesh): MeshReport {
  const { positions, indices } = mesh;
  const vertices = positions.length / 3;
  const triangles = indices.length / 3;
  // Each edge twice, as (smaller · V + larger) · 2 + direction: a closed oriented mesh sorts into
  // pairs k, k + 1 with k even, each pair's edge unlike the next one's.
  const keys = new Float64Array(indices.length);
  for (let t = 0; t < triangles; t++) {
    for (let j = 0; j < 3; j++) {
      const a = indices[t * 3 + j]!;
      const b = indices[t * 3 + ((j + 1) % 3)]!;
      keys[t * 3 + j] = (Math.min(a, b) * vertices + Math.max(a, b)) * 2 + (a < b ? 0 : 1);
    }
  }
  keys.sort();
  let badEdges = 0;
  for (let i = 0; i < keys.length; ) {
    const edge = Math.floor(keys[i]! / 2);
    let end = i;
    while (end < keys.length && Math.floor(keys[end]! / 2) === edge) end++;
    if (end - i !== 2 || keys[i]! % 2 !== 0 || keys[i + 1]! % 2 !== 1) badEdges++;
    i = end;
  }
  let extent = 0;
  for (let a = 0; a < 3; a++) {
    let low = Infinity;
    let high = -Infinity;
    for (let v = a; v < positions.length; v += 3) {
      low = Math.min(low, positions[v]!);
      high = Math.max(high, positions[v]!);
    }
    extent = Math.max(extent, high - low);
  }
  const tinyArea = 1e-12 * extent * extent;
  let degenerateTriangles = 0;
  let volume = 0;
  const parent = new Int32Array(vertices).map((_, i) => i);
  const root = (v: number): number => {
    while (parent[v] !== v) v = parent[v] = parent[parent[v]!]!;
    return v;
  };
  for (let t = 0; t < triangles; t++) {
    const [a, b, c] = [indices[t * 3]!, indices[t * 3 + 1]!, indices[t * 3 + 2]!];
    const p = [a, b, c].map((v) => [positions[v * 3]!, positions[v * 3 + 1]!, positions[v * 3 + 2]!]) as number[][];
    const u = [0, 1, 2].map((k) => p[1]![k]! - p[0]![k]!);
    const w = [0, 1, 2].map((k) => p[2]![k]! - p[0]![k]!);
    const normal = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
    if (a === b || b === c || a === c || Math.hypot(normal[0]!, normal[1]!, normal[2]!) / 2 <= tinyArea)
      degenerateTriangles++;
    volume += (p[0]![0]! * normal[0]! + p[0]![1]! * normal[1]! + p[0]![2]! * normal[2]!) / 6;
    parent[root(b)] = root(a);
    parent[root(c)] = root(a);
  }
  const roots = new Set<number>();
  for (let v = 0; v < vertices; v++) roots.add(root(v));
  return {
    triangles,
    vertices,
    badEdges,
    pinchedVertices: countPinched(indices, vertices),
    degenerateTriangles,
    components: roots.size,
    volume,
  };
}

/** Vertices whose corners, each the step from one neighbour to the next, do not make a single cycle. */
function countPinched(indices: Uint32Array, vertices: number): number {
  const start = new Uint32Array(vertices + 1);
  for (const v of indices) start[v + 1]!++;
  for (let v = 0; v < vertices; v++) start[v + 1]! += start[v]!;
  const from = new Uint32Array(indices.length);
  const to = new Uint32Array(indices.length);
  const filled = start.slice(0, vertices);
  for (let t = 0; t < indices.length; t += 3) {
    for (let j = 0; j < 3; j++) {
      const slot = filled[indices[t + j]!]!++;
      from[slot] = indices[t + ((j + 1) % 3)]!;
      to[slot] = indices[t + ((j + 2) % 3)]!;
    }
  }
  let pinched = 0;
  for (let v = 0; v < vertices; v++) {
    const first = start[v]!;
    const end = start[v + 1]!;
    let at = to[first]!;
    let steps = 1;
    while (at !== from[first] && steps <= end - first) {
      let k = first;
      while (k < end && from[k] !== at) k++;
      if (k === end) break;
      at = to[k]!;
      steps++;
    }
    if (at !== from[first] || steps !== end - first) pinched++;
  }
  return pinched;
}

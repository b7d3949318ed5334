// How the surface runs through one cell, as marching cubes has it: which of the cell's crossing
// edges are joined across each face, a face with four crossings (the ambiguous case) split by
// the value of the bilinear field at its saddle, so that both cells sharing the face decide
// alike; and the rare pair of cells whose pieces join both segments of such a face.

import { type Crossings, type Grid, type Growing, inside, OTHER_AXES } from './grid';

export interface CellTables {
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

export const TABLES = cellTables();

/** Which of a face's crossing edges join: pairs of indices into its four edges. */
export function facePairs(values: readonly number[], crossing: readonly boolean[]): [number, number][] {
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
 * Where the pieces of two cells both join the two segments of their shared ambiguous face, the
 * two quad edges between their vertices would be one edge of four triangles. Each such edge
 * gets a vertex of its own, at the middle of its segment, so that it becomes two edges of two
 * triangles each. Returns the vertex to put after corner i of crossing c's quad, by c · 4 + i.
 */
export function splitDoubledEdges(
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

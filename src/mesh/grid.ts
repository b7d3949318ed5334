// The sampled field and where its surface crosses the grid: the first step of the mesher,
// and the tangent planes the GPU's gradients give at the crossings.

import type { Vec3 } from '../model/types';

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
export class Growing<T extends Float64Array | Uint32Array> {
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

export const inside = (value: number): boolean => value < 0;

/** The two other axes of `axis`, in right-handed order: (b, c) with b × c = axis. */
export const OTHER_AXES: readonly (readonly [number, number])[] = [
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

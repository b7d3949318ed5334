import { describe, expect, it } from 'vitest';
import { contour } from '../../src/mesh/dual-contour';
import { findCrossings, type Grid, tangentPlanes } from '../../src/mesh/grid';
import { checkMesh, isWatertight } from '../../src/mesh/mesh-check';
import type { Vec3 } from '../../src/model/types';
import { meshField } from './mesh-field';
import { REFERENCES } from './reference-sdf';
import { seededRandom } from './seeded-random';

const sphere = (p: Vec3) => REFERENCES.sphere!.distance!(p, { radius: 1 });

function vertexDistances(positions: Float32Array, field: (p: Vec3) => number): number[] {
  const out: number[] = [];
  for (let i = 0; i < positions.length; i += 3)
    out.push(Math.abs(field([positions[i]!, positions[i + 1]!, positions[i + 2]!])));
  return out;
}

/** The Mandelbulb's distance estimate, as shaders/sdf/mandelbulb.glsl has it, in float64. */
function mandelbulb(p: Vec3, power = 8, iterations = 8): number {
  const bound = Math.hypot(...p) - 2;
  if (bound > 0.5) return bound;
  let [x, y, z] = p;
  let dr = 1;
  let r = Math.hypot(x, y, z);
  for (let i = 0; i < iterations && r <= 2; i++) {
    r = Math.max(r, 1e-9);
    const theta = Math.acos(Math.min(1, Math.max(-1, z / r))) * power;
    const phi = Math.atan2(y, x) * power;
    dr = r ** (power - 1) * power * dr + 1;
    const rp = r ** power;
    [x, y, z] = [
      rp * Math.sin(theta) * Math.cos(phi) + p[0],
      rp * Math.sin(theta) * Math.sin(phi) + p[1],
      rp * Math.cos(theta) + p[2],
    ];
    r = Math.hypot(x, y, z);
  }
  r = Math.max(r, 1e-9);
  return (0.5 * Math.log(r) * r) / dr;
}

/** Each triangle's area, in units of a cell's face. */
function triangleAreas(mesh: { positions: Float32Array; indices: Uint32Array }, cell: number): number[] {
  const { positions: p, indices } = mesh;
  const areas: number[] = [];
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t]! * 3, indices[t + 1]! * 3, indices[t + 2]! * 3];
    const u = [0, 1, 2].map((k) => p[b + k]! - p[a + k]!);
    const w = [0, 1, 2].map((k) => p[c + k]! - p[a + k]!);
    const n = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
    areas.push(Math.hypot(n[0]!, n[1]!, n[2]!) / 2 / (cell * cell));
  }
  return areas;
}

describe('dual contouring', () => {
  it('leaves no sliver where the Mandelbulb’s spikes crowd vertices into cell corners (a piece of its 256³ grid)', () => {
    // The 256³ export's cell, and a 64³ piece of its grid around spikes near (0.1, 0.1, −0.99).
    const cell = 2.5 / 256;
    const center = [10 * cell, 10 * cell, -101 * cell];
    const region = { min: center.map((c) => c - 32 * cell) as Vec3, max: center.map((c) => c + 32 * cell) as Vec3 };
    const { grid, mesh } = meshField((p) => mandelbulb(p), region, 64);
    expect(grid.cell).toBeCloseTo(cell, 12);
    expect(checkMesh(mesh)).toMatchObject({ badEdges: 0, pinchedVertices: 0, degenerateTriangles: 0 });
    expect(Math.min(...triangleAreas(mesh, cell))).toBeGreaterThan(1e-4);
  });

  it('meshes a unit sphere at 128³ as a closed, outward mesh of the right volume, every vertex within half a cell', () => {
    const { grid, mesh } = meshField(sphere, { min: [-1.05, -1.05, -1.05], max: [1.05, 1.05, 1.05] }, 128);
    const report = checkMesh(mesh);
    expect(report).toMatchObject({ badEdges: 0, degenerateTriangles: 0, components: 1 });
    expect(Math.abs(report.volume / ((4 * Math.PI) / 3) - 1)).toBeLessThan(0.01);
    expect(Math.max(...vertexDistances(mesh.positions, sphere))).toBeLessThan(grid.cell / 2);
  });

  it('keeps the corners and edges of a box at 64³: every vertex within 0.1 cell of its surface', () => {
    const halfSize: Vec3 = [0.6, 0.4, 0.3];
    const box = (p: Vec3) => REFERENCES.box!.distance!(p, { halfSize });
    const { grid, mesh } = meshField(box, { min: [-0.63, -0.43, -0.33], max: [0.63, 0.43, 0.33] }, 64);
    const report = checkMesh(mesh);
    expect(report).toMatchObject({ badEdges: 0, degenerateTriangles: 0, components: 1 });
    expect(Math.max(...vertexDistances(mesh.positions, box)) / grid.cell).toBeLessThan(0.1);
    // Each of the eight corners has a vertex on it.
    for (const corner of [0, 1, 2, 3, 4, 5, 6, 7]) {
      const target = halfSize.map((h, a) => ((corner >> a) & 1 ? h : -h));
      let nearest = Infinity;
      for (let i = 0; i < mesh.positions.length; i += 3)
        nearest = Math.min(nearest, Math.hypot(...target.map((t, a) => mesh.positions[i + a]! - t)));
      expect(nearest / grid.cell).toBeLessThan(0.1);
    }
  });
});

/** A field of noise: every cell ambiguous somewhere, the worst case for a mesher's topology. */
function noiseGrid(seed: number, n: number): Grid {
  const random = seededRandom(seed);
  const values = new Float64Array(n * n * n);
  for (let z = 0; z < n; z++)
    for (let y = 0; y < n; y++)
      for (let x = 0; x < n; x++) {
        const onFace = [x, y, z].some((c) => c === 0 || c === n - 1);
        values[x + n * (y + n * z)] = onFace ? 1 : random() - 0.5;
      }
  return { size: [n, n, n], origin: [0, 0, 0], cell: 1, values };
}

describe('the mesh is a closed 2-manifold', () => {
  it('for noise fields, ambiguous faces and cells included, with any tangent planes', () => {
    for (let seed = 1; seed <= 60; seed++) {
      const grid = noiseGrid(seed, 10);
      const crossings = findCrossings(grid);
      const samples = new Float64Array(crossings.edges.length * 4).map((_, i) => Math.sin(seed * 7.1 + i * 1.3));
      const report = checkMesh(contour(grid, crossings, tangentPlanes(crossings, samples)));
      expect(report, `seed ${seed}`).toMatchObject({ badEdges: 0, pinchedVertices: 0, degenerateTriangles: 0 });
      expect(report.volume).toBeGreaterThan(0);
    }
  });

  it('refuses a grid whose faces are not all outside the shape', () => {
    const grid = noiseGrid(3, 6);
    grid.values[0] = -1;
    expect(() => contour(grid, findCrossings(grid), new Float64Array())).toThrow(/outside the shape on all its faces/);
  });
});

describe('checkMesh', () => {
  const tetrahedron = (offset: number) => [
    [offset, 0, 0],
    [offset + 1, 0, 0],
    [offset, 1, 0],
    [offset, 0, 1],
  ];
  const faces = [
    [0, 2, 1],
    [0, 1, 3],
    [0, 3, 2],
    [1, 2, 3],
  ];
  it('finds a tetrahedron closed and outward, with its volume', () => {
    const mesh = { positions: new Float32Array(tetrahedron(0).flat()), indices: new Uint32Array(faces.flat()) };
    const report = checkMesh(mesh);
    expect(isWatertight(report)).toBe(true);
    expect(report.volume).toBeCloseTo(1 / 6, 6);
  });

  it('finds a flipped triangle, a hole, and two solids touching at a corner', () => {
    const flipped = {
      positions: new Float32Array(tetrahedron(0).flat()),
      indices: new Uint32Array([...faces.slice(0, 3).flat(), 1, 3, 2]),
    };
    expect(checkMesh(flipped).badEdges).toBe(3);
    const holed = {
      positions: new Float32Array(tetrahedron(0).flat()),
      indices: new Uint32Array(faces.slice(1).flat()),
    };
    expect(checkMesh(holed).badEdges).toBe(3);
    // The second tetrahedron's corner 0 is the first one's corner 1.
    const touching = {
      positions: new Float32Array([...tetrahedron(0), ...tetrahedron(1).slice(1)].flat()),
      indices: new Uint32Array([...faces.flat(), ...faces.flat().map((v) => (v === 0 ? 1 : v + 3))]),
    };
    const report = checkMesh(touching);
    expect(report).toMatchObject({ badEdges: 0, pinchedVertices: 1, components: 1 });
    expect(isWatertight(report)).toBe(false);
  });
});

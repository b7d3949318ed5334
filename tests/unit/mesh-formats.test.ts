// Each format read back by a parser written by someone else: the triangles, the sizes, and the
// GLB's colours and validity (the Khronos glTF validator).

import { WebIO } from '@gltf-transform/core';
import { validateBytes } from 'gltf-validator';
import OBJFile from 'obj-file-parser';
import parseStl from 'parse-stl';
import { describe, expect, it } from 'vitest';
import { encodeMesh, meshFileName } from '../../src/mesh/formats';
import { checkMesh } from '../../src/mesh/mesh-check';
import type { Vec3 } from '../../src/model/types';
import { meshField } from './mesh-field';

// A box of 1.2 × 0.8 × 0.6 with a red half (x < 0) and a blue one.
const box = (p: Vec3) => {
  const q = [Math.abs(p[0]) - 0.6, Math.abs(p[1]) - 0.4, Math.abs(p[2]) - 0.3];
  return Math.hypot(...q.map((c) => Math.max(c, 0))) + Math.min(Math.max(q[0]!, q[1]!, q[2]!), 0);
};
const { mesh } = meshField(box, { min: [-0.65, -0.45, -0.35], max: [0.65, 0.45, 0.35] }, 64);
const triangles = mesh.indices.length / 3;
const colors = new Float32Array(mesh.positions.length);
for (let v = 0; v < mesh.positions.length; v += 3)
  colors.set(mesh.positions[v]! < 0 ? [0.9, 0.1, 0.1] : [0.1, 0.2, 0.9], v);
const options = { sizeMm: 120, title: 'Two-tone box', colors };

function extent(points: number[][], axis: number): number {
  const values = points.map((p) => p[axis]!);
  return Math.max(...values) - Math.min(...values);
}

describe('mesh files', () => {
  it('binary STL: every triangle, in millimetres, z up, normals outward', () => {
    const parsed = parseStl(Buffer.from(encodeMesh(mesh, 'stl', options)));
    expect(parsed.cells.length).toBe(triangles);
    // 1.2 scene units → 120 mm; the scene's y (0.8) is the file's z.
    expect(extent(parsed.positions, 0)).toBeCloseTo(120, 3);
    expect(extent(parsed.positions, 2)).toBeCloseTo(80, 3);
    expect(extent(parsed.positions, 1)).toBeCloseTo(60, 3);
    const top = parsed.faceNormals.filter((_, t) => parsed.cells[t]!.every((v) => parsed.positions[v]![2]! > 39.99));
    expect(top.length).toBeGreaterThan(0);
    for (const normal of top) expect(normal[2]).toBeCloseTo(1, 5);
  });

  it('OBJ: the same vertices and triangles, still closed and outward', () => {
    const text = new TextDecoder().decode(encodeMesh(mesh, 'obj', options));
    const [model] = new OBJFile(text).parse().models;
    expect(model!.faces.length).toBe(triangles);
    expect(model!.vertices.length).toBe(mesh.positions.length / 3);
    const reread = {
      positions: new Float32Array(model!.vertices.flatMap((v) => [v.x, v.y, v.z])),
      indices: new Uint32Array(model!.faces.flatMap((f) => f.vertices.map((v) => v.vertexIndex - 1))),
    };
    const report = checkMesh(reread);
    expect(report).toMatchObject({ badEdges: 0, pinchedVertices: 0, degenerateTriangles: 0 });
    expect(Math.abs(report.volume / (120 * 80 * 60) - 1)).toBeLessThan(1e-3);
  });

  it('GLB: valid for the Khronos validator, the same triangles, the colours of the vertices, in metres', async () => {
    const bytes = encodeMesh(mesh, 'glb', options);
    const { issues } = await validateBytes(bytes);
    expect(issues.messages.filter((m) => m.severity <= 1)).toEqual([]);
    const document = await new WebIO().readBinary(bytes);
    const [primitive] = document.getRoot().listMeshes()[0]!.listPrimitives();
    expect(primitive!.getIndices()!.getCount() / 3).toBe(triangles);
    expect(Array.from(primitive!.getAttribute('COLOR_0')!.getArray()!)).toEqual(Array.from(colors));
    const positions = primitive!.getAttribute('POSITION')!;
    expect(positions.getMax([0, 0, 0])[0]! - positions.getMin([0, 0, 0])[0]!).toBeCloseTo(0.12, 6);
  });

  it('are named after the scene, with what file systems refuse replaced', () => {
    expect(meshFileName('Fig. 5 — the Menger sponge from outside', 'stl')).toBe(
      'Fig. 5 — the Menger sponge from outside.stl',
    );
    expect(meshFileName('a/b\\c: "d"?', 'glb')).toBe('a-b-c- -d.glb');
    expect(meshFileName(undefined, 'obj')).toBe('marchlab-mesh.obj');
    expect(meshFileName(' ... ', 'obj')).toBe('marchlab-mesh.obj');
  });

  it('says in words what it cannot write', () => {
    const empty = { positions: new Float32Array(), indices: new Uint32Array() };
    expect(() => encodeMesh(empty, 'stl', options)).toThrow(/empty/);
    expect(() => encodeMesh(mesh, 'stl', { ...options, sizeMm: 0 })).toThrow(/positive number of millimetres/);
    expect(() => encodeMesh(mesh, 'glb', { ...options, colors: undefined })).toThrow(/colour for every vertex/);
  });
});

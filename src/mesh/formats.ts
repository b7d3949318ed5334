// The mesh as a file: binary STL for printing, OBJ, and GLB (glTF 2.0 binary) with the scene's
// colours on the vertices. Every format gets the same triangles; the mesh is scaled so that its
// longest side is the size asked for, in millimetres for STL and OBJ (what slicers assume) and
// in metres for GLB (what glTF says). STL is turned to z up, as printers have it; OBJ and GLB
// stay y up, as Blender's importers and glTF expect.

import { fileNameOf } from '../export/file-name';
import type { Mesh } from './grid';

export const MESH_FORMATS = ['stl', 'obj', 'glb'] as const;
export type MeshFormat = (typeof MESH_FORMATS)[number];

/** What each file is, for the browser's download. */
export const MEDIA_TYPES: Record<MeshFormat, string> = { stl: 'model/stl', obj: 'model/obj', glb: 'model/gltf-binary' };

export interface EncodeOptions {
  /** The longest side of the mesh's bounding box, in millimetres. */
  sizeMm: number;
  /** Linear RGB per vertex (GLB only). */
  colors?: Float32Array;
  /** Written into the file where the format has room: the STL header, the OBJ comment, glTF's asset. */
  title: string;
}

function boundsOf(positions: Float32Array): { low: number[]; high: number[] } {
  const low = [Infinity, Infinity, Infinity];
  const high = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    low[i % 3] = Math.min(low[i % 3]!, positions[i]!);
    high[i % 3] = Math.max(high[i % 3]!, positions[i]!);
  }
  return { low, high };
}

/** A file name from the scene's title: what file systems refuse becomes a dash. */
export function meshFileName(title: string | undefined, format: MeshFormat): string {
  return fileNameOf(title, 'marchlab-mesh', format);
}

/** Positions scaled so that the longest side measures `size`, and centred on the origin. */
function scaled(positions: Float32Array, size: number): Float32Array {
  const { low, high } = boundsOf(positions);
  const factor = size / Math.max(...high.map((h, a) => h - low[a]!));
  return positions.map((p, i) => (p - (low[i % 3]! + high[i % 3]!) / 2) * factor);
}

export function encodeMesh(mesh: Mesh, format: MeshFormat, options: EncodeOptions): Uint8Array {
  if (mesh.indices.length === 0) throw new Error('The mesh is empty: the region holds no surface.');
  if (!(options.sizeMm > 0 && Number.isFinite(options.sizeMm)))
    throw new Error('The size must be a positive number of millimetres.');
  if (format === 'stl') return stl(mesh, scaled(mesh.positions, options.sizeMm), options.title);
  if (format === 'obj') return obj(mesh, scaled(mesh.positions, options.sizeMm), options.title);
  if (!options.colors || options.colors.length !== mesh.positions.length)
    throw new Error('A GLB needs a colour for every vertex.');
  return glb(mesh, scaled(mesh.positions, options.sizeMm / 1000), options.colors, options.title);
}

function stl(mesh: Mesh, positions: Float32Array, title: string): Uint8Array {
  const triangles = mesh.indices.length / 3;
  const bytes = new Uint8Array(84 + 50 * triangles);
  // The header is 80 bytes of anything but "solid" first, which readers take for ASCII STL.
  const header = new TextEncoder().encode(`marchlab mesh: ${title}`.replace(/[^\x20-\x7e]/g, '?').slice(0, 80));
  bytes.set(header);
  const view = new DataView(bytes.buffer);
  view.setUint32(80, triangles, true);
  // y up → z up: (x, y, z) → (x, −z, y), a rotation, so the winding stays outward.
  const at = (v: number): [number, number, number] => [
    positions[v * 3]!,
    -positions[v * 3 + 2]!,
    positions[v * 3 + 1]!,
  ];
  for (let t = 0; t < triangles; t++) {
    const [a, b, c] = [at(mesh.indices[t * 3]!), at(mesh.indices[t * 3 + 1]!), at(mesh.indices[t * 3 + 2]!)];
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
    const length = Math.hypot(n[0]!, n[1]!, n[2]!) || 1;
    const offset = 84 + t * 50;
    for (const [k, x] of [...n.map((x) => x / length), ...a, ...b, ...c].entries())
      view.setFloat32(offset + k * 4, x, true);
  }
  return bytes;
}

function obj(mesh: Mesh, positions: Float32Array, title: string): Uint8Array {
  const lines: string[] = [`# marchlab mesh: ${title.replace(/[\r\n]/g, ' ')}`, '# units: millimetres, y up'];
  for (let i = 0; i < positions.length; i += 3)
    lines.push(`v ${positions[i]!.toFixed(4)} ${positions[i + 1]!.toFixed(4)} ${positions[i + 2]!.toFixed(4)}`);
  for (let i = 0; i < mesh.indices.length; i += 3)
    lines.push(`f ${mesh.indices[i]! + 1} ${mesh.indices[i + 1]! + 1} ${mesh.indices[i + 2]! + 1}`);
  return new TextEncoder().encode(`${lines.join('\n')}\n`);
}

const GLB_MAGIC = 0x46546c67; // "glTF"
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;
const ARRAY_BUFFER = 34962;
const ELEMENT_ARRAY_BUFFER = 34963;
const FLOAT = 5126;
const UNSIGNED_INT = 5125;

function glb(mesh: Mesh, positions: Float32Array, colors: Float32Array, title: string): Uint8Array {
  const vertices = positions.length / 3;
  const { low, high } = boundsOf(positions);
  const binary = [positions, colors, mesh.indices];
  const offsets = [0, positions.byteLength, positions.byteLength + colors.byteLength];
  const binLength = offsets[2]! + mesh.indices.byteLength;
  const json = {
    asset: { version: '2.0', generator: 'marchlab', extras: { title } },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0, name: title }],
    meshes: [{ name: title, primitives: [{ attributes: { POSITION: 0, COLOR_0: 1 }, indices: 2, material: 0 }] }],
    // The vertex colours are the colour: a white, rough, non-metallic base under them.
    materials: [{ pbrMetallicRoughness: { baseColorFactor: [1, 1, 1, 1], metallicFactor: 0, roughnessFactor: 1 } }],
    buffers: [{ byteLength: binLength }],
    bufferViews: [
      { buffer: 0, byteOffset: offsets[0], byteLength: positions.byteLength, target: ARRAY_BUFFER },
      { buffer: 0, byteOffset: offsets[1], byteLength: colors.byteLength, target: ARRAY_BUFFER },
      { buffer: 0, byteOffset: offsets[2], byteLength: mesh.indices.byteLength, target: ELEMENT_ARRAY_BUFFER },
    ],
    accessors: [
      { bufferView: 0, componentType: FLOAT, count: vertices, type: 'VEC3', min: low, max: high },
      { bufferView: 1, componentType: FLOAT, count: vertices, type: 'VEC3' },
      { bufferView: 2, componentType: UNSIGNED_INT, count: mesh.indices.length, type: 'SCALAR' },
    ],
  };
  const jsonBytes = new TextEncoder().encode(JSON.stringify(json));
  // Chunks are 4-byte aligned: JSON padded with spaces, the binary one with zeros (it already is).
  const jsonLength = Math.ceil(jsonBytes.length / 4) * 4;
  const total = 12 + 8 + jsonLength + 8 + binLength;
  const bytes = new Uint8Array(total);
  const view = new DataView(bytes.buffer);
  view.setUint32(0, GLB_MAGIC, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, CHUNK_JSON, true);
  bytes.fill(0x20, 20, 20 + jsonLength);
  bytes.set(jsonBytes, 20);
  view.setUint32(20 + jsonLength, binLength, true);
  view.setUint32(24 + jsonLength, CHUNK_BIN, true);
  for (const [k, part] of binary.entries())
    bytes.set(new Uint8Array(part.buffer, part.byteOffset, part.byteLength), 28 + jsonLength + offsets[k]!);
  return bytes;
}

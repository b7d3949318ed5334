// The parsers the mesh-format tests read files back with ship without types.
declare module 'parse-stl' {
  export default function parse(buffer: Buffer): { positions: number[][]; cells: number[][]; faceNormals: number[][] };
}
declare module 'obj-file-parser' {
  export default class OBJFile {
    constructor(contents: string);
    parse(): {
      models: { vertices: { x: number; y: number; z: number }[]; faces: { vertices: { vertexIndex: number }[] }[] }[];
    };
  }
}
declare module 'gltf-validator' {
  export function validateBytes(
    bytes: Uint8Array,
    options?: { maxIssues?: number },
  ): Promise<{
    issues: { numErrors: number; numWarnings: number; messages: { code: string; message: string; severity: number }[] };
  }>;
}

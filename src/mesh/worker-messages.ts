// What the page and the mesh worker (mesh.worker.ts) say to each other.

import type { EncodeOptions, MeshFormat } from './formats';
import type { Grid } from './grid';
import type { MeshReport } from './mesh-check';

export type WorkerRequest =
  | { kind: 'grid'; grid: Grid }
  | { kind: 'surface'; samples: Float32Array }
  | { kind: 'encode'; format: MeshFormat; options: EncodeOptions };

export type WorkerReply =
  | { kind: 'crossings'; count: number; points: Float32Array }
  | { kind: 'progress'; fraction: number }
  | { kind: 'mesh'; positions: Float32Array; report: MeshReport }
  /** Made in the worker: handing a Blob over copies nothing on the page's thread. */
  | { kind: 'file'; file: Blob }
  | { kind: 'error'; message: string };

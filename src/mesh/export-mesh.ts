// The mesh export, loaded only when it is used: the GPU samples the field with passes of the
// scene's own shader (so the mesh is the shape the picture shows), a worker turns the samples
// into a mesh and a file. The page's thread only issues draws, each a bounded piece of work,
// and yields between them, so the page answers throughout.

import { t } from '../i18n/i18n';
import type { Scene } from '../model/types';
import type { SceneRenderer } from '../render/renderer';
import type { SceneUniform } from '../render/uniforms';
import type { Box } from '../scene/bounds';
import type { MeshFormat } from './formats';
import type { Grid } from './grid';
import type { MeshReport } from './mesh-check';
import { type GridLayout, gridLayout, type Resolution } from './region';
import type { WorkerReply, WorkerRequest } from './worker-messages';

export interface MeshRequest {
  format: MeshFormat;
  resolution: Resolution;
  region: Box;
  sizeMm: number;
}

export interface MeshExport {
  file: Blob;
  report: MeshReport;
  seconds: number;
  /** How long each step took, in seconds: sampling the grid, the gradients, meshing, colours, the file. */
  steps: Record<'grid' | 'surface' | 'mesh' | 'colours' | 'file', number>;
}

export type MeshProgress = (step: string, fraction: number) => void;

export class MeshExportCancelled extends Error {
  constructor() {
    super(t('mesh.cancelled'));
  }
}

// Texels a draw: each is four evaluations of the scene on the grid, five for the gradient,
// which keeps a draw of the heaviest presets to tens of milliseconds on a CPU renderer.
const TEXELS_PER_DRAW = 1 << 16;
const POINTS_ROW = 1024;

const nextTask = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 0));

class Steps {
  private readonly start = performance.now();
  private last = this.start;
  readonly times: Partial<MeshExport['steps']> = {};
  constructor(private readonly signal: AbortSignal) {}
  mark(step: keyof MeshExport['steps']): void {
    const now = performance.now();
    this.times[step] = (now - this.last) / 1000;
    this.last = now;
  }
  seconds(): number {
    return (performance.now() - this.start) / 1000;
  }
  /** Gives the page its turn, and stops here if the user cancelled. */
  async pause(): Promise<void> {
    await nextTask();
    if (this.signal.aborted) throw new MeshExportCancelled();
  }
  readonly idle = (): Promise<void> => this.pause();
}

async function passResult(result: Promise<Float32Array | { ok: false; message: string }>): Promise<Float32Array> {
  const outcome = await result;
  if ('ok' in outcome) throw new Error(outcome.message);
  return outcome;
}

/** Points as the point passes read them: xyz, and w = −1 (probe: the whole scene), one texel each. */
function pointTexels(
  points: Float32Array,
  first: number,
  count: number,
): { size: [number, number]; texels: Float32Array } {
  const width = Math.min(count, POINTS_ROW);
  const height = Math.ceil(count / width);
  const texels = new Float32Array(width * height * 4).fill(-1);
  for (let i = 0; i < count; i++) texels.set(points.subarray((first + i) * 3, (first + i) * 3 + 3), i * 4);
  return { size: [width, height], texels };
}

function clipUniforms(layout: GridLayout): SceneUniform[] {
  return [
    { name: 'uClipMin', type: 'vec3', value: layout.clip.min },
    { name: 'uClipMax', type: 'vec3', value: layout.clip.max },
  ];
}

async function sampleGrid(
  renderer: SceneRenderer,
  scene: Scene,
  layout: GridLayout,
  steps: Steps,
  progress: MeshProgress,
): Promise<Grid> {
  const [nx, ny, nz] = layout.size;
  const values = new Float32Array(nx * ny * nz);
  const rows = Math.max(1, Math.min(ny, Math.floor(TEXELS_PER_DRAW / nx)));
  for (let z = 0; z < nz; z += 4) {
    for (let row = 0; row < ny; row += rows) {
      const height = Math.min(rows, ny - row);
      const out = await passResult(
        renderer.meshPass(scene, 'meshGrid', {
          size: [nx, height],
          uniforms: [
            ...clipUniforms(layout),
            {
              name: 'uGridOrigin',
              type: 'vec3',
              value: [layout.origin[0], layout.origin[1] + row * layout.cell, layout.origin[2]],
            },
            { name: 'uGridCell', type: 'float', value: layout.cell },
            { name: 'uGridSlice', type: 'float', value: z },
          ],
          idle: steps.idle,
        }),
      );
      for (let slice = 0; slice < 4 && z + slice < nz; slice++) {
        const base = nx * (row + ny * (z + slice));
        for (let i = 0; i < nx * height; i++) values[base + i] = out[i * 4 + slice]!;
      }
      await steps.pause();
    }
    progress(t('mesh.stepGrid'), Math.min(1, (z + 4) / nz));
  }
  return { size: layout.size, origin: layout.origin, cell: layout.cell, values };
}

/** Runs a pass over points (xyz each) in draws of TEXELS_PER_DRAW; `take` gets each draw's texels. */
async function samplePoints(
  renderer: SceneRenderer,
  scene: Scene,
  pass: { name: 'meshSurface' | 'probe'; uniforms: readonly SceneUniform[]; what: string },
  points: Float32Array,
  steps: Steps,
  progress: MeshProgress,
  take: (out: Float32Array, first: number, batch: number) => void,
): Promise<void> {
  const count = points.length / 3;
  for (let first = 0; first < count; first += TEXELS_PER_DRAW) {
    const batch = Math.min(TEXELS_PER_DRAW, count - first);
    const { size, texels } = pointTexels(points, first, batch);
    const request = { size, uniforms: pass.uniforms, idle: steps.idle, points: texels };
    take(await passResult(renderer.meshPass(scene, pass.name, request)), first, batch);
    progress(pass.what, (first + batch) / count);
    await steps.pause();
  }
}

/** The clipped field's gradient and value at each point: what the tangent planes are made from. */
async function sampleSurface(
  renderer: SceneRenderer,
  scene: Scene,
  layout: GridLayout,
  points: Float32Array,
  steps: Steps,
  progress: MeshProgress,
): Promise<Float32Array> {
  const samples = new Float32Array((points.length / 3) * 4);
  // A step small against a cell, and large against float32's steps at the scene's scale.
  const uniforms: SceneUniform[] = [
    ...clipUniforms(layout),
    { name: 'uGradientStep', type: 'float', value: layout.cell * 0.01 },
  ];
  const pass = { name: 'meshSurface', uniforms, what: t('mesh.stepNormals') } as const;
  await samplePoints(renderer, scene, pass, points, steps, progress, (out, first, batch) =>
    samples.set(out.subarray(0, batch * 4), first * 4),
  );
  return samples;
}

/** The scene's colour at each vertex, by the probe pass. */
async function sampleColours(
  renderer: SceneRenderer,
  scene: Scene,
  positions: Float32Array,
  steps: Steps,
  progress: MeshProgress,
): Promise<Float32Array> {
  const colours = new Float32Array(positions.length);
  const pass = { name: 'probe', uniforms: [], what: t('mesh.stepColours') } as const;
  await samplePoints(renderer, scene, pass, positions, steps, progress, (out, first, batch) => {
    for (let i = 0; i < batch; i++) colours.set(out.subarray(i * 4 + 1, i * 4 + 4), (first + i) * 3);
  });
  return colours;
}

/** Talks to the worker one request at a time; progress replies go to the callback meanwhile. */
class MeshWorker {
  private readonly worker = new Worker(new URL('./mesh.worker.ts', import.meta.url), { type: 'module' });

  constructor(signal: AbortSignal) {
    signal.addEventListener('abort', () => this.worker.terminate(), { once: true });
  }

  ask<K extends WorkerReply['kind']>(
    request: WorkerRequest,
    expected: K,
    transfer: Transferable[],
    progress: (fraction: number) => void = () => undefined,
  ): Promise<Extract<WorkerReply, { kind: K }>> {
    return new Promise((resolve, reject) => {
      this.worker.onmessage = (event: MessageEvent<WorkerReply>) => {
        const reply = event.data;
        if (reply.kind === 'progress') progress(reply.fraction);
        else if (reply.kind === 'error') reject(new Error(reply.message));
        else if (reply.kind === expected) resolve(reply as Extract<WorkerReply, { kind: K }>);
      };
      this.worker.onerror = (event) => reject(new Error(`The mesh worker failed: ${event.message}`));
      this.worker.postMessage(request, transfer);
    });
  }

  close(): void {
    this.worker.terminate();
  }
}

export async function exportMesh(
  renderer: SceneRenderer,
  scene: Scene,
  request: MeshRequest,
  progress: MeshProgress,
  signal: AbortSignal,
): Promise<MeshExport> {
  const layout = gridLayout(request.region, request.resolution);
  if (typeof layout === 'string') throw new Error(layout);
  const steps = new Steps(signal);
  const worker = new MeshWorker(signal);
  try {
    // A compile on the page's thread would hold it for as long as the driver takes.
    progress(t('mesh.stepCompile'), 0);
    while (!renderer.programsReady(scene, ['meshGrid', 'meshSurface', 'probe'])) await steps.pause();
    const grid = await sampleGrid(renderer, scene, layout, steps, progress);
    steps.mark('grid');
    progress(t('mesh.stepCrossings'), 0);
    const crossings = await worker.ask({ kind: 'grid', grid }, 'crossings', [grid.values.buffer]);
    if (crossings.count === 0) throw new Error(t('mesh.noSurface'));
    const samples = await sampleSurface(renderer, scene, layout, crossings.points, steps, progress);
    steps.mark('surface');
    const meshed = await worker.ask({ kind: 'surface', samples }, 'mesh', [samples.buffer], (fraction) =>
      progress(t('mesh.stepVertices'), fraction),
    );
    steps.mark('mesh');
    const colors =
      request.format === 'glb' ? await sampleColours(renderer, scene, meshed.positions, steps, progress) : undefined;
    steps.mark('colours');
    progress(t('mesh.stepWrite'), 1);
    const file = await worker.ask(
      {
        kind: 'encode',
        format: request.format,
        options: { sizeMm: request.sizeMm, colors, title: scene.title ?? 'marchlab' },
      },
      'file',
      colors ? [colors.buffer] : [],
    );
    steps.mark('file');
    return {
      file: file.file,
      report: meshed.report,
      seconds: steps.seconds(),
      steps: steps.times as MeshExport['steps'],
    };
  } finally {
    worker.close();
  }
}

// The mesh worker's replies hand their large arrays over instead of copying them: the page
// deserialises a copied array on its own thread, which held it for 100–150 ms at 256³.

import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { findCrossings } from '../../src/mesh/grid';
import type { WorkerReply, WorkerRequest } from '../../src/mesh/worker-messages';
import { clipped, sampleGrid, surfaceSamples } from './mesh-field';

interface Posted {
  message: WorkerReply;
  transfer: Transferable[];
}

describe('the mesh worker', () => {
  const posted: Posted[] = [];
  let send: (request: WorkerRequest) => void = () => undefined;

  beforeEach(async () => {
    vi.resetModules();
    vi.stubGlobal('postMessage', (message: WorkerReply, options: { transfer: Transferable[] }) =>
      posted.push({ message, transfer: options.transfer }),
    );
    vi.stubGlobal('addEventListener', (_type: string, listener: (event: { data: WorkerRequest }) => void) => {
      send = (data) => listener({ data });
    });
    await import('../../src/mesh/mesh.worker');
  });
  afterEach(() => {
    vi.unstubAllGlobals();
    posted.length = 0;
  });

  it('hands over the crossings and the mesh positions, and makes the file', () => {
    const sphere = (p: readonly number[]): number => Math.hypot(...p) - 1;
    const region = { min: [-1.2, -1.2, -1.2], max: [1.2, 1.2, 1.2] } as const;
    const grid = sampleGrid(sphere, { min: [...region.min], max: [...region.max] }, 64);
    const samples = Float32Array.from(
      surfaceSamples(
        clipped(sphere, { min: [...region.min], max: [...region.max] }),
        findCrossings(grid),
        grid.cell * 1e-3,
      ),
    );

    send({ kind: 'grid', grid });
    const crossings = posted.find((p) => p.message.kind === 'crossings')!;
    expect(crossings.message).toMatchObject({ kind: 'crossings', count: samples.length / 4 });
    expect(crossings.transfer).toEqual([(crossings.message as { points: Float32Array }).points.buffer]);

    send({ kind: 'surface', samples });
    const mesh = posted.find((p) => p.message.kind === 'mesh')!;
    const positions = (mesh.message as { positions: Float32Array }).positions;
    expect(positions.length).toBeGreaterThan(100);
    expect(mesh.transfer).toEqual([positions.buffer]);

    send({ kind: 'encode', format: 'stl', options: { sizeMm: 50, title: 'sphere' } });
    const file = posted.find((p) => p.message.kind === 'file')!.message as { file: Blob };
    expect(file.file.size).toBeGreaterThan(84);
  });
});

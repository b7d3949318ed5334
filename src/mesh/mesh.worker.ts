// The mesh export's worker: the CPU part of the export, off the page's thread. It keeps the
// grid and the mesh between the steps, while the page samples the GPU for what it asks.
//
//   page → { grid }            worker → { crossings: the points to sample the gradient at }
//   page → { surface samples } worker → progress…, { mesh: its positions and its report }
//   page → { encode, colours } worker → { file }

import { contour } from './dual-contour';
import { encodeMesh, MEDIA_TYPES } from './formats';
import { type Crossings, findCrossings, type Grid, type Mesh, tangentPlanes } from './grid';
import { checkMesh } from './mesh-check';
import type { WorkerReply, WorkerRequest } from './worker-messages';

let grid: Grid | undefined;
let crossings: Crossings | undefined;
let mesh: Mesh | undefined;

const reply = (message: WorkerReply, transfer: Transferable[] = []): void => postMessage(message, { transfer });

function handle(request: WorkerRequest): void {
  if (request.kind === 'grid') {
    grid = request.grid;
    crossings = findCrossings(grid);
    // Handed over, not copied: copying tens of megabytes holds the page's thread for 100 ms or more.
    const points = Float32Array.from(crossings.points);
    reply({ kind: 'crossings', count: crossings.edges.length, points }, [points.buffer]);
  } else if (request.kind === 'surface') {
    if (!grid || !crossings) throw new Error('The surface samples came before the grid.');
    const planes = tangentPlanes(crossings, request.samples);
    mesh = contour(grid, crossings, planes, (fraction) => reply({ kind: 'progress', fraction }));
    grid = undefined;
    crossings = undefined;
    const positions = mesh.positions.slice();
    reply({ kind: 'mesh', positions, report: checkMesh(mesh) }, [positions.buffer]);
  } else {
    if (!mesh) throw new Error('The file was asked for before the mesh was made.');
    const bytes = encodeMesh(mesh, request.format, request.options) as Uint8Array<ArrayBuffer>;
    reply({ kind: 'file', file: new Blob([bytes], { type: MEDIA_TYPES[request.format] }) });
  }
}

addEventListener('message', (event: MessageEvent<WorkerRequest>) => {
  try {
    handle(event.data);
  } catch (error) {
    reply({ kind: 'error', message: error instanceof Error ? error.message : String(error) });
  }
});

// The mesh export's controls in the export panel: format, resolution, region, size, progress,
// Cancel and the report. The exporter itself (GPU sampling, the worker, the writers) is loaded
// only when Export mesh is pressed; this panel itself, when the export panel is first opened.

import { type LiveText, localized, type PlainKey, showLiveText } from '../i18n/dom';
import { onLanguageChange, t } from '../i18n/i18n';
import type { Scene, Vec3 } from '../model/types';
import type { SceneRenderer } from '../render/renderer';
import { type Box, sceneBounds } from '../scene/bounds';
import { cameraBasis } from '../scene/camera';
import { h, textOf } from '../ui/dom';
import { download, exportRunner } from '../ui/export-run';
import { BoxWireframe } from './box-wireframe';
import type { MeshExport } from './export-mesh';
import { MESH_FORMATS, type MeshFormat, meshFileName } from './formats';
import { isWatertight } from './mesh-check';
import { gridLayout, MAX_CELLS, MIN_CELLS, type Resolution } from './region';

export interface MeshSource {
  scene(): Scene;
  renderer: SceneRenderer;
  canvas: HTMLCanvasElement;
}

const FORMAT_NAMES: Record<MeshFormat, PlainKey> = {
  stl: 'mesh.formatStl',
  obj: 'mesh.formatObj',
  glb: 'mesh.formatGlb',
};

/** Grids above this many points ask before they start: minutes of work and files of hundreds of megabytes. */
const LARGE_GRID_POINTS = 300 ** 3;
/** Room around the scene's bounds, as a share of their longest side, so the cut never touches the shape. */
const BOUNDS_MARGIN = 0.03;

function grownBounds(box: Box): Box {
  const margin = BOUNDS_MARGIN * Math.max(...box.max.map((m, a) => m - box.min[a]!));
  return { min: box.min.map((m) => m - margin) as Vec3, max: box.max.map((m) => m + margin) as Vec3 };
}

const megabytes = (bytes: number): string => `${(bytes / 1e6).toFixed(bytes < 1e7 ? 2 : 1)} MB`;

/** A number field whose label (said, not shown) follows the page's language. */
function numberField(label: () => string, value: string, attributes: Record<string, string> = {}): HTMLInputElement {
  const input = h('input', { type: 'number', step: 'any', value, 'aria-label': label(), ...attributes });
  onLanguageChange(() => input.setAttribute('aria-label', label()));
  return input;
}

export function showMeshPanel(container: HTMLElement, source: MeshSource): void {
  const format = localized(
    h('select', { id: 'mesh-format' }, ...MESH_FORMATS.map((f) => textOf('option', FORMAT_NAMES[f], { value: f }))),
    { attributes: { 'aria-label': 'mesh.format' } },
  );
  const cells = numberField(() => t('mesh.cells'), '128', {
    id: 'mesh-cells',
    min: String(MIN_CELLS),
    max: String(MAX_CELLS),
    step: '1',
  });
  const cellSize = localized(
    numberField(() => t('mesh.cellSize'), '', { id: 'mesh-cell-size', min: '0' }),
    {
      attributes: { placeholder: 'mesh.cellSizePlaceholder' },
    },
  );
  const region = localized(
    h(
      'select',
      { id: 'mesh-region' },
      textOf('option', 'mesh.bounds', { value: 'bounds' }),
      textOf('option', 'mesh.box', { value: 'box' }),
    ),
    { attributes: { 'aria-label': 'mesh.region' } },
  );
  const boxMin = ['x', 'y', 'z'].map((axis) =>
    numberField(() => t('mesh.boxMin', { axis }), '-1', { id: `mesh-box-min-${axis}` }),
  );
  const boxMax = ['x', 'y', 'z'].map((axis) =>
    numberField(() => t('mesh.boxMax', { axis }), '1', { id: `mesh-box-max-${axis}` }),
  );
  const boxRows = h(
    'div',
    { class: 'mesh-box-fields' },
    h('div', { class: 'control-row' }, textOf('span', 'mesh.min'), ...boxMin),
    h('div', { class: 'control-row' }, textOf('span', 'mesh.max'), ...boxMax),
  );
  const sizeMm = numberField(() => t('mesh.size'), '100', { id: 'mesh-size', min: '0' });
  const exportButton = textOf('button', 'mesh.export', { type: 'button', id: 'mesh-export' });
  const cancel = textOf('button', 'mesh.cancel', { type: 'button', id: 'mesh-cancel', hidden: true });
  const progress = localized(h('progress', { id: 'mesh-progress', max: '1', value: '0', hidden: true }), {
    attributes: { 'aria-label': 'mesh.progress' },
  });
  const status = h('p', { id: 'mesh-status', class: 'mesh-status', role: 'status', 'aria-live': 'polite' });
  container.append(
    h(
      'fieldset',
      { class: 'mesh-export' },
      textOf('legend', 'mesh.legend'),
      h('div', { class: 'control-row' }, format),
      h('div', { class: 'control-row' }, textOf('span', 'mesh.cellsLabel'), cells, cellSize),
      h('div', { class: 'control-row' }, region),
      boxRows,
      h('div', { class: 'control-row' }, textOf('span', 'mesh.sizeLabel'), sizeMm),
      h('div', { class: 'control-row' }, exportButton, cancel),
      progress,
      status,
    ),
  );

  const wireframe = new BoxWireframe(source.canvas);
  const fold = container.closest('details');
  let confirmedLarge = '';

  const userBox = (): Box => ({
    min: boxMin.map((input) => Number(input.value)) as Vec3,
    max: boxMax.map((input) => Number(input.value)) as Vec3,
  });
  /** A box the user starts from: the scene's bounds, or the ground around where the camera looks. */
  const startingBox = (scene: Scene): Box => {
    const bounds = sceneBounds(scene.root);
    if (bounds) return grownBounds(bounds);
    const target = scene.camera.target;
    const reach = 0.5 * Math.hypot(...scene.camera.position.map((p, a) => p - target[a]!));
    const level = cameraBasis(scene.camera).forward[1] < 0 ? target[1] : scene.camera.position[1];
    return {
      min: [target[0] - reach, level - reach / 2, target[2] - reach],
      max: [target[0] + reach, level + reach / 2, target[2] + reach],
    };
  };
  const setBox = (box: Box): void => {
    for (const a of [0, 1, 2]) {
      boxMin[a]!.value = String(Number(box.min[a]!.toPrecision(4)));
      boxMax[a]!.value = String(Number(box.max[a]!.toPrecision(4)));
    }
  };

  // The region follows the scene: an unbounded one can only be meshed inside a box.
  let lastRoot: unknown;
  const refresh = (): void => {
    const scene = source.scene();
    if (scene.root !== lastRoot) {
      lastRoot = scene.root;
      const bounded = sceneBounds(scene.root) !== undefined;
      region.options[0]!.disabled = !bounded;
      if (!bounded && region.value === 'bounds') {
        region.value = 'box';
        setBox(startingBox(scene));
      }
      region.title = bounded ? '' : t('mesh.unboundedHint');
    }
    boxRows.hidden = region.value !== 'box';
    if (region.value === 'box' && fold?.open !== false) wireframe.show(scene, userBox());
    else wireframe.hide();
    requestAnimationFrame(refresh);
  };
  region.addEventListener('change', () => {
    if (region.value === 'box') setBox(startingBox(source.scene()));
  });
  // The hint is said again in the new language at the next frame.
  onLanguageChange(() => {
    lastRoot = undefined;
  });
  refresh();

  // Said again in the page's language when it changes.
  const say = (text: LiveText): void => showLiveText(status, text);
  const run = exportRunner(
    { start: exportButton, cancel, progress, status },
    { cancelled: () => t('mesh.cancelled'), failed: (reason) => t('mesh.failed', { reason }) },
  );

  /** The region and resolution asked for, or a sentence saying what is wrong. */
  const request = (scene: Scene): { region: Box; resolution: Resolution; sizeMm: number } | LiveText => {
    let box: Box;
    if (region.value === 'bounds') {
      const bounds = sceneBounds(scene.root);
      if (!bounds) return () => t('mesh.unbounded');
      box = grownBounds(bounds);
    } else {
      box = userBox();
      if (![...box.min, ...box.max].every(Number.isFinite)) return () => t('mesh.boxNumbers');
    }
    const resolution: Resolution = cellSize.value.trim()
      ? { cellSize: Number(cellSize.value) }
      : { cells: Number(cells.value) };
    const size = Number(sizeMm.value);
    if (!(size > 0 && size <= 1e5)) return () => t('mesh.badSize');
    const layout = gridLayout(box, resolution);
    // The layout's problem in words, said again in another language from the same numbers.
    return typeof layout === 'string'
      ? () => gridLayout(box, resolution) as string
      : { region: box, resolution, sizeMm: size };
  };

  exportButton.addEventListener('click', async () => {
    const scene = source.scene();
    const asked = request(scene);
    if (typeof asked === 'function') {
      say(asked);
      return;
    }
    const layout = gridLayout(asked.region, asked.resolution);
    const points = typeof layout === 'string' ? 0 : layout.size[0] * layout.size[1] * layout.size[2];
    const key = JSON.stringify(asked);
    if (points > LARGE_GRID_POINTS && confirmedLarge !== key) {
      confirmedLarge = key;
      say(() => t('mesh.large', { millions: Math.round(points / 1e6) }));
      return;
    }
    confirmedLarge = '';
    status.removeAttribute('data-triangles');
    say(() => t('mesh.loading'));
    await run(async (signal) => {
      const { exportMesh } = await import('./export-mesh');
      const chosen = format.value as MeshFormat;
      const result = await exportMesh(
        source.renderer,
        scene,
        { ...asked, format: chosen },
        (step, fraction) => {
          progress.value = fraction;
          say(() => t('mesh.step', { step, percent: Math.round(fraction * 100) }));
        },
        signal,
      );
      download(meshFileName(scene.title, chosen), result.file);
      say(() => reportText(result));
      Object.assign(status.dataset, {
        triangles: String(result.report.triangles),
        bytes: String(result.file.size),
        seconds: result.seconds.toFixed(2),
        watertight: String(isWatertight(result.report)),
        components: String(result.report.components),
      });
    });
  });
}

function reportText(result: MeshExport): string {
  const { report, steps } = result;
  const pieces = report.components === 1 ? t('mesh.onePiece') : t('mesh.pieces', { count: report.components });
  const shape = isWatertight(report)
    ? t('mesh.closed', { pieces })
    : t('mesh.notWatertight', {
        badEdges: report.badEdges,
        pinched: report.pinchedVertices,
        degenerate: report.degenerateTriangles,
      });
  const timing = t('mesh.timing', {
    grid: steps.grid.toFixed(1),
    surface: steps.surface.toFixed(1),
    mesh: steps.mesh.toFixed(1),
  });
  return t('mesh.report', {
    triangles: report.triangles.toLocaleString('en'),
    size: megabytes(result.file.size),
    seconds: result.seconds.toFixed(1),
    timing,
    shape,
  });
}

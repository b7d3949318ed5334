// The classroom: why the marching loop works, and when it fails, on the scene on screen.
// Every number shown comes from a pass of the scene's own generated shader: the ray pass
// for the inspector, the probe pass for the slice diagram and the object hit, the trace
// pass for the steps statistics.

import { catalogueEntry } from '../catalogue/entries';
import { preorder } from '../codegen/slots';
import { MARCH_METHODS, type March, type Scene, type SceneNode, type Vec3 } from '../model/types';
import type { ProbePoint, RayTrace } from '../render/readback';
import type { SceneRenderer } from '../render/renderer';
import { cameraBasis } from '../scene/camera';
import { MARCH_RANGES } from '../scene/parse';
import { h } from '../ui/dom';
import { MARCH_METHOD_NAMES } from '../ui/march-names';
import { formatNumber } from '../ui/slider';
import { drawCameraDiagram } from './camera-diagram';
import { drawLegend, EXHAUSTED_CSS } from './heatmap';
import { drawField, drawSteps, fitWindow, type SliceFrame, type SliceWindow, sliceFrame, slicePoint } from './slice';

export interface ClassroomHost {
  scene(): Scene;
  renderer: SceneRenderer;
  canvas: HTMLCanvasElement;
  /** The picture must be drawn again: the step limit, the compare view or the pick changed. */
  redraw(): void;
}

export interface ClassroomElements {
  panel: HTMLElement;
  legend: HTMLElement;
  crosshair: HTMLElement;
  compareLabels: HTMLElement;
}

const SLICE_SIZE = { width: 360, height: 220 };
const PLAY_INTERVAL_MS = 350;

const OUTCOME_TEXT = {
  hit: 'hit: h fell under the threshold',
  missed: 'missed: t passed ZFAR',
  exhausted: 'ran out of iterations: drawn as a hit on the nearest object',
} as const;

/** The primitives with their pre-order indices, as the shader numbers them. */
function primitivesInOrder(root: SceneNode): { index: number; node: SceneNode; path: string }[] {
  return preorder(root)
    .map(({ node, path }, index) => ({ index, node, path }))
    .filter(({ node }) => catalogueEntry(node.type)?.kind === 'primitive');
}

const numberCell = (value: number): HTMLTableCellElement =>
  h('td', { 'data-value': String(value) }, formatNumber(value));
const vectorText = (v: Vec3): string => v.map((c) => formatNumber(c)).join(', ');

export class Classroom {
  /** Draw the image with at most this many iterations (the step-through), or all of them. */
  stepLimit: number | null = null;
  /** What the compare view's B changes in the marching settings, when it is on. */
  compare: Partial<March> | null = null;
  /** The picked pixel's centre, in canvas device pixels, origin bottom-left. */
  private picked: [number, number] | null = null;
  private trace: RayTrace | null = null;
  private sliceWindow: SliceWindow | null = null;
  private sliceFrame: SliceFrame | null = null;
  private playTimer: number | undefined;

  private readonly stepText = h('span', { class: 'step-text', 'aria-live': 'polite' });
  private readonly table = h('table', { class: 'steps-table', 'aria-label': 'Steps of the picked ray' });
  private readonly summary = h('div', { class: 'ray-summary', 'aria-live': 'polite' });
  private readonly slice = h('canvas', {
    class: 'slice',
    width: String(SLICE_SIZE.width),
    height: String(SLICE_SIZE.height),
    'aria-label': 'Slice diagram: the distance field in the plane of the ray and the camera’s up vector',
  });
  private readonly cameraDiagram = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  private readonly lessonText = h('p', { class: 'lesson-text', id: 'lesson-text' });
  private readonly legendCanvas = h('canvas', { class: 'legend-ramp', id: 'steps-legend', 'aria-hidden': 'true' });
  private readonly legendStats = h('span', { class: 'legend-stats', id: 'steps-stats' });
  private readonly legendLimit = h('span', { class: 'legend-limit' });

  constructor(
    private readonly host: ClassroomHost,
    private readonly ui: ClassroomElements,
  ) {
    this.cameraDiagram.setAttribute('class', 'camera-diagram');
    this.cameraDiagram.setAttribute('role', 'img');
    this.cameraDiagram.setAttribute('aria-label', 'Camera diagram: C, f, r, u, the screen and the picked ray');
    this.buildPanel();
    this.buildLegend();
    this.listenForPicks();
    this.listenForSlicePanZoom();
  }

  /** A new scene: its own lesson text, all iterations, no picked ray, no play running. */
  reset(lesson: string): void {
    this.stopPlay();
    this.stepLimit = null;
    this.picked = null;
    this.trace = null;
    this.sliceWindow = null;
    this.sliceFrame = null;
    this.table.replaceChildren();
    for (const name of ['steps', 'outcome', 'pixel']) delete this.table.dataset[name];
    this.summary.replaceChildren();
    this.slice.getContext('2d')!.clearRect(0, 0, this.slice.width, this.slice.height);
    this.setLesson(lesson);
  }

  private setLesson(text: string): void {
    this.lessonText.textContent = text;
    this.lessonText.hidden = text === '';
  }

  /** The scene the picture is drawn from: the user's, with the step-through's limit. */
  viewScene(scene: Scene): Scene {
    if (this.stepLimit === null) return scene;
    return { ...scene, march: { ...scene.march, iterations: Math.min(this.stepLimit, scene.march.iterations) } };
  }

  private buildPanel(): void {
    const button = (label: string, text: string, action: () => void) => {
      const b = h('button', { type: 'button', 'aria-label': label, title: label }, text);
      b.addEventListener('click', action);
      return b;
    };
    const controls = h(
      'div',
      { class: 'step-controls', role: 'group', 'aria-label': 'Step through the march' },
      button('First step', '|◀', () => this.stepTo(1)),
      button('Previous step', '◀', () => this.stepTo(Math.max(1, (this.stepLimit ?? this.lastStep()) - 1))),
      button('Next step', '▶', () => this.stepTo((this.stepLimit ?? this.lastStep()) + 1)),
      button('Last step', '▶|', () => this.stepTo(null)),
      button('Play', 'Play', () => this.play()),
      this.stepText,
    );
    const compareToggle = h('input', { type: 'checkbox', id: 'compare-toggle' });
    const { min, max } = MARCH_RANGES.relaxation;
    const relaxation = h('input', {
      type: 'number',
      min: String(min),
      max: String(max),
      step: '0.05',
      value: '1.6',
      'aria-label': 'Relaxation of B',
    });
    const method = h(
      'select',
      { 'aria-label': 'March method of B' },
      h('option', { value: '' }, "A's method"),
      ...MARCH_METHODS.map((m) => h('option', { value: m }, MARCH_METHOD_NAMES[m])),
    );
    const applyCompare = () => {
      const omega = Math.min(max, Math.max(min, Number(relaxation.value) || 1.6));
      const chosen = MARCH_METHODS.find((m) => m === method.value);
      this.compare = compareToggle.checked ? { relaxation: omega, ...(chosen ? { method: chosen } : {}) } : null;
      this.host.redraw();
    };
    compareToggle.addEventListener('change', applyCompare);
    relaxation.addEventListener('change', applyCompare);
    method.addEventListener('change', applyCompare);
    const compare = h(
      'div',
      { class: 'compare-controls' },
      h('label', { for: 'compare-toggle' }, compareToggle, ' Compare: A as set, B with relaxation '),
      relaxation,
      h('label', {}, ' and ', method),
    );

    this.ui.panel.replaceChildren(
      h(
        'div',
        { class: 'classroom-column' },
        h('h2', {}, 'Ray inspector'),
        h('p', { class: 'hint' }, 'Click a pixel, or focus the picture and use the arrow keys, to follow its ray.'),
        controls,
        this.summary,
        // Focusable, so that keyboard users can scroll a long table too.
        h('div', { class: 'table-scroll', tabindex: '0', role: 'region', 'aria-label': 'Table of steps' }, this.table),
      ),
      h(
        'div',
        { class: 'classroom-column' },
        h('h2', {}, 'Slice through the ray (Fig. 2)'),
        this.slice,
        h('p', { class: 'hint' }, 'Drag to pan, wheel to zoom. White: the surface (distance 0).'),
      ),
      h(
        'div',
        { class: 'classroom-column' },
        h('h2', {}, 'Camera (Fig. 1)'),
        this.cameraDiagram,
        this.lessonText,
        compare,
      ),
    );
    this.setLesson('');
  }

  private buildLegend(): void {
    this.ui.legend.replaceChildren(
      h('span', {}, 'steps per pixel'),
      h('span', { class: 'legend-scale' }, h('span', {}, '0'), this.legendCanvas, this.legendLimit),
      h(
        'span',
        { class: 'legend-key' },
        'hits bright, misses past ZFAR dark, ',
        h('span', { class: 'swatch', 'data-color': EXHAUSTED_CSS }, '■'),
        ' ran out of iterations',
      ),
      this.legendStats,
    );
    this.ui.legend.querySelector<HTMLElement>('.swatch')!.style.color = EXHAUSTED_CSS;
  }

  private lastStep(): number {
    return this.trace?.totalSteps ?? this.host.scene().march.iterations;
  }

  private setStep(k: number | null): void {
    const limit = this.host.scene().march.iterations;
    this.stepLimit = k === null || k >= limit ? null : Math.max(1, k);
    this.host.redraw();
  }

  /** Whether Play is stepping through the march: each step is a new picture, like a drag. */
  get playing(): boolean {
    return this.playTimer !== undefined;
  }

  private stopPlay(): void {
    window.clearInterval(this.playTimer);
    this.playTimer = undefined;
  }

  /** A step chosen by hand stops Play. */
  private stepTo(k: number | null): void {
    this.stopPlay();
    this.setStep(k);
  }

  private play(): void {
    this.stopPlay();
    this.setStep(1);
    this.playTimer = window.setInterval(() => {
      const next = (this.stepLimit ?? this.lastStep()) + 1;
      if (this.stepLimit === null || next > this.lastStep()) {
        this.stopPlay();
        this.setStep(null);
      } else {
        this.setStep(next);
      }
    }, PLAY_INTERVAL_MS);
  }

  private listenForPicks(): void {
    const canvas = this.host.canvas;
    canvas.tabIndex = 0;
    canvas.addEventListener('click', (event) => {
      if (this.compare) return;
      const rect = canvas.getBoundingClientRect();
      const x = Math.floor(((event.clientX - rect.left) / rect.width) * canvas.width);
      const y = Math.floor(((event.clientY - rect.top) / rect.height) * canvas.height);
      this.pick([x + 0.5, canvas.height - y - 0.5]);
    });
    canvas.addEventListener('keydown', (event) => {
      if (this.ui.panel.hidden) return;
      const moves: Record<string, [number, number]> = {
        ArrowLeft: [-1, 0],
        ArrowRight: [1, 0],
        ArrowUp: [0, 1],
        ArrowDown: [0, -1],
      };
      const move = moves[event.key];
      if (!move && event.key !== 'Enter') return;
      event.preventDefault();
      const centre: [number, number] = [Math.floor(canvas.width / 2) + 0.5, Math.floor(canvas.height / 2) + 0.5];
      const [x, y] = this.picked ?? centre;
      const step = event.shiftKey ? 10 : 1;
      const [dx, dy] = move ?? [0, 0];
      this.pick([
        Math.min(canvas.width - 0.5, Math.max(0.5, x + dx * step)),
        Math.min(canvas.height - 0.5, Math.max(0.5, y + dy * step)),
      ]);
    });
  }

  /** Picks the ray through the pixel whose centre is at `fragCoord` (device pixels, origin bottom-left). */
  pick(fragCoord: [number, number]): void {
    this.picked = fragCoord;
    this.sliceWindow = null;
    this.host.redraw();
  }

  private listenForSlicePanZoom(): void {
    let drag: { x: number; y: number } | null = null;
    this.slice.addEventListener('pointerdown', (event) => {
      drag = { x: event.clientX, y: event.clientY };
      this.slice.setPointerCapture(event.pointerId);
    });
    this.slice.addEventListener('pointermove', (event) => {
      if (!drag || !this.sliceWindow) return;
      const scale = this.sliceWindow.scale * (this.slice.getBoundingClientRect().width / this.slice.width);
      this.sliceWindow = {
        ...this.sliceWindow,
        a0: this.sliceWindow.a0 - (event.clientX - drag.x) / scale,
        b0: this.sliceWindow.b0 + (event.clientY - drag.y) / scale,
      };
      drag = { x: event.clientX, y: event.clientY };
      this.drawSlice();
    });
    this.slice.addEventListener('pointerup', () => {
      drag = null;
    });
    this.slice.addEventListener(
      'wheel',
      (event) => {
        if (!this.sliceWindow) return;
        event.preventDefault();
        const rect = this.slice.getBoundingClientRect();
        const x = ((event.clientX - rect.left) / rect.width) * this.slice.width;
        const y = this.slice.height - ((event.clientY - rect.top) / rect.height) * this.slice.height;
        const zoom = Math.exp(-event.deltaY * 0.0015);
        const w = this.sliceWindow;
        const a = w.a0 + x / w.scale;
        const b = w.b0 + y / w.scale;
        const scale = w.scale * zoom;
        this.sliceWindow = { a0: a - x / scale, b0: b - y / scale, scale };
        this.drawSlice();
      },
      { passive: false },
    );
  }

  /**
   * Called after each frame of the picture: brings the legend, and the panel when open, up to
   * date. The steps statistics come from one pass over the frame at 1/`divisor` of its
   * resolution, which the caller chooses so that the pass is not too long a draw.
   */
  afterFrame(panelOpen: boolean, divisor = 1): void {
    const scene = this.host.scene();
    this.updateLegend(scene, divisor);
    this.updateCrosshair();
    if (panelOpen) this.updateInspector(scene);
    if (!this.compare) this.ui.compareLabels.hidden = true;
  }

  private updateLegend(scene: Scene, divisor: number): void {
    const shown = scene.render.mode === 'steps' && !this.compare;
    this.ui.legend.hidden = !shown;
    if (!shown) return;
    const view = this.viewScene(scene);
    drawLegend(this.legendCanvas, view.march.iterations);
    this.legendLimit.textContent = String(view.march.iterations);
    const stats = this.host.renderer.trace(
      view,
      Math.ceil(this.host.canvas.width / divisor),
      Math.ceil(this.host.canvas.height / divisor),
    );
    const measured = divisor > 1 ? ` (measured at 1/${divisor} resolution)` : '';
    this.legendStats.textContent = stats.ok
      ? `mean ${formatNumber(stats.meanSteps)} · max ${stats.maxSteps} steps per pixel${measured}`
      : stats.message;
    if (stats.ok) {
      this.legendStats.dataset.mean = String(stats.meanSteps);
      this.legendStats.dataset.max = String(stats.maxSteps);
    }
  }

  private updateCrosshair(): void {
    const crosshair = this.ui.crosshair;
    crosshair.hidden = this.picked === null || this.compare !== null;
    if (!this.picked) return;
    const canvas = this.host.canvas;
    const rect = canvas.getBoundingClientRect();
    const parent = crosshair.offsetParent?.getBoundingClientRect() ?? { left: 0, top: 0 };
    crosshair.style.left = `${rect.left - parent.left + (this.picked[0] / canvas.width) * rect.width}px`;
    crosshair.style.top = `${rect.top - parent.top + (1 - this.picked[1] / canvas.height) * rect.height}px`;
  }

  private updateInspector(scene: Scene): void {
    const canvas = this.host.canvas;
    const aspect = canvas.width / canvas.height;
    const basis = cameraBasis(scene.camera);
    const uv: [number, number] | undefined = this.picked
      ? [(2 * this.picked[0] - canvas.width) / canvas.height, (2 * this.picked[1] - canvas.height) / canvas.height]
      : undefined;
    if (!this.picked) {
      this.trace = null;
      this.stepText.textContent =
        this.stepLimit === null ? 'all iterations' : `image drawn with at most ${this.stepLimit} iterations`;
      drawCameraDiagram(this.cameraDiagram, scene.camera, basis, aspect, undefined);
      return;
    }
    const result = this.host.renderer.traceRay(scene, this.picked);
    if (!result.ok) {
      this.summary.textContent = result.message;
      return;
    }
    const trace = result.trace;
    this.trace = trace;
    const shown = Math.min(this.stepLimit ?? trace.totalSteps, trace.totalSteps);
    this.stepText.textContent = `step ${shown} of ${trace.totalSteps}${this.stepLimit === null ? '' : `; image drawn with at most ${this.stepLimit} iterations`}`;
    this.renderTable(trace, shown);
    this.renderSummary(scene, trace);
    drawCameraDiagram(
      this.cameraDiagram,
      scene.camera,
      basis,
      aspect,
      uv && { uv, t: trace.outcome === 'missed' ? undefined : trace.t },
    );
    this.sliceFrame = sliceFrame(scene.camera.position, trace.direction, basis.up);
    this.sliceWindow ??= fitWindow(trace, scene.march.zfar, this.slice.width, this.slice.height);
    this.drawSlice();
  }

  private renderTable(trace: RayTrace, shown: number): void {
    const head = h('tr', {}, ...['i', 't_i', 'h_i = sdf(P_i)', 'P_i'].map((t) => h('th', { scope: 'col' }, t)));
    const rows = trace.steps.map((step, i) => {
      const row = h(
        'tr',
        { 'data-step': String(i) },
        h('td', {}, String(i)),
        numberCell(step.t),
        numberCell(step.h),
        h('td', { 'data-value': step.point.join(',') }, vectorText(step.point)),
      );
      if (i >= shown) row.classList.add('future');
      if (i === shown - 1) row.classList.add('current');
      return row;
    });
    this.table.replaceChildren(h('thead', {}, head), h('tbody', {}, ...rows));
    this.table.dataset.steps = String(trace.totalSteps);
    // The picked pixel, column and row from the top-left, as screenshots and tests count them.
    const [x, y] = this.picked!;
    this.table.dataset.pixel = `${x - 0.5},${this.host.canvas.height - y - 0.5}`;
    this.table.dataset.outcome = trace.outcome;
  }

  private renderSummary(scene: Scene, trace: RayTrace): void {
    const lines = [
      h(
        'p',
        { class: `outcome ${trace.outcome}` },
        `Ended after ${trace.totalSteps} steps: ${OUTCOME_TEXT[trace.outcome]}.`,
      ),
    ];
    if (trace.totalSteps > trace.steps.length)
      lines.push(h('p', {}, `The table shows the first ${trace.steps.length} steps.`));
    if (trace.startT > 0) {
      lines.push(
        h(
          'p',
          {},
          `The cone pre-pass found no surface before t = ${formatNumber(trace.startT)}, so the loop started there; this pixel's share of the cone's evaluations is ${formatNumber(trace.sharedSteps)} steps.`,
        ),
      );
    }
    if (trace.outcome !== 'missed') {
      const point = scene.camera.position.map((c, i) => c + trace.t * trace.direction[i]!) as Vec3;
      const object = this.objectAt(scene, point);
      lines.push(
        h('p', {}, `Hit point (${vectorText(point)}), normal (${vectorText(trace.normal)}).`),
        h('p', {}, `Object: ${object}.`),
      );
    }
    this.summary.replaceChildren(...lines);
  }

  /** The primitive nearest to the point, by each primitive's own distance from the probe pass. */
  private objectAt(scene: Scene, point: Vec3): string {
    const primitives = primitivesInOrder(scene.root);
    const result = this.host.renderer.probe(
      scene,
      primitives.map((p) => [...point, p.index] as ProbePoint),
    );
    if (!result.ok) return result.message;
    let best = 0;
    result.samples.forEach((s, i) => {
      if (Math.abs(s.distance) < Math.abs(result.samples[best]!.distance)) best = i;
    });
    const found = primitives[best]!;
    return `${found.node.type}${found.node.label ? ` “${found.node.label}”` : ''} at ${found.path}`;
  }

  private drawSlice(): void {
    const window = this.sliceWindow;
    const frame = this.sliceFrame;
    const trace = this.trace;
    if (!window || !frame || !trace) return;
    const { width, height } = this.slice;
    const scene = this.host.scene();
    const points: Vec3[] = [];
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++) points.push(slicePoint(frame, window, height, x, y));
    const result = this.host.renderer.probe(scene, points);
    if (!result.ok) return;
    const context = this.slice.getContext('2d')!;
    drawField(
      context,
      Float32Array.from(result.samples, (s) => s.distance),
      width,
      height,
      window,
    );
    const shown = Math.min(this.stepLimit ?? trace.totalSteps, trace.steps.length);
    drawSteps(context, trace, shown, window, height, { threshold: scene.march.threshold, zfar: scene.march.zfar });
    Object.assign(this.slice.dataset, { a0: String(window.a0), b0: String(window.b0), scale: String(window.scale) });
  }

  /** Labels of the compare view's four quarters, with each setting's mean steps per pixel. */
  labelCompare(a: Scene, b: Scene, width: number, height: number): void {
    this.ui.compareLabels.hidden = !this.compare;
    if (!this.compare) return;
    const mean = (scene: Scene) => {
      const stats = this.host.renderer.trace(scene, width, height);
      return stats.ok ? stats.meanSteps : NaN;
    };
    const [meanA, meanB] = [mean(a), mean(b)];
    const marchText = (march: March) =>
      `${MARCH_METHOD_NAMES[march.method]}, relaxation ${formatNumber(march.relaxation)}, ${march.iterations} iterations`;
    this.ui.compareLabels.replaceChildren(
      h(
        'span',
        { class: 'quarter a', 'data-mean': String(meanA) },
        `A: ${marchText(a.march)} · mean ${formatNumber(meanA)} steps`,
      ),
      h(
        'span',
        { class: 'quarter b', 'data-mean': String(meanB) },
        `B: ${marchText(b.march)} · mean ${formatNumber(meanB)} steps`,
      ),
    );
  }
}

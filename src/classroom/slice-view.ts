// The slice diagram's canvas: sized to the CSS pixels it gets times devicePixelRatio, so it is
// sharp at any size, panned by a drag and zoomed by the wheel, and drawn from the probe pass.

import { localized } from '../i18n/dom';
import { t } from '../i18n/i18n';
import type { Scene, Vec3 } from '../model/types';
import type { RayTrace } from '../render/readback';
import type { SceneRenderer } from '../render/renderer';
import { h } from '../ui/dom';
import { drawField, drawSteps, fitWindow, type SliceFrame, type SliceWindow, sliceFrame, slicePoint } from './slice';

/** The canvas's size before it is laid out (the panel starts hidden), in CSS pixels. */
const DEFAULT_SIZE = { width: 360, height: 220 };

export interface SliceHost {
  scene(): Scene;
  renderer: SceneRenderer;
}

export class SliceView {
  readonly canvas = localized(
    h('canvas', { class: 'slice', width: String(DEFAULT_SIZE.width), height: String(DEFAULT_SIZE.height) }),
    { attributes: { 'aria-label': 'slice.label' } },
  );
  private window: SliceWindow | null = null;
  private frame: SliceFrame | null = null;
  private trace: RayTrace | null = null;
  private shownSteps = 0;

  constructor(private readonly host: SliceHost) {
    this.listenForPanZoom();
    new ResizeObserver(() => this.fitCanvas()).observe(this.canvas);
  }

  private get pixelRatio(): number {
    return window.devicePixelRatio || 1;
  }

  /** No ray: a blank diagram, and the next ray gets a window fitted to it. */
  clear(): void {
    this.trace = null;
    this.frame = null;
    this.window = null;
    this.canvas.getContext('2d')!.clearRect(0, 0, this.canvas.width, this.canvas.height);
  }

  /** A new ray was picked: its diagram is framed afresh. */
  refit(): void {
    this.window = null;
  }

  show(trace: RayTrace, shownSteps: number, origin: Vec3, cameraUp: Vec3, zfar: number): void {
    this.trace = trace;
    this.shownSteps = shownSteps;
    this.frame = sliceFrame(origin, trace.direction, cameraUp);
    this.window ??= fitWindow(trace, zfar, this.canvas.width, this.canvas.height);
    this.draw();
  }

  /** Matches the drawing buffer to the laid-out size; the view keeps its place, scaled with it. */
  private fitCanvas(): void {
    const { clientWidth, clientHeight } = this.canvas;
    if (clientWidth === 0 || clientHeight === 0) return;
    const width = Math.round(clientWidth * this.pixelRatio);
    const height = Math.round(clientHeight * this.pixelRatio);
    if (width === this.canvas.width && height === this.canvas.height) return;
    const ratio = width / this.canvas.width;
    if (this.window) this.window = { ...this.window, scale: this.window.scale * ratio };
    this.canvas.width = width;
    this.canvas.height = height;
    this.draw();
  }

  private listenForPanZoom(): void {
    const canvas = this.canvas;
    let drag: { x: number; y: number } | null = null;
    canvas.addEventListener('pointerdown', (event) => {
      drag = { x: event.clientX, y: event.clientY };
      canvas.setPointerCapture(event.pointerId);
    });
    canvas.addEventListener('pointermove', (event) => {
      if (!drag || !this.window) return;
      const scale = this.window.scale * (canvas.getBoundingClientRect().width / canvas.width);
      this.window = {
        ...this.window,
        a0: this.window.a0 - (event.clientX - drag.x) / scale,
        b0: this.window.b0 + (event.clientY - drag.y) / scale,
      };
      drag = { x: event.clientX, y: event.clientY };
      this.draw();
    });
    for (const end of ['pointerup', 'pointercancel'] as const)
      canvas.addEventListener(end, () => {
        drag = null;
      });
    canvas.addEventListener(
      'wheel',
      (event) => {
        if (!this.window) return;
        event.preventDefault();
        const rect = canvas.getBoundingClientRect();
        const x = ((event.clientX - rect.left) / rect.width) * canvas.width;
        const y = canvas.height - ((event.clientY - rect.top) / rect.height) * canvas.height;
        const zoom = Math.exp(-event.deltaY * 0.0015);
        const w = this.window;
        const a = w.a0 + x / w.scale;
        const b = w.b0 + y / w.scale;
        const scale = w.scale * zoom;
        this.window = { a0: a - x / scale, b0: b - y / scale, scale };
        this.draw();
      },
      { passive: false },
    );
  }

  /** The field from the probe pass, one point per canvas pixel, and the ray's steps over it. */
  draw(): void {
    const { window, frame, trace } = this;
    if (!window || !frame || !trace) return;
    const { width, height } = this.canvas;
    const scene = this.host.scene();
    const points: Vec3[] = [];
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++) points.push(slicePoint(frame, window, height, x, y));
    const result = this.host.renderer.probe(scene, points);
    if (!result.ok) return;
    const context = this.canvas.getContext('2d')!;
    const distances = Float32Array.from(result.samples, (s) => s.distance);
    drawField(context, distances, width, height, window, this.pixelRatio);
    const threshold = scene.march.threshold;
    drawSteps(context, trace, Math.min(this.shownSteps, trace.steps.length), window, height, {
      zfar: scene.march.zfar,
      labels: { origin: t('slice.origin'), zfar: t('slice.zfar'), threshold: t('slice.threshold', { threshold }) },
      pixelRatio: this.pixelRatio,
    });
    Object.assign(this.canvas.dataset, { a0: String(window.a0), b0: String(window.b0), scale: String(window.scale) });
  }
}

// What the progressive drawing of the picture tells the user: a thin progress bar over the
// canvas while a frame is unfinished, a sentence when what is shown is not the full-resolution
// frame (or cannot become it here), and an optional HUD with the frame's numbers.

import type { FrameProgress } from '../render/frame-job';
import { h } from './dom';

export interface FrameStatusElements {
  progress: HTMLElement;
  note: HTMLElement;
  hud: HTMLElement;
}

/** Frames quicker than this show no bar and no note, so that they do not flicker. */
const SHOW_AFTER_MS = 300;
const LIGHTER =
  'Fewer MARCHING_ITERATIONS, a larger threshold, or no soft shadows and ambient occlusion make it lighter.';

export function formatDuration(ms: number): string {
  const seconds = ms / 1000;
  if (seconds < 1) return `${Math.max(1, Math.round(ms))} ms`;
  if (seconds < 90) return `${Math.round(seconds)} s`;
  if (seconds < 90 * 60) return `${Math.round(seconds / 60)} min`;
  return `${Math.round(seconds / 3600)} h`;
}

const resolution = (divisor: number): string => (divisor === 1 ? 'full resolution' : `1/${divisor} resolution`);

/** The sentence for the frame on screen, or '' when there is nothing to say. */
export function frameNote(p: FrameProgress): string {
  if (p.tooHeavy) {
    const cost =
      'tileMs' in p.tooHeavy
        ? `even its smallest tile takes about ${formatDuration(p.tooHeavy.tileMs)}, longer than a frame may`
        : `the next resolution alone would take about ${formatDuration(p.tooHeavy.levelMs)}`;
    return `This scene is too heavy for this GPU to draw at full resolution: ${cost}. It is shown at ${resolution(p.divisor)}. ${LIGHTER}`;
  }
  if (p.noAccumulation && p.final)
    return 'This GPU cannot add up anti-aliasing samples (it has no float targets that blend), so each pixel is drawn once.';
  if (p.final || p.divisor === 1 || p.elapsedMs < SHOW_AFTER_MS) return '';
  const left = p.remainingMs === undefined ? '' : `, about ${formatDuration(p.remainingMs)} left`;
  return `Showing ${resolution(p.divisor)}, not full resolution, while the full frame is drawn: ${Math.floor(p.done * 100)} % done${left}.`;
}

export class FrameStatus {
  private readonly fill = h('span', { class: 'frame-progress-fill' });
  private readonly hudBox = h('input', { type: 'checkbox', id: 'hud-toggle' });
  /** The HUD's switch, for the marching panel. */
  readonly hudToggle = h('label', { class: 'control toggle' }, this.hudBox, 'Frame statistics (HUD)');

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly ui: FrameStatusElements,
  ) {
    ui.progress.replaceChildren(this.fill);
    this.hudBox.addEventListener('change', () => {
      ui.hud.hidden = !this.hudBox.checked;
    });
  }

  show(p: FrameProgress): void {
    const { progress, note, hud } = this.ui;
    const percent = Math.floor(p.done * 100);
    progress.hidden = p.final || p.tooHeavy !== undefined || p.elapsedMs < SHOW_AFTER_MS;
    progress.setAttribute('aria-valuenow', String(percent));
    progress.setAttribute(
      'aria-valuetext',
      `${percent} %, ${resolution(p.divisor)}, ${p.sample} of ${p.samples} samples`,
    );
    this.fill.style.width = `${percent}%`;
    if (!progress.hidden) {
      // Over the canvas's top edge, wherever the canvas sits in the stage.
      const rect = this.canvas.getBoundingClientRect();
      const stage = progress.offsetParent?.getBoundingClientRect() ?? { left: 0, top: 0 };
      Object.assign(progress.style, {
        left: `${rect.left - stage.left}px`,
        top: `${rect.top - stage.top}px`,
        width: `${rect.width}px`,
      });
    }
    const text = frameNote(p);
    note.textContent = text;
    note.hidden = text === '';
    hud.textContent = [
      `GPU ${p.batchMs.toFixed(1)} ms a frame`,
      resolution(p.divisor),
      `samples ${p.sample}/${p.samples}`,
      p.final ? 'final' : `${percent} %`,
    ].join(' · ');
  }

  /** Nothing is being drawn (an error, a lost context). */
  hide(): void {
    this.ui.progress.hidden = true;
    this.ui.note.hidden = true;
  }
}

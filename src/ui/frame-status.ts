// What the progressive drawing of the picture tells the user: a thin progress bar over the
// canvas while a frame is unfinished, a sentence when what is shown is not the full-resolution
// frame (or cannot become it here), and an optional HUD with the frame's numbers.

import { localized } from '../i18n/dom';
import { t } from '../i18n/i18n';
import type { FrameProgress } from '../render/frame-job';
import { h } from './dom';

export interface FrameStatusElements {
  progress: HTMLElement;
  note: HTMLElement;
  hud: HTMLElement;
}

/** Frames quicker than this show no bar and no note, so that they do not flicker. */
const SHOW_AFTER_MS = 300;

export function formatDuration(ms: number): string {
  const seconds = ms / 1000;
  if (seconds < 1) return t('duration.ms', { value: Math.max(1, Math.round(ms)) });
  if (seconds < 90) return t('duration.s', { value: Math.round(seconds) });
  if (seconds < 90 * 60) return t('duration.min', { value: Math.round(seconds / 60) });
  return t('duration.h', { value: Math.round(seconds / 3600) });
}

const resolution = (divisor: number): string =>
  divisor === 1 ? t('frame.fullResolution') : t('frame.resolution', { divisor });

/** The sentence for the frame on screen, or '' when there is nothing to say. */
export function frameNote(p: FrameProgress): string {
  if (p.tooHeavy) {
    const cost =
      'tileMs' in p.tooHeavy
        ? t('frame.tileTooSlow', { duration: formatDuration(p.tooHeavy.tileMs) })
        : t('frame.levelTooSlow', { duration: formatDuration(p.tooHeavy.levelMs) });
    return t('frame.tooHeavy', { cost, resolution: resolution(p.divisor), lighter: t('frame.lighter') });
  }
  if (p.noAccumulation && p.final) return t('frame.noAccumulation');
  if (p.final || p.divisor === 1 || p.elapsedMs < SHOW_AFTER_MS) return '';
  const shown = { resolution: resolution(p.divisor), percent: Math.floor(p.done * 100) };
  return p.remainingMs === undefined
    ? t('frame.partial', shown)
    : t('frame.partialLeft', { ...shown, left: formatDuration(p.remainingMs) });
}

export class FrameStatus {
  private readonly fill = h('span', { class: 'frame-progress-fill' });
  private readonly hudBox = h('input', { type: 'checkbox', id: 'hud-toggle' });
  /** The HUD's switch, for the marching panel. */
  readonly hudToggle = h(
    'label',
    { class: 'control toggle' },
    this.hudBox,
    localized(h('span'), { text: 'frame.hud' }),
  );
  /** The progress last shown, to say it again in another language. */
  private last: FrameProgress | undefined;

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
    this.last = p;
    const { progress, note, hud } = this.ui;
    const percent = Math.floor(p.done * 100);
    progress.hidden = p.final || p.tooHeavy !== undefined || p.elapsedMs < SHOW_AFTER_MS;
    progress.setAttribute('aria-valuenow', String(percent));
    progress.setAttribute(
      'aria-valuetext',
      t('frame.progress', { percent, resolution: resolution(p.divisor), sample: p.sample, samples: p.samples }),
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
      t('frame.hudGpu', { ms: p.batchMs.toFixed(1) }),
      resolution(p.divisor),
      t('frame.hudSamples', { sample: p.sample, samples: p.samples }),
      p.final ? t('frame.hudFinal') : `${percent} %`,
    ].join(' · ');
  }

  /** Says the last progress again, in the language now current. */
  retell(): void {
    if (this.last) this.show(this.last);
  }

  /** Nothing is being drawn (an error, a lost context). */
  hide(): void {
    this.last = undefined;
    this.ui.progress.hidden = true;
    this.ui.note.hidden = true;
  }
}

// The video export's controls in the export panel: what moves (the animation or a turntable),
// size, frame rate, format, progress, Cancel and the report.

import { type LiveText, localized, type PlainKey, showLiveText } from '../../i18n/dom';
import { onLanguageChange, t } from '../../i18n/i18n';
import { h, textOf } from '../../ui/dom';
import { download, exportRunner } from '../../ui/export-run';
import { fileNameOf } from '../file-name';
import type { VideoExport } from './export-video';
import {
  FRAME_RATES,
  type FrameRate,
  TURNTABLE_SECONDS,
  VIDEO_SIZE,
  type VideoPlan,
  validSize,
  validTurntableSeconds,
} from './frames';
import type { EncodedCodec } from './sinks';
import type { VideoSource } from './video-export-hook';

type Container = 'webm' | 'mp4';

const field = (id: string, label: PlainKey, value: string, min: number, max: number, step: string) =>
  localized(h('input', { type: 'number', id, value, min: String(min), max: String(max), step }), {
    attributes: { 'aria-label': label },
  });

const CODEC_NAMES: Record<EncodedCodec, PlainKey> = {
  vp9: 'video.codec.vp9',
  vp8: 'video.codec.vp8',
  avc: 'video.codec.avc',
};
const FORMAT_NAMES: Record<Container, PlainKey> = { webm: 'video.formatWebm', mp4: 'video.formatMp4' };

const sizeText = (bytes: number): string =>
  bytes < 1e6 ? `${(bytes / 1e3).toFixed(1)} kB` : `${(bytes / 1e6).toFixed(bytes < 1e7 ? 2 : 1)} MB`;

export function showVideoPanel(container: HTMLElement, source: VideoSource): void {
  const animationOption = h('option', { value: 'animation' });
  const motion = localized(
    h(
      'select',
      { id: 'video-source' },
      animationOption,
      textOf('option', 'video.sourceTurntable', { value: 'turntable' }),
    ),
    { attributes: { 'aria-label': 'video.source' } },
  );
  const turn = field(
    'video-turn',
    'video.turnSeconds',
    String(TURNTABLE_SECONDS.default),
    TURNTABLE_SECONDS.min,
    TURNTABLE_SECONDS.max,
    'any',
  );
  const turnRow = h(
    'div',
    { class: 'control-row' },
    textOf('span', 'video.turnLabel'),
    turn,
    textOf('span', 'video.seconds'),
  );
  const width = field('video-width', 'video.width', '640', VIDEO_SIZE.min, VIDEO_SIZE.max, '2');
  const height = field('video-height', 'video.height', '360', VIDEO_SIZE.min, VIDEO_SIZE.max, '2');
  const rates = FRAME_RATES.map((rate) => h('option', { value: String(rate), selected: rate === 30 }));
  const fps = localized(h('select', { id: 'video-fps' }, ...rates), { attributes: { 'aria-label': 'video.fps' } });
  const format = localized(
    h(
      'select',
      { id: 'video-format' },
      ...(['webm', 'mp4'] as const).map((f) => textOf('option', FORMAT_NAMES[f], { value: f })),
    ),
    { attributes: { 'aria-label': 'video.format' } },
  );
  const exportButton = textOf('button', 'video.export', { type: 'button', id: 'video-export' });
  const cancel = textOf('button', 'video.cancel', { type: 'button', id: 'video-cancel', hidden: true });
  const progress = localized(h('progress', { id: 'video-progress', max: '1', value: '0', hidden: true }), {
    attributes: { 'aria-label': 'video.progress' },
  });
  const status = h('p', { id: 'video-status', class: 'export-status', role: 'status', 'aria-live': 'polite' });
  container.replaceChildren(
    h(
      'fieldset',
      { class: 'video-export' },
      textOf('legend', 'video.legend'),
      h('div', { class: 'control-row' }, motion),
      turnRow,
      h('div', { class: 'control-row' }, textOf('span', 'video.sizeLabel'), width, h('span', {}, '×'), height),
      h('div', { class: 'control-row' }, fps, format),
      h('div', { class: 'control-row' }, exportButton, cancel),
      progress,
      status,
    ),
  );

  /** The words that depend on the scene or on a number, and which source can be chosen. */
  const refresh = (): void => {
    const animation = source.scene().animation;
    const seconds = animation?.duration;
    animationOption.disabled = !animation;
    animationOption.textContent = seconds
      ? t('video.sourceAnimation', { seconds: String(Number(seconds.toFixed(3))) })
      : t('video.sourceNoAnimation');
    if (!animation && motion.value === 'animation') motion.value = 'turntable';
    turnRow.hidden = motion.value !== 'turntable';
    rates.forEach((option, i) => {
      option.textContent = t('video.fpsOption', { fps: FRAME_RATES[i]! });
    });
  };
  refresh();
  onLanguageChange(refresh);
  motion.addEventListener('change', refresh);
  // The scene may have gained or lost its animation since: looked at again whenever the panel is used.
  container.addEventListener('focusin', refresh);
  container.addEventListener('pointerenter', refresh);

  // Said again in the page's language when it changes.
  const say = (words: LiveText): void => showLiveText(status, words);

  /** The plan the fields ask for, or a sentence saying what is wrong. */
  const plan = (): VideoPlan | LiveText => {
    const w = Number(width.value);
    const hgt = Number(height.value);
    if (!validSize(w, hgt)) return () => t('video.badSize', { min: VIDEO_SIZE.min, max: VIDEO_SIZE.max });
    const rate = Number(fps.value) as FrameRate;
    if (motion.value === 'animation') {
      if (!source.scene().animation) return () => t('video.noAnimation');
      return { motion: { kind: 'animation' }, width: w, height: hgt, fps: rate };
    }
    const seconds = Number(turn.value);
    if (!validTurntableSeconds(seconds))
      return () => t('video.badTurn', { min: TURNTABLE_SECONDS.min, max: TURNTABLE_SECONDS.max });
    return { motion: { kind: 'turntable', seconds, at: source.time() }, width: w, height: hgt, fps: rate };
  };

  const run = exportRunner(
    { start: exportButton, cancel, progress, status },
    { cancelled: () => t('video.cancelled'), failed: (reason) => t('video.failed', { reason }) },
  );
  exportButton.addEventListener('click', async () => {
    refresh();
    const asked = plan();
    if (typeof asked === 'function') {
      say(asked);
      return;
    }
    const scene = source.scene();
    const container = format.value as Container;
    for (const key of Object.keys(status.dataset)) delete status.dataset[key];
    say(() => t('video.loading'));
    await run(async (signal) => {
      const { exportVideo } = await import('./export-video');
      const result = await exportVideo(
        scene,
        asked,
        container,
        source.render,
        (done, frames) => {
          progress.value = done / frames;
          say(() => t('video.frame', { done, frames }));
        },
        signal,
      );
      download(
        fileNameOf(scene.title, 'marchlab-video', result.extension),
        new Blob([result.bytes], { type: result.mime }),
      );
      say(() => reportText(result, asked, container));
      Object.assign(status.dataset, {
        frames: String(result.frames),
        bytes: String(result.bytes.length),
        seconds: result.seconds.toFixed(2),
        codec: result.codec,
        extension: result.extension,
      });
    });
  });
}

function reportText(result: VideoExport, plan: VideoPlan, container: Container): string {
  const words = {
    count: result.frames,
    width: plan.width,
    height: plan.height,
    size: sizeText(result.bytes.length),
    seconds: result.seconds.toFixed(1),
  };
  if (result.extension === 'zip') return t('video.reportZip', { ...words, format: t(FORMAT_NAMES[container]) });
  return t('video.report', { ...words, fps: plan.fps, codec: t(CODEC_NAMES[result.codec as EncodedCodec]) });
}

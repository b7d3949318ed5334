// The video export: every frame rendered off screen at the plan's size with all its samples
// (never read from the screen), then encoded or zipped, one frame at a time, with the page's
// thread given back between frames. Loaded only when Export video is pressed.

import { t } from '../../i18n/i18n';
import type { Scene } from '../../model/types';
import { frameCount, frameScene, type VideoPlan, videoSeconds } from './frames';
import { type FrameSink, type VideoContainer, videoSink, zipSink } from './sinks';

export type RenderPixels = (scene: Scene, width: number, height: number) => Promise<Uint8ClampedArray<ArrayBuffer>>;

export interface VideoExport {
  bytes: Uint8Array<ArrayBuffer>;
  extension: FrameSink['extension'];
  mime: string;
  codec: string;
  frames: number;
  /** Wall-clock seconds the export took. */
  seconds: number;
}

const nextTask = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 0));

export async function exportVideo(
  scene: Scene,
  plan: VideoPlan,
  container: VideoContainer,
  render: RenderPixels,
  progress: (done: number, frames: number) => void,
  signal: AbortSignal,
): Promise<VideoExport> {
  const started = performance.now();
  const frames = frameCount(videoSeconds(scene, plan.motion), plan.fps);
  const sink =
    (await videoSink(container, plan)) ??
    zipSink(plan, { pngFailed: () => t('io.pngEncode'), tooLarge: () => t('video.zipTooLarge') });
  try {
    for (let i = 0; i < frames; i++) {
      signal.throwIfAborted();
      const pixels = await render(frameScene(scene, plan.motion, plan.fps, i), plan.width, plan.height);
      signal.throwIfAborted();
      await sink.add(pixels, i);
      progress(i + 1, frames);
      await nextTask();
    }
    signal.throwIfAborted();
    const bytes = await sink.finish();
    const { codec, extension, mime } = sink;
    return { bytes, extension, mime, codec, frames, seconds: (performance.now() - started) / 1000 };
  } catch (error) {
    await sink.cancel().catch(() => undefined);
    throw error;
  }
}

// Where the frames go: a WebM (VP9, else VP8) or MP4 (H.264) file muxed by mediabunny from
// WebCodecs' VideoEncoder, or, where the browser has no encoder for it, a ZIP of PNG frames.
// mediabunny is well kept, typed, tree-shaken to what is used here, and feeds the encoder with
// backpressure; this module is loaded only when a video is exported.

import {
  BufferTarget,
  getFirstEncodableVideoCodec,
  Mp4OutputFormat,
  Output,
  QUALITY_HIGH,
  VideoSample,
  VideoSampleSource,
  WebMOutputFormat,
} from 'mediabunny';
import { encodePng } from '../png';
import type { VideoPlan } from './frames';
import { storedZip, ZIP_LIMIT_BYTES, ZIP_LIMIT_FILES, type ZipEntry } from './zip';

export const CONTAINERS = ['webm', 'mp4'] as const;
export type VideoContainer = (typeof CONTAINERS)[number];

/** Each container's codecs, best first: VP9 falls back to VP8 where `VideoEncoder.isConfigSupported` refuses it. */
const CODECS = { webm: ['vp9', 'vp8'], mp4: ['avc'] } as const;
export type EncodedCodec = (typeof CODECS)[VideoContainer][number];

export interface FrameSink {
  /** The video's codec, or `png` for the ZIP. */
  codec: EncodedCodec | 'png';
  extension: 'webm' | 'mp4' | 'zip';
  mime: string;
  add(pixels: Uint8ClampedArray<ArrayBuffer>, index: number): Promise<void>;
  finish(): Promise<Uint8Array<ArrayBuffer>>;
  cancel(): Promise<void>;
}

/** The codec this browser can encode the plan with, or undefined (no VideoEncoder, or none of the container's codecs). */
export function encodableCodec(container: VideoContainer, plan: Pick<VideoPlan, 'width' | 'height' | 'fps'>) {
  return getFirstEncodableVideoCodec([...CODECS[container]], {
    width: plan.width,
    height: plan.height,
    frameRate: plan.fps,
    quality: QUALITY_HIGH,
  });
}

/** A video file, or undefined where the browser cannot encode this container. */
export async function videoSink(container: VideoContainer, plan: VideoPlan): Promise<FrameSink | undefined> {
  const codec = (await encodableCodec(container, plan)) as EncodedCodec | null;
  if (!codec) return undefined;
  const output = new Output({
    format: container === 'webm' ? new WebMOutputFormat() : new Mp4OutputFormat({ fastStart: 'in-memory' }),
    target: new BufferTarget(),
  });
  const source = new VideoSampleSource({ codec, quality: QUALITY_HIGH, keyFrameInterval: 2 });
  output.addVideoTrack(source, { frameRate: plan.fps });
  await output.start();
  return {
    codec,
    extension: container,
    mime: container === 'webm' ? 'video/webm' : 'video/mp4',
    async add(pixels, index) {
      // Frame i is shown from i / fps for 1 / fps: the container keeps these times to its own unit (WebM: 1 ms).
      const sample = new VideoSample(pixels, {
        format: 'RGBA',
        codedWidth: plan.width,
        codedHeight: plan.height,
        timestamp: index / plan.fps,
        duration: 1 / plan.fps,
      });
      try {
        await source.add(sample);
      } finally {
        sample.close();
      }
    },
    async finish() {
      source.close();
      await output.finalize();
      return new Uint8Array(output.target.buffer!);
    },
    cancel: () => output.cancel(),
  };
}

/** What the ZIP fallback says when it cannot go on. */
export interface ZipWords {
  pngFailed(): string;
  tooLarge(): string;
}

/** PNG frames `frame-0000.png`, `frame-0001.png`, … in a stored ZIP, which stays under ZIP's 4 GiB. */
export function zipSink(plan: VideoPlan, words: ZipWords): FrameSink {
  const entries: ZipEntry[] = [];
  let bytes = 0;
  return {
    codec: 'png',
    extension: 'zip',
    mime: 'application/zip',
    async add(pixels, index) {
      const png = await encodePng(pixels, plan.width, plan.height, words.pngFailed);
      const name = `frame-${String(index).padStart(4, '0')}.png`;
      // Each file's two headers and two copies of its name besides its bytes.
      bytes += png.size + 2 * name.length + 76;
      if (bytes + 22 > ZIP_LIMIT_BYTES || entries.length >= ZIP_LIMIT_FILES) throw new Error(words.tooLarge());
      entries.push({ name, bytes: new Uint8Array(await png.arrayBuffer()) });
    },
    finish: async () => storedZip(entries),
    async cancel() {
      entries.length = 0;
    },
  };
}

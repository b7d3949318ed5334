// The video export's pure parts: the frames a video is made of, the turntable's camera, and the
// stored ZIP of the fallback, read back by the tests' own reader (CRC-32 by Node's zlib).

import { crc32 as nodeCrc32 } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { fileNameOf } from '../../src/export/file-name';
import {
  frameCount,
  frameScene,
  turntableCamera,
  validSize,
  validTurntableSeconds,
  videoSeconds,
} from '../../src/export/video/frames';
import { crc32, storedZip } from '../../src/export/video/zip';
import type { Camera, Scene, Vec3 } from '../../src/model/types';
import { cross, dot, length, sub } from '../../src/model/vec';
import { parseScene } from '../../src/scene/parse';
import { readZip } from '../browser/media-files';
import { GROWING_SPHERE } from '../browser/video-scenes';

function parsed(document: unknown): Scene {
  const result = parseScene(document);
  if (!result.ok) throw new Error(JSON.stringify(result.errors));
  return result.scene;
}

const growing = parsed(GROWING_SPHERE);
const radiusOf = (scene: Scene): number => scene.root.params.radius as number;

describe('the frames of a video', () => {
  it('are seconds × fps, each at i / fps: 2 s at 30 fps is 60 frames, the last at 59/30 s', () => {
    expect(frameCount(videoSeconds(growing, { kind: 'animation' }), 30)).toBe(60);
    expect(frameCount(videoSeconds(growing, { kind: 'turntable', seconds: 6, at: 0 }), 24)).toBe(144);
    expect(frameCount(1.5, 60)).toBe(90);
    expect(radiusOf(frameScene(growing, { kind: 'animation' }, 30, 0))).toBe(0.5);
    expect(radiusOf(frameScene(growing, { kind: 'animation' }, 30, 45))).toBeCloseTo(0.875, 12);
    expect(radiusOf(frameScene(growing, { kind: 'animation' }, 30, 59))).toBeCloseTo(0.5 + 0.5 * (59 / 60), 12);
  });

  it('of a turntable hold the scene at the timeline’s moment and move only the camera', () => {
    const frame = frameScene(growing, { kind: 'turntable', seconds: 4, at: 1 }, 30, 30);
    expect(radiusOf(frame)).toBe(0.75);
    expect(radiusOf(frameScene(growing, { kind: 'turntable', seconds: 4, at: 1 }, 30, 59))).toBe(0.75);
    expect(frame.camera.target).toEqual(growing.camera.target);
    expect(frame.camera.position).not.toEqual(growing.camera.position);
  });

  it('accept even sizes from 16 to 1920 and turns of 1 to 60 s', () => {
    expect(validSize(640, 360)).toBe(true);
    expect(validSize(16, 1920)).toBe(true);
    for (const [w, h] of [
      [641, 360],
      [14, 360],
      [1922, 360],
      [640.5, 360],
      [Number.NaN, 360],
    ] as const)
      expect(validSize(w, h), `${w}×${h}`).toBe(false);
    expect(validTurntableSeconds(6)).toBe(true);
    expect(validTurntableSeconds(0.5)).toBe(false);
    expect(validTurntableSeconds(Number.POSITIVE_INFINITY)).toBe(false);
  });

  it('are named after the scene’s title', () => {
    expect(fileNameOf('Growing: a / sphere', 'marchlab-video', 'webm')).toBe('Growing- a - sphere.webm');
    expect(fileNameOf(undefined, 'marchlab-video', 'zip')).toBe('marchlab-video.zip');
  });
});

describe('the turntable camera', () => {
  const camera: Camera = { position: [1, 2, -4], target: [1, 0.5, 0.5], up: [0, 2, 0], focal: 1.3 };
  const offset = (c: Camera): Vec3 => sub(c.position, c.target);

  it('is the camera itself, exactly, at time 0 and after a whole turn to 1e-12', () => {
    expect(turntableCamera(camera, 6, 0)).toEqual(camera);
    const turned = turntableCamera(camera, 6, 6);
    turned.position.forEach((p, a) => {
      expect(p).toBeCloseTo(camera.position[a]!, 12);
    });
  });

  it('keeps its target, up, focal, distance and height along up at every moment', () => {
    for (const time of [0.3, 1.5, 2.9, 4.4]) {
      const turned = turntableCamera(camera, 6, time);
      expect([turned.target, turned.up, turned.focal]).toEqual([camera.target, camera.up, camera.focal]);
      expect(length(offset(turned))).toBeCloseTo(length(offset(camera)), 12);
      expect(dot(offset(turned), [0, 1, 0])).toBeCloseTo(dot(offset(camera), [0, 1, 0]), 12);
    }
  });

  it('turns by 360° × time / seconds about up, by the right-hand rule', () => {
    // A quarter turn about +y takes the offset (0, 1.5, −4.5) to (−4.5, 1.5, 0): +90° about y takes −z to −x.
    const quarter = turntableCamera(camera, 8, 2);
    const [x, y, z] = offset(quarter);
    expect([x, y, z].map((v) => Number(v.toFixed(12)) + 0)).toEqual([-4.5, 1.5, 0]);
    // The angle between the horizontal parts of the offsets at 1 s of a 6 s turn: 60°.
    const flat = (v: Vec3): Vec3 => [v[0], 0, v[2]];
    const a = flat(offset(camera));
    const b = flat(offset(turntableCamera(camera, 6, 1)));
    const angle = Math.atan2(dot(cross(a, b), [0, 1, 0]), dot(a, b));
    expect((angle * 180) / Math.PI).toBeCloseTo(60, 10);
  });
});

describe('the stored ZIP of PNG frames', () => {
  it('has the CRC-32 of zlib', () => {
    for (const text of ['', 'a', 'The quick brown fox jumps over the lazy dog', 'é'.repeat(1000)]) {
      const bytes = new TextEncoder().encode(text);
      expect(crc32(bytes), text.slice(0, 10)).toBe(nodeCrc32(bytes));
    }
    const noise = Uint8Array.from({ length: 70_000 }, (_, i) => (i * 2654435761) >>> 24);
    expect(crc32(noise)).toBe(nodeCrc32(noise));
  });

  it('reads back, entry for entry, with another reader', () => {
    const entries = Array.from({ length: 60 }, (_, i) => ({
      name: `frame-${String(i).padStart(4, '0')}.png`,
      bytes: Uint8Array.from({ length: 100 + i * 37 }, (_, j) => (i * 31 + j * 7) & 0xff),
    }));
    const read = readZip(Buffer.from(storedZip(entries)));
    expect(read.map((entry) => entry.name)).toEqual(entries.map((entry) => entry.name));
    read.forEach((entry, i) => {
      expect(new Uint8Array(entry.bytes)).toEqual(entries[i]!.bytes);
    });
    expect(readZip(Buffer.from(storedZip([])))).toEqual([]);
  });

  it('is the same archive for the same frames (fixed dates)', () => {
    const entries = [{ name: 'a.png', bytes: new Uint8Array([1, 2, 3]) }];
    expect(storedZip(entries)).toEqual(storedZip(entries));
  });
});

// The document's optional `animation` section, read as strictly as the rest: each track's path
// must name an animatable number of this very scene, each key's value is checked against that
// number's range, keys go forward in time, and the number of tracks and keys is bounded.

import { t } from '../i18n/i18n';
import {
  type Animation,
  DURATION_RANGE,
  EASINGS,
  type Keyframe,
  MAX_KEYS,
  MAX_TRACKS,
  type Scene,
  type Track,
  type Vec3,
} from '../model/types';
import { type AnimatedValue, resolvePath } from './animated-values';
import { isRecord, type Json, valueText } from './scene-errors';
import { join, MIN_DIRECTION_LENGTH, type ValueReader } from './value-reader';

/** The nearest the straight segment from a to b comes to the origin (a direction's keys may not pass through it). */
function closestToOrigin(a: Vec3, b: Vec3): number {
  const d: Vec3 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  const dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const s = dd === 0 ? 0 : Math.min(1, Math.max(0, -(a[0] * d[0] + a[1] * d[1] + a[2] * d[2]) / dd));
  return Math.hypot(a[0] + s * d[0], a[1] + s * d[1], a[2] + s * d[2]);
}

class AnimationReader {
  private keysRead = 0;

  constructor(
    private readonly reader: ValueReader,
    private readonly scene: Scene,
    private readonly duration: number,
  ) {}

  track(value: Json, path: string, earlier: readonly Track[]): Track | undefined {
    const r = this.reader;
    if (!isRecord(value)) {
      r.fail(path, 'parse.expectedObject', { value: () => valueText(value) });
      return undefined;
    }
    r.knownFields(value, path, ['path', 'keys'], () => t('anim.ownerTrack'));
    const name = value.path;
    if (typeof name !== 'string') {
      r.fail(join(path, 'path'), 'anim.expectedPath');
      return undefined;
    }
    const resolved = resolvePath(this.scene, name);
    if (!resolved.ok) {
      r.fail(join(path, 'path'), 'anim.unknownPath', { path: name, problem: resolved.problem });
      return undefined;
    }
    const twin = earlier.findIndex((track) => track.path === name);
    if (twin >= 0) r.fail(join(path, 'path'), 'anim.duplicateTrack', { path: name, index: twin });
    const keysPath = join(path, 'keys');
    const keys = value.keys;
    if (!Array.isArray(keys) || keys.length === 0) {
      r.fail(keysPath, 'anim.expectedKeys', { value: () => valueText(keys) });
      return undefined;
    }
    const read: Keyframe[] = [];
    for (let i = 0; i < keys.length; i++) {
      if (++this.keysRead > MAX_KEYS) {
        r.fail(`${keysPath}[${i}]`, 'anim.tooManyKeys', { max: MAX_KEYS });
        return undefined;
      }
      const key = this.key(keys[i], `${keysPath}[${i}]`, resolved.value, read[read.length - 1]);
      if (key) read.push(key);
    }
    return { path: name, keys: read };
  }

  private key(value: Json, path: string, target: AnimatedValue, previous: Keyframe | undefined): Keyframe | undefined {
    const r = this.reader;
    if (!isRecord(value)) {
      r.fail(path, 'parse.expectedObject', { value: () => valueText(value) });
      return undefined;
    }
    r.knownFields(value, path, ['time', 'value', 'ease'], () => t('anim.ownerKey'));
    const before = r.errors.length;
    if (value.time === undefined) r.fail(join(path, 'time'), 'anim.missing', { field: 'time' });
    if (value.value === undefined) r.fail(join(path, 'value'), 'anim.missing', { field: 'value' });
    const time = r.number(value.time, join(path, 'time'), 0, this.duration, 0);
    const valuePath = join(path, 'value');
    const keyed =
      target.kind === 'number'
        ? r.number(value.value, valuePath, target.min, target.max, target.min, target.integer)
        : r.vec3(value.value, valuePath, target.min, target.max, [1, 1, 1], target.direction, target.integer);
    const ease = r.choice(value.ease, join(path, 'ease'), EASINGS, 'linear');
    if (r.errors.length > before) return undefined;
    if (previous && time <= previous.time) {
      r.fail(join(path, 'time'), 'anim.keysOutOfOrder', { time, previous: previous.time });
      return undefined;
    }
    if (
      previous &&
      target.direction &&
      previous.ease !== 'step' &&
      closestToOrigin(previous.value as Vec3, keyed as Vec3) < MIN_DIRECTION_LENGTH
    ) {
      r.fail(valuePath, 'anim.throughZero');
      return undefined;
    }
    return { time, value: keyed, ease };
  }
}

/** Reads `animation` after the rest of the document (its paths name the scene's own numbers). */
export function readAnimation(reader: ValueReader, value: Json, scene: Scene): Animation | undefined {
  if (value === undefined) return undefined;
  if (!isRecord(value)) {
    reader.fail('animation', 'parse.expectedObject', { value: () => valueText(value) });
    return undefined;
  }
  reader.knownFields(value, 'animation', ['duration', 'loop', 'tracks'], () => t('anim.ownerAnimation'));
  if (value.duration === undefined) reader.fail('animation.duration', 'anim.missing', { field: 'duration' });
  const duration = reader.number(value.duration, 'animation.duration', DURATION_RANGE.min, DURATION_RANGE.max, 1);
  const loop = reader.boolean(value.loop, 'animation.loop', true);
  const tracks = value.tracks;
  if (!Array.isArray(tracks)) {
    reader.fail('animation.tracks', 'anim.expectedTracks', { value: () => valueText(tracks) });
    return undefined;
  }
  if (tracks.length > MAX_TRACKS) {
    reader.fail('animation.tracks', 'anim.tooManyTracks', { max: MAX_TRACKS, got: tracks.length });
    return undefined;
  }
  const keys = new AnimationReader(reader, scene, duration);
  const read: Track[] = [];
  for (let i = 0; i < tracks.length; i++) {
    const track = keys.track(tracks[i], `animation.tracks[${i}]`, read);
    if (track) read.push(track);
  }
  return { duration, loop, tracks: read };
}

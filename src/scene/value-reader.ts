// The parser's reading of single values: numbers in their ranges, vectors, choices, flags and
// text, each failure recorded with the path of its field (the first 20 of them).

import type { MessageArgs, MessageKey } from '../i18n/i18n';
import { t } from '../i18n/i18n';
import { inRange } from '../model/range';
import { closest } from '../model/suggest';
import type { Vec3 } from '../model/types';
import { type Json, type SceneError, sceneError, valueText } from './scene-errors';

const MAX_REPORTED_ERRORS = 20;
/** Shorter directions vanish in float32 on the GPU. */
export const MIN_DIRECTION_LENGTH = 1e-6;

export function join(path: string, key: string): string {
  return path ? `${path}.${key}` : key;
}

export class ValueReader {
  readonly errors: SceneError[] = [];

  fail<K extends MessageKey>(path: string, key: K, ...args: MessageArgs<K>): void {
    if (this.errors.length < MAX_REPORTED_ERRORS) this.errors.push(sceneError(path, key, ...args));
  }

  /** Reports every key that is not `allowed` (the fields the message lists) nor checked elsewhere. */
  knownFields(
    object: Record<string, Json>,
    path: string,
    allowed: readonly string[],
    owner: () => string,
    checkedElsewhere: readonly string[] = [],
  ): void {
    for (const key of Object.keys(object)) {
      if (allowed.includes(key) || checkedElsewhere.includes(key)) continue;
      const suggestion = closest(key, allowed);
      this.fail(join(path, key), 'parse.unknownField', {
        hint: () => (suggestion ? t('parse.didYouMean', { suggestion }) : ''),
        owner,
        fields: allowed.map((f) => `"${f}"`).join(', '),
      });
    }
  }

  number(value: Json, path: string, min: number, max: number, fallback: number, integer = false): number {
    if (value === undefined) return fallback;
    if (!inRange(value, { min, max, integer })) {
      this.fail(path, integer ? 'parse.expectedInteger' : 'parse.expectedNumber', {
        min,
        max,
        value: () => valueText(value),
      });
      return fallback;
    }
    // JSON has no −0, so a document read back from its own JSON must not hold one either.
    return value === 0 ? 0 : value;
  }

  vec3(value: Json, path: string, min: number, max: number, fallback: Vec3, nonZero = false, integer = false): Vec3 {
    if (value === undefined) return [...fallback];
    if (!Array.isArray(value) || value.length !== 3) {
      this.fail(path, 'parse.expectedVector', { value: () => valueText(value) });
      return [...fallback];
    }
    const errorsBefore = this.errors.length;
    const result = value.map((component, i) =>
      this.number(component, `${path}[${i}]`, min, max, fallback[i]!, integer),
    ) as Vec3;
    if (nonZero && this.errors.length === errorsBefore && Math.hypot(...result) < MIN_DIRECTION_LENGTH) {
      if (result.every((c) => c === 0)) this.fail(path, 'parse.zeroDirection');
      else this.fail(path, 'parse.shortDirection', { min: MIN_DIRECTION_LENGTH });
    }
    return result;
  }

  choice<T extends string>(value: Json, path: string, options: readonly T[], fallback: T): T {
    if (value === undefined) return fallback;
    if (typeof value === 'string' && (options as readonly string[]).includes(value)) return value as T;
    this.fail(path, 'parse.expectedChoice', {
      options: options.map((o) => `"${o}"`).join(', '),
      value: () => valueText(value),
    });
    return fallback;
  }

  boolean(value: Json, path: string, fallback: boolean): boolean {
    if (value === undefined) return fallback;
    if (typeof value !== 'boolean') {
      this.fail(path, 'parse.expectedBoolean', { value: () => valueText(value) });
      return fallback;
    }
    return value;
  }

  text(value: Json, path: string, maxLength: number): string | undefined {
    if (value === undefined) return undefined;
    if (typeof value !== 'string' || value.length > maxLength) {
      this.fail(path, 'parse.expectedText', { max: maxLength, value: () => valueText(value) });
      return undefined;
    }
    return value;
  }
}

// A bad document's errors: each names the path of its field, and its words are looked up when
// read, so they follow the page's language; and the helpers that put a bad value into words.

import { type MessageArgs, type MessageKey, t } from '../i18n/i18n';

export interface SceneError {
  /** Where in the document, e.g. `root.children[1].radius`; empty for the document itself. */
  readonly path: string;
  /** In the current language. */
  readonly message: string;
}

/** An error whose message is the catalogue's `key`, in whichever language is current when it is read. */
export function sceneError<K extends MessageKey>(path: string, key: K, ...args: MessageArgs<K>): SceneError {
  return {
    path,
    get message() {
      return t(key, ...args);
    },
  };
}

export function formatSceneError(error: SceneError): string {
  return error.path ? `${error.path}: ${error.message}` : error.message;
}

export type Json = unknown;

export function valueText(value: Json): string {
  if (value === undefined) return t('parse.nothing');
  if (typeof value === 'number' && !Number.isFinite(value)) return String(value);
  let text: string;
  try {
    text = JSON.stringify(value) ?? String(value);
  } catch {
    text = String(value);
  }
  return text.length > 40 ? `${text.slice(0, 37)}...` : text;
}

export function isRecord(value: Json): value is Record<string, Json> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

export function closest(word: string, candidates: readonly string[]): string | undefined {
  const distance = (a: string, b: string): number => {
    const row = Array.from({ length: b.length + 1 }, (_, j) => j);
    for (let i = 1; i <= a.length; i++) {
      let diagonal = row[0]!;
      row[0] = i;
      for (let j = 1; j <= b.length; j++) {
        const above = row[j]!;
        row[j] = Math.min(
          above + 1,
          row[j - 1]! + 1,
          diagonal + (a[i - 1]!.toLowerCase() === b[j - 1]!.toLowerCase() ? 0 : 1),
        );
        diagonal = above;
      }
    }
    return row[b.length]!;
  };
  let best: string | undefined;
  let bestDistance = Math.max(2, Math.floor(word.length / 3)) + 1;
  for (const candidate of candidates) {
    const d = distance(word, candidate);
    if (d < bestDistance) {
      best = candidate;
      bestDistance = d;
    }
  }
  return best;
}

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

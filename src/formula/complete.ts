// What the formula field offers to complete: the word being typed, and the names it may become.

import { FUNCTION_NAMES } from './functions';
import { PARAMETER_NAMES } from './parse';

/** Names a formula may use, with what each is, for the completion list. */
export const COMPLETIONS: readonly { name: string; call: boolean }[] = [
  { name: 'p', call: false },
  ...PARAMETER_NAMES.map((name) => ({ name, call: false })),
  { name: 'vec2', call: true },
  { name: 'vec3', call: true },
  ...FUNCTION_NAMES.map((name) => ({ name, call: true })),
];

/** The name that the caret is in the middle or at the end of, and where it starts. */
export function wordBefore(text: string, caret: number): { word: string; start: number } {
  const match = /[A-Za-z_][A-Za-z0-9_]*$/.exec(text.slice(0, caret));
  return match ? { word: match[0], start: caret - match[0].length } : { word: '', start: caret };
}

/** Names that begin with `prefix` (not the prefix itself), at most `limit` of them. */
export function completionsOf(prefix: string, limit = 6): { name: string; call: boolean }[] {
  if (!prefix) return [];
  return COMPLETIONS.filter(({ name }) => name.startsWith(prefix) && name !== prefix).slice(0, limit);
}

// Splits a formula into tokens. Anything that is not a number, a name, an operator or white
// space stops it here, with the column and the reason: this is where `#define`, comments,
// strings, brackets, semicolons and look-alike letters from other alphabets are refused.

import type { FormulaError } from './messages';

export type TokenKind = 'number' | 'name' | 'operator' | 'end';

export interface Token {
  kind: TokenKind;
  text: string;
  /** 1-based, as errors count columns. */
  column: number;
}

export const MAX_LITERAL = 1e6;

const OPERATORS = new Set(['+', '-', '*', '/', '(', ')', ',', '.']);
const NUMBER = /^(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/;
const NAME = /^[A-Za-z_][A-Za-z0-9_]*/;
const SPACE = /^[ \t\r\n]+/;

export type TokenResult = { ok: true; tokens: Token[] } | { ok: false; error: FormulaError; tokens: Token[] };

/** Tokens up to the first bad character; the partial list lets an editor colour what it can. */
export function tokenize(source: string, maxLength: number): TokenResult {
  const tokens: Token[] = [];
  const fail = (error: FormulaError): TokenResult => ({ ok: false, error, tokens });
  if (source.length > maxLength) {
    return fail({ code: 'tooLong', column: maxLength + 1, facts: { length: source.length, max: maxLength } });
  }
  let at = 0;
  while (at < source.length) {
    const rest = source.slice(at);
    const column = at + 1;
    const space = SPACE.exec(rest);
    if (space) {
      at += space[0].length;
      continue;
    }
    const number = NUMBER.exec(rest);
    if (number) {
      // A number runs into a letter or a point in `1.0f`, `0x1F`, `1.2.3`: not one of ours.
      const glued = /^[A-Za-z0-9_.]*/.exec(rest.slice(number[0].length))![0];
      const text = number[0] + glued;
      if (glued) return fail({ code: 'badNumber', column, facts: { text } });
      if (Number(text) > MAX_LITERAL)
        return fail({ code: 'numberTooLarge', column, facts: { text, max: MAX_LITERAL } });
      tokens.push({ kind: 'number', text, column });
      at += text.length;
      continue;
    }
    const name = NAME.exec(rest);
    if (name) {
      tokens.push({ kind: 'name', text: name[0], column });
      at += name[0].length;
      continue;
    }
    const character = String.fromCodePoint(rest.codePointAt(0)!);
    if (rest.startsWith('//') || rest.startsWith('/*')) return fail({ code: 'comment', column, facts: {} });
    if (OPERATORS.has(character)) {
      tokens.push({ kind: 'operator', text: character, column });
      at += 1;
      continue;
    }
    if (character.codePointAt(0)! > 0x7e || character.codePointAt(0)! < 0x20) {
      const codePoint = `U+${character.codePointAt(0)!.toString(16).toUpperCase().padStart(4, '0')}`;
      return fail({ code: 'nonAscii', column, facts: { character, codePoint } });
    }
    return fail({ code: 'character', column, facts: { character } });
  }
  tokens.push({ kind: 'end', text: '', column: source.length + 1 });
  return { ok: true, tokens };
}

// What a formula error says. The parser reports a code and its facts; the words come from a
// table, one per language of the interface, so a translation adds a table and leaves the
// parser alone.

import type { FormulaType } from './functions';

/** The facts each kind of error carries. */
export interface FormulaErrorFacts {
  empty: Record<string, never>;
  tooLong: { length: number; max: number };
  tooManyNodes: { max: number };
  tooDeep: { max: number };
  character: { character: string };
  nonAscii: { character: string; codePoint: string };
  comment: Record<string, never>;
  badNumber: { text: string };
  numberTooLarge: { text: string; max: number };
  expectedValue: { found: string };
  expectedClose: { open: number; found: string };
  expectedComma: { callee: string; found: string };
  trailing: { found: string };
  statement: { word: string };
  unknownName: { name: string; suggestion?: string };
  unknownFunction: { name: string; suggestion?: string };
  notCallable: { name: string };
  notAValue: { name: string };
  noTime: Record<string, never>;
  noVec4: { name: string };
  swizzleLetters: { text: string };
  swizzleTooLong: { text: string };
  noComponent: { text: string; owner: string; type: FormulaType; component: string };
  floatHasNoComponents: { text: string; owner: string };
  operands: { operator: string; left: FormulaType; right: FormulaType };
  arguments: { name: string; given: string; usage: string };
  result: { wanted: FormulaType; got: FormulaType; role: 'distance' | 'point' };
}

export type FormulaErrorCode = keyof FormulaErrorFacts;

export type FormulaError = {
  [Code in FormulaErrorCode]: { code: Code; column: number; facts: FormulaErrorFacts[Code] };
}[FormulaErrorCode];

export type FormulaMessages = { [Code in FormulaErrorCode]: (facts: FormulaErrorFacts[Code]) => string } & {
  at: (column: number, text: string) => string;
};

const OPERATOR_VERBS: Record<string, string> = { '+': 'add', '-': 'subtract', '*': 'multiply', '/': 'divide' };
const didYouMean = (suggestion: string | undefined): string => (suggestion ? ` (did you mean \`${suggestion}\`?)` : '');

export const ENGLISH: FormulaMessages = {
  at: (column, text) => `column ${column}: ${text}`,
  empty: () => 'the formula is empty',
  tooLong: ({ length, max }) => `a formula has at most ${max} characters, this one has ${length}`,
  tooManyNodes: ({ max }) => `a formula has at most ${max} parts (numbers, names, operators and calls)`,
  tooDeep: ({ max }) => `a formula nests at most ${max} levels deep (parentheses, calls, minus signs)`,
  character: ({ character }) => `\`${character}\` is not part of the formula language`,
  nonAscii: ({ character, codePoint }) =>
    `\`${character}\` (${codePoint}) is not a plain Latin letter, digit or operator: type it on a Latin keyboard`,
  comment: () => 'comments are not part of a formula',
  badNumber: ({ text }) =>
    `\`${text}\` is not a number: write digits, a point and an optional exponent, like 0.5 or 2e-3`,
  numberTooLarge: ({ text, max }) => `\`${text}\` is too large: numbers in a formula are at most ${max}`,
  expectedValue: ({ found }) => `expected a number, a name or \`(\`, got ${found}`,
  expectedClose: ({ open, found }) => `expected \`)\` to close the \`(\` of column ${open}, got ${found}`,
  expectedComma: ({ callee, found }) => `expected \`,\` or \`)\` in the arguments of \`${callee}\`, got ${found}`,
  trailing: ({ found }) => `the formula is complete here, but ${found} follows`,
  statement: ({ word }) =>
    `\`${word}\`: a formula is one expression; statements, declarations and loops are not part of it`,
  unknownName: ({ name, suggestion }) =>
    `unknown name \`${name}\`${didYouMean(suggestion)}; a formula knows p, a, b, c and d`,
  unknownFunction: ({ name, suggestion }) => `unknown function \`${name}\`${didYouMean(suggestion)}`,
  notCallable: ({ name }) => `\`${name}\` is a value, not a function`,
  notAValue: ({ name }) => `\`${name}\` is a function: call it, as in ${name}(...)`,
  noTime: () => '`time` is not available yet: marchlab has no animation',
  noVec4: ({ name }) => `\`${name}\`: a formula has float, vec2 and vec3 only`,
  swizzleLetters: ({ text }) => `\`${text}\`: components are named x, y and z`,
  swizzleTooLong: ({ text }) => `\`${text}\`: a formula has vectors of at most 3 components`,
  noComponent: ({ text, owner, type, component }) =>
    owner ? `\`${text}\`: ${owner} has no ${component}` : `\`${text}\`: a ${type} has no ${component}`,
  floatHasNoComponents: ({ text, owner }) => `\`${text}\`: ${owner || 'this value'} is a float and has no components`,
  operands: ({ operator, left, right }) =>
    `\`${operator}\` cannot ${OPERATOR_VERBS[operator]} a ${left} and a ${right}; both sides must be the same type, or one a float`,
  arguments: ({ name, given, usage }) => `\`${name}\` cannot take (${given}): it takes ${usage}`,
  result: ({ wanted, got, role }) =>
    role === 'distance'
      ? `the formula gives a ${got}, but a distance is a ${wanted}`
      : `the formula gives a ${got}, but a point is a ${wanted}`,
};

export function formatFormulaError(error: FormulaError, messages: FormulaMessages = ENGLISH): string {
  const message = messages[error.code] as (facts: FormulaError['facts']) => string;
  return messages.at(error.column, message(error.facts));
}

// Formula text -> typed syntax tree, or the first error with its column. Recursive descent
// over the tokens; each node is type-checked as it is built, the way GLSL would check it,
// so whatever parses here also compiles there.

import { closest } from '../model/suggest';
import {
  COMPONENTS,
  type FormulaType,
  FUNCTION_NAMES,
  FUNCTIONS,
  resolveOverload,
  typeOfSize,
  usage,
} from './functions';
import type { FormulaError } from './messages';
import { type Token, tokenize } from './tokens';

export interface FormulaLimits {
  /** Characters. */
  length: number;
  /** Syntax nodes: numbers, names, operators, calls. */
  nodes: number;
  /** Levels of parentheses, calls and minus signs. */
  depth: number;
}

/** What a formula from a document may be: small enough that no link can hang the parser or the GPU. */
export const FORMULA_LIMITS: FormulaLimits = { length: 500, nodes: 200, depth: 24 };

export const PARAMETER_NAMES = ['a', 'b', 'c', 'd'] as const;
export type ParameterName = (typeof PARAMETER_NAMES)[number];
export type BinaryOperator = '+' | '-' | '*' | '/';
const CONSTRUCTORS = ['vec2', 'vec3'] as const;

export type FormulaNode = { type: FormulaType; column: number } & (
  | { kind: 'number'; value: number }
  | { kind: 'point' }
  | { kind: 'parameter'; name: ParameterName }
  | { kind: 'swizzle'; target: FormulaNode; components: string }
  | { kind: 'negate'; operand: FormulaNode }
  | { kind: 'binary'; operator: BinaryOperator; left: FormulaNode; right: FormulaNode }
  | { kind: 'construct'; args: FormulaNode[] }
  | { kind: 'call'; name: string; args: FormulaNode[] }
);

/** What the whole formula must give: a distance (float) or a point (vec3). */
export type FormulaRole = 'distance' | 'point';
const ROLE_TYPES: Record<FormulaRole, FormulaType> = { distance: 'float', point: 'vec3' };

export type FormulaResult = { ok: true; tree: FormulaNode } | { ok: false; error: FormulaError };

/** Words that mean someone is writing GLSL statements rather than an expression. */
const STATEMENT_WORDS = new Set(
  'for while do if else return break continue discard void float int bool uniform const in out inout struct precision highp mediump lowp true false'.split(
    ' ',
  ),
);
const MATRIX_OR_VEC4 = /^(?:[iub]?vec4|mat\d(?:x\d)?)$/;
const SUGGESTED_VALUES = ['p', ...PARAMETER_NAMES];

class FormulaSyntaxError extends Error {
  constructor(readonly error: FormulaError) {
    super(error.code);
  }
}

const quoted = (token: Token): string => (token.kind === 'end' ? 'the end' : `\`${token.text}\``);

class Parser {
  private index = 0;
  private nodes = 0;
  private depth = 0;

  constructor(
    private readonly tokens: Token[],
    private readonly source: string,
    private readonly limits: FormulaLimits,
  ) {}

  private get token(): Token {
    return this.tokens[this.index]!;
  }

  private fail(error: FormulaError): never {
    throw new FormulaSyntaxError(error);
  }

  private node(
    column: number,
    type: FormulaType,
    fields: DistributiveOmit<FormulaNode, 'type' | 'column'>,
  ): FormulaNode {
    if (++this.nodes > this.limits.nodes)
      this.fail({ code: 'tooManyNodes', column, facts: { max: this.limits.nodes } });
    return { ...fields, type, column } as FormulaNode;
  }

  /** Guards every way down (parentheses, calls, minus signs), so no input can exhaust the stack. */
  private nested<T>(column: number, parse: () => T): T {
    if (++this.depth > this.limits.depth) this.fail({ code: 'tooDeep', column, facts: { max: this.limits.depth } });
    const result = parse();
    this.depth--;
    return result;
  }

  private isOperator(text: string): boolean {
    return this.token.kind === 'operator' && this.token.text === text;
  }

  formula(): FormulaNode {
    if (this.token.kind === 'end') this.fail({ code: 'empty', column: 1, facts: {} });
    const tree = this.expression();
    const after = this.token;
    if (after.kind !== 'end') this.fail({ code: 'trailing', column: after.column, facts: { found: quoted(after) } });
    return tree;
  }

  private expression(): FormulaNode {
    return this.binaryChain(['+', '-'], () => this.term());
  }

  private term(): FormulaNode {
    return this.binaryChain(['*', '/'], () => this.unary());
  }

  private binaryChain(operators: BinaryOperator[], operand: () => FormulaNode): FormulaNode {
    let left = operand();
    while (this.token.kind === 'operator' && (operators as string[]).includes(this.token.text)) {
      const { text, column } = this.token;
      this.index++;
      const right = operand();
      const type =
        left.type === right.type || right.type === 'float' ? left.type : left.type === 'float' ? right.type : undefined;
      if (!type) this.fail({ code: 'operands', column, facts: { operator: text, left: left.type, right: right.type } });
      left = this.node(column, type, { kind: 'binary', operator: text as BinaryOperator, left, right });
    }
    return left;
  }

  private unary(): FormulaNode {
    if (!this.isOperator('-')) return this.postfix();
    const { column } = this.token;
    this.index++;
    const operand = this.nested(column, () => this.unary());
    return this.node(column, operand.type, { kind: 'negate', operand });
  }

  private postfix(): FormulaNode {
    const start = this.token;
    let target = this.primary();
    while (this.isOperator('.')) {
      const dot = this.token;
      this.index++;
      const components = this.token;
      const text = this.source.slice(start.column - 1, components.column - 1 + components.text.length);
      if (components.kind !== 'name') this.fail({ code: 'swizzleLetters', column: components.column, facts: { text } });
      const owner = target.kind === 'point' ? 'p' : target.kind === 'parameter' ? target.name : '';
      if (target.type === 'float')
        this.fail({ code: 'floatHasNoComponents', column: dot.column, facts: { text, owner } });
      if (!/^[xyzw]+$/.test(components.text))
        this.fail({ code: 'swizzleLetters', column: components.column, facts: { text } });
      if (components.text.length > 3) this.fail({ code: 'swizzleTooLong', column: components.column, facts: { text } });
      const size = COMPONENTS[target.type];
      const missing = [...components.text].find((letter) => 'xyzw'.indexOf(letter) >= size);
      if (missing)
        this.fail({
          code: 'noComponent',
          column: components.column,
          facts: { text, owner, type: target.type, component: missing },
        });
      this.index++;
      target = this.node(dot.column, typeOfSize(components.text.length), {
        kind: 'swizzle',
        target,
        components: components.text,
      });
    }
    return target;
  }

  private primary(): FormulaNode {
    const token = this.token;
    if (token.kind === 'number') {
      this.index++;
      return this.node(token.column, 'float', { kind: 'number', value: Number(token.text) });
    }
    if (this.isOperator('(')) {
      this.index++;
      const inner = this.nested(token.column, () => this.expression());
      this.close(token);
      return inner;
    }
    if (token.kind !== 'name')
      this.fail({ code: 'expectedValue', column: token.column, facts: { found: quoted(token) } });
    this.index++;
    const called = this.isOperator('(');
    const name = token.text;
    if (STATEMENT_WORDS.has(name)) this.fail({ code: 'statement', column: token.column, facts: { word: name } });
    if (MATRIX_OR_VEC4.test(name)) this.fail({ code: 'noVec4', column: token.column, facts: { name } });
    if (name === 'time') this.fail({ code: 'noTime', column: token.column, facts: {} });
    const isValue = name === 'p' || (PARAMETER_NAMES as readonly string[]).includes(name);
    if (called) {
      if (isValue) this.fail({ code: 'notCallable', column: token.column, facts: { name } });
      return this.call(token);
    }
    if (name === 'p') return this.node(token.column, 'vec3', { kind: 'point' });
    if (isValue) return this.node(token.column, 'float', { kind: 'parameter', name: name as ParameterName });
    if (Object.hasOwn(FUNCTIONS, name) || (CONSTRUCTORS as readonly string[]).includes(name))
      this.fail({ code: 'notAValue', column: token.column, facts: { name } });
    const suggestion = /^[xyz]$/.test(name) ? `p.${name}` : closest(name, SUGGESTED_VALUES);
    return this.fail({ code: 'unknownName', column: token.column, facts: { name, suggestion } });
  }

  private close(open: Token): void {
    if (!this.isOperator(')'))
      this.fail({
        code: 'expectedClose',
        column: this.token.column,
        facts: { open: open.column, found: quoted(this.token) },
      });
    this.index++;
  }

  private call(callee: Token): FormulaNode {
    const name = callee.text;
    const isConstructor = (CONSTRUCTORS as readonly string[]).includes(name);
    const fn = Object.hasOwn(FUNCTIONS, name) ? FUNCTIONS[name] : undefined;
    if (!isConstructor && !fn) {
      const suggestion = closest(name, [...FUNCTION_NAMES, ...CONSTRUCTORS]);
      this.fail({ code: 'unknownFunction', column: callee.column, facts: { name, suggestion } });
    }
    const open = this.token;
    this.index++;
    const args = this.nested(open.column, () => this.argumentList(name));
    this.close(open);
    const given = args.map((arg) => arg.type);
    if (isConstructor) {
      const size = COMPONENTS[name as FormulaType];
      const components = given.reduce((sum, type) => sum + COMPONENTS[type], 0);
      if (!(components === size || (given.length === 1 && given[0] === 'float')))
        this.fail({
          code: 'arguments',
          column: callee.column,
          facts: {
            name,
            given: given.join(', '),
            usage: `${size} floats, or vectors and floats of ${size} components in all, or one float for all`,
          },
        });
      return this.node(callee.column, name as FormulaType, { kind: 'construct', args });
    }
    const type = resolveOverload(fn!, given);
    if (!type)
      this.fail({
        code: 'arguments',
        column: callee.column,
        facts: { name, given: given.join(', '), usage: usage(name, fn!) },
      });
    return this.node(callee.column, type, { kind: 'call', name, args });
  }

  private argumentList(callee: string): FormulaNode[] {
    if (this.isOperator(')')) return [];
    const args = [this.expression()];
    while (!this.isOperator(')')) {
      if (!this.isOperator(','))
        this.fail({ code: 'expectedComma', column: this.token.column, facts: { callee, found: quoted(this.token) } });
      this.index++;
      args.push(this.expression());
    }
    return args;
  }
}

type DistributiveOmit<T, K extends PropertyKey> = T extends unknown ? Omit<T, K> : never;

/** Parses and type-checks a formula that must give a distance or a point. */
export function parseFormula(source: string, role: FormulaRole, limits = FORMULA_LIMITS): FormulaResult {
  const tokens = tokenize(source, limits.length);
  if (!tokens.ok) return { ok: false, error: tokens.error };
  try {
    const tree = new Parser(tokens.tokens, source, limits).formula();
    const wanted = ROLE_TYPES[role];
    if (tree.type !== wanted)
      return { ok: false, error: { code: 'result', column: 1, facts: { wanted, got: tree.type, role } } };
    return { ok: true, tree };
  } catch (error) {
    if (error instanceof FormulaSyntaxError) return { ok: false, error: error.error };
    throw error;
  }
}

// fast-check generators of formula text that type-checks: random trees of the formula
// language written out with random spacing and parentheses.

import fc from 'fast-check';
import type { FormulaType } from '../../src/formula/functions';
import type { FormulaRole } from '../../src/formula/parse';
import type { Vec3 } from '../../src/model/types';

type Generators = Record<FormulaType, fc.Memo<string>>;

const space = fc.constantFrom('', ' ', '  ');
const literal = fc.oneof(
  fc.integer({ min: 0, max: 20 }).map(String),
  fc.double({ min: 0, max: 100, noNaN: true, noDefaultInfinity: true }).map((x) => x.toPrecision(4)),
  fc.constantFrom('0.5', '.25', '1e-3', '2.'),
);
const parameter = fc.constantFrom('a', 'b', 'c', 'd');

const call = (name: string, ...args: fc.Arbitrary<string>[]): fc.Arbitrary<string> =>
  fc.tuple(space, ...args).map(([s, ...values]) => `${name}(${values.join(`,${s}`)})`);

/**
 * `smooth` keeps to functions that are continuous and bounded in slope near the origin, so
 * float32 on the GPU stays within 1e-4 of float64; otherwise every function of the language.
 */
function generators(smooth: boolean): Generators {
  const g: Generators = {
    float: fc.memo((n) => (n <= 1 ? floatLeaf : fc.oneof(floatLeaf, ...composite('float', n - 1)))),
    vec2: fc.memo((n) => (n <= 1 ? vec2Leaf : fc.oneof(vec2Leaf, ...composite('vec2', n - 1)))),
    vec3: fc.memo((n) => (n <= 1 ? vec3Leaf : fc.oneof(vec3Leaf, ...composite('vec3', n - 1)))),
  };
  const smallLiteral = smooth ? fc.constantFrom('0.5', '1.0', '0.25', '2', '1.5') : literal;
  const floatLeaf = fc.oneof(smallLiteral, parameter, fc.constantFrom('p.x', 'p.y', 'p.z'));
  const vec2Leaf = fc.constantFrom('p.xz', 'p.xy', 'p.zy', 'vec2(0.5)');
  const vec3Leaf = fc.constantFrom('p', 'p.zxy', 'vec3(1.0)', 'abs(p)');

  // No sin or cos: SwiftShader's are off by up to 1.9e-4 (measured over −3…3), a limit of
  // its built-ins and not of the formula's GLSL.
  const perComponent = smooth
    ? ['abs', 'atan']
    : ['abs', 'sin', 'cos', 'tan', 'sqrt', 'exp', 'log', 'floor', 'fract', 'sign', 'atan', 'normalize'];
  const twoOfT = smooth ? ['min', 'max'] : ['min', 'max', 'mod', 'pow', 'atan'];

  function composite(type: FormulaType, n: number): fc.Arbitrary<string>[] {
    const same = g[type](n);
    const float = g.float(n);
    const parts: fc.Arbitrary<string>[] = [
      fc
        .tuple(same, space, fc.constantFrom(...(smooth ? ['+', '-', '*'] : ['+', '-', '*', '/'])), space, same)
        .map(([l, s, op, t, r]) => `${l}${s}${op}${t}${r}`),
      fc.tuple(same, fc.constantFrom('*', '+'), float).map(([l, op, r]) => `(${l}) ${op} (${r})`),
      same.map((x) => `-(${x})`),
      same.map((x) => `(${x})`),
      fc.constantFrom(...perComponent).chain((name) => call(name, same)),
      fc.constantFrom(...twoOfT).chain((name) => call(name, same, same)),
      call('clamp', same, float, float),
      call('mix', same, same, float),
    ];
    if (!smooth) parts.push(call('smoothstep', float, float, same));
    if (type === 'float') {
      const v3 = g.vec3(n);
      parts.push(
        call('length', g.vec2(n)),
        call('length', v3),
        call('dot', v3, v3),
        v3.map((x) => `(${x}).y`),
        call('sdSphere', v3, float),
        call('sdBox', v3, v3),
        call('sdTorus', v3, float, float),
        call('sdCylinder', v3, float, float),
      );
    }
    if (type === 'vec2')
      parts.push(
        call('vec2', float, float),
        g.vec3(n).map((x) => `(${x}).zx`),
      );
    if (type === 'vec3') {
      parts.push(call('vec3', float, float, float), call('vec3', g.vec2(n), float), call('cross', same, same));
    }
    return parts;
  }
  return g;
}

const ALL = generators(false);
const SMOOTH = generators(true);
const ROLE_TYPES: Record<FormulaRole, FormulaType> = { distance: 'float', point: 'vec3' };

/** Formulas of any size: many parse, and the biggest are refused for their size or depth. */
export const anyFormula = (role: FormulaRole, depth = 6): fc.Arbitrary<string> => ALL[ROLE_TYPES[role]](depth);

/** Formulas small enough to pass every limit, for documents and scenes. */
export const formulaText = (role: FormulaRole): fc.Arbitrary<string> =>
  ALL[ROLE_TYPES[role]](2).filter((text) => text.length <= 200);

/** Well-conditioned distance formulas, for checking the GPU's float32 against float64. */
export const smoothFormula = (): fc.Arbitrary<string> => SMOOTH.float(3);

/** `count` points in the cube −extent…extent, the same ones for the same seed. */
export function pointsIn(extent: number, count: number, seed: number): Vec3[] {
  const coordinate = fc.double({ min: -extent, max: extent, noNaN: true });
  return fc.sample(fc.tuple(coordinate, coordinate, coordinate), { numRuns: count, seed });
}

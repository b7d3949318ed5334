// Nodes whose geometry is a formula the user writes (src/formula/): a primitive whose
// distance is an expression of p, and a warp that moves the point its child is evaluated at.

import type { FormulaRole } from '../formula/parse';
import { modifier, primitive } from './build';
import type { ExpressionParam, FloatParam } from './types';

const PARAMETER_LIMIT = 10;
const parameter = <const N extends 'a' | 'b' | 'c' | 'd'>(name: N): FloatParam<N> => ({
  name,
  kind: 'float',
  default: 0,
  min: -PARAMETER_LIMIT,
  max: PARAMETER_LIMIT,
  doc: `The formula's parameter ${name}: a slider, so moving it never recompiles.`,
});
const parameters = [parameter('a'), parameter('b'), parameter('c'), parameter('d')] as const;

const lipschitz: FloatParam<'lipschitz'> = {
  name: 'lipschitz',
  kind: 'float',
  default: 1,
  min: 1,
  max: 100,
  log: true,
  doc: 'Divides the distance: how much faster than 1 the formula can change, so the march does not overstep.',
};

const expression = (value: string, role: FormulaRole, doc: string): ExpressionParam<'expression'> => ({
  name: 'expression',
  kind: 'expression',
  default: value,
  role,
  doc,
});

export const FORMULA_ENTRIES = [
  primitive({
    type: 'formula',
    summary: 'A distance you write: a formula of the point p, with parameters a–d.',
    exact: false,
    params: [expression('length(p) - 1.0', 'distance', 'The distance at p, a float.'), ...parameters, lipschitz],
    chunks: [],
    distance: (p, u) => `(${u.expression}(${p}) / ${u.lipschitz})`,
  }),
  modifier({
    type: 'warp',
    group: 'modifier',
    summary: 'Bends space for its child: a formula gives the point, a vec3 of p, where the child is evaluated.',
    exact: false,
    params: [expression('p', 'point', 'The point where the child is evaluated, a vec3.'), ...parameters, lipschitz],
    chunks: [],
    point: (p, u) => `${u.expression}(${p})`,
    distance: (d, _p, u) => `(${d} / ${u.lipschitz})`,
  }),
];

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
});
const parameters = [parameter('a'), parameter('b'), parameter('c'), parameter('d')] as const;

const lipschitz: FloatParam<'lipschitz'> = {
  name: 'lipschitz',
  kind: 'float',
  default: 1,
  min: 1,
  max: 100,
  log: true,
};

const expression = (value: string, role: FormulaRole): ExpressionParam<'expression'> => ({
  name: 'expression',
  kind: 'expression',
  default: value,
  role,
});

export const FORMULA_ENTRIES = [
  primitive({
    type: 'formula',
    exact: false,
    params: [expression('length(p) - 1.0', 'distance'), ...parameters, lipschitz],
    chunks: [],
    distance: (p, u) => `(${u.expression}(${p}) / ${u.lipschitz})`,
  }),
  modifier({
    type: 'warp',
    group: 'modifier',
    exact: false,
    params: [expression('p', 'point'), ...parameters, lipschitz],
    chunks: [],
    point: (p, u) => `${u.expression}(${p})`,
    distance: (d, _p, u) => `(${d} / ${u.lipschitz})`,
  }),
];

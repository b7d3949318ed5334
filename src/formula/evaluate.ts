// A formula evaluated in float64 from the same syntax tree the GLSL is made from: the
// reference the GPU's distances are checked against, and the classroom's exact numbers.

import { componentwise, FUNCTIONS, type Value } from './functions';
import type { FormulaNode, ParameterName } from './parse';

export interface FormulaInputs {
  p: readonly [number, number, number];
  parameters: Readonly<Record<ParameterName, number>>;
}

const ARITHMETIC = {
  '+': componentwise((x, y) => x + y),
  '-': componentwise((x, y) => x - y),
  '*': componentwise((x, y) => x * y),
  '/': componentwise((x, y) => x / y),
};
const negate = componentwise((x) => -x);

export function evaluateFormula(tree: FormulaNode, inputs: FormulaInputs): Value {
  const evaluate = (node: FormulaNode): Value => {
    switch (node.kind) {
      case 'number':
        return node.value;
      case 'point':
        return inputs.p;
      case 'parameter':
        return inputs.parameters[node.name];
      case 'swizzle': {
        const vector = evaluate(node.target) as readonly number[];
        const picked = [...node.components].map((letter) => vector['xyz'.indexOf(letter)]!);
        return picked.length === 1 ? picked[0]! : picked;
      }
      case 'negate':
        return negate([evaluate(node.operand)]);
      case 'binary':
        return ARITHMETIC[node.operator]([evaluate(node.left), evaluate(node.right)]);
      case 'construct': {
        const parts = node.args.map(evaluate);
        const size = node.type === 'vec2' ? 2 : 3;
        return parts.length === 1 && typeof parts[0] === 'number'
          ? Array(size).fill(parts[0])
          : parts.flatMap((part) => (typeof part === 'number' ? [part] : [...part]));
      }
      case 'call':
        return FUNCTIONS[node.name]!.evaluate(node.args.map(evaluate));
    }
  };
  return evaluate(tree);
}

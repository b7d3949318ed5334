// GLSL from a formula's syntax tree. Nothing of the source text is copied: numbers are
// written from their values, names from the tree's kinds, and every operation is put in
// parentheses, so the GLSL means exactly what the tree means.

import { FUNCTIONS } from './functions';
import { formatFormulaError } from './messages';
import { type FormulaNode, type FormulaRole, type ParameterName, parseFormula } from './parse';

export interface GlslNames {
  /** The GLSL of the point p. */
  point: string;
  /** The GLSL of each parameter, e.g. `sceneParam3.y`. */
  parameters: Readonly<Record<ParameterName, string>>;
}

/** A float literal GLSL reads as a float: integers get a fraction part. */
function literal(value: number): string {
  return Number.isInteger(value) ? value.toFixed(1) : String(value);
}

export function formulaGlsl(tree: FormulaNode, names: GlslNames): string {
  const emit = (node: FormulaNode): string => {
    switch (node.kind) {
      case 'number':
        return literal(node.value);
      case 'point':
        return names.point;
      case 'parameter':
        return names.parameters[node.name];
      case 'swizzle':
        return `${emit(node.target)}.${node.components}`;
      case 'negate':
        return `(-${emit(node.operand)})`;
      case 'binary':
        return `(${emit(node.left)} ${node.operator} ${emit(node.right)})`;
      case 'construct':
        return `${node.type}(${node.args.map(emit).join(', ')})`;
      case 'call':
        return `${node.name}(${node.args.map(emit).join(', ')})`;
    }
  };
  return emit(tree);
}

/** The shader chunks defining the catalogue SDFs the formula calls. */
export function formulaChunks(tree: FormulaNode): string[] {
  const chunks = new Set<string>();
  const visit = (node: FormulaNode): void => {
    if (node.kind === 'call') {
      const chunk = FUNCTIONS[node.name]!.chunk;
      if (chunk) chunks.add(chunk);
    }
    for (const child of children(node)) visit(child);
  };
  visit(tree);
  return [...chunks];
}

export function children(node: FormulaNode): FormulaNode[] {
  switch (node.kind) {
    case 'swizzle':
      return [node.target];
    case 'negate':
      return [node.operand];
    case 'binary':
      return [node.left, node.right];
    case 'construct':
    case 'call':
      return node.args;
    default:
      return [];
  }
}

export interface FormulaFunctionGlsl {
  /** `float name(vec3 p) { return …; }` (a vec3 for a point). */
  source: string;
  chunks: string[];
}

/** The GLSL function of a formula the scene parser has already accepted. */
export function formulaFunction(
  name: string,
  formula: string,
  role: FormulaRole,
  parameters: GlslNames['parameters'],
): FormulaFunctionGlsl {
  const parsed = parseFormula(formula, role);
  if (!parsed.ok) throw new Error(`a formula reached codegen unchecked: ${formatFormulaError(parsed.error)}`);
  const body = formulaGlsl(parsed.tree, { point: 'p', parameters });
  return { source: `${parsed.tree.type} ${name}(vec3 p) { return ${body}; }`, chunks: formulaChunks(parsed.tree) };
}

// The functions a formula may call: GLSL's built-ins from a fixed list and the catalogue's
// SDFs by name, each with the overloads GLSL gives it and a float64 implementation that
// follows the GLSL definition, so the GPU's numbers can be checked against the same formula.

export type FormulaType = 'float' | 'vec2' | 'vec3';
export type Value = number | readonly number[];

/** `T` stands for any of float, vec2 and vec3, the same in every place of one overload. */
type ArgumentType = FormulaType | 'T';

interface Overload {
  args: readonly ArgumentType[];
  result: ArgumentType;
}

export interface FormulaFunction {
  overloads: readonly Overload[];
  evaluate: (args: readonly Value[]) => Value;
  /** For a catalogue SDF: the shader chunk that defines it. */
  chunk?: string;
}

const GENERIC_TYPES: readonly FormulaType[] = ['float', 'vec2', 'vec3'];
export const COMPONENTS: Readonly<Record<FormulaType, number>> = { float: 1, vec2: 2, vec3: 3 };
export const typeOfSize = (size: number): FormulaType => GENERIC_TYPES[size - 1]!;

/** Applies a function of numbers to each component, a float argument standing for every one. */
export function componentwise(f: (...xs: number[]) => number): (args: readonly Value[]) => Value {
  return (args) => {
    const vector = args.find((a): a is readonly number[] => typeof a !== 'number');
    if (!vector) return f(...(args as number[]));
    return vector.map((_, i) => f(...args.map((a) => (typeof a === 'number' ? a : a[i]!))));
  };
}

const vectorOf = (value: Value): readonly number[] => (typeof value === 'number' ? [value] : value);
const dot = (x: Value, y: Value): number => vectorOf(x).reduce((sum, xi, i) => sum + xi * vectorOf(y)[i]!, 0);
const length = (x: Value): number => Math.sqrt(dot(x, x));
const clamp = (x: number, lo: number, hi: number): number => Math.min(Math.max(x, lo), hi);
const minus = componentwise((x, y) => x - y);
const fract = (x: number): number => x - Math.floor(x);

const unary: Overload[] = [{ args: ['T'], result: 'T' }];
const perComponent = (f: (x: number) => number): FormulaFunction => ({ overloads: unary, evaluate: componentwise(f) });
const withFloat = (arity: 2 | 3): Overload[] => [
  { args: Array(arity).fill('T'), result: 'T' },
  { args: ['T', ...Array(arity - 1).fill('float')], result: 'T' },
];

/** The catalogue's SDFs, transcribed from their chunks under shaders/sdf/. */
function sdBox(p: Value, b: Value): number {
  const q = minus([componentwise(Math.abs)([p]), b]) as number[];
  return length(q.map((x) => Math.max(x, 0))) + Math.min(Math.max(...q), 0);
}
const xzLength = (p: readonly number[]): number => Math.hypot(p[0]!, p[2]!);

const sdf = (chunk: string, args: FormulaType[], evaluate: (args: readonly Value[]) => number): FormulaFunction => ({
  overloads: [{ args, result: 'float' }],
  evaluate,
  chunk,
});

export const FUNCTIONS: Readonly<Record<string, FormulaFunction>> = {
  length: { overloads: [{ args: ['T'], result: 'float' }], evaluate: ([x]) => length(x!) },
  abs: perComponent(Math.abs),
  sin: perComponent(Math.sin),
  cos: perComponent(Math.cos),
  tan: perComponent(Math.tan),
  sqrt: perComponent(Math.sqrt),
  exp: perComponent(Math.exp),
  log: perComponent(Math.log),
  floor: perComponent(Math.floor),
  fract: perComponent(fract),
  sign: perComponent(Math.sign),
  atan: {
    overloads: [...unary, { args: ['T', 'T'], result: 'T' }],
    evaluate: (args) => componentwise(args.length === 1 ? Math.atan : Math.atan2)(args),
  },
  min: { overloads: withFloat(2), evaluate: componentwise(Math.min) },
  max: { overloads: withFloat(2), evaluate: componentwise(Math.max) },
  clamp: { overloads: withFloat(3), evaluate: componentwise(clamp) },
  mod: { overloads: withFloat(2), evaluate: componentwise((x, y) => x - y * Math.floor(x / y)) },
  pow: { overloads: [{ args: ['T', 'T'], result: 'T' }], evaluate: componentwise(Math.pow) },
  mix: {
    overloads: [
      { args: ['T', 'T', 'T'], result: 'T' },
      { args: ['T', 'T', 'float'], result: 'T' },
    ],
    evaluate: componentwise((x, y, a) => x * (1 - a) + y * a),
  },
  smoothstep: {
    overloads: [
      { args: ['T', 'T', 'T'], result: 'T' },
      { args: ['float', 'float', 'T'], result: 'T' },
    ],
    evaluate: componentwise((edge0, edge1, x) => {
      const t = clamp((x - edge0) / (edge1 - edge0), 0, 1);
      return t * t * (3 - 2 * t);
    }),
  },
  dot: { overloads: [{ args: ['T', 'T'], result: 'float' }], evaluate: ([x, y]) => dot(x!, y!) },
  cross: {
    overloads: [{ args: ['vec3', 'vec3'], result: 'vec3' }],
    evaluate: ([x, y]) => {
      const [a, b] = [vectorOf(x!), vectorOf(y!)];
      return [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
    },
  },
  normalize: {
    overloads: unary,
    evaluate: ([x]) => componentwise((xi) => xi / length(x!))([x!]),
  },
  sdSphere: sdf('sdf/sphere', ['vec3', 'float'], ([p, r]) => length(p!) - (r as number)),
  sdBox: sdf('sdf/box', ['vec3', 'vec3'], ([p, b]) => sdBox(p!, b!)),
  sdRoundBox: sdf('sdf/box', ['vec3', 'vec3', 'float'], ([p, b, radius]) => {
    const r = Math.min(radius as number, ...vectorOf(b!));
    return sdBox(p!, componentwise((x) => x - r)([b!])) - r;
  }),
  sdTorus: sdf('sdf/torus', ['vec3', 'float', 'float'], ([p, major, minor]) => {
    const q = vectorOf(p!);
    return Math.hypot(xzLength(q) - (major as number), q[1]!) - (minor as number);
  }),
  sdCapsule: sdf('sdf/capsule', ['vec3', 'vec3', 'vec3', 'float'], ([p, a, b, radius]) => {
    const pa = minus([p!, a!]);
    const ba = minus([b!, a!]);
    const along = clamp(dot(pa, ba) / Math.max(dot(ba, ba), 1e-12), 0, 1);
    return length(minus([pa, componentwise((x) => x * along)([ba])])) - (radius as number);
  }),
  sdCylinder: sdf('sdf/cylinder', ['vec3', 'float', 'float'], ([p, halfHeight, radius]) => {
    const q = vectorOf(p!);
    const d = [xzLength(q) - (radius as number), Math.abs(q[1]!) - (halfHeight as number)];
    return Math.min(Math.max(d[0]!, d[1]!), 0) + length(d.map((x) => Math.max(x, 0)));
  }),
  sdPlane: sdf('sdf/plane', ['vec3', 'vec3', 'float'], ([p, normal, offset]) => dot(p!, normal!) + (offset as number)),
};

export const FUNCTION_NAMES: readonly string[] = Object.keys(FUNCTIONS);

/** The result type of a call, or undefined when no overload takes these argument types. */
export function resolveOverload(fn: FormulaFunction, given: readonly FormulaType[]): FormulaType | undefined {
  for (const overload of fn.overloads) {
    if (overload.args.length !== given.length) continue;
    for (const t of GENERIC_TYPES) {
      const bind = (type: ArgumentType): FormulaType => (type === 'T' ? t : type);
      if (overload.args.every((type, i) => bind(type) === given[i])) return bind(overload.result);
    }
  }
  return undefined;
}

/** How a function is called, in words for an error: `min(T, T) or min(T, float), T being …`. */
export function usage(name: string, fn: FormulaFunction): string {
  const forms = fn.overloads.map((o) => `${name}(${o.args.join(', ')})`).join(' or ');
  return fn.overloads.some((o) => o.args.includes('T')) ? `${forms}, T being float, vec2 or vec3` : forms;
}

import type { FormulaRole } from '../formula/parse';
import type { ParamValue, Vec3 } from '../scene/types';

interface ParamBase {
  name: string;
  doc: string;
}

export interface FloatParam extends ParamBase {
  kind: 'float';
  default: number;
  min: number;
  max: number;
  /** Sliders move on a log scale (the range spans decades). */
  log?: boolean;
}

export interface IntParam extends ParamBase {
  kind: 'int';
  default: number;
  min: number;
  max: number;
}

export interface Vec3Param extends ParamBase {
  kind: 'vec3';
  default: Vec3;
  min: number;
  max: number;
  /** A direction: the zero vector is rejected. */
  direction?: boolean;
  /** Whole numbers only (counts). */
  integer?: boolean;
}

export interface ColorParam extends ParamBase {
  kind: 'color';
  default: Vec3;
}

export interface EnumParam extends ParamBase {
  kind: 'enum';
  default: string;
  options: readonly string[];
}

/** A formula (src/formula/): GLSL re-made from its syntax tree, so its text is part of the shader's shape. */
export interface ExpressionParam extends ParamBase {
  kind: 'expression';
  default: string;
  role: FormulaRole;
}

export type ParamSpec = FloatParam | IntParam | Vec3Param | ColorParam | EnumParam | ExpressionParam;

/** A value as the GPU receives it: a float, an integer (sent as a float), or a vec3. */
export type UniformKind = 'float' | 'int' | 'vec3';
export interface UniformSpec {
  name: string;
  kind: UniformKind;
}

export type ParamValues = Readonly<Record<string, ParamValue>>;
export type UniformValues = Record<string, number | Vec3>;

/**
 * GLSL expressions, one per uniform of the node, e.g. `uParams[3].x`; for an expression
 * parameter, the name of the GLSL function made from its formula.
 */
export type GlslArgs = Readonly<Record<string, string>>;

export type EntryGroup = 'primitive' | 'fractal' | 'transform' | 'combine' | 'modifier' | 'repeat';

interface EntryBase {
  type: string;
  group: EntryGroup;
  summary: string;
  params: readonly ParamSpec[];
  /** Shader chunks (paths under shaders/, without .glsl) this entry calls, dependencies first. */
  chunks: readonly string[];
  /**
   * What reaches the GPU when it is not the parameters themselves (a rotation matrix
   * instead of axis and angle, say). The specs must not depend on the values.
   */
  derived?: {
    uniforms: readonly UniformSpec[];
    values: (params: ParamValues) => UniformValues;
  };
  /** A check across parameters that ranges cannot express; returns the message and the field. */
  check?: (params: ParamValues) => { param: string; message: string } | null;
}

export interface PrimitiveEntry extends EntryBase {
  kind: 'primitive';
  /** Exact Euclidean distance, or only a bound (which never overestimates). */
  exact: boolean;
  distance: (p: string, u: GlslArgs) => string;
}

export interface ModifierEntry extends EntryBase {
  kind: 'modifier';
  /** Maps the point before the child is evaluated. */
  point?: (p: string, u: GlslArgs) => string;
  /** Maps the child's distance `d`; `p` is the point the modifier received. */
  distance?: (d: string, p: string, u: GlslArgs) => string;
  /** Whether an exact child stays exact. */
  exact: boolean;
}

export interface CombineEntry extends EntryBase {
  kind: 'combine';
  minChildren: number;
  /**
   * Folds the children left to right. `a` and `b` are both float (distance only) or both
   * vec4 (rgb colour, distance in w): the chunk's GLSL has an overload for each.
   */
  combine: (a: string, b: string, u: GlslArgs) => string;
}

export type CatalogueEntry = PrimitiveEntry | ModifierEntry | CombineEntry;

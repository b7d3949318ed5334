// What a catalogue entry is. Entries are written as definitions (`PrimitiveDef` and the
// others), whose parameter names type their GLSL arguments and derived values, so that a
// misspelt name fails the type check; the builders in build.ts turn them into the entries
// codegen reads, where a node's arguments are looked up by name.

import type { ParamValue, Vec3 } from '../model/types';

interface ParamBase<N extends string> {
  name: N;
  doc: string;
}

export interface FloatParam<N extends string = string> extends ParamBase<N> {
  kind: 'float';
  default: number;
  min: number;
  max: number;
  /** Sliders move on a log scale (the range spans decades). */
  log?: boolean;
}

export interface IntParam<N extends string = string> extends ParamBase<N> {
  kind: 'int';
  default: number;
  min: number;
  max: number;
}

export interface Vec3Param<N extends string = string> extends ParamBase<N> {
  kind: 'vec3';
  default: Vec3;
  min: number;
  max: number;
  /** A direction: the zero vector is rejected. */
  direction?: boolean;
  /** Whole numbers only (counts). */
  integer?: boolean;
}

export interface ColorParam<N extends string = string> extends ParamBase<N> {
  kind: 'color';
  default: Vec3;
}

/** A choice among words. The GPU cannot take a word: an entry with one must derive its uniforms. */
export interface EnumParam<N extends string = string> extends ParamBase<N> {
  kind: 'enum';
  default: string;
  options: readonly string[];
}

export type ParamSpec<N extends string = string> =
  | FloatParam<N>
  | IntParam<N>
  | Vec3Param<N>
  | ColorParam<N>
  | EnumParam<N>;

/** A value as the GPU receives it: a float, an integer (sent as a float), or a vec3. */
export type UniformKind = 'float' | 'int' | 'vec3';
export interface UniformSpec<N extends string = string> {
  name: N;
  kind: UniformKind;
}

export type ParamValues = Readonly<Record<string, ParamValue>>;
export type UniformValues = Record<string, number | Vec3>;

/** GLSL expressions, one per uniform of the node (e.g. `sceneParam3.x`), by the entry's names. */
export type GlslArgs<N extends string = string> = Readonly<Record<N, string>>;

type NameOf<T extends readonly { name: string }[]> = T[number]['name'];
type ValueOf<S extends ParamSpec> = S extends FloatParam | IntParam ? number : S extends EnumParam ? string : Vec3;
/** A node's parameters as the definition names them, each with its kind's type. */
export type ParamValuesOf<P extends readonly ParamSpec[]> = { readonly [S in P[number] as S['name']]: ValueOf<S> };

export type EntryGroup = 'primitive' | 'fractal' | 'transform' | 'combine' | 'modifier' | 'repeat';

/** A check across parameters that ranges cannot express; returns the message and the field. */
type Check = (params: ParamValues) => { param: string; message: string } | null;

interface EntryBase {
  /** The node's `type` in documents: the catalogue is where node types are made. */
  type: string;
  group: EntryGroup;
  summary: string;
  params: readonly ParamSpec[];
  /** Shader chunks (paths under shaders/, without .glsl) this entry calls; each chunk names what it needs itself. */
  chunks: readonly string[];
  /**
   * What reaches the GPU when it is not the parameters themselves (a rotation matrix
   * instead of axis and angle, say). The specs must not depend on the values.
   */
  derived?: {
    uniforms: readonly UniformSpec[];
    values: (params: ParamValues) => UniformValues;
  };
  check?: Check;
}

export interface PrimitiveEntry extends EntryBase {
  kind: 'primitive';
  /** Exact Euclidean distance, or only a bound (which never overestimates). */
  exact: boolean;
  distance: (p: string, u: GlslArgs) => string;
}

/** A point and a rough size around it, in some node's space. */
export interface Place {
  point: Vec3;
  size: number;
}

export interface ModifierEntry extends EntryBase {
  kind: 'modifier';
  /** Maps the point before the child is evaluated. */
  point?: (p: string, u: GlslArgs) => string;
  /** Maps the child's distance `d`; `p` is the point the modifier received. */
  distance?: (d: string, p: string, u: GlslArgs) => string;
  /** Whether an exact child stays exact. */
  exact: boolean;
  /**
   * For transforms: where a place in the child's space is in this node's space (the camera
   * panel's Frame selection follows it up the tree).
   */
  placeChild?: (params: ParamValues, place: Place) => Place;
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

/**
 * The names a definition's GLSL sees: its derived uniforms where it has them (`D` is never
 * without), else its parameters.
 */
export type ArgNames<P extends readonly ParamSpec[], D extends readonly UniformSpec[]> = [D] extends [never]
  ? NameOf<P>
  : NameOf<D>;

interface DefBase<T extends string, P extends readonly ParamSpec[], D extends readonly UniformSpec[]> {
  type: T;
  summary: string;
  params: P;
  chunks: readonly string[];
  derived?: {
    uniforms: D;
    values: (params: ParamValuesOf<P>) => Record<NameOf<D>, number | Vec3>;
  };
  check?: (params: ParamValuesOf<P>) => { param: NameOf<P>; message: string } | null;
}

export type PrimitiveDef<T extends string, P extends readonly ParamSpec[], D extends readonly UniformSpec[]> = DefBase<
  T,
  P,
  D
> & {
  group?: 'primitive' | 'fractal';
  exact: boolean;
} & (
    | /** The usual distance: this GLSL function of the point and the uniforms, in order. */ { glslFunction: string }
    | { distance: (p: string, u: GlslArgs<ArgNames<P, D>>) => string }
  );

export interface ModifierDef<T extends string, P extends readonly ParamSpec[], D extends readonly UniformSpec[]>
  extends DefBase<T, P, D> {
  group: 'transform' | 'modifier' | 'repeat';
  exact: boolean;
  point?: (p: string, u: GlslArgs<ArgNames<P, D>>) => string;
  distance?: (d: string, p: string, u: GlslArgs<ArgNames<P, D>>) => string;
  placeChild?: (params: ParamValuesOf<P>, place: Place) => Place;
}

export interface CombineDef<T extends string, P extends readonly ParamSpec[], D extends readonly UniformSpec[]>
  extends DefBase<T, P, D> {
  minChildren: number;
  combine: (a: string, b: string, u: GlslArgs<ArgNames<P, D>>) => string;
}

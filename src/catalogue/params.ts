// Building blocks of catalogue entries: parameter kinds with their usual ranges. Each keeps
// its name's literal type, so the entry's GLSL arguments are typed by it.

import type { Vec3 } from '../model/types';
import type { ColorParam, FloatParam, IntParam, UniformSpec, Vec3Param } from './types';

// Ranges shared by many parameters: sizes are non-negative, positions and offsets are
// bounded so that no link can push numbers to where float32 stops being useful.
const SIZE_MAX = 1000;
const POSITION_MAX = 1000;

export const size = <const N extends string>(name: N, value: number, doc: string): FloatParam<N> => ({
  name,
  kind: 'float',
  default: value,
  min: 0,
  max: SIZE_MAX,
  doc,
});
export const signed = <const N extends string>(
  name: N,
  value: number,
  doc: string,
  limit = POSITION_MAX,
): FloatParam<N> => ({ name, kind: 'float', default: value, min: -limit, max: limit, doc });
export const sizeVec = <const N extends string>(name: N, value: Vec3, doc: string): Vec3Param<N> => ({
  name,
  kind: 'vec3',
  default: value,
  min: 0,
  max: SIZE_MAX,
  doc,
});
export const pointVec = <const N extends string>(name: N, value: Vec3, doc: string): Vec3Param<N> => ({
  name,
  kind: 'vec3',
  default: value,
  min: -POSITION_MAX,
  max: POSITION_MAX,
  doc,
});
export const direction = <const N extends string>(name: N, value: Vec3, doc: string): Vec3Param<N> => ({
  ...pointVec(name, value, doc),
  direction: true,
});
export const integer = <const N extends string>(
  name: N,
  value: number,
  min: number,
  max: number,
  doc: string,
): IntParam<N> => ({ name, kind: 'int', default: value, min, max, doc });
/** An angle in degrees, 0…180. */
export const angle = <const N extends string>(name: N, value: number, doc: string): FloatParam<N> => ({
  name,
  kind: 'float',
  default: value,
  min: 0,
  max: 180,
  doc,
});
export const smoothness: FloatParam<'k'> = {
  name: 'k',
  kind: 'float',
  default: 0.25,
  min: 0,
  max: 10,
  doc: 'Width of the blend, in scene units.',
};

export const COLOR_PARAM: ColorParam<'color'> = {
  name: 'color',
  kind: 'color',
  default: [0.8, 0.8, 0.8],
  doc: 'Linear RGB, 0…1.',
};

export const floats = <const T extends readonly string[]>(...names: T): UniformSpec<T[number]>[] =>
  names.map((name) => ({ name, kind: 'float' }));

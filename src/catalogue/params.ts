// Building blocks of catalogue entries: parameter kinds with their usual ranges.

import type { Vec3 } from '../model/types';
import type { ColorParam, FloatParam, IntParam, ParamValues, PrimitiveEntry, Vec3Param } from './types';

// Ranges shared by many parameters: sizes are non-negative, positions and offsets are
// bounded so that no link can push numbers to where float32 stops being useful.
const SIZE_MAX = 1000;
const POSITION_MAX = 1000;

export const size = (name: string, value: number, doc: string): FloatParam => ({
  name,
  kind: 'float',
  default: value,
  min: 0,
  max: SIZE_MAX,
  doc,
});
export const signed = (name: string, value: number, doc: string, limit = POSITION_MAX): FloatParam => ({
  name,
  kind: 'float',
  default: value,
  min: -limit,
  max: limit,
  doc,
});
export const sizeVec = (name: string, value: Vec3, doc: string): Vec3Param => ({
  name,
  kind: 'vec3',
  default: value,
  min: 0,
  max: SIZE_MAX,
  doc,
});
export const pointVec = (name: string, value: Vec3, doc: string): Vec3Param => ({
  name,
  kind: 'vec3',
  default: value,
  min: -POSITION_MAX,
  max: POSITION_MAX,
  doc,
});
export const direction = (name: string, value: Vec3, doc: string): Vec3Param => ({
  name,
  kind: 'vec3',
  default: value,
  min: -POSITION_MAX,
  max: POSITION_MAX,
  direction: true,
  doc,
});
export const integer = (name: string, value: number, min: number, max: number, doc: string): IntParam => ({
  name,
  kind: 'int',
  default: value,
  min,
  max,
  doc,
});
export const smoothness: FloatParam = {
  name: 'k',
  kind: 'float',
  default: 0.25,
  min: 0,
  max: 10,
  doc: 'Width of the blend, in scene units.',
};

export const COLOR_PARAM: ColorParam = {
  name: 'color',
  kind: 'color',
  default: [0.8, 0.8, 0.8],
  doc: 'Linear RGB, 0…1.',
};

export function vec(params: ParamValues, name: string): Vec3 {
  return params[name] as Vec3;
}
export function num(params: ParamValues, name: string): number {
  return params[name] as number;
}

/** A primitive entry: every primitive takes a colour after its own parameters. */
export const primitive = (
  entry: Omit<PrimitiveEntry, 'kind' | 'group'> & { group?: 'primitive' | 'fractal' },
): PrimitiveEntry => ({
  kind: 'primitive',
  group: 'primitive',
  ...entry,
  params: [...entry.params, COLOR_PARAM],
});

// The contract's primitives and the paper's fractals.

import { normalize } from '../model/vec';
import { primitive } from './build';
import { direction, integer, pointVec, signed, size, sizeVec } from './params';

/**
 * Bound on |∇(height·fbm(xz/scale))| for the terrain chunk: each octave of shaders/noise/perlin.glsl
 * adds at most 0.5·PERLIN_GRADIENT_BOUND·height/scale (amplitude halves as frequency doubles).
 * The gradient of one octave of unit-gradient Perlin noise with the quintic fade peaks near
 * 2.05 (found by random search); 2.5 leaves a margin.
 */
export const PERLIN_GRADIENT_BOUND = 2.5;
export function terrainInverseLipschitz(height: number, scale: number, octaves: number): number {
  const slope = (Math.abs(height) / scale) * 0.5 * PERLIN_GRADIENT_BOUND * octaves;
  return 1 / Math.sqrt(1 + slope * slope);
}

export const PRIMITIVES = [
  primitive({
    type: 'sphere',
    exact: true,
    params: [size('radius', 1)],
    chunks: ['sdf/sphere'],
    glslFunction: 'sdSphere',
  }),
  primitive({
    type: 'box',
    exact: true,
    params: [sizeVec('halfSize', [0.5, 0.5, 0.5])],
    chunks: ['sdf/box'],
    glslFunction: 'sdBox',
  }),
  primitive({
    type: 'roundBox',
    exact: true,
    params: [sizeVec('halfSize', [0.5, 0.5, 0.5]), size('radius', 0.1)],
    chunks: ['sdf/box'],
    glslFunction: 'sdRoundBox',
  }),
  primitive({
    type: 'torus',
    exact: true,
    params: [size('majorRadius', 1), size('minorRadius', 0.25)],
    chunks: ['sdf/torus'],
    glslFunction: 'sdTorus',
  }),
  primitive({
    type: 'capsule',
    exact: true,
    params: [pointVec('a', [0, -0.5, 0]), pointVec('b', [0, 0.5, 0]), size('radius', 0.25)],
    chunks: ['sdf/capsule'],
    glslFunction: 'sdCapsule',
  }),
  primitive({
    type: 'cylinder',
    exact: true,
    params: [size('halfHeight', 0.5), size('radius', 0.5)],
    chunks: ['sdf/cylinder'],
    glslFunction: 'sdCylinder',
  }),
  primitive({
    type: 'cone',
    exact: true,
    params: [size('halfHeight', 0.5), size('bottomRadius', 0.5), size('topRadius', 0)],
    chunks: ['sdf/cone'],
    glslFunction: 'sdCone',
  }),
  primitive({
    type: 'plane',
    exact: true,
    params: [direction('normal', [0, 1, 0]), signed('offset', 0)],
    chunks: ['sdf/plane'],
    derived: {
      uniforms: [
        { name: 'normal', kind: 'vec3' },
        { name: 'offset', kind: 'float' },
      ],
      values: (params) => ({ normal: normalize(params.normal), offset: params.offset }),
    },
    glslFunction: 'sdPlane',
  }),
  primitive({
    type: 'menger',
    group: 'fractal',
    exact: false,
    params: [size('halfSize', 1), integer('iterations', 4, 0, 8)],
    chunks: ['sdf/menger'],
    glslFunction: 'sdMenger',
  }),
  primitive({
    type: 'mandelbulb',
    group: 'fractal',
    exact: false,
    params: [{ name: 'power', kind: 'float', default: 8, min: 1, max: 16 }, integer('iterations', 8, 1, 64)],
    chunks: ['sdf/mandelbulb'],
    glslFunction: 'sdMandelbulb',
  }),
  primitive({
    type: 'terrain',
    group: 'fractal',
    exact: false,
    params: [
      signed('height', 1, 100),
      {
        name: 'scale',
        kind: 'float',
        default: 1,
        min: 0.01,
        max: 1000,
        log: true,
      },
      integer('octaves', 5, 1, 12),
      integer('seed', 0, 0, 9999),
    ],
    chunks: ['sdf/terrain'],
    derived: {
      uniforms: [
        { name: 'height', kind: 'float' },
        { name: 'scale', kind: 'float' },
        { name: 'octaves', kind: 'int' },
        { name: 'seed', kind: 'int' },
        { name: 'inverseLipschitz', kind: 'float' },
      ],
      values: (params) => ({
        height: params.height,
        scale: params.scale,
        octaves: params.octaves,
        seed: params.seed,
        inverseLipschitz: terrainInverseLipschitz(params.height, params.scale, params.octaves),
      }),
    },
    glslFunction: 'sdTerrain',
  }),
];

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
    summary: 'A ball around the origin.',
    exact: true,
    params: [size('radius', 1, 'Radius.')],
    chunks: ['sdf/sphere'],
    glslFunction: 'sdSphere',
  }),
  primitive({
    type: 'box',
    summary: 'An axis-aligned box.',
    exact: true,
    params: [sizeVec('halfSize', [0.5, 0.5, 0.5], 'Half of the size on each axis.')],
    chunks: ['sdf/box'],
    glslFunction: 'sdBox',
  }),
  primitive({
    type: 'roundBox',
    summary: 'A box with rounded edges, rounded inside its size.',
    exact: true,
    params: [
      sizeVec('halfSize', [0.5, 0.5, 0.5], 'Half of the size on each axis.'),
      size('radius', 0.1, 'Radius of the edges; the shader uses at most the smallest half-size.'),
    ],
    chunks: ['sdf/box'],
    glslFunction: 'sdRoundBox',
  }),
  primitive({
    type: 'torus',
    summary: 'A ring in the xz plane.',
    exact: true,
    params: [size('majorRadius', 1, 'Radius of the ring.'), size('minorRadius', 0.25, 'Radius of the tube.')],
    chunks: ['sdf/torus'],
    glslFunction: 'sdTorus',
  }),
  primitive({
    type: 'capsule',
    summary: 'A segment from a to b, thickened.',
    exact: true,
    params: [
      pointVec('a', [0, -0.5, 0], 'One end.'),
      pointVec('b', [0, 0.5, 0], 'The other end.'),
      size('radius', 0.25, 'Thickness.'),
    ],
    chunks: ['sdf/capsule'],
    glslFunction: 'sdCapsule',
  }),
  primitive({
    type: 'cylinder',
    summary: 'A capped cylinder along y.',
    exact: true,
    params: [size('halfHeight', 0.5, 'Half of the height.'), size('radius', 0.5, 'Radius.')],
    chunks: ['sdf/cylinder'],
    glslFunction: 'sdCylinder',
  }),
  primitive({
    type: 'cone',
    summary: 'A capped cone along y.',
    exact: true,
    params: [
      size('halfHeight', 0.5, 'Half of the height.'),
      size('bottomRadius', 0.5, 'Radius at y = −halfHeight.'),
      size('topRadius', 0, 'Radius at y = +halfHeight.'),
    ],
    chunks: ['sdf/cone'],
    glslFunction: 'sdCone',
  }),
  primitive({
    type: 'plane',
    summary: 'An infinite plane: dot(p, normal) + offset.',
    exact: true,
    params: [
      direction('normal', [0, 1, 0], 'Direction the plane faces (normalised).'),
      signed('offset', 0, 'Offset along the normal.'),
    ],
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
    summary: 'The Menger sponge: a cube with square holes, level after level.',
    exact: false,
    params: [
      size('halfSize', 1, 'Half of the cube’s size.'),
      integer('iterations', 4, 0, 8, 'Levels of holes (0: the plain cube).'),
    ],
    chunks: ['sdf/menger'],
    glslFunction: 'sdMenger',
  }),
  primitive({
    type: 'mandelbulb',
    group: 'fractal',
    summary: 'The Mandelbulb fractal, within radius 1.2 of the origin.',
    exact: false,
    params: [
      { name: 'power', kind: 'float', default: 8, min: 1, max: 16, doc: 'Exponent of z → z^power + p.' },
      integer('iterations', 8, 1, 64, 'Iterations of the distance estimator.'),
    ],
    chunks: ['sdf/mandelbulb'],
    glslFunction: 'sdMandelbulb',
  }),
  primitive({
    type: 'terrain',
    group: 'fractal',
    summary: 'A mountain landscape: a Perlin fBm height field, y up.',
    exact: false,
    params: [
      signed('height', 1, 'Height of the mountains.', 100),
      {
        name: 'scale',
        kind: 'float',
        default: 1,
        min: 0.01,
        max: 1000,
        log: true,
        doc: 'Horizontal size of the features.',
      },
      integer('octaves', 5, 1, 12, 'Layers of noise, each twice as fine.'),
      integer('seed', 0, 0, 9999, 'Which landscape.'),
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

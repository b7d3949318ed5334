// Primitives from Inigo Quilez's catalogue of 3D distance functions, beyond the contract's set
// (https://iquilezles.org/articles/distfunctions/). `exact` follows the article's marks.

import { primitive } from './build';
import { angle, floats, pointVec, signed, size, sizeVec } from './params';

/**
 * Uniforms: the sine and cosine of the `angle` parameter (degrees), then the other float
 * parameters as they are.
 */
function withSinCos<const N extends string>(others: readonly N[]) {
  return {
    uniforms: floats('sinA', 'cosA', ...others),
    values: (params: { readonly angle: number } & { readonly [K in N]: number }) => {
      const radians = (params.angle * Math.PI) / 180;
      const values = { sinA: Math.sin(radians), cosA: Math.cos(radians) } as Record<N | 'sinA' | 'cosA', number>;
      for (const name of others) values[name] = params[name];
      return values;
    },
  };
}

export const MORE_PRIMITIVES = [
  primitive({
    type: 'boxFrame',
    exact: true,
    params: [sizeVec('halfSize', [0.6, 0.5, 0.4]), size('thickness', 0.1)],
    chunks: ['sdf/box-frame'],
    glslFunction: 'sdBoxFrame',
  }),
  primitive({
    type: 'cappedTorus',
    exact: true,
    params: [angle('angle', 120), size('majorRadius', 0.8), size('minorRadius', 0.2)],
    chunks: ['sdf/capped-torus'],
    derived: withSinCos(['majorRadius', 'minorRadius']),
    glslFunction: 'sdCappedTorus',
  }),
  primitive({
    type: 'link',
    exact: true,
    params: [size('halfLength', 0.3), size('majorRadius', 0.4), size('minorRadius', 0.15)],
    chunks: ['sdf/link'],
    glslFunction: 'sdLink',
  }),
  primitive({
    type: 'hexPrism',
    exact: true,
    params: [size('halfLength', 0.5), size('radius', 0.6)],
    chunks: ['sdf/hex-prism'],
    glslFunction: 'sdHexPrism',
  }),
  primitive({
    type: 'triPrism',
    exact: false,
    params: [size('halfLength', 0.5), size('radius', 0.8)],
    chunks: ['sdf/tri-prism'],
    glslFunction: 'sdTriPrism',
  }),
  primitive({
    type: 'roundCylinder',
    exact: true,
    params: [size('halfHeight', 0.5), size('radius', 0.6), size('rounding', 0.1)],
    chunks: ['sdf/round-cylinder'],
    glslFunction: 'sdRoundCylinder',
  }),
  primitive({
    type: 'roundCone',
    exact: true,
    params: [size('halfHeight', 0.5), size('bottomRadius', 0.5), size('topRadius', 0.2)],
    chunks: ['sdf/round-cone'],
    glslFunction: 'sdRoundCone',
  }),
  primitive({
    type: 'solidAngle',
    exact: true,
    params: [angle('angle', 30), size('radius', 1)],
    chunks: ['sdf/solid-angle'],
    derived: withSinCos(['radius']),
    glslFunction: 'sdSolidAngle',
  }),
  primitive({
    type: 'cutSphere',
    exact: true,
    params: [size('radius', 0.8), signed('height', -0.3)],
    chunks: ['sdf/cut-sphere'],
    glslFunction: 'sdCutSphere',
  }),
  primitive({
    type: 'cutHollowSphere',
    exact: true,
    params: [size('radius', 0.8), signed('height', 0.4), size('thickness', 0.05)],
    chunks: ['sdf/cut-sphere'],
    glslFunction: 'sdCutHollowSphere',
  }),
  primitive({
    type: 'deathStar',
    exact: true,
    params: [size('radius', 0.8), size('cutRadius', 0.5), size('cutDistance', 0.9)],
    chunks: ['sdf/death-star'],
    glslFunction: 'sdDeathStar',
  }),
  primitive({
    type: 'ellipsoid',
    exact: false,
    params: [sizeVec('radii', [0.8, 0.5, 0.4])],
    chunks: ['sdf/ellipsoid'],
    glslFunction: 'sdEllipsoid',
  }),
  primitive({
    type: 'octahedron',
    exact: true,
    params: [size('size', 0.9)],
    chunks: ['sdf/octahedron'],
    glslFunction: 'sdOctahedron',
  }),
  primitive({
    type: 'pyramid',
    exact: true,
    params: [size('base', 1), size('height', 1)],
    chunks: ['sdf/pyramid'],
    glslFunction: 'sdPyramid',
  }),
  primitive({
    type: 'rhombus',
    exact: true,
    params: [size('halfWidth', 0.8), size('halfDepth', 0.5), size('halfHeight', 0.1), size('radius', 0.05)],
    chunks: ['sdf/rhombus'],
    glslFunction: 'sdRhombus',
  }),
  primitive({
    type: 'vesica',
    exact: true,
    params: [size('halfLength', 0.9), size('halfWidth', 0.4)],
    chunks: ['sdf/vesica'],
    glslFunction: 'sdVesica',
  }),
  primitive({
    type: 'infiniteCylinder',
    exact: true,
    params: [size('radius', 0.5)],
    chunks: ['sdf/infinite'],
    glslFunction: 'sdInfiniteCylinder',
  }),
  primitive({
    type: 'infiniteCone',
    exact: true,
    params: [angle('angle', 30)],
    chunks: ['sdf/infinite'],
    derived: withSinCos([]),
    glslFunction: 'sdInfiniteCone',
  }),
  primitive({
    type: 'triangle',
    exact: true,
    params: [pointVec('a', [-0.8, -0.6, 0]), pointVec('b', [0.8, -0.6, 0]), pointVec('c', [0, 0.8, 0])],
    chunks: ['sdf/triangle'],
    glslFunction: 'udTriangle',
  }),
  primitive({
    type: 'quad',
    exact: true,
    params: [
      pointVec('a', [-0.7, -0.7, 0]),
      pointVec('b', [0.7, -0.7, 0]),
      pointVec('c', [0.7, 0.7, 0]),
      pointVec('d', [-0.7, 0.7, 0]),
    ],
    chunks: ['sdf/triangle'],
    glslFunction: 'udQuad',
  }),
  primitive({
    type: 'horseshoe',
    exact: true,
    params: [
      angle('angle', 120),
      size('radius', 0.6),
      size('legLength', 0.4),
      size('halfWidth', 0.1),
      size('halfDepth', 0.15),
    ],
    chunks: ['sdf/horseshoe'],
    derived: withSinCos(['radius', 'legLength', 'halfWidth', 'halfDepth']),
    distance: (p, u) =>
      `sdHorseshoe(${p}, ${u.sinA}, ${u.cosA}, ${u.radius}, ${u.legLength}, vec2(${u.halfWidth}, ${u.halfDepth}))`,
  }),
];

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
    summary: 'The twelve edges of a box, as square bars.',
    exact: true,
    params: [
      sizeVec('halfSize', [0.6, 0.5, 0.4], 'Half of the outer size on each axis.'),
      size('thickness', 0.1, 'Width of the bars (at most the smallest half-size).'),
    ],
    chunks: ['sdf/box-frame'],
    glslFunction: 'sdBoxFrame',
  }),
  primitive({
    type: 'cappedTorus',
    summary: 'An arc of a torus in the xy plane, open at the bottom.',
    exact: true,
    params: [
      angle('angle', 120, 'How far the arc reaches either side of +y, in degrees.'),
      size('majorRadius', 0.8, 'Radius of the ring.'),
      size('minorRadius', 0.2, 'Radius of the tube.'),
    ],
    chunks: ['sdf/capped-torus'],
    derived: withSinCos(['majorRadius', 'minorRadius']),
    glslFunction: 'sdCappedTorus',
  }),
  primitive({
    type: 'link',
    summary: 'A chain link: a ring in the xy plane stretched along y.',
    exact: true,
    params: [
      size('halfLength', 0.3, 'Half of the straight part along y.'),
      size('majorRadius', 0.4, 'Radius of the round ends.'),
      size('minorRadius', 0.15, 'Radius of the tube.'),
    ],
    chunks: ['sdf/link'],
    glslFunction: 'sdLink',
  }),
  primitive({
    type: 'hexPrism',
    summary: 'A hexagonal prism along z, flat sides up and down.',
    exact: true,
    params: [
      size('halfLength', 0.5, 'Half of the length along z.'),
      size('radius', 0.6, 'Distance from the axis to the flat sides.'),
    ],
    chunks: ['sdf/hex-prism'],
    glslFunction: 'sdHexPrism',
  }),
  primitive({
    type: 'triPrism',
    summary: 'An equilateral triangular prism along z, one corner up.',
    exact: false,
    params: [
      size('halfLength', 0.5, 'Half of the length along z.'),
      size('radius', 0.8, 'Distance from the axis to the corners.'),
    ],
    chunks: ['sdf/tri-prism'],
    glslFunction: 'sdTriPrism',
  }),
  primitive({
    type: 'roundCylinder',
    summary: 'A capped cylinder along y with rounded rims, rounded inside its size.',
    exact: true,
    params: [
      size('halfHeight', 0.5, 'Half of the height.'),
      size('radius', 0.6, 'Radius.'),
      size('rounding', 0.1, 'Radius of the rims (at most the radius and the half-height).'),
    ],
    chunks: ['sdf/round-cylinder'],
    glslFunction: 'sdRoundCylinder',
  }),
  primitive({
    type: 'roundCone',
    summary: 'Two balls on the y axis and the cone that wraps them.',
    exact: true,
    params: [
      size('halfHeight', 0.5, 'Half of the distance between the balls’ centres.'),
      size('bottomRadius', 0.5, 'Radius of the ball at y = −halfHeight.'),
      size('topRadius', 0.2, 'Radius of the ball at y = +halfHeight.'),
    ],
    chunks: ['sdf/round-cone'],
    glslFunction: 'sdRoundCone',
  }),
  primitive({
    type: 'solidAngle',
    summary: 'A cone from the origin up +y, capped by a ball: an ice-cream cone.',
    exact: true,
    params: [
      angle('angle', 30, 'Half-angle of the cone, in degrees.'),
      size('radius', 1, 'Radius of the ball that caps it.'),
    ],
    chunks: ['sdf/solid-angle'],
    derived: withSinCos(['radius']),
    glslFunction: 'sdSolidAngle',
  }),
  primitive({
    type: 'cutSphere',
    summary: 'A ball with everything below a horizontal plane cut off.',
    exact: true,
    params: [
      size('radius', 0.8, 'Radius of the ball.'),
      signed('height', -0.3, 'Height of the cut (clamped to ±radius); the part above it stays.'),
    ],
    chunks: ['sdf/cut-sphere'],
    glslFunction: 'sdCutSphere',
  }),
  primitive({
    type: 'cutHollowSphere',
    summary: 'A bowl: the part of a spherical shell below a horizontal plane.',
    exact: true,
    params: [
      size('radius', 0.8, 'Radius of the sphere.'),
      signed('height', 0.4, 'Height of the rim (clamped to ±radius); the part below it stays.'),
      size('thickness', 0.05, 'Half of the thickness of the shell.'),
    ],
    chunks: ['sdf/cut-sphere'],
    glslFunction: 'sdCutHollowSphere',
  }),
  primitive({
    type: 'deathStar',
    summary: 'A ball with a smaller ball scooped out of its +x side.',
    exact: true,
    params: [
      size('radius', 0.8, 'Radius of the ball.'),
      size('cutRadius', 0.5, 'Radius of the ball carved out.'),
      size('cutDistance', 0.9, 'Distance from the centre to the carved ball’s centre, along +x.'),
    ],
    chunks: ['sdf/death-star'],
    glslFunction: 'sdDeathStar',
  }),
  primitive({
    type: 'ellipsoid',
    summary: 'An axis-aligned ellipsoid.',
    exact: false,
    params: [sizeVec('radii', [0.8, 0.5, 0.4], 'Semi-axis on each axis.')],
    chunks: ['sdf/ellipsoid'],
    glslFunction: 'sdEllipsoid',
  }),
  primitive({
    type: 'octahedron',
    summary: 'A regular octahedron, corners on the axes.',
    exact: true,
    params: [size('size', 0.9, 'Distance from the centre to each corner.')],
    chunks: ['sdf/octahedron'],
    glslFunction: 'sdOctahedron',
  }),
  primitive({
    type: 'pyramid',
    summary: 'A square pyramid standing on the xz plane, centred on the origin.',
    exact: true,
    params: [
      size('base', 1, 'Side of the square base, at y = −height/2.'),
      size('height', 1, 'Height from the base to the apex.'),
    ],
    chunks: ['sdf/pyramid'],
    glslFunction: 'sdPyramid',
  }),
  primitive({
    type: 'rhombus',
    summary: 'A rounded rhombic slab in the xz plane.',
    exact: true,
    params: [
      size('halfWidth', 0.8, 'Half of the diagonal along x.'),
      size('halfDepth', 0.5, 'Half of the diagonal along z.'),
      size('halfHeight', 0.1, 'Half of the thickness along y.'),
      size('radius', 0.05, 'How much the rhombus grows, rounding its corners.'),
    ],
    chunks: ['sdf/rhombus'],
    glslFunction: 'sdRhombus',
  }),
  primitive({
    type: 'vesica',
    summary: 'A pointed lens turned about the y axis, like a lemon.',
    exact: true,
    params: [
      size('halfLength', 0.9, 'Distance from the centre to each tip, along y.'),
      size('halfWidth', 0.4, 'Radius at the middle (at most halfLength).'),
    ],
    chunks: ['sdf/vesica'],
    glslFunction: 'sdVesica',
  }),
  primitive({
    type: 'infiniteCylinder',
    summary: 'A cylinder along the y axis, endless both ways.',
    exact: true,
    params: [size('radius', 0.5, 'Radius.')],
    chunks: ['sdf/infinite'],
    glslFunction: 'sdInfiniteCylinder',
  }),
  primitive({
    type: 'infiniteCone',
    summary: 'An endless cone, apex at the origin, opening down −y.',
    exact: true,
    params: [angle('angle', 30, 'Half-angle of the cone, in degrees.')],
    chunks: ['sdf/infinite'],
    derived: withSinCos([]),
    glslFunction: 'sdInfiniteCone',
  }),
  primitive({
    type: 'triangle',
    summary: 'A flat triangle with corners a, b, c (a surface, no inside).',
    exact: true,
    params: [
      pointVec('a', [-0.8, -0.6, 0], 'First corner.'),
      pointVec('b', [0.8, -0.6, 0], 'Second corner.'),
      pointVec('c', [0, 0.8, 0], 'Third corner.'),
    ],
    chunks: ['sdf/triangle'],
    glslFunction: 'udTriangle',
  }),
  primitive({
    type: 'quad',
    summary: 'A flat quadrilateral a, b, c, d (a surface, no inside); exact when planar and convex.',
    exact: true,
    params: [
      pointVec('a', [-0.7, -0.7, 0], 'First corner.'),
      pointVec('b', [0.7, -0.7, 0], 'Second corner.'),
      pointVec('c', [0.7, 0.7, 0], 'Third corner.'),
      pointVec('d', [-0.7, 0.7, 0], 'Fourth corner (in the plane of the others, keeping the quad convex).'),
    ],
    chunks: ['sdf/triangle'],
    glslFunction: 'udQuad',
  }),
  primitive({
    type: 'horseshoe',
    summary: 'A horseshoe in the xy plane: an arc open at the top, with straight legs.',
    exact: true,
    params: [
      angle('angle', 120, 'How far the arc reaches either side of −y, in degrees.'),
      size('radius', 0.6, 'Radius of the arc’s centre line.'),
      size('legLength', 0.4, 'Length of each straight leg.'),
      size('halfWidth', 0.1, 'Half of the bar’s width in the xy plane (keep the bars apart).'),
      size('halfDepth', 0.15, 'Half of the bar’s depth along z.'),
    ],
    chunks: ['sdf/horseshoe'],
    derived: withSinCos(['radius', 'legLength', 'halfWidth', 'halfDepth']),
    distance: (p, u) =>
      `sdHorseshoe(${p}, ${u.sinA}, ${u.cosA}, ${u.radius}, ${u.legLength}, vec2(${u.halfWidth}, ${u.halfDepth}))`,
  }),
];

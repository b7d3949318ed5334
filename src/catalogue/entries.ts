import type { Vec3 } from '../scene/types';
import { normalize } from '../scene/vec';
import { FORMULA_ENTRIES } from './formula';
import { MORE_PRIMITIVES } from './more-primitives';
import { direction, integer, num, pointVec, primitive, signed, size, sizeVec, smoothness, vec } from './params';
import type { CatalogueEntry, CombineEntry, ModifierEntry, PrimitiveEntry } from './types';

/**
 * Rows of the inverse of the rotation by `degrees` about `axis` (right-hand rule,
 * Rodrigues' formula): multiplying the point by them turns space back, so the child turns.
 */
export function inverseRotationRows(axis: Vec3, degrees: number): [Vec3, Vec3, Vec3] {
  const [x, y, z] = normalize(axis);
  const angle = (degrees * Math.PI) / 180;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const t = 1 - c;
  // R = c·I + s·[k]× + t·k kᵀ; its inverse is its transpose, whose rows are R's columns.
  return [
    [t * x * x + c, t * x * y + s * z, t * x * z - s * y],
    [t * x * y - s * z, t * y * y + c, t * y * z + s * x],
    [t * x * z + s * y, t * y * z - s * x, t * z * z + c],
  ];
}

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

const primitives: PrimitiveEntry[] = [
  primitive({
    type: 'sphere',
    summary: 'A ball around the origin.',
    exact: true,
    params: [size('radius', 1, 'Radius.')],
    chunks: ['sdf/sphere'],
    distance: (p, u) => `sdSphere(${p}, ${u.radius})`,
  }),
  primitive({
    type: 'box',
    summary: 'An axis-aligned box.',
    exact: true,
    params: [sizeVec('halfSize', [0.5, 0.5, 0.5], 'Half of the size on each axis.')],
    chunks: ['sdf/box'],
    distance: (p, u) => `sdBox(${p}, ${u.halfSize})`,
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
    distance: (p, u) => `sdRoundBox(${p}, ${u.halfSize}, ${u.radius})`,
  }),
  primitive({
    type: 'torus',
    summary: 'A ring in the xz plane.',
    exact: true,
    params: [size('majorRadius', 1, 'Radius of the ring.'), size('minorRadius', 0.25, 'Radius of the tube.')],
    chunks: ['sdf/torus'],
    distance: (p, u) => `sdTorus(${p}, ${u.majorRadius}, ${u.minorRadius})`,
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
    distance: (p, u) => `sdCapsule(${p}, ${u.a}, ${u.b}, ${u.radius})`,
  }),
  primitive({
    type: 'cylinder',
    summary: 'A capped cylinder along y.',
    exact: true,
    params: [size('halfHeight', 0.5, 'Half of the height.'), size('radius', 0.5, 'Radius.')],
    chunks: ['sdf/cylinder'],
    distance: (p, u) => `sdCylinder(${p}, ${u.halfHeight}, ${u.radius})`,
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
    distance: (p, u) => `sdCone(${p}, ${u.halfHeight}, ${u.bottomRadius}, ${u.topRadius})`,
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
      values: (params) => ({ normal: normalize(vec(params, 'normal')), offset: num(params, 'offset') }),
    },
    distance: (p, u) => `sdPlane(${p}, ${u.normal}, ${u.offset})`,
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
    chunks: ['sdf/box', 'sdf/menger'],
    distance: (p, u) => `sdMenger(${p}, ${u.halfSize}, ${u.iterations})`,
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
    distance: (p, u) => `sdMandelbulb(${p}, ${u.power}, ${u.iterations})`,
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
    chunks: ['noise/perlin', 'sdf/terrain'],
    derived: {
      uniforms: [
        { name: 'height', kind: 'float' },
        { name: 'scale', kind: 'float' },
        { name: 'octaves', kind: 'int' },
        { name: 'seed', kind: 'int' },
        { name: 'inverseLipschitz', kind: 'float' },
      ],
      values: (params) => ({
        height: num(params, 'height'),
        scale: num(params, 'scale'),
        octaves: num(params, 'octaves'),
        seed: num(params, 'seed'),
        inverseLipschitz: terrainInverseLipschitz(num(params, 'height'), num(params, 'scale'), num(params, 'octaves')),
      }),
    },
    distance: (p, u) => `sdTerrain(${p}, ${u.height}, ${u.scale}, ${u.octaves}, ${u.seed}, ${u.inverseLipschitz})`,
  }),
];

/** 1 on each axis the name lists ("xz" → [1, 0, 1]). */
function axisMask(axes: string): Vec3 {
  return [axes.includes('x') ? 1 : 0, axes.includes('y') ? 1 : 0, axes.includes('z') ? 1 : 0];
}

const modifier = (entry: Omit<ModifierEntry, 'kind'>): ModifierEntry => ({ kind: 'modifier', ...entry });

const modifiers: ModifierEntry[] = [
  modifier({
    type: 'translate',
    group: 'transform',
    summary: 'Moves the child by offset.',
    exact: true,
    params: [pointVec('offset', [0, 0, 0], 'How far to move.')],
    chunks: [],
    point: (p, u) => `${p} - ${u.offset}`,
  }),
  modifier({
    type: 'rotate',
    group: 'transform',
    summary: 'Turns the child about an axis through the origin (right-hand rule).',
    exact: true,
    params: [
      direction('axis', [0, 1, 0], 'Axis of the turn.'),
      { name: 'angle', kind: 'float', default: 0, min: -360, max: 360, doc: 'Angle in degrees.' },
    ],
    chunks: [],
    derived: {
      uniforms: [
        { name: 'row0', kind: 'vec3' },
        { name: 'row1', kind: 'vec3' },
        { name: 'row2', kind: 'vec3' },
      ],
      values: (params) => {
        const [row0, row1, row2] = inverseRotationRows(vec(params, 'axis'), num(params, 'angle'));
        return { row0, row1, row2 };
      },
    },
    point: (p, u) => `vec3(dot(${u.row0}, ${p}), dot(${u.row1}, ${p}), dot(${u.row2}, ${p}))`,
  }),
  modifier({
    type: 'scale',
    group: 'transform',
    summary: 'Scales the child uniformly.',
    exact: true,
    params: [{ name: 'factor', kind: 'float', default: 1, min: 0.001, max: 1000, log: true, doc: 'Scale factor.' }],
    chunks: [],
    point: (p, u) => `${p} / ${u.factor}`,
    distance: (d, _p, u) => `${d} * ${u.factor}`,
  }),
  modifier({
    type: 'round',
    group: 'modifier',
    summary: 'Grows the child by radius, rounding its edges.',
    exact: true,
    params: [size('radius', 0.1, 'How much to grow.')],
    chunks: [],
    distance: (d, _p, u) => `${d} - ${u.radius}`,
  }),
  modifier({
    type: 'onion',
    group: 'modifier',
    summary: 'A shell of the given thickness around the child’s surface.',
    exact: true,
    params: [size('thickness', 0.05, 'Thickness of the shell.')],
    chunks: [],
    distance: (d, _p, u) => `abs(${d}) - ${u.thickness}`,
  }),
  modifier({
    type: 'mirror',
    group: 'modifier',
    summary: 'The child and its mirror image across a plane through the origin.',
    exact: true,
    params: [
      {
        name: 'axis',
        kind: 'enum',
        default: 'x',
        options: ['x', 'y', 'z'],
        doc: 'Axis that the mirror plane is perpendicular to.',
      },
    ],
    chunks: [],
    derived: {
      uniforms: [{ name: 'mask', kind: 'vec3' }],
      values: (params) => ({ mask: axisMask(params.axis as string) }),
    },
    point: (p, u) => `mix(${p}, abs(${p}), ${u.mask})`,
  }),
  modifier({
    type: 'symmetry',
    group: 'modifier',
    summary: 'Mirrors the child across several planes through the origin at once.',
    exact: true,
    params: [
      {
        name: 'axes',
        kind: 'enum',
        default: 'xz',
        options: ['x', 'y', 'z', 'xy', 'xz', 'yz', 'xyz'],
        doc: 'Axes whose sign no longer matters.',
      },
    ],
    chunks: [],
    derived: {
      uniforms: [{ name: 'mask', kind: 'vec3' }],
      values: (params) => ({ mask: axisMask(params.axes as string) }),
    },
    point: (p, u) => `mix(${p}, abs(${p}), ${u.mask})`,
  }),
  modifier({
    type: 'polarRepeat',
    group: 'repeat',
    summary: 'Copies of the child around the y axis, like the spokes of a wheel.',
    exact: true,
    params: [integer('count', 6, 1, 128, 'Copies around the axis.')],
    chunks: ['ops/repeat'],
    point: (p, u) => `opPolarRepeat(${p}, float(${u.count}))`,
  }),
  modifier({
    type: 'repeat',
    group: 'repeat',
    summary: 'Repeats the child forever on a grid.',
    exact: true,
    params: [sizeVec('period', [2, 2, 2], 'Grid spacing on each axis; 0: no repetition there.')],
    chunks: ['ops/repeat'],
    point: (p, u) => `opRepeat(${p}, ${u.period})`,
  }),
  modifier({
    type: 'repeatLimited',
    group: 'repeat',
    summary: 'Copies −count…count of the child on each axis.',
    exact: true,
    params: [
      sizeVec('period', [2, 2, 2], 'Grid spacing on each axis; 0: no repetition there.'),
      {
        name: 'count',
        kind: 'vec3',
        default: [1, 1, 1],
        min: 0,
        max: 100,
        integer: true,
        doc: 'Copies on each side of the origin (whole numbers).',
      },
    ],
    chunks: ['ops/repeat'],
    point: (p, u) => `opRepeatLimited(${p}, ${u.period}, ${u.count})`,
  }),
  modifier({
    type: 'twist',
    group: 'modifier',
    summary: 'Twists the child about the y axis.',
    exact: false,
    params: [signed('rate', 1, 'Radians of turn per unit along y.', 100)],
    chunks: ['ops/deform'],
    point: (p, u) => `opTwist(${p}, ${u.rate})`,
  }),
  modifier({
    type: 'bend',
    group: 'modifier',
    summary: 'Bends the child along the x axis.',
    exact: false,
    params: [signed('rate', 1, 'Radians of turn per unit along x.', 100)],
    chunks: ['ops/deform'],
    point: (p, u) => `opBend(${p}, ${u.rate})`,
  }),
  modifier({
    type: 'elongate',
    group: 'modifier',
    summary: 'Stretches the child by cutting it at the origin and inserting amount.',
    exact: true,
    params: [sizeVec('amount', [0, 0, 0], 'Half of the length inserted on each axis.')],
    chunks: [],
    point: (p, u) => `${p} - clamp(${p}, -${u.amount}, ${u.amount})`,
  }),
  modifier({
    type: 'displace',
    group: 'modifier',
    summary: 'Ripples on the child’s surface: sin(fx)·sin(fy)·sin(fz).',
    exact: false,
    params: [signed('amplitude', 0.1, 'Height of the ripples.', 100), size('frequency', 5, 'Ripples per 2π units.')],
    chunks: ['ops/displace'],
    distance: (d, p, u) => `opDisplace(${d}, ${p}, ${u.amplitude}, ${u.frequency})`,
  }),
];

const combiner = (entry: Omit<CombineEntry, 'kind' | 'group'>): CombineEntry => ({
  kind: 'combine',
  group: 'combine',
  ...entry,
});

const combiners: CombineEntry[] = [
  combiner({
    type: 'union',
    summary: 'All children together.',
    minChildren: 1,
    params: [],
    chunks: ['ops/boolean'],
    combine: (a, b) => `opUnion(${a}, ${b})`,
  }),
  combiner({
    type: 'intersection',
    summary: 'Only where all children overlap.',
    minChildren: 1,
    params: [],
    chunks: ['ops/boolean'],
    combine: (a, b) => `opIntersection(${a}, ${b})`,
  }),
  combiner({
    type: 'subtraction',
    summary: 'The first child minus all the others.',
    minChildren: 2,
    params: [],
    chunks: ['ops/boolean'],
    combine: (a, b) => `opSubtraction(${a}, ${b})`,
  }),
  combiner({
    type: 'xor',
    summary: 'Where exactly one child is: overlaps are cut away.',
    minChildren: 1,
    params: [],
    chunks: ['ops/boolean'],
    combine: (a, b) => `opXor(${a}, ${b})`,
  }),
  combiner({
    type: 'chamferUnion',
    summary: 'A union with a 45° chamfer along the seam (hg_sdf).',
    minChildren: 1,
    params: [size('radius', 0.2, 'Width of the chamfer.')],
    chunks: ['ops/blend'],
    combine: (a, b, u) => `opChamferUnion(${a}, ${b}, ${u.radius})`,
  }),
  combiner({
    type: 'chamferIntersection',
    summary: 'An intersection with a 45° chamfer along the seam (hg_sdf).',
    minChildren: 1,
    params: [size('radius', 0.2, 'Width of the chamfer.')],
    chunks: ['ops/blend'],
    combine: (a, b, u) => `opChamferIntersection(${a}, ${b}, ${u.radius})`,
  }),
  combiner({
    type: 'stairsUnion',
    summary: 'A union whose seam is a flight of steps (hg_sdf).',
    minChildren: 1,
    params: [size('radius', 0.3, 'Width of the stairs.'), integer('steps', 4, 1, 32, 'Number of steps.')],
    chunks: ['ops/blend'],
    combine: (a, b, u) => `opStairsUnion(${a}, ${b}, ${u.radius}, float(${u.steps}))`,
  }),
  combiner({
    type: 'roundUnion',
    summary: 'A union with a circular fillet in the seam (hg_sdf).',
    minChildren: 1,
    params: [size('radius', 0.2, 'Radius of the fillet.')],
    chunks: ['ops/blend'],
    combine: (a, b, u) => `opRoundUnion(${a}, ${b}, ${u.radius})`,
  }),
  combiner({
    type: 'smoothUnion',
    summary: 'A union that melts the children together.',
    minChildren: 1,
    params: [smoothness],
    chunks: ['ops/smooth'],
    combine: (a, b, u) => `opSmoothUnion(${a}, ${b}, ${u.k})`,
  }),
  combiner({
    type: 'smoothIntersection',
    summary: 'An intersection with rounded seams.',
    minChildren: 1,
    params: [smoothness],
    chunks: ['ops/smooth'],
    combine: (a, b, u) => `opSmoothIntersection(${a}, ${b}, ${u.k})`,
  }),
  combiner({
    type: 'smoothSubtraction',
    summary: 'A subtraction with rounded seams.',
    minChildren: 2,
    params: [smoothness],
    chunks: ['ops/smooth'],
    combine: (a, b, u) => `opSmoothSubtraction(${a}, ${b}, ${u.k})`,
  }),
];

export const CATALOGUE: readonly CatalogueEntry[] = [
  ...primitives,
  ...MORE_PRIMITIVES,
  ...modifiers,
  ...combiners,
  ...FORMULA_ENTRIES,
];

const byType = new Map(CATALOGUE.map((entry) => [entry.type, entry]));

export function catalogueEntry(type: string): CatalogueEntry | undefined {
  return byType.get(type);
}

/** Children an entry takes: primitives none, modifiers exactly one, combiners minChildren or more. */
export function childRange(entry: CatalogueEntry): { min: number; max: number } {
  if (entry.kind === 'primitive') return { min: 0, max: 0 };
  if (entry.kind === 'modifier') return { min: 1, max: 1 };
  return { min: entry.minChildren, max: Infinity };
}

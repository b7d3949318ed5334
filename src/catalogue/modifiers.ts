// Transforms, modifiers and repeats: nodes of one child that map its point or its distance.

import type { Vec3 } from '../model/types';
import { add, type Mat3, rotate, rotationMatrix, scale, transpose } from '../model/vec';
import { modifier } from './build';
import { direction, integer, pointVec, signed, size, sizeVec } from './params';

/** Rows of the inverse of the rotation by `degrees` about `axis`: multiplying the point by them turns space back, so the child turns. */
export function inverseRotationRows(axis: Vec3, degrees: number): Mat3 {
  return transpose(rotationMatrix(axis, (degrees * Math.PI) / 180));
}

/** 1 on each axis the name lists ("xz" → [1, 0, 1]). */
function axisMask(axes: string): Vec3 {
  return [axes.includes('x') ? 1 : 0, axes.includes('y') ? 1 : 0, axes.includes('z') ? 1 : 0];
}

export const MODIFIERS = [
  modifier({
    type: 'translate',
    group: 'transform',
    summary: 'Moves the child by offset.',
    exact: true,
    params: [pointVec('offset', [0, 0, 0], 'How far to move.')],
    chunks: [],
    point: (p, u) => `${p} - ${u.offset}`,
    placeChild: (params, { point, size }) => ({ point: add(point, params.offset), size }),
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
        const [row0, row1, row2] = inverseRotationRows(params.axis, params.angle);
        return { row0, row1, row2 };
      },
    },
    point: (p, u) => `vec3(dot(${u.row0}, ${p}), dot(${u.row1}, ${p}), dot(${u.row2}, ${p}))`,
    placeChild: (params, { point, size }) => ({
      point: rotate(point, params.axis, (params.angle * Math.PI) / 180),
      size,
    }),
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
    placeChild: (params, { point, size }) => ({
      point: scale(point, params.factor),
      size: size * params.factor,
    }),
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
      values: (params) => ({ mask: axisMask(params.axis) }),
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
      values: (params) => ({ mask: axisMask(params.axes) }),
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

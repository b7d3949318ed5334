// Combiners: nodes that fold their children's distances (and colours) into one.

import { combiner } from './build';
import { integer, size, smoothness } from './params';

export const COMBINERS = [
  combiner({
    type: 'union',
    minChildren: 1,
    params: [],
    chunks: ['ops/boolean'],
    combine: (a, b) => `opUnion(${a}, ${b})`,
  }),
  combiner({
    type: 'intersection',
    minChildren: 1,
    params: [],
    chunks: ['ops/boolean'],
    combine: (a, b) => `opIntersection(${a}, ${b})`,
  }),
  combiner({
    type: 'subtraction',
    minChildren: 2,
    params: [],
    chunks: ['ops/boolean'],
    combine: (a, b) => `opSubtraction(${a}, ${b})`,
  }),
  combiner({
    type: 'xor',
    minChildren: 1,
    params: [],
    chunks: ['ops/boolean'],
    combine: (a, b) => `opXor(${a}, ${b})`,
  }),
  combiner({
    type: 'chamferUnion',
    minChildren: 1,
    params: [size('radius', 0.2)],
    chunks: ['ops/blend'],
    combine: (a, b, u) => `opChamferUnion(${a}, ${b}, ${u.radius})`,
  }),
  combiner({
    type: 'chamferIntersection',
    minChildren: 1,
    params: [size('radius', 0.2)],
    chunks: ['ops/blend'],
    combine: (a, b, u) => `opChamferIntersection(${a}, ${b}, ${u.radius})`,
  }),
  combiner({
    type: 'stairsUnion',
    minChildren: 1,
    params: [size('radius', 0.3), integer('steps', 4, 1, 32)],
    chunks: ['ops/blend'],
    combine: (a, b, u) => `opStairsUnion(${a}, ${b}, ${u.radius}, float(${u.steps}))`,
  }),
  combiner({
    type: 'roundUnion',
    minChildren: 1,
    params: [size('radius', 0.2)],
    chunks: ['ops/blend'],
    combine: (a, b, u) => `opRoundUnion(${a}, ${b}, ${u.radius})`,
  }),
  combiner({
    type: 'smoothUnion',
    minChildren: 1,
    params: [smoothness],
    chunks: ['ops/smooth'],
    combine: (a, b, u) => `opSmoothUnion(${a}, ${b}, ${u.k})`,
  }),
  combiner({
    type: 'smoothIntersection',
    minChildren: 1,
    params: [smoothness],
    chunks: ['ops/smooth'],
    combine: (a, b, u) => `opSmoothIntersection(${a}, ${b}, ${u.k})`,
  }),
  combiner({
    type: 'smoothSubtraction',
    minChildren: 2,
    params: [smoothness],
    chunks: ['ops/smooth'],
    combine: (a, b, u) => `opSmoothSubtraction(${a}, ${b}, ${u.k})`,
  }),
];

// Combiners: nodes that fold their children's distances (and colours) into one.

import { combiner } from './build';
import { integer, size, smoothness } from './params';
import type { CombineEntry } from './types';

export const COMBINERS: CombineEntry[] = [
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

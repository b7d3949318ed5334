// Scenes that exercise each modifier and combiner of the catalogue, shared by the float64
// property tests (Vitest) and the GPU checks (the browser's probe pass). Children are chosen
// so that the shader's cell, sector and side shortcuts agree with the references' geometry:
// what a mirror keeps lies on one side, what repeats fits inside its cell.

import type { SceneNode } from '../../src/model/types';
import { parseScene } from '../../src/scene/parse';

type NodeDocument = Record<string, unknown>;

export interface OperatorCase {
  /** Names the case in messages and seeds its points. */
  name: string;
  type: string;
  root: NodeDocument;
  /** Points are drawn from [−extent, extent]³. */
  extent: number;
}

const translate = (offset: number[], child: NodeDocument): NodeDocument => ({
  type: 'translate',
  offset,
  children: [child],
});
const box = (halfSize: number[], color = [0.2, 0.6, 0.9]): NodeDocument => ({ type: 'box', halfSize, color });
const sphere = (radius: number, color = [0.9, 0.4, 0.2]): NodeDocument => ({ type: 'sphere', radius, color });

/** Three children, so that folding left to right (and the order of a subtraction) shows. */
const COMBINED = [
  sphere(0.7),
  translate([0.5, 0.3, -0.3], box([0.4, 0.4, 0.4], [0.2, 0.8, 0.4])),
  translate([-0.4, -0.2, 0.3], { type: 'torus', majorRadius: 0.5, minorRadius: 0.15, color: [0.9, 0.9, 0.2] }),
];
/** Pre-order indices of COMBINED's primitives under a combiner at the root. */
export const COMBINED_PRIMITIVES = [1, 3, 5];

/** An off-centre, unequal box: a turn, a twist or a stretch of it shows in its distances. */
const LOPSIDED = translate([0.3, 0.2, 0.1], box([0.5, 0.35, 0.25]));
/** Wholly in the octant x, y, z > 0, which is what mirror and symmetry keep. */
const IN_POSITIVE_OCTANT = translate([0.9, 0.7, 0.6], box([0.4, 0.3, 0.25]));

const modifier = (name: string, type: string, params: NodeDocument, child = LOPSIDED, extent = 2): OperatorCase => ({
  name,
  type,
  root: { type, ...params, children: [child] },
  extent,
});
const combiner = (type: string, params: NodeDocument = {}): OperatorCase => ({
  name: type,
  type,
  root: { type, ...params, children: COMBINED },
  extent: 2,
});

export const REPEAT_PERIOD = [2, 0, 1.5];
export const SMOOTHNESS = 0.3;
export const POLAR_COUNT = 5;

export const OPERATOR_CASES: readonly OperatorCase[] = [
  modifier('translate', 'translate', { offset: [0.4, -0.3, 0.7] }),
  // The contract's example: +90° about y takes +x to −z.
  modifier('rotate +90° about y', 'rotate', { axis: [0, 1, 0], angle: 90 }, translate([1, 0, 0], sphere(0.25))),
  modifier('rotate about a tilted axis', 'rotate', { axis: [1, 2, -0.5], angle: 70 }),
  modifier('rotate backwards about z', 'rotate', { axis: [0, 0, 1], angle: -130 }),
  modifier('scale', 'scale', { factor: 1.7 }),
  modifier('round', 'round', { radius: 0.1 }),
  modifier('onion', 'onion', { thickness: 0.05 }),
  modifier('mirror across x', 'mirror', { axis: 'x' }, IN_POSITIVE_OCTANT),
  modifier('mirror across y', 'mirror', { axis: 'y' }, IN_POSITIVE_OCTANT),
  modifier('mirror across z', 'mirror', { axis: 'z' }, IN_POSITIVE_OCTANT),
  modifier('symmetry in x and z', 'symmetry', { axes: 'xz' }, IN_POSITIVE_OCTANT),
  modifier('symmetry in x, y and z', 'symmetry', { axes: 'xyz' }, IN_POSITIVE_OCTANT),
  modifier('polarRepeat', 'polarRepeat', { count: POLAR_COUNT }, translate([1, 0.1, 0], sphere(0.3))),
  modifier('repeat', 'repeat', { period: REPEAT_PERIOD }, box([0.5, 0.4, 0.3]), 4),
  modifier('repeatLimited', 'repeatLimited', { period: [1.5, 1.5, 2], count: [1, 2, 0] }, box([0.4, 0.3, 0.5]), 4),
  modifier('twist', 'twist', { rate: 1.3 }, translate([0.2, 0, 0.1], box([0.5, 0.8, 0.3]))),
  modifier('bend', 'bend', { rate: 0.8 }, translate([0, 0.2, 0.1], box([0.9, 0.2, 0.3]))),
  modifier('elongate', 'elongate', { amount: [0.3, 0, 0.2] }),
  modifier('displace', 'displace', { amplitude: 0.1, frequency: 5 }),
  combiner('union'),
  combiner('intersection'),
  combiner('subtraction'),
  combiner('xor'),
  combiner('chamferUnion', { radius: 0.2 }),
  combiner('chamferIntersection', { radius: 0.2 }),
  combiner('stairsUnion', { radius: 0.3, steps: 4 }),
  combiner('roundUnion', { radius: 0.2 }),
  combiner('smoothUnion', { k: SMOOTHNESS }),
  combiner('smoothIntersection', { k: SMOOTHNESS }),
  combiner('smoothSubtraction', { k: SMOOTHNESS }),
];

/** The case's document, as a link would carry it; flat, the mode with the least code to compile. */
export function caseDocument(operatorCase: OperatorCase) {
  return {
    version: 1,
    title: `operator: ${operatorCase.name}`,
    render: { mode: 'flat' },
    root: operatorCase.root,
  } as const;
}

/** The case's tree with every default filled in, as the app holds it. */
export function caseNode(operatorCase: OperatorCase): SceneNode {
  const parsed = parseScene(caseDocument(operatorCase));
  if (!parsed.ok) throw new Error(`${operatorCase.name}: ${JSON.stringify(parsed.errors)}`);
  return parsed.scene.root;
}

// The float64 references of the modifiers and combiners, and the properties the operators
// promise, checked on those references (the browser's operators spec checks the GPU against
// them): union and intersection bound their children, smooth operators stay within k of the
// sharp ones, mirrors and repeats are symmetric, rotate turns the way the contract says, and
// what claims to be exact or a bound never overestimates.

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { CATALOGUE } from '../../src/catalogue/entries';
import { inverseRotationRows } from '../../src/catalogue/modifiers';
import { PERLIN_GRADIENT_BOUND, terrainInverseLipschitz } from '../../src/catalogue/primitives';
import type { SceneNode, Vec3 } from '../../src/model/types';
import { parseScene } from '../../src/scene/parse';
import { caseNode, OPERATOR_CASES, type OperatorCase, POLAR_COUNT, REPEAT_PERIOD } from '../shared/operator-cases';
import { randomFor, randomPoint } from '../shared/random';
import {
  COMBINE_REFERENCES,
  type Field,
  MODIFIER_REFERENCES,
  referenceField,
  rotateVector,
} from './reference-operators';
import { terrainHeight } from './reference-sdf';

const operators = CATALOGUE.filter((e) => e.kind !== 'primitive');
const caseOf = (name: string): OperatorCase => OPERATOR_CASES.find((c) => c.name === name)!;
const fieldOf = (name: string): Field => referenceField(caseNode(caseOf(name)));
const childFields = (node: SceneNode): Field[] => node.children.map(referenceField);

const coordinate = fc.double({ min: -3, max: 3, noNaN: true });
const point = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;
const distance = fc.double({ min: -5, max: 5, noNaN: true });
const smoothness = fc.double({ min: 0.01, max: 3, noNaN: true });
const closeTo = (a: number, b: number, tolerance = 1e-9): boolean => Math.abs(a - b) <= tolerance;

describe('float64 references of the operators', () => {
  it('every modifier and combiner has a reference and a test scene', () => {
    const references = { ...MODIFIER_REFERENCES, ...COMBINE_REFERENCES };
    expect(operators.filter((e) => !references[e.type]).map((e) => e.type)).toEqual([]);
    expect(Object.keys(references).filter((type) => !operators.some((e) => e.type === type))).toEqual([]);
    expect(operators.filter((e) => !OPERATOR_CASES.some((c) => c.type === e.type)).map((e) => e.type)).toEqual([]);
  });

  it('hand-computed values', () => {
    const at = (root: Record<string, unknown>, p: Vec3): number => {
      const parsed = parseScene({ version: 1, root });
      if (!parsed.ok) throw new Error(JSON.stringify(parsed.errors));
      return referenceField(parsed.scene.root)(p);
    };
    const unitSphere = { type: 'sphere', radius: 1 };
    expect(at({ type: 'scale', factor: 2, children: [unitSphere] }, [3, 0, 0])).toBeCloseTo(1, 12);
    expect(at({ type: 'onion', thickness: 0.1, children: [unitSphere] }, [0, 0, 0])).toBeCloseTo(0.9, 12);
    expect(at({ type: 'smoothUnion', k: 1, children: [unitSphere, unitSphere] }, [2, 0, 0])).toBeCloseTo(0.75, 12);
    // Cut at the origin and pulled 0.5 apart on x: the ball's ends move to ±1.5.
    expect(at({ type: 'elongate', amount: [0.5, 0, 0], children: [unitSphere] }, [2, 0, 0])).toBeCloseTo(0.5, 12);
    expect(at({ type: 'elongate', amount: [0.5, 0, 0], children: [unitSphere] }, [0.3, 1.5, 0])).toBeCloseTo(0.5, 12);
    const copies = { type: 'repeatLimited', period: [3, 0, 0], count: [1, 0, 0], children: [unitSphere] };
    expect(at(copies, [3, 0, 0])).toBeCloseTo(-1, 12);
    expect(at(copies, [7, 0, 0])).toBeCloseTo(3, 12); // the last copy is at x = 3
    // A quarter turn per unit along y: at y = 1 a wall on +x has turned onto −z (the right-hand rule).
    const wall = { type: 'translate', offset: [1, 0, 0], children: [{ type: 'box', halfSize: [0.5, 2, 0.1] }] };
    expect(at({ type: 'twist', rate: Math.PI / 2, children: [wall] }, [0, 1, -1])).toBeCloseTo(-0.1, 9);
    expect(at({ type: 'twist', rate: Math.PI / 2, children: [wall] }, [0, 1, 1])).toBeCloseTo(1.5, 9);
  });
});

describe('rotate follows the contract', () => {
  it('+90° about y takes +x to −z, and a child placed on +x ends on −z', () => {
    const turned = rotateVector([1, 0, 0], [0, 1, 0], 90);
    expect(Math.hypot(turned[0], turned[1], turned[2] + 1)).toBeLessThan(1e-12);
    const field = fieldOf('rotate +90° about y');
    expect(field([0, 0, -1])).toBeCloseTo(-0.25, 12);
    expect(field([1, 0, 0])).toBeCloseTo(Math.SQRT2 - 0.25, 12);
  });

  it('the rows the catalogue sends the GPU turn the point back by the contract’s rotation', () => {
    const axis = point.filter((a) => Math.hypot(...a) > 0.1);
    fc.assert(
      fc.property(axis, fc.double({ min: -360, max: 360, noNaN: true }), point, (k, degrees, p) => {
        const rows = inverseRotationRows(k, degrees);
        const expected = rotateVector(p, k, -degrees);
        return rows.every((row, i) => closeTo(row[0] * p[0] + row[1] * p[1] + row[2] * p[2], expected[i]!, 1e-9));
      }),
      { numRuns: 500 },
    );
  });
});

describe('combiners', () => {
  const { union, intersection, subtraction, smoothUnion, smoothIntersection, smoothSubtraction } = COMBINE_REFERENCES;
  const { chamferUnion, chamferIntersection } = COMBINE_REFERENCES;

  it('union ≤ each child, intersection ≥ each child, as operations and on trees', () => {
    fc.assert(
      fc.property(distance, distance, (a, b) => {
        const [u, i] = [union!(a, b, {}), intersection!(a, b, {})];
        return u <= a && u <= b && i >= a && i >= b && (u === a || u === b) && (i === a || i === b);
      }),
      { numRuns: 1000 },
    );
    for (const name of ['union', 'intersection']) {
      const node = caseNode(caseOf(name));
      const [field, children] = [referenceField(node), childFields(node)];
      fc.assert(
        fc.property(point, (p) =>
          children.every((child) => (name === 'union' ? field(p) <= child(p) : field(p) >= child(p))),
        ),
        { numRuns: 500 },
      );
    }
  });

  it('the smooth operators stay within k of the sharp ones, on the side they round', () => {
    fc.assert(
      fc.property(distance, distance, smoothness, (a, b, k) => {
        const u = smoothUnion!(a, b, { k });
        const i = smoothIntersection!(a, b, { k });
        const s = smoothSubtraction!(a, b, { k });
        const sharpS = subtraction!(a, b, {});
        // The polynomial blend moves the surface by at most k/4 (reached where a = b, so the
        // rounding of k²/4k is allowed for), and only within k of the seam.
        const most = k / 4 + 1e-12;
        return (
          u <= Math.min(a, b) &&
          u >= Math.min(a, b) - most &&
          i >= Math.max(a, b) &&
          i <= Math.max(a, b) + most &&
          s >= sharpS &&
          s <= sharpS + most &&
          (Math.abs(a - b) < k || u === Math.min(a, b))
        );
      }),
      { numRuns: 1000 },
    );
  });

  it('the chamfers only add to a union and only cut from an intersection', () => {
    const radius = fc.double({ min: 0, max: 2, noNaN: true });
    fc.assert(
      fc.property(distance, distance, radius, (a, b, r) => {
        return (
          chamferUnion!(a, b, { radius: r }) <= Math.min(a, b) &&
          chamferIntersection!(a, b, { radius: r }) >= Math.max(a, b)
        );
      }),
      { numRuns: 1000 },
    );
  });
});

describe('mirrors and repeats are symmetric', () => {
  const reflect = (p: Vec3, axis: number): Vec3 => p.map((c, i) => (i === axis ? -c : c)) as Vec3;
  const symmetric = (field: Field, image: (p: Vec3) => Vec3) =>
    fc.assert(
      fc.property(point, (p) => closeTo(field(p), field(image(p)))),
      { numRuns: 300 },
    );

  it('mirror and symmetry: the distance at p and at its mirror image are equal', () => {
    for (const [i, axis] of ['x', 'y', 'z'].entries())
      symmetric(fieldOf(`mirror across ${axis}`), (p) => reflect(p, i));
    for (const axis of [0, 1, 2]) symmetric(fieldOf('symmetry in x, y and z'), (p) => reflect(p, axis));
    symmetric(fieldOf('symmetry in x and z'), (p) => reflect(reflect(p, 0), 2));
  });

  it('repeat: a period along each repeating axis; repeatLimited: through the origin; polarRepeat: a sector', () => {
    const repeat = fieldOf('repeat');
    symmetric(repeat, (p) => [p[0] + REPEAT_PERIOD[0]!, p[1], p[2]]);
    symmetric(repeat, (p) => [p[0], p[1], p[2] - REPEAT_PERIOD[2]!]);
    symmetric(fieldOf('repeatLimited'), (p) => [-p[0], -p[1], -p[2]]);
    symmetric(fieldOf('polarRepeat'), (p) => rotateVector(p, [0, 1, 0], 360 / POLAR_COUNT));
  });
});

describe('bounds never overestimate', () => {
  // A 1-Lipschitz field never overestimates the distance to its zero set: a surface point q has
  // |f(p)| = |f(p) − f(q)| ≤ |p − q|. hg_sdf's blends are not: where both children are near,
  // they add two distances, steeper than 1 (√2 at most) where the children's gradients agree.
  const STEEP_BLENDS = new Set(['chamferUnion', 'chamferIntersection', 'stairsUnion', 'roundUnion']);
  const claimed = OPERATOR_CASES.filter((c) => {
    const entry = CATALOGUE.find((e) => e.type === c.type)!;
    return entry.kind === 'modifier' ? entry.exact : !STEEP_BLENDS.has(c.type);
  });

  it.each(claimed.map((c) => c.name))('%s of exact children is 1-Lipschitz', (name) => {
    const operatorCase = caseOf(name);
    const field = referenceField(caseNode(operatorCase));
    const random = randomFor(`lipschitz of ${name}`);
    const steeper: string[] = [];
    for (let i = 0; i < 2000; i++) {
      const p = randomPoint(random, operatorCase.extent);
      const step = randomPoint(random, 0.2);
      const q: Vec3 = [p[0] + step[0], p[1] + step[1], p[2] + step[2]];
      if (Math.abs(field(p) - field(q)) > Math.hypot(...step) * (1 + 1e-9) + 1e-12) steeper.push(`${p} → ${q}`);
    }
    expect(steeper.slice(0, 3)).toEqual([]);
  });

  it('the terrain’s Lipschitz bound holds: its height field is never steeper than the bound', () => {
    const random = randomFor('terrain slope');
    for (const params of [
      { height: 1, scale: 1, octaves: 1, seed: 0 },
      { height: 1, scale: 1, octaves: 5, seed: 7 },
      { height: -3, scale: 0.5, octaves: 8, seed: 4242 },
    ]) {
      const il = terrainInverseLipschitz(params.height, params.scale, params.octaves);
      const bound = Math.sqrt(1 / (il * il) - 1);
      let steepest = 0;
      const h = 1e-6;
      for (let i = 0; i < 4000; i++) {
        const [x, , z] = randomPoint(random, 8);
        const gx = (terrainHeight(x + h, z, params) - terrainHeight(x - h, z, params)) / (2 * h);
        const gz = (terrainHeight(x, z + h, params) - terrainHeight(x, z - h, params)) / (2 * h);
        steepest = Math.max(steepest, Math.hypot(gx, gz));
      }
      expect(steepest, JSON.stringify(params)).toBeLessThanOrEqual(bound);
      // The bound is meant to be tight enough to matter: not more than PERLIN_GRADIENT_BOUND / 2.05 loose per octave.
      if (params.octaves === 1) expect(steepest).toBeGreaterThan(bound / PERLIN_GRADIENT_BOUND);
    }
  });
});

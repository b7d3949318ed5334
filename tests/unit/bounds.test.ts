import { describe, expect, it } from 'vitest';
import { CATALOGUE } from '../../src/catalogue/entries';
import type { SceneNode, Vec3 } from '../../src/model/types';
import { sceneBounds } from '../../src/scene/bounds';
import { parseScene } from '../../src/scene/parse';
import { REFERENCES } from './reference-sdf';
import { seededRandom } from './seeded-random';

function node(root: unknown): SceneNode {
  const parsed = parseScene({ version: 1, root });
  if (!parsed.ok) throw new Error(JSON.stringify(parsed.errors));
  return parsed.scene.root;
}

const UNBOUNDED = new Set(['plane', 'terrain', 'infiniteCylinder', 'infiniteCone']);

describe('scene bounds', () => {
  // The Mandelbulb has no float64 reference; the contract puts it within radius 1.2.
  const primitives = CATALOGUE.filter(
    (entry) => entry.kind === 'primitive' && !UNBOUNDED.has(entry.type) && REFERENCES[entry.type],
  );

  it.each(primitives.map((entry) => entry.type))('hold every point of the %s with its default parameters', (type) => {
    const root = node({ type });
    const box = sceneBounds(root)!;
    const reference = REFERENCES[type]!;
    const unit = seededRandom(7);
    const random = () => unit() * 6 - 3;
    let insidePoints = 0;
    for (let i = 0; i < 40_000; i++) {
      const p: Vec3 = [random(), random(), random()];
      // The surfaces triangle and quad have no inside: points near them count.
      const isInside = reference.inside ? reference.inside(p, root.params) : reference.distance!(p, root.params) < 0.01;
      if (!isInside) continue;
      insidePoints++;
      for (const a of [0, 1, 2]) {
        expect(p[a]).toBeGreaterThanOrEqual(box.min[a]! - 0.01);
        expect(p[a]).toBeLessThanOrEqual(box.max[a]! + 0.01);
      }
    }
    expect(insidePoints).toBeGreaterThan(0);
  });

  it('know the unbounded shapes: planes, terrains, infinite repetition', () => {
    for (const type of UNBOUNDED) expect(sceneBounds(node({ type })), type).toBeUndefined();
    expect(sceneBounds(node({ type: 'repeat', children: [{ type: 'sphere' }] }))).toBeUndefined();
    expect(sceneBounds(node({ type: 'union', children: [{ type: 'sphere' }, { type: 'plane' }] }))).toBeUndefined();
  });

  it('follow transforms and operators', () => {
    expect(
      sceneBounds(node({ type: 'translate', offset: [1, 2, 3], children: [{ type: 'sphere', radius: 0.5 }] })),
    ).toEqual({
      min: [0.5, 1.5, 2.5],
      max: [1.5, 2.5, 3.5],
    });
    // A plane cuts a sphere: the intersection is bounded by the sphere.
    expect(sceneBounds(node({ type: 'intersection', children: [{ type: 'plane' }, { type: 'sphere' }] }))).toEqual({
      min: [-1, -1, -1],
      max: [1, 1, 1],
    });
    const turned = sceneBounds(
      node({ type: 'rotate', axis: [0, 0, 1], angle: 90, children: [{ type: 'box', halfSize: [2, 0.5, 0.5] }] }),
    )!;
    expect(turned.max[0]).toBeCloseTo(0.5, 9);
    expect(turned.max[1]).toBeCloseTo(2, 9);
    expect(
      sceneBounds(node({ type: 'repeatLimited', period: [2, 0, 0], count: [3, 1, 1], children: [{ type: 'sphere' }] })),
    ).toEqual({
      min: [-7, -1, -1],
      max: [7, 1, 1],
    });
    expect(sceneBounds(node({ type: 'subtraction', children: [{ type: 'box' }, { type: 'plane' }] }))).toEqual({
      min: [-0.5, -0.5, -0.5],
      max: [0.5, 0.5, 0.5],
    });
  });
});

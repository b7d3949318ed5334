import { expect, it } from 'vitest';
import type { NodeType, SceneNode } from '../../src/model/types';
import { selectionPlace } from '../../src/scene/place';

const node = (type: NodeType, params: SceneNode['params'], children: SceneNode[] = []): SceneNode => ({
  type,
  params,
  children,
});
const sphere = node('sphere', { radius: 0.5, color: [1, 0, 0] });

it('follows translations, rotations and scales from the node up to the root', () => {
  // scale 2 ∘ rotate 90° about z ∘ translate (1, 0, 0): (1, 0, 0) → (0, 1, 0) → (0, 2, 0).
  const root = node('scale', { factor: 2 }, [
    node('rotate', { axis: [0, 0, 1], angle: 90 }, [node('translate', { offset: [1, 0, 0] }, [sphere])]),
  ]);
  const { point, size } = selectionPlace(root, [0, 0, 0]);
  expect(point[0]).toBeCloseTo(0, 12);
  expect(point[1]).toBeCloseTo(2, 12);
  expect(point[2]).toBeCloseTo(0, 12);
  expect(size).toBeCloseTo(2 * 1, 12); // the sphere's largest number is its colour's 1
});

it('turns by the right-hand rule, as the rotate node turns its child', () => {
  const root = node('rotate', { axis: [0, 1, 0], angle: 90 }, [node('translate', { offset: [0, 0, 1] }, [sphere])]);
  const { point } = selectionPlace(root, [0, 0]);
  // A quarter turn about +y takes +z to +x.
  expect(point[0]).toBeCloseTo(1, 12);
  expect(point[2]).toBeCloseTo(0, 12);
});

it('ignores nodes that do not move their child, and sizes a group as 1', () => {
  const root = node('union', {}, [
    node('round', { radius: 0.1 }, [node('translate', { offset: [0, 3, 0] }, [sphere])]),
  ]);
  expect(selectionPlace(root, [0, 0, 0])).toEqual({ point: [0, 3, 0], size: 1 });
  expect(() => selectionPlace(root, [5])).toThrow(/no node/);
});

import { expect, it } from 'vitest';
import type { Camera } from '../../src/model/types';
import { cameraBasis, orbit, pan, zoom } from '../../src/scene/camera';

const camera: Camera = { position: [0, 0, -4], target: [0, 0, 0], up: [0, 1, 0], focal: 1 };
const angleFromUp = (c: Camera) =>
  Math.acos((c.position[1] - c.target[1]) / Math.hypot(...c.position.map((p, i) => p - c.target[i]!)));

it('orbits around the target, keeping the distance, and never over the poles', () => {
  let c = camera;
  for (let i = 0; i < 100; i++) c = orbit(c, 0.1, 0.1);
  expect(Math.hypot(...c.position)).toBeCloseTo(4, 9);
  expect(angleFromUp(c)).toBeGreaterThanOrEqual(0.05 - 1e-9);
  for (let i = 0; i < 100; i++) c = orbit(c, 0, -0.1);
  expect(angleFromUp(c)).toBeLessThanOrEqual(Math.PI - 0.05 + 1e-9);
  expect(cameraBasis(c).right.every(Number.isFinite)).toBe(true);
  // Positive elevation moves the camera away from up, by that angle.
  expect(angleFromUp(orbit(camera, 0, 0.2))).toBeCloseTo(Math.PI / 2 + 0.2, 9);
});

it('zooms toward the target and pans camera and target together', () => {
  expect(zoom(camera, 0.5).position).toEqual([0, 0, -2]);
  const panned = pan(camera, 0.25, 0);
  expect(panned.position[0]).toBeCloseTo(1, 9);
  expect(panned.target[0]).toBeCloseTo(1, 9);
});

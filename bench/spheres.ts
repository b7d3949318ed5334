// The N-sphere union of the benchmark, in one place: the layout and the marchlab document
// (bench/spheres-reference.ts writes the hand-written GLSL for the same picture).
//
// N spheres on a ceil(√N)-wide grid of equal cells that fill the square [−2, 2]² of the z = 0
// plane, row after row from the top left; each sphere's radius is 0.35 of the cell. The camera
// stands at (0, 0, −5) and looks at the origin with focal length 1 (90°: the square fills the
// middle of the view).

import type { Vec3 } from '../src/model/types';

export interface SphereSpec {
  offset: Vec3;
  radius: number;
  color: Vec3;
}

const SQUARE_HALF = 2;
const round = (value: number, digits: number): number => Number(value.toFixed(digits)) || 0;

/** A distinct colour for each sphere: hues a golden angle apart, rounded to 3 digits. */
function colorOf(index: number): Vec3 {
  const hue = (index * 0.618033988749895) % 1;
  const [s, v] = [0.65, 0.9];
  const channel = (n: number): number => {
    const k = (n + hue * 6) % 6;
    return round(v - v * s * Math.max(0, Math.min(k, 4 - k, 1)), 3);
  };
  return [channel(5), channel(3), channel(1)];
}

export function sphereLayout(count: number): SphereSpec[] {
  const columns = Math.ceil(Math.sqrt(count));
  const cell = (2 * SQUARE_HALF) / columns;
  const radius = round(0.35 * cell, 4);
  return Array.from({ length: count }, (_, i) => ({
    offset: [
      round(-SQUARE_HALF + ((i % columns) + 0.5) * cell, 4),
      round(SQUARE_HALF - (Math.floor(i / columns) + 0.5) * cell, 4),
      0,
    ],
    radius,
    color: colorOf(i),
  }));
}

export type SphereMode = 'flat' | 'phong';

export const SPHERE_CAMERA = {
  position: [0, 0, -5] as Vec3,
  target: [0, 0, 0] as Vec3,
  up: [0, 1, 0] as Vec3,
  focal: 1,
};
export const SPHERE_MARCH = { iterations: 128, threshold: 0.001, zfar: 100, relaxation: 1 };
export const SPHERE_RENDER = { background: [0.08, 0.09, 0.11] as Vec3, light: [0.6, 0.8, -0.4] as Vec3 };

/** The marchlab document: a union of `translate → sphere`, phong without shadows or occlusion. */
export function sphereScene(
  count: number,
  mode: SphereMode,
  title = `Bench: ${count} spheres, ${mode}`,
): { title: string } & Record<string, unknown> {
  return {
    version: 1,
    title,
    camera: SPHERE_CAMERA,
    march: SPHERE_MARCH,
    render: { mode, ...SPHERE_RENDER, shadows: false, occlusion: false, fog: 0 },
    root: {
      type: 'union',
      children: sphereLayout(count).map((s) => ({
        type: 'translate',
        offset: s.offset,
        children: [{ type: 'sphere', radius: s.radius, color: s.color }],
      })),
    },
  };
}

/** The document as bench/scenes holds it: JSON indented by two, each vector on one line. */
export function sphereSceneText(count: number, mode: SphereMode): string {
  const text = JSON.stringify(sphereScene(count, mode), null, 2);
  return `${text.replace(/\[\s+([^[\]{}]*?)\s+\]/g, (_, inner: string) => `[${inner.split(/,\s+/).join(', ')}]`)}\n`;
}

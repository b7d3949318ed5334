// The scenes that `npm run bench` draws both with marchlab and with a shader written by hand:
// bench/scenes/<id>.json is the marchlab document, bench/reference/<id>.glsl the reference.

import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { SphereMode } from './spheres';

export const BENCH_DIR = dirname(fileURLToPath(import.meta.url));

export interface ReferenceBench {
  id: string;
  label: string;
  /** What is known to differ between marchlab's picture and the reference's, if anything. */
  note?: string;
}

export const REFERENCE_BENCHES: readonly ReferenceBench[] = [
  { id: 'mandelbulb-flat', label: 'Mandelbulb (Fig. 8), flat' },
  { id: 'menger-flat', label: 'Menger sponge, 4 levels (Fig. 5), flat' },
  { id: 'spheres32-flat', label: '32 spheres, flat' },
  { id: 'spheres32-phong', label: '32 spheres, phong' },
  {
    id: 'terrain-phong',
    label: 'Perlin terrain (Fig. 7), phong',
    note:
      'the reference divides by the literal 3.0 (p.xz / SCALE), which the compiler turns into a multiplication ' +
      "by 1/3, while marchlab divides by a uniform, exactly. The noise's input differs in the last bit at some points, " +
      'and under 1 % of the pixels by a level (a few by more, on ridges). The same reference with a non-constant ' +
      "divisor agrees on 100 %; marchlab's Shadertoy export, which bakes 3.0 in as a literal, differs from the " +
      'uniform program exactly as the reference does.',
  },
];

/** The benches whose files bench/spheres.ts and spheres-reference.ts write (a unit test keeps them equal). */
export const GENERATED_SPHERE_BENCHES: readonly { id: string; count: number; mode: SphereMode }[] = [
  { id: 'spheres32-flat', count: 32, mode: 'flat' },
  { id: 'spheres32-phong', count: 32, mode: 'phong' },
];

export const scenePath = (id: string): string => join(BENCH_DIR, 'scenes', `${id}.json`);
export const referencePath = (id: string): string => join(BENCH_DIR, 'reference', `${id}.glsl`);

export function readScene(id: string): { title: string } & Record<string, unknown> {
  return JSON.parse(readFileSync(scenePath(id), 'utf8')) as { title: string } & Record<string, unknown>;
}

export function readReference(id: string): string {
  return readFileSync(referencePath(id), 'utf8');
}

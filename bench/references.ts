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
}

export const REFERENCE_BENCHES: readonly ReferenceBench[] = [
  { id: 'mandelbulb-flat', label: 'Mandelbulb (Fig. 8), flat' },
  { id: 'menger-flat', label: 'Menger sponge, 4 levels (Fig. 5), flat' },
  { id: 'spheres32-flat', label: '32 spheres, flat' },
  { id: 'spheres32-phong', label: '32 spheres, phong' },
  { id: 'terrain-phong', label: 'Perlin terrain (Fig. 7), phong' },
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

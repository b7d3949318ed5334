// Golden images: small PNGs rendered by SwiftShader, checked in after a person looked at them.
// `npm run goldens` (UPDATE_GOLDENS=1) writes them anew after an intended change.

import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import type { Pixels } from './fixture';

const GOLDEN_DIR = join(dirname(fileURLToPath(import.meta.url)), 'goldens');

export interface GoldenComparison {
  /** Pixels whose largest channel difference exceeds the tolerance. */
  differing: number;
  total: number;
  maxDifference: number;
}

export function comparePixels(a: Pixels, b: Pixels, tolerance: number): GoldenComparison {
  if (a.width !== b.width || a.height !== b.height) {
    throw new Error(`sizes differ: ${a.width}×${a.height} and ${b.width}×${b.height}`);
  }
  let differing = 0;
  let maxDifference = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.max(
      Math.abs(a.data[i]! - b.data[i]!),
      Math.abs(a.data[i + 1]! - b.data[i + 1]!),
      Math.abs(a.data[i + 2]! - b.data[i + 2]!),
    );
    maxDifference = Math.max(maxDifference, d);
    if (d > tolerance) differing++;
  }
  return { differing, total: a.width * a.height, maxDifference };
}

export function writePng(path: string, pixels: Pixels): void {
  const png = new PNG({ width: pixels.width, height: pixels.height });
  png.data = Buffer.from(pixels.data);
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, PNG.sync.write(png));
}

export function readPng(path: string): Pixels {
  const png = PNG.sync.read(readFileSync(path));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

/**
 * Compares with the golden `name`: at most `maxDifferingShare` of the pixels may differ by
 * more than `tolerance` in any channel (SwiftShader's float paths vary a little by CPU).
 */
export function matchesGolden(
  pixels: Pixels,
  name: string,
  tolerance = 3,
  maxDifferingShare = 0.002,
): { ok: boolean; detail: string } {
  const path = join(GOLDEN_DIR, `${name}.png`);
  if (process.env.UPDATE_GOLDENS) {
    writePng(path, pixels);
    return { ok: true, detail: `wrote ${path}` };
  }
  if (!existsSync(path)) return { ok: false, detail: `no golden ${path}: run npm run goldens, look at it, commit it` };
  const result = comparePixels(pixels, readPng(path), tolerance);
  const ok = result.differing <= maxDifferingShare * result.total;
  return {
    ok,
    detail: `${result.differing} of ${result.total} pixels differ by more than ${tolerance} (max ${result.maxDifference})`,
  };
}

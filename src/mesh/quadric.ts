// The point that best fits a set of planes (dual contouring's quadratic error function):
// least squares about the mass point, through the pseudo-inverse of AᵀA, so that directions
// the planes do not pin down (a flat face, an edge) stay at the mass point.

import type { Vec3 } from '../model/types';

/** Directions whose eigenvalue is below this share of the largest are left at the mass point. */
const SINGULAR_SHARE = 0.1;

/** Eigen-decomposition of a symmetric 3 × 3 matrix (row-major) by Jacobi rotations. */
function eigenSymmetric(m: number[]): { values: Vec3; vectors: Vec3[] } {
  const a = [...m];
  const v = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  for (let sweep = 0; sweep < 24; sweep++) {
    const off = a[1]! * a[1]! + a[2]! * a[2]! + a[5]! * a[5]!;
    if (off < 1e-30) break;
    for (const [p, q] of [
      [0, 1],
      [0, 2],
      [1, 2],
    ] as const) {
      const apq = a[p * 3 + q]!;
      if (Math.abs(apq) < 1e-300) continue;
      const theta = (a[q * 3 + q]! - a[p * 3 + p]!) / (2 * apq);
      const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
      const c = 1 / Math.sqrt(t * t + 1);
      const s = t * c;
      for (let k = 0; k < 3; k++) {
        const akp = a[k * 3 + p]!;
        const akq = a[k * 3 + q]!;
        a[k * 3 + p] = c * akp - s * akq;
        a[k * 3 + q] = s * akp + c * akq;
      }
      for (let k = 0; k < 3; k++) {
        const apk = a[p * 3 + k]!;
        const aqk = a[q * 3 + k]!;
        a[p * 3 + k] = c * apk - s * aqk;
        a[q * 3 + k] = s * apk + c * aqk;
      }
      for (let k = 0; k < 3; k++) {
        const vkp = v[k * 3 + p]!;
        const vkq = v[k * 3 + q]!;
        v[k * 3 + p] = c * vkp - s * vkq;
        v[k * 3 + q] = s * vkp + c * vkq;
      }
    }
  }
  return {
    values: [a[0]!, a[4]!, a[8]!],
    vectors: [0, 1, 2].map((j) => [v[j]!, v[3 + j]!, v[6 + j]!] as Vec3),
  };
}

/**
 * Minimises Σ (n · x − w)² over planes (n, w), n of unit length. With `keep` only that many of
 * the strongest directions are fitted (1: the mass point moved onto the planes along their mean normal).
 */
export function solveQuadric(planes: readonly ArrayLike<number>[], mass: Vec3, keep = 3): Vec3 {
  const ata = [0, 0, 0, 0, 0, 0, 0, 0, 0];
  const atb = [0, 0, 0];
  for (const plane of planes) {
    const n = [plane[0]!, plane[1]!, plane[2]!];
    const r = plane[3]! - (n[0]! * mass[0] + n[1]! * mass[1] + n[2]! * mass[2]);
    for (let i = 0; i < 3; i++) {
      atb[i]! += n[i]! * r;
      for (let j = 0; j < 3; j++) ata[i * 3 + j]! += n[i]! * n[j]!;
    }
  }
  const { values, vectors } = eigenSymmetric(ata);
  const largest = Math.max(...values);
  const order = [0, 1, 2].sort((i, j) => values[j]! - values[i]!).slice(0, keep);
  const x: Vec3 = [...mass];
  for (const k of order) {
    if (!(values[k]! > SINGULAR_SHARE * largest)) continue;
    const e = vectors[k]!;
    const along = (e[0] * atb[0]! + e[1] * atb[1]! + e[2] * atb[2]!) / values[k]!;
    for (let a = 0; a < 3; a++) x[a]! += e[a]! * along;
  }
  return x;
}

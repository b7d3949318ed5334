// Which pixels show something, computed in float64 from the contract: its camera model, and its
// march (the paper's loop) through a float64 reference of the scene. Tests compare silhouettes
// drawn by the GPU against these.

import { terrainInverseLipschitz } from '../../src/catalogue/primitives';
import type { Scene, Vec3 } from '../../src/model/types';
import { type Field, referenceField } from '../unit/reference-operators';
import { REFERENCES, terrainHeight } from '../unit/reference-sdf';

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const normalize = (a: Vec3): Vec3 => {
  const length = Math.hypot(...a);
  return [a[0] / length, a[1] / length, a[2] / length];
};
export const along = (o: Vec3, d: Vec3, t: number): Vec3 => [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];

/** The ray through the centre of pixel (x, y), y counted from the top, by the contract's camera. */
export function pixelRay(scene: Scene, x: number, y: number, width: number, height: number): Vec3 {
  const { position, target, up, focal } = scene.camera;
  const f = normalize(sub(target, position));
  const r = normalize(cross(up, f));
  const u = cross(f, r);
  const uvx = (2 * (x + 0.5) - width) / height;
  const uvy = (2 * (height - y - 0.5) - height) / height;
  return normalize([0, 1, 2].map((i) => uvx * r[i]! + uvy * u[i]! + focal * f[i]!) as Vec3);
}

/** Where the paper's loop ends along the ray: t of the hit (or the last step), or undefined for a miss. */
export function marchRay(scene: Scene, field: Field, direction: Vec3): number | undefined {
  const { iterations, threshold, zfar } = scene.march;
  let t = 0;
  for (let i = 0; i < iterations; i++) {
    const h = field(along(scene.camera.position, direction, t));
    if (h < threshold) return t > zfar ? undefined : t;
    if (t > zfar) return undefined;
    t += h;
  }
  // Out of iterations: drawn as a hit on the nearest object.
  return t > zfar ? undefined : t;
}

/**
 * The float64 field to march: the reference distance of the tree, or for a bound primitive at the
 * root the bound it promises (for the terrain, its Lipschitz bound on the height field's slope).
 */
function marchedField(scene: Scene): Field | undefined {
  const { type, params } = scene.root;
  if (type === 'terrain') {
    const il = terrainInverseLipschitz(params.height as number, params.scale as number, params.octaves as number);
    return (p) => (p[1] - terrainHeight(p[0], p[2], params)) * il;
  }
  return REFERENCES[type]?.inside ? undefined : referenceField(scene.root);
}

/**
 * Whether each pixel (rows from the top) shows the scene. A bound primitive without a float64
 * bound is found by stepping through its membership test, in steps of 0.01 as far as `reach`.
 */
export function referenceHits(scene: Scene, width: number, height: number, reach = 10): boolean[] {
  const field = marchedField(scene);
  const inside = REFERENCES[scene.root.type]?.inside;
  const enter = (direction: Vec3): number | undefined => {
    for (let t = 0; t <= reach; t += 0.01)
      if (inside!(along(scene.camera.position, direction, t), scene.root.params)) return t;
    return undefined;
  };
  const hits: boolean[] = [];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const direction = pixelRay(scene, x, y, width, height);
      hits.push((field ? marchRay(scene, field, direction) : enter(direction)) !== undefined);
    }
  }
  return hits;
}

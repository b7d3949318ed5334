import type { Scene } from '../model/types';
import { parseScene } from '../scene/parse';

// What a first visit shows: the paper's primitives, lit, on a floor.
const DEFAULT_DOCUMENT = {
  version: 1,
  title: 'Hello, ray marching',
  camera: { position: [2.6, 1.9, -3.6], target: [0, 0.35, 0], up: [0, 1, 0], focal: 1.6 },
  march: { iterations: 160, threshold: 0.001, zfar: 60, relaxation: 1, method: 'coneAuto' },
  render: { mode: 'phong', background: [0.08, 0.09, 0.11], light: [0.6, 0.8, -0.4], fog: 0.04 },
  root: {
    type: 'union',
    children: [
      {
        type: 'smoothUnion',
        k: 0.3,
        label: 'blob',
        children: [
          { type: 'sphere', radius: 0.6, color: [0.92, 0.36, 0.24] },
          {
            type: 'translate',
            offset: [0.55, 0.35, 0.1],
            children: [{ type: 'sphere', radius: 0.35, color: [0.98, 0.72, 0.2] }],
          },
        ],
      },
      {
        type: 'translate',
        offset: [-1.5, 0, 0.4],
        children: [
          {
            type: 'rotate',
            axis: [1, 0, 0],
            angle: 65,
            children: [{ type: 'torus', majorRadius: 0.55, minorRadius: 0.16, color: [0.25, 0.62, 0.9] }],
          },
        ],
      },
      {
        type: 'translate',
        offset: [1.5, -0.1, 0.9],
        children: [
          {
            type: 'subtraction',
            children: [
              { type: 'roundBox', halfSize: [0.5, 0.5, 0.5], radius: 0.08, color: [0.35, 0.78, 0.45] },
              { type: 'sphere', radius: 0.65, color: [0.95, 0.95, 0.9] },
            ],
          },
        ],
      },
      { type: 'plane', normal: [0, 1, 0], offset: 0.6, color: [0.42, 0.43, 0.46] },
    ],
  },
};

export function defaultScene(): Scene {
  const parsed = parseScene(DEFAULT_DOCUMENT);
  if (!parsed.ok) throw new Error(`the default scene is invalid: ${JSON.stringify(parsed.errors)}`);
  return parsed.scene;
}

/** What New scene starts from: one sphere, marched with the fastest method, anti-aliased, the rest at its defaults. */
export function newScene(): Scene {
  const parsed = parseScene({
    version: 1,
    title: 'New scene',
    march: { method: 'coneAuto' },
    render: { samples: 8 },
    root: { type: 'sphere' },
  });
  if (!parsed.ok) throw new Error('the new scene is invalid');
  return parsed.scene;
}

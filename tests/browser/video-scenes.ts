// The scenes the video export is tested with, in the browser and in the unit tests: flat colour,
// one sample a pixel, so that 60 frames draw in seconds on SwiftShader.

const FLAT = {
  version: 1,
  march: { iterations: 64, threshold: 0.001, zfar: 100 },
  render: { mode: 'flat', background: [0.1, 0.1, 0.1], samples: 1 },
} as const;

const SPHERE = { type: 'sphere', radius: 0.5, color: [0.8, 0.4, 0.2] } as const;

/** A sphere whose radius grows linearly 0.5 → 1 over 2 s. */
export const GROWING_SPHERE = {
  ...FLAT,
  title: 'Growing sphere',
  camera: { position: [0, 0, -2], target: [0, 0, 0], up: [0, 1, 0], focal: 1 },
  root: SPHERE,
  animation: {
    duration: 2,
    tracks: [{ path: 'root.radius', keys: [0.5, 1].map((value, i) => ({ time: 2 * i, value })) }],
  },
};

/** A sphere and a box off the camera's target, so that a turn of the camera changes the picture. */
export const SPHERE_AND_BOX = {
  ...FLAT,
  title: 'A sphere and a box',
  camera: { position: [0, 1, -4], target: [0, 0, 0], up: [0, 1, 0], focal: 1 },
  root: {
    type: 'union',
    children: [
      { type: 'translate', offset: [-1, 0, 0], children: [{ ...SPHERE, radius: 0.6 }] },
      { type: 'translate', offset: [1, 0, 0.5], children: [{ type: 'box', color: [0.1, 0.3, 0.9] }] },
    ],
  },
};

import type { Camera, March, Render } from '../model/types';

// The defaults of the contract's example document.
export const DEFAULT_CAMERA: Readonly<Camera> = Object.freeze<Camera>({
  position: [0, 1, -4],
  target: [0, 0, 0],
  up: [0, 1, 0],
  focal: 1,
});

export const DEFAULT_MARCH: Readonly<March> = Object.freeze<March>({
  iterations: 128,
  threshold: 0.001,
  zfar: 100,
  relaxation: 1,
  method: 'sphere',
});

export const DEFAULT_RENDER: Readonly<Render> = Object.freeze<Render>({
  mode: 'phong',
  background: [0.08, 0.09, 0.11],
  light: [0.6, 0.8, -0.4],
  shadows: true,
  occlusion: true,
  fog: 0,
  samples: 1,
});

// The ranges of the contract's numbers (the parser's, the sliders' and the animation's).
export const MARCH_RANGES = {
  iterations: { min: 1, max: 4096, integer: true },
  threshold: { min: 1e-6, max: 1 },
  zfar: { min: 0.01, max: 1e5 },
  relaxation: { min: 0.1, max: 1.99 },
} as const;
export const CAMERA_LIMIT = 1e5;
export const FOCAL_RANGE = { min: 0.05, max: 20 } as const;
export const FOG_RANGE = { min: 0, max: 10 } as const;
export const SAMPLES_RANGE = { min: 1, max: 64, integer: true } as const;

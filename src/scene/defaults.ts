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

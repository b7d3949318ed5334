// The paper's Fig. 2, live: the cut of the scene through a ray, in the plane of the ray and
// the camera's up vector. The distance field comes from the probe pass (the GPU's numbers);
// this file only colours it and draws the ray's steps over it.

import type { Vec3 } from '../model/types';
import { dot } from '../model/vec';
import type { RayTrace } from '../render/readback';

export interface SliceFrame {
  origin: Vec3;
  /** Unit vectors of the plane: along the ray, and the camera's up made perpendicular to it. */
  along: Vec3;
  across: Vec3;
}

export interface SliceWindow {
  /** Plane coordinates (a along the ray, b across) of the canvas's left and bottom edges. */
  a0: number;
  b0: number;
  /** Canvas pixels per scene unit. */
  scale: number;
}

export function sliceFrame(origin: Vec3, direction: Vec3, cameraUp: Vec3): SliceFrame {
  const d = dot(cameraUp, direction);
  let across: Vec3 = [cameraUp[0] - d * direction[0], cameraUp[1] - d * direction[1], cameraUp[2] - d * direction[2]];
  const length = Math.hypot(...across);
  // A ray straight along up (never from this camera, whose up is perpendicular to f) would leave no plane.
  across = length > 1e-9 ? (across.map((c) => c / length) as Vec3) : [1, 0, 0];
  return { origin, along: direction, across };
}

/** The point of the scene under the centre of canvas pixel (x, y), y from the top. */
export function slicePoint(frame: SliceFrame, window: SliceWindow, height: number, x: number, y: number): Vec3 {
  const a = window.a0 + (x + 0.5) / window.scale;
  const b = window.b0 + (height - y - 0.5) / window.scale;
  return [0, 1, 2].map((k) => frame.origin[k]! + a * frame.along[k]! + b * frame.across[k]!) as Vec3;
}

/** Fits the ray's length (its end, or at most zfar) into the canvas, with a margin. */
export function fitWindow(trace: RayTrace, zfar: number, width: number, height: number): SliceWindow {
  const end = trace.outcome === 'missed' ? Math.min(zfar, Math.max(trace.t, 4)) : trace.t;
  const length = Math.max(end, 1e-3) * 1.25;
  const scale = width / length;
  return { a0: -0.1 * length, b0: -height / scale / 2, scale };
}

const ISO_SPACING_PX = 18;

/** Colours the field: blue outside, orange inside, iso-lines, and the zero contour in white. */
export function drawField(
  context: CanvasRenderingContext2D,
  distances: Float32Array,
  width: number,
  height: number,
  window: SliceWindow,
): void {
  const image = context.createImageData(width, height);
  const spacing = ISO_SPACING_PX / window.scale;
  const at = (x: number, y: number) => distances[y * width + x]!;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const d = at(x, y);
      const i = (y * width + x) * 4;
      const shade = 1 - Math.exp(-Math.abs(d) * 0.8);
      let rgb = d > 0 ? [40 + 60 * shade, 70 + 80 * shade, 120 + 100 * shade] : [170 + 60 * shade, 90 + 40 * shade, 40];
      // An iso-line or the zero contour crosses between this pixel and its right or lower neighbour.
      const right = x + 1 < width ? at(x + 1, y) : d;
      const below = y + 1 < height ? at(x, y + 1) : d;
      const band = Math.floor(d / spacing);
      if (band !== Math.floor(right / spacing) || band !== Math.floor(below / spacing)) rgb = rgb.map((c) => c * 0.7);
      if (Math.sign(d) !== Math.sign(right) || Math.sign(d) !== Math.sign(below)) rgb = [255, 255, 255];
      image.data.set([rgb[0]!, rgb[1]!, rgb[2]!, 255], i);
    }
  }
  context.putImageData(image, 0, 0);
}

/** The ray, each point P_i with its circle of radius h_i, the threshold and ZFAR. */
export function drawSteps(
  context: CanvasRenderingContext2D,
  trace: RayTrace,
  shownSteps: number,
  window: SliceWindow,
  height: number,
  marks: { threshold: number; zfar: number },
): void {
  const toX = (a: number) => (a - window.a0) * window.scale;
  const toY = (b: number) => height - (b - window.b0) * window.scale;
  context.save();
  context.lineWidth = 1.5;
  context.strokeStyle = 'rgba(255, 214, 90, 0.95)';
  context.beginPath();
  context.moveTo(toX(0), toY(0));
  context.lineTo(toX(Math.min(trace.t, marks.zfar * 1.5)), toY(0));
  context.stroke();
  trace.steps.slice(0, shownSteps).forEach((step, i) => {
    context.strokeStyle = i === shownSteps - 1 ? 'rgba(255, 120, 60, 1)' : 'rgba(255, 214, 90, 0.6)';
    context.beginPath();
    context.arc(toX(step.t), toY(0), Math.abs(step.h) * window.scale, 0, 2 * Math.PI);
    context.stroke();
    context.fillStyle = 'rgb(255, 214, 90)';
    context.beginPath();
    context.arc(toX(step.t), toY(0), 2.5, 0, 2 * Math.PI);
    context.fill();
  });
  context.fillStyle = 'rgb(255, 240, 200)';
  context.font = '11px system-ui, sans-serif';
  context.fillText('C', toX(0) + 4, toY(0) - 6);
  const zfarX = toX(marks.zfar);
  if (zfarX < context.canvas.width) {
    context.setLineDash([4, 4]);
    context.strokeStyle = 'rgba(255, 110, 110, 0.9)';
    context.beginPath();
    context.moveTo(zfarX, 0);
    context.lineTo(zfarX, height);
    context.stroke();
    context.fillStyle = 'rgb(255, 150, 150)';
    context.fillText('ZFAR', zfarX + 3, 12);
  }
  context.setLineDash([]);
  context.fillStyle = 'rgb(230, 230, 240)';
  context.fillText(`threshold ${marks.threshold}: the ray stops where h < threshold`, 6, height - 6);
  context.restore();
}

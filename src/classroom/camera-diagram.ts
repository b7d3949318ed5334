// The paper's Fig. 1, live: the camera C with its unit vectors f, r, u, the screen rectangle
// one focal length in front of it, the picked pixel and its ray. Drawn in an oblique view
// of the camera's own frame, labelled with world coordinates.

import type { Camera, Vec3 } from '../model/types';
import type { CameraBasis } from '../scene/camera';
import { formatNumber } from '../ui/slider';

const SVG = 'http://www.w3.org/2000/svg';
const SIZE = { width: 260, height: 200 };
/** Oblique projection of camera-frame coordinates (along r, u, f) to the drawing, `unit` pixels per unit. */
function projection(unit: number): (x: number, y: number, z: number) => [number, number] {
  return (x, y, z) => [70 + unit * (x + 0.62 * z), 150 - unit * (y + 0.38 * z)];
}

function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attributes: Record<string, string | number>,
  text?: string,
): SVGElementTagNameMap[K] {
  const element = document.createElementNS(SVG, tag);
  for (const [name, value] of Object.entries(attributes)) element.setAttribute(name, String(value));
  if (text !== undefined) element.textContent = text;
  return element;
}

const vectorText = (v: Vec3) => `(${v.map((c) => formatNumber(c)).join(', ')})`;

export interface PickedRay {
  /** The pixel's uv, as in the shader. */
  uv: [number, number];
  /** Where its march ended, if known. */
  t?: number;
}

export function drawCameraDiagram(
  host: SVGSVGElement,
  camera: Camera,
  basis: CameraBasis,
  aspect: number,
  ray: PickedRay | undefined,
): void {
  host.setAttribute('viewBox', `0 0 ${SIZE.width} ${SIZE.height}`);
  // Scaled so that the screen rectangle, however wide or far, fits the drawing.
  const project = projection(
    Math.min(52, 175 / (aspect + 0.62 * camera.focal + 0.3), 135 / (1 + 0.38 * camera.focal + 0.3)),
  );
  const parts: SVGElement[] = [];
  const line = (from: [number, number], to: [number, number], stroke: string, width = 1.5, dashed = false) =>
    parts.push(
      svg('line', {
        x1: from[0],
        y1: from[1],
        x2: to[0],
        y2: to[1],
        stroke,
        'stroke-width': width,
        ...(dashed ? { 'stroke-dasharray': '4 3' } : {}),
      }),
    );
  const label = (at: [number, number], text: string, fill = '#e7e9ee') =>
    parts.push(svg('text', { x: at[0], y: at[1], fill, 'font-size': 10 }, text));

  const f = camera.focal;
  const corners = [
    [-aspect, -1],
    [aspect, -1],
    [aspect, 1],
    [-aspect, 1],
  ].map(([x, y]) => project(x!, y!, f));
  parts.push(
    svg('polygon', {
      points: corners.map((c) => c.join(',')).join(' '),
      fill: 'rgba(120, 160, 255, 0.12)',
      stroke: '#7aa2ff',
      'stroke-width': 1,
    }),
  );
  label([corners[2]![0] - 40, corners[2]![1] - 4], 'screen');
  const c = project(0, 0, 0);
  line(c, project(0, 0, f), '#f08a4b', 2);
  line(c, project(1, 0, 0), '#6bd68b', 2);
  line(c, project(0, 1, 0), '#7aa2ff', 2);
  label(project(0, 0, f).map((v, i) => v + (i ? -6 : 4)) as [number, number], 'f', '#f08a4b');
  label(project(1.05, 0, 0), 'r', '#6bd68b');
  label(project(0, 1.08, 0), 'u', '#7aa2ff');
  parts.push(svg('circle', { cx: c[0], cy: c[1], r: 3.5, fill: '#fff' }));
  label([c[0] - 12, c[1] + 14], 'C');
  if (ray) {
    const [u, v] = ray.uv;
    const pixel = project(u, v, f);
    const length = Math.hypot(u, v, f);
    const reach = Math.min(ray.t ?? 2.5 * length, 2.5 * length) / length;
    line(c, project(u * reach, v * reach, f * reach), '#ffd65a', 1.5, ray.t === undefined);
    parts.push(svg('circle', { cx: pixel[0], cy: pixel[1], r: 3, fill: '#ffd65a' }));
    label([pixel[0] + 5, pixel[1] - 5], 'pixel', '#ffd65a');
  }
  const caption = svg('text', { x: 4, y: SIZE.height - 30, fill: '#9aa3b2', 'font-size': 9 });
  for (const [i, text] of [
    `C = ${vectorText(camera.position)}`,
    `f = ${vectorText(basis.forward)}  r = ${vectorText(basis.right)}`,
    `u = ${vectorText(basis.up)}  focal = ${formatNumber(f)}`,
  ].entries())
    caption.append(svg('tspan', { x: 4, dy: i ? 11 : 0 }, text));
  parts.push(caption);
  host.replaceChildren(...parts);
}

// The export region's box over the picture: its twelve edges projected with the scene's camera
// (the contract's camera model), in an SVG laid over the canvas.

import type { Scene, Vec3 } from '../model/types';
import type { Box } from '../scene/bounds';
import { cameraBasis } from '../scene/camera';

/** The twelve edges of the box, drawn over the picture with the scene's camera. */
export class BoxWireframe {
  private readonly svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  private readonly lines = Array.from({ length: 12 }, () =>
    document.createElementNS('http://www.w3.org/2000/svg', 'line'),
  );

  constructor(private readonly canvas: HTMLCanvasElement) {
    this.svg.classList.add('mesh-box');
    this.svg.setAttribute('aria-hidden', 'true');
    this.svg.append(...this.lines);
    canvas.after(this.svg);
  }

  hide(): void {
    this.svg.style.display = 'none';
  }

  show(scene: Scene, box: Box): void {
    const { canvas, svg } = this;
    const width = canvas.clientWidth;
    const height = canvas.clientHeight;
    Object.assign(svg.style, {
      display: 'block',
      left: `${canvas.offsetLeft}px`,
      top: `${canvas.offsetTop}px`,
      width: `${width}px`,
      height: `${height}px`,
    });
    svg.setAttribute('viewBox', `0 0 ${width} ${height}`);
    const { forward, right, up } = cameraBasis(scene.camera);
    const eye = scene.camera.position;
    // Camera space (along right, up, forward); the screen is the paper's uv, y up, spanning the height.
    const toCamera = (p: Vec3): Vec3 => {
      const d: Vec3 = [p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]];
      const along = (axis: Vec3) => d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2];
      return [along(right), along(up), along(forward)];
    };
    const toScreen = (c: Vec3): [number, number] => {
      const scale = (scene.camera.focal / c[2]) * (height / 2);
      return [width / 2 + c[0] * scale, height / 2 - c[1] * scale];
    };
    const near = 1e-3;
    const corner = (i: number): Vec3 => [0, 1, 2].map((a) => ((i >> a) & 1 ? box.max[a]! : box.min[a]!)) as Vec3;
    let line = 0;
    for (let i = 0; i < 8; i++) {
      for (let a = 0; a < 3; a++) {
        if ((i >> a) & 1) continue;
        let p = toCamera(corner(i));
        let q = toCamera(corner(i | (1 << a)));
        const element = this.lines[line++]!;
        // A part behind the camera is cut off where the edge crosses the near plane.
        if (p[2] < near && q[2] < near) {
          element.setAttribute('visibility', 'hidden');
          continue;
        }
        const cut = (from: Vec3, to: Vec3): Vec3 => {
          const t = (near - from[2]) / (to[2] - from[2]);
          return from.map((v, k) => v + (to[k]! - v) * t) as Vec3;
        };
        if (p[2] < near) p = cut(p, q);
        if (q[2] < near) q = cut(q, p);
        const [x1, y1] = toScreen(p);
        const [x2, y2] = toScreen(q);
        for (const [name, value] of [
          ['x1', x1],
          ['y1', y1],
          ['x2', x2],
          ['y2', y2],
        ] as const)
          element.setAttribute(name, value.toFixed(1));
        element.setAttribute('visibility', 'visible');
      }
    }
  }
}

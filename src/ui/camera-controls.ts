// Camera by mouse, touch and keys: drag to orbit, wheel or pinch to zoom, right-drag, shift-drag
// or two fingers to pan; arrows orbit, shift+arrows pan, + and − zoom.

import type { Camera } from '../model/types';
import { orbit, pan, zoom } from '../scene/camera';

const ORBIT_PER_PIXEL = 0.008;
const KEY_ORBIT = 0.08;
const DRAG_THRESHOLD_PX = 3;

export interface CameraControlsOptions {
  canvas: HTMLCanvasElement;
  camera(): Camera;
  change(camera: Camera): void;
  /** Whether plain arrow keys belong to someone else (the classroom's crosshair). */
  arrowsTaken(): boolean;
}

export function attachCameraControls(options: CameraControlsOptions): void {
  const { canvas } = options;
  const pointers = new Map<number, { x: number; y: number }>();
  let dragged = false;
  let start = { x: 0, y: 0 };
  canvas.style.touchAction = 'none';

  const spread = () => {
    const [a, b] = [...pointers.values()];
    return a && b ? { distance: Math.hypot(a.x - b.x, a.y - b.y), x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 } : undefined;
  };

  canvas.addEventListener('pointerdown', (event) => {
    pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
    canvas.setPointerCapture(event.pointerId);
    if (pointers.size === 1) {
      dragged = false;
      start = { x: event.clientX, y: event.clientY };
    }
  });
  canvas.addEventListener('pointermove', (event) => {
    const last = pointers.get(event.pointerId);
    if (!last) return;
    const before = spread();
    pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
    if (!dragged && Math.hypot(event.clientX - start.x, event.clientY - start.y) < DRAG_THRESHOLD_PX) return;
    dragged = true;
    const height = canvas.getBoundingClientRect().height || 1;
    const after = spread();
    let camera = options.camera();
    if (before && after) {
      camera = zoom(camera, before.distance / Math.max(after.distance, 1));
      camera = pan(camera, -(after.x - before.x) / height, (after.y - before.y) / height);
    } else if (event.buttons === 2 || event.shiftKey) {
      camera = pan(camera, -(event.clientX - last.x) / height, (event.clientY - last.y) / height);
    } else {
      camera = orbit(camera, -(event.clientX - last.x) * ORBIT_PER_PIXEL, (event.clientY - last.y) * ORBIT_PER_PIXEL);
    }
    options.change(camera);
  });
  const release = (event: PointerEvent) => pointers.delete(event.pointerId);
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  // A drag is not a click: the click that ends it must not pick a pixel.
  canvas.addEventListener(
    'click',
    (event) => {
      if (dragged) event.stopImmediatePropagation();
    },
    { capture: true },
  );
  canvas.addEventListener('contextmenu', (event) => event.preventDefault());
  canvas.addEventListener(
    'wheel',
    (event) => {
      event.preventDefault();
      options.change(zoom(options.camera(), Math.exp(event.deltaY * 0.001)));
    },
    { passive: false },
  );
  canvas.addEventListener('keydown', (event) => {
    const arrows: Record<string, [number, number]> = {
      ArrowLeft: [1, 0],
      ArrowRight: [-1, 0],
      ArrowUp: [0, 1],
      ArrowDown: [0, -1],
    };
    const arrow = arrows[event.key];
    if (arrow && options.arrowsTaken()) return;
    let camera: Camera | undefined;
    if (arrow && event.shiftKey) camera = pan(options.camera(), -arrow[0] * 0.05, arrow[1] * 0.05);
    else if (arrow) camera = orbit(options.camera(), arrow[0] * KEY_ORBIT, arrow[1] * KEY_ORBIT);
    else if (event.key === '+' || event.key === '=') camera = zoom(options.camera(), 0.9);
    else if (event.key === '-' || event.key === '_') camera = zoom(options.camera(), 1 / 0.9);
    if (!camera) return;
    event.preventDefault();
    options.change(camera);
  });
}

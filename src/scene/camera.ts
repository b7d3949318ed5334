import type { Camera, Vec3 } from '../model/types';
import { add, cross, dot, length, normalize, rotate, scale, sub } from '../model/vec';

/**
 * Why a camera has no view (its target on its position, or its up along the view), for the
 * parser's message and for an animation's moment that would have none; undefined when it has one.
 */
export function cameraFault(camera: Camera): 'target' | 'up' | undefined {
  const f = sub(camera.target, camera.position);
  if (length(f) === 0) return 'target';
  if (length(cross(camera.up, f)) <= 1e-9 * length(camera.up) * length(f)) return 'up';
  return undefined;
}

export interface CameraBasis {
  forward: Vec3;
  right: Vec3;
  up: Vec3;
}

/** The paper's camera: f = normalize(target − position), r = normalize(cross(up, f)), u = cross(f, r). */
export function cameraBasis(camera: Camera): CameraBasis {
  const forward = normalize(sub(camera.target, camera.position));
  const right = normalize(cross(camera.up, forward));
  return { forward, right, up: cross(forward, right) };
}

/** Turns the camera around its target: azimuth about up, elevation toward it, kept off the poles. */
export function orbit(camera: Camera, azimuth: number, elevation: number): Camera {
  const up = normalize(camera.up);
  let offset = sub(camera.position, camera.target);
  offset = rotate(offset, up, azimuth);
  const distance = Math.hypot(...offset);
  const angleFromUp = Math.acos(Math.max(-1, Math.min(1, dot(offset, up) / distance)));
  // Turning about up × offset by a positive angle moves the offset away from up.
  const limited = Math.max(0.05, Math.min(Math.PI - 0.05, angleFromUp + elevation));
  const axis = normalize(cross(up, offset));
  offset = rotate(offset, axis, limited - angleFromUp);
  return { ...camera, position: add(camera.target, offset) };
}

/** Moves the camera toward (factor < 1) or away from its target. */
export function zoom(camera: Camera, factor: number): Camera {
  const offset = sub(camera.position, camera.target);
  const distance = Math.hypot(...offset);
  const next = Math.max(0.02, Math.min(5e4, distance * factor));
  return { ...camera, position: add(camera.target, scale(offset, next / distance)) };
}

/** Slides camera and target sideways and up, by fractions of the distance between them. */
export function pan(camera: Camera, right: number, upward: number): Camera {
  const basis = cameraBasis(camera);
  const distance = Math.hypot(...sub(camera.position, camera.target));
  const shift = add(scale(basis.right, right * distance), scale(basis.up, upward * distance));
  return { ...camera, position: add(camera.position, shift), target: add(camera.target, shift) };
}

/** Looks at `point` from the current direction, from `distance` away. */
export function frame(camera: Camera, point: Vec3, distance: number): Camera {
  const direction = normalize(sub(camera.position, camera.target));
  return { ...camera, target: point, position: add(point, scale(direction, distance)) };
}

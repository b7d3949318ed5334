// What a video is made of, before any pixel is drawn: how many frames, the scene of each, and
// the sizes and rates the panel accepts. Pure, so the turntable's maths is unit-tested.

import type { Camera, Scene } from '../../model/types';
import { add, rotate, sub } from '../../model/vec';
import { sceneAt } from '../../scene/animation';

/**
 * What moves in the video: the scene's own animation, or the camera turning once around its
 * target in `seconds`, the scene held as it is at the moment `at` of its animation.
 */
export type VideoMotion = { kind: 'animation' } | { kind: 'turntable'; seconds: number; at: number };

export const FRAME_RATES = [24, 30, 60] as const;
export type FrameRate = (typeof FRAME_RATES)[number];

export const VIDEO_SIZE = { min: 16, max: 1920 } as const;
export const TURNTABLE_SECONDS = { min: 1, max: 60, default: 6 } as const;

export interface VideoPlan {
  motion: VideoMotion;
  width: number;
  height: number;
  fps: FrameRate;
}

/** Even sides in VIDEO_SIZE: the encoders' 4:2:0 colour planes are half the size of the picture. */
export function validSize(width: number, height: number): boolean {
  return [width, height].every(
    (side) => Number.isInteger(side) && side % 2 === 0 && side >= VIDEO_SIZE.min && side <= VIDEO_SIZE.max,
  );
}

export function validTurntableSeconds(seconds: number): boolean {
  return Number.isFinite(seconds) && seconds >= TURNTABLE_SECONDS.min && seconds <= TURNTABLE_SECONDS.max;
}

/** The video's length in seconds: the animation's duration, or one turn of the turntable. */
export function videoSeconds(scene: Scene, motion: VideoMotion): number {
  return motion.kind === 'turntable' ? motion.seconds : (scene.animation?.duration ?? 0);
}

/** Frames in the video: frame i shows the moment i / fps, for every moment before the end. */
export function frameCount(seconds: number, fps: number): number {
  return Math.max(1, Math.round(seconds * fps));
}

/**
 * The camera turned about its up vector through its target, by the right-hand rule, a whole
 * turn every `seconds`: at 0 it is the camera itself, exactly. Target, up and focal stay.
 */
export function turntableCamera(camera: Camera, seconds: number, time: number): Camera {
  const angle = (2 * Math.PI * time) / seconds;
  const offset = rotate(sub(camera.position, camera.target), camera.up, angle);
  return { ...camera, position: add(camera.target, offset) };
}

/** The scene of frame `index`: the animation at index / fps, or the held scene seen from the turning camera. */
export function frameScene(scene: Scene, motion: VideoMotion, fps: number, index: number): Scene {
  const time = index / fps;
  if (motion.kind === 'animation') return sceneAt(scene, time);
  const still = sceneAt(scene, motion.at);
  return { ...still, camera: turntableCamera(still.camera, motion.seconds, time) };
}

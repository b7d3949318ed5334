// The scene document, version 1 (see docs/scene-format.md), as the app holds it after parsing:
// every default filled in, every number checked.

export type Vec3 = [number, number, number];

export type ParamValue = number | Vec3 | string;

/**
 * The node types, one per catalogue entry. src/catalogue/entries.ts fills this registry in
 * (declaration merging), so the union follows the catalogue while this leaf imports nothing.
 */
// biome-ignore lint/suspicious/noEmptyInterface: filled in by src/catalogue/entries.ts
export interface NodeTypeRegistry {}
export type NodeType = keyof NodeTypeRegistry & string;

export interface Camera {
  position: Vec3;
  target: Vec3;
  up: Vec3;
  focal: number;
}

/**
 * How rays are marched: `sphere` is the paper's loop from t = 0; `auto` lengthens each step
 * from the slope of the distance along the ray (auto-relaxed sphere tracing, with a step back
 * when it overshoots); `cone` first marches one cone per block of pixels at low resolution,
 * and each pixel's loop starts where its cone was still empty; `coneAuto` does both.
 * See shaders/core/march.glsl and cone.glsl.
 */
export const MARCH_METHODS = ['sphere', 'auto', 'cone', 'coneAuto'] as const;
export type MarchMethod = (typeof MARCH_METHODS)[number];

export interface March {
  iterations: number;
  threshold: number;
  zfar: number;
  relaxation: number;
  method: MarchMethod;
}

export const RENDER_MODES = ['flat', 'phong', 'steps', 'normals', 'depth'] as const;
export type RenderMode = (typeof RENDER_MODES)[number];

export interface Render {
  mode: RenderMode;
  background: Vec3;
  light: Vec3;
  /** marchlab's additions to the contract, used in phong mode only. */
  shadows: boolean;
  occlusion: boolean;
  /** Density of the fog toward the background colour, per unit of distance. */
  fog: number;
  /** Anti-aliasing: jittered samples per pixel, averaged once the picture is still. */
  samples: number;
}

export interface SceneNode {
  type: NodeType;
  label?: string;
  /** Every parameter of the node's catalogue entry, defaults filled in. */
  params: Record<string, ParamValue>;
  children: SceneNode[];
}

export interface Scene {
  version: 1;
  title?: string;
  camera: Camera;
  march: March;
  render: Render;
  root: SceneNode;
}

export const SCENE_VERSION = 1;
export const MAX_NODES = 256;
export const MAX_DEPTH = 32;
export const MAX_TITLE_LENGTH = 120;
export const MAX_LABEL_LENGTH = 60;

// The scene document, version 1 (see docs/scene-format.md), as the app holds it after parsing:
// every default filled in, every number checked.

export type Vec3 = [number, number, number];

export type ParamValue = number | Vec3 | string;

/** Every node type of the catalogue; src/catalogue/ has one entry for each (a test checks). */
// biome-ignore format: a table, grouped as the catalogue is
export const NODE_TYPES = [
  // primitives and fractals
  'sphere', 'box', 'roundBox', 'torus', 'capsule', 'cylinder', 'cone', 'plane', 'menger', 'mandelbulb', 'terrain',
  'boxFrame', 'cappedTorus', 'link', 'hexPrism', 'triPrism', 'roundCylinder', 'roundCone', 'solidAngle', 'cutSphere',
  'cutHollowSphere', 'deathStar', 'ellipsoid', 'octahedron', 'pyramid', 'rhombus', 'vesica', 'infiniteCylinder',
  'infiniteCone', 'triangle', 'quad', 'horseshoe',
  // transforms, modifiers and repeats
  'translate', 'rotate', 'scale', 'round', 'onion', 'mirror', 'symmetry', 'polarRepeat', 'repeat', 'repeatLimited',
  'twist', 'bend', 'elongate', 'displace',
  // combiners
  'union', 'intersection', 'subtraction', 'xor', 'chamferUnion', 'chamferIntersection', 'stairsUnion', 'roundUnion',
  'smoothUnion', 'smoothIntersection', 'smoothSubtraction',
] as const;
export type NodeType = (typeof NODE_TYPES)[number];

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

// Turns untrusted JSON (a link, a pasted file) into a Scene, or into errors that each name
// the path of the bad field. Nothing from the document is trusted: unknown fields are
// errors, every number is range-checked, and the size of the tree is bounded.

import { CATALOGUE, catalogueEntry, childRange } from '../catalogue/entries';
import type { ParamSpec } from '../catalogue/types';
import { inRange } from '../model/range';
import {
  type Camera,
  MARCH_METHODS,
  MAX_DEPTH,
  MAX_LABEL_LENGTH,
  MAX_NODES,
  MAX_TITLE_LENGTH,
  type March,
  type ParamValue,
  RENDER_MODES,
  type Render,
  SCENE_VERSION,
  type Scene,
  type SceneNode,
  type Vec3,
} from '../model/types';
import { cross, length, sub } from '../model/vec';
import { DEFAULT_CAMERA, DEFAULT_MARCH, DEFAULT_RENDER } from './defaults';

export interface SceneError {
  /** Where in the document, e.g. `root.children[1].radius`; empty for the document itself. */
  path: string;
  message: string;
}

export type ParseResult = { ok: true; scene: Scene } | { ok: false; errors: SceneError[] };

export function formatSceneError(error: SceneError): string {
  return error.path ? `${error.path}: ${error.message}` : error.message;
}

const MAX_REPORTED_ERRORS = 20;

export const MARCH_RANGES = {
  iterations: { min: 1, max: 4096, integer: true },
  threshold: { min: 1e-6, max: 1 },
  zfar: { min: 0.01, max: 1e5 },
  relaxation: { min: 0.1, max: 1.99 },
} as const;
const CAMERA_LIMIT = 1e5;
/** Shorter directions vanish in float32 on the GPU. */
export const MIN_DIRECTION_LENGTH = 1e-6;
const FOCAL_RANGE = { min: 0.05, max: 20 };
export const FOG_RANGE = { min: 0, max: 10 } as const;
export const SAMPLES_RANGE = { min: 1, max: 64, integer: true } as const;

type Json = unknown;

function valueText(value: Json): string {
  if (value === undefined) return 'nothing';
  if (typeof value === 'number' && !Number.isFinite(value)) return String(value);
  let text: string;
  try {
    text = JSON.stringify(value) ?? String(value);
  } catch {
    text = String(value);
  }
  return text.length > 40 ? `${text.slice(0, 37)}...` : text;
}

function isRecord(value: Json): value is Record<string, Json> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

function closest(word: string, candidates: readonly string[]): string | undefined {
  const distance = (a: string, b: string): number => {
    const row = Array.from({ length: b.length + 1 }, (_, j) => j);
    for (let i = 1; i <= a.length; i++) {
      let diagonal = row[0]!;
      row[0] = i;
      for (let j = 1; j <= b.length; j++) {
        const above = row[j]!;
        row[j] = Math.min(
          above + 1,
          row[j - 1]! + 1,
          diagonal + (a[i - 1]!.toLowerCase() === b[j - 1]!.toLowerCase() ? 0 : 1),
        );
        diagonal = above;
      }
    }
    return row[b.length]!;
  };
  let best: string | undefined;
  let bestDistance = Math.max(2, Math.floor(word.length / 3)) + 1;
  for (const candidate of candidates) {
    const d = distance(word, candidate);
    if (d < bestDistance) {
      best = candidate;
      bestDistance = d;
    }
  }
  return best;
}

class Parser {
  readonly errors: SceneError[] = [];
  private nodeCount = 0;

  fail(path: string, message: string): void {
    if (this.errors.length < MAX_REPORTED_ERRORS) this.errors.push({ path, message });
  }

  /** Reports every key that is not `allowed` (the fields the message lists) nor checked elsewhere. */
  knownFields(
    object: Record<string, Json>,
    path: string,
    allowed: readonly string[],
    owner: string,
    checkedElsewhere: readonly string[] = [],
  ): void {
    for (const key of Object.keys(object)) {
      if (allowed.includes(key) || checkedElsewhere.includes(key)) continue;
      const suggestion = closest(key, allowed);
      const hint = suggestion ? ` (did you mean "${suggestion}"?)` : '';
      this.fail(join(path, key), `unknown field${hint}; ${owner} takes ${allowed.map((f) => `"${f}"`).join(', ')}`);
    }
  }

  number(value: Json, path: string, min: number, max: number, fallback: number, integer = false): number {
    if (value === undefined) return fallback;
    const kind = integer ? 'an integer' : 'a number';
    if (!inRange(value, { min, max, integer })) {
      this.fail(path, `expected ${kind} in ${min}…${max}, got ${valueText(value)}`);
      return fallback;
    }
    // JSON has no −0, so a document read back from its own JSON must not hold one either.
    return value === 0 ? 0 : value;
  }

  vec3(value: Json, path: string, min: number, max: number, fallback: Vec3, nonZero = false, integer = false): Vec3 {
    if (value === undefined) return [...fallback];
    if (!Array.isArray(value) || value.length !== 3) {
      this.fail(path, `expected 3 numbers [x, y, z], got ${valueText(value)}`);
      return [...fallback];
    }
    const errorsBefore = this.errors.length;
    const result = value.map((component, i) =>
      this.number(component, `${path}[${i}]`, min, max, fallback[i]!, integer),
    ) as Vec3;
    if (nonZero && this.errors.length === errorsBefore && Math.hypot(...result) < MIN_DIRECTION_LENGTH) {
      this.fail(
        path,
        `expected a direction, got ${result.every((c) => c === 0) ? 'the zero vector [0, 0, 0]' : `a vector shorter than ${MIN_DIRECTION_LENGTH}`}`,
      );
    }
    return result;
  }

  choice<T extends string>(value: Json, path: string, options: readonly T[], fallback: T): T {
    if (value === undefined) return fallback;
    if (typeof value === 'string' && (options as readonly string[]).includes(value)) return value as T;
    this.fail(path, `expected one of ${options.map((o) => `"${o}"`).join(', ')}, got ${valueText(value)}`);
    return fallback;
  }

  boolean(value: Json, path: string, fallback: boolean): boolean {
    if (value === undefined) return fallback;
    if (typeof value !== 'boolean') {
      this.fail(path, `expected true or false, got ${valueText(value)}`);
      return fallback;
    }
    return value;
  }

  text(value: Json, path: string, maxLength: number): string | undefined {
    if (value === undefined) return undefined;
    if (typeof value !== 'string' || value.length > maxLength) {
      this.fail(path, `expected text of at most ${maxLength} characters, got ${valueText(value)}`);
      return undefined;
    }
    return value;
  }

  param(spec: ParamSpec, value: Json, path: string): ParamValue {
    switch (spec.kind) {
      case 'float':
        return this.number(value, path, spec.min, spec.max, spec.default);
      case 'int':
        return this.number(value, path, spec.min, spec.max, spec.default, true);
      case 'vec3':
        return this.vec3(value, path, spec.min, spec.max, spec.default, spec.direction, spec.integer);
      case 'color':
        return this.vec3(value, path, 0, 1, spec.default);
      case 'enum':
        return this.choice(value, path, spec.options, spec.default);
    }
  }

  node(value: Json, path: string, depth: number): SceneNode | undefined {
    this.nodeCount++;
    if (this.nodeCount > MAX_NODES) {
      if (this.nodeCount === MAX_NODES + 1) this.fail(path, `too many nodes: a scene has at most ${MAX_NODES}`);
      return undefined;
    }
    if (depth > MAX_DEPTH) {
      this.fail(path, `nested too deep: a scene is at most ${MAX_DEPTH} levels deep`);
      return undefined;
    }
    if (!isRecord(value)) {
      this.fail(path, `expected a node {"type": ...}, got ${valueText(value)}`);
      return undefined;
    }
    const type = value.type;
    const entry = typeof type === 'string' && Object.hasOwn(value, 'type') ? catalogueEntry(type) : undefined;
    if (!entry) {
      const suggestion =
        typeof type === 'string'
          ? closest(
              type,
              CATALOGUE.map((e) => e.type),
            )
          : undefined;
      const hint = suggestion ? ` (did you mean "${suggestion}"?)` : '';
      this.fail(
        join(path, 'type'),
        type === undefined ? 'missing node type' : `unknown node type ${valueText(type)}${hint}`,
      );
      return undefined;
    }
    // A primitive may say "children": [] (it has none); any child at all is an error.
    if (
      entry.kind === 'primitive' &&
      value.children !== undefined &&
      !(Array.isArray(value.children) && value.children.length === 0)
    ) {
      const count = Array.isArray(value.children) ? `${value.children.length}` : valueText(value.children);
      this.fail(join(path, 'children'), `a ${entry.type} is a primitive and takes no children, got ${count}`);
    }
    const fields = [
      'type',
      'label',
      ...entry.params.map((p) => p.name),
      ...(entry.kind === 'primitive' ? [] : ['children']),
    ];
    this.knownFields(value, path, fields, `a ${entry.type} node`, ['children']);

    const params: Record<string, ParamValue> = {};
    for (const spec of entry.params) params[spec.name] = this.param(spec, value[spec.name], join(path, spec.name));
    const problem = entry.check?.(params);
    if (problem) this.fail(join(path, problem.param), problem.message);

    const node: SceneNode = { type: entry.type, params, children: [] };
    const label = this.text(value.label, join(path, 'label'), MAX_LABEL_LENGTH);
    if (label !== undefined) node.label = label;

    if (entry.kind === 'primitive') return node;
    const children = value.children;
    const range = childRange(entry);
    const childrenPath = join(path, 'children');
    if (!Array.isArray(children)) {
      this.fail(childrenPath, `expected a list of child nodes, got ${valueText(children)}`);
      return node;
    }
    if (children.length < range.min || children.length > range.max) {
      const wanted = range.max === range.min ? `exactly ${range.min}` : `at least ${range.min}`;
      this.fail(
        childrenPath,
        `a ${entry.type} takes ${wanted} ${range.min === 1 ? 'child' : 'children'}, got ${children.length}`,
      );
    }
    for (let i = 0; i < children.length && this.nodeCount <= MAX_NODES; i++) {
      const child = this.node(children[i], `${childrenPath}[${i}]`, depth + 1);
      if (child) node.children.push(child);
    }
    return node;
  }

  camera(value: Json): Camera {
    if (value === undefined) return structuredClone(DEFAULT_CAMERA);
    if (!isRecord(value)) {
      this.fail('camera', `expected an object, got ${valueText(value)}`);
      return structuredClone(DEFAULT_CAMERA);
    }
    this.knownFields(value, 'camera', ['position', 'target', 'up', 'focal'], 'the camera');
    const camera: Camera = {
      position: this.vec3(value.position, 'camera.position', -CAMERA_LIMIT, CAMERA_LIMIT, DEFAULT_CAMERA.position),
      target: this.vec3(value.target, 'camera.target', -CAMERA_LIMIT, CAMERA_LIMIT, DEFAULT_CAMERA.target),
      up: this.vec3(value.up, 'camera.up', -CAMERA_LIMIT, CAMERA_LIMIT, DEFAULT_CAMERA.up, true),
      focal: this.number(value.focal, 'camera.focal', FOCAL_RANGE.min, FOCAL_RANGE.max, DEFAULT_CAMERA.focal),
    };
    const f = sub(camera.target, camera.position);
    if (length(f) === 0)
      this.fail('camera.target', 'must differ from camera.position (the camera needs a direction to look in)');
    else if (length(cross(camera.up, f)) <= 1e-9 * length(camera.up) * length(f)) {
      this.fail('camera.up', 'must not point along the viewing direction (target − position)');
    }
    return camera;
  }

  march(value: Json): March {
    if (value === undefined) return { ...DEFAULT_MARCH };
    if (!isRecord(value)) {
      this.fail('march', `expected an object, got ${valueText(value)}`);
      return { ...DEFAULT_MARCH };
    }
    this.knownFields(value, 'march', [...Object.keys(MARCH_RANGES), 'method'], 'march');
    const r = MARCH_RANGES;
    return {
      iterations: this.number(
        value.iterations,
        'march.iterations',
        r.iterations.min,
        r.iterations.max,
        DEFAULT_MARCH.iterations,
        true,
      ),
      threshold: this.number(
        value.threshold,
        'march.threshold',
        r.threshold.min,
        r.threshold.max,
        DEFAULT_MARCH.threshold,
      ),
      zfar: this.number(value.zfar, 'march.zfar', r.zfar.min, r.zfar.max, DEFAULT_MARCH.zfar),
      relaxation: this.number(
        value.relaxation,
        'march.relaxation',
        r.relaxation.min,
        r.relaxation.max,
        DEFAULT_MARCH.relaxation,
      ),
      method: this.choice(value.method, 'march.method', MARCH_METHODS, DEFAULT_MARCH.method),
    };
  }

  render(value: Json): Render {
    if (value === undefined) return structuredClone(DEFAULT_RENDER);
    if (!isRecord(value)) {
      this.fail('render', `expected an object, got ${valueText(value)}`);
      return structuredClone(DEFAULT_RENDER);
    }
    this.knownFields(
      value,
      'render',
      ['mode', 'background', 'light', 'shadows', 'occlusion', 'fog', 'samples'],
      'render',
    );
    return {
      mode: this.choice(value.mode, 'render.mode', RENDER_MODES, DEFAULT_RENDER.mode),
      background: this.vec3(value.background, 'render.background', 0, 1, DEFAULT_RENDER.background),
      light: this.vec3(value.light, 'render.light', -1000, 1000, DEFAULT_RENDER.light, true),
      shadows: this.boolean(value.shadows, 'render.shadows', DEFAULT_RENDER.shadows),
      occlusion: this.boolean(value.occlusion, 'render.occlusion', DEFAULT_RENDER.occlusion),
      fog: this.number(value.fog, 'render.fog', FOG_RANGE.min, FOG_RANGE.max, DEFAULT_RENDER.fog),
      samples: this.number(
        value.samples,
        'render.samples',
        SAMPLES_RANGE.min,
        SAMPLES_RANGE.max,
        DEFAULT_RENDER.samples,
        true,
      ),
    };
  }
}

function join(path: string, key: string): string {
  return path ? `${path}.${key}` : key;
}

const TOP_LEVEL_FIELDS = ['version', 'title', 'camera', 'march', 'render', 'root'];

/** Validates a parsed JSON value as a scene document of version 1. */
export function parseScene(document: Json): ParseResult {
  const parser = new Parser();
  if (!isRecord(document)) {
    parser.fail('', `a scene is a JSON object {"version": 1, "root": ...}, got ${valueText(document)}`);
    return { ok: false, errors: parser.errors };
  }
  const version = document.version;
  if (version === undefined) {
    parser.fail('version', `missing: a scene document says "version": ${SCENE_VERSION}`);
  } else if (typeof version === 'number' && Number.isInteger(version) && version > SCENE_VERSION) {
    parser.fail(
      'version',
      `this scene was made by a newer marchlab (version ${version}); this app reads version ${SCENE_VERSION}`,
    );
    return { ok: false, errors: parser.errors };
  } else if (version !== SCENE_VERSION) {
    parser.fail('version', `expected ${SCENE_VERSION}, got ${valueText(version)}`);
  }
  parser.knownFields(document, '', TOP_LEVEL_FIELDS, 'a scene document');
  const title = parser.text(document.title, 'title', MAX_TITLE_LENGTH);
  const camera = parser.camera(document.camera);
  const march = parser.march(document.march);
  const render = parser.render(document.render);
  const root =
    document.root === undefined
      ? parser.fail('root', 'missing: a scene needs a root node')
      : parser.node(document.root, 'root', 1);
  if (parser.errors.length > 0 || !root) return { ok: false, errors: parser.errors };
  const scene: Scene = { version: SCENE_VERSION, camera, march, render, root };
  if (title !== undefined) scene.title = title;
  return { ok: true, scene };
}

/** Parses JSON text, then validates it. */
export function parseSceneText(text: string): ParseResult {
  let document: Json;
  try {
    document = JSON.parse(text);
  } catch (error) {
    const detail = error instanceof Error ? error.message : String(error);
    return { ok: false, errors: [{ path: '', message: `the scene is not valid JSON (${detail})` }] };
  }
  return parseScene(document);
}

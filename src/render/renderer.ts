// Draws a Scene on a Surface with two kinds of program made from the same generated scene
// functions. The uniform program is compiled when the tree's shape (or the look, or the march
// method) changes; every number is a uniform, so edits while dragging never recompile. Once
// the scene holds still the app asks for the specialised program, with the numbers baked in
// as constants, built without blocking the page; it draws the same pixels, faster. The camera
// stays a uniform in both. Every pass (the image, the probe, the trace) shares the scene code.

import {
  CONE_BLOCK,
  compileErrorPlace,
  type GeneratedShader,
  generateShader,
  type ShaderPass,
  shaderKey,
  usesCone,
} from '../codegen/codegen';
import { runFloatPass, runFloatPassLater, uploadFloatTexture } from '../gl/float-pass';
import { FloatTarget } from '../gl/float-target';
import { type DrawTarget, drawInto } from '../gl/frame-buffers';
import { type BuildResult, PendingBuild, type ShaderProgram } from '../gl/program';
import type { Surface } from '../gl/surface';
import type { Scene, Vec3 } from '../model/types';
import { bakeUniforms, LIVE_UNIFORMS } from './specialise';
import { type SceneUniform, sceneUniforms, type View } from './uniforms';

/** Which program draws: the specialised one where it is built ('best'), or the one named. */
export type ProgramChoice = 'best' | 'uniform' | 'specialised';

/** A failure may name the node and the line of the generated source that the compiler rejected. */
/**
 * `specialised`: drawn by the specialised program; `final`: no better program is to come
 * (it is the specialised one, or that one could not be built).
 */
export type RenderResult =
  | { ok: true; specialised: boolean; final: boolean }
  | { ok: false; message: string; node?: string; line?: number };

/** How far the specialised program of a scene has got. */
export type SpecialiseState = 'ready' | 'pending' | 'failed';

export interface ProbeSample {
  distance: number;
  color: Vec3;
}
export type ProbePoint = Vec3 | [number, number, number, number];
export type ProbeResult = { ok: true; samples: ProbeSample[] } | { ok: false; message: string };

export type { View } from './uniforms';

/** Where and how `render` draws; by default into the canvas, every pixel of the view, through pixel centres. */
export interface DrawOptions extends DrawTarget {
  /** Offset of every ray from its pixel's centre, in pixels: an anti-aliasing sample. */
  jitter?: readonly [number, number];
  /** Which image program draws (by default the specialised one where it is built). */
  program?: ProgramChoice;
}

export type TraceResult = { ok: true; meanSteps: number; maxSteps: number } | { ok: false; message: string };

export type RayOutcome = 'hit' | 'missed' | 'exhausted';
const OUTCOMES: readonly RayOutcome[] = ['hit', 'missed', 'exhausted']; // RAY_HIT, RAY_MISSED, RAY_EXHAUSTED in core/march.glsl

export interface RayStep {
  t: number;
  h: number;
  point: Vec3;
}

export interface RayTrace {
  direction: Vec3;
  outcome: RayOutcome;
  /** Where the ray ended. */
  t: number;
  normal: Vec3;
  color: Vec3;
  /** Evaluations of the ray's own loop. */
  totalSteps: number;
  /** Where the loop started: 0, or where the cone pre-pass left the ray's block. */
  startT: number;
  /** The ray's share of the cone pre-pass's evaluations. */
  sharedSteps: number;
  /** The first MAX_INSPECTED_STEPS steps. */
  steps: RayStep[];
}

export type RayTraceResult = { ok: true; trace: RayTrace } | { ok: false; message: string };

export const MAX_INSPECTED_STEPS = 1024;

interface Compiled {
  shader: GeneratedShader;
  program: ShaderProgram;
}

// Uniform vectors the core shader declares besides uParams (core/uniforms.glsl), with room to spare.
const CORE_UNIFORM_VECTORS = 16;
const PROGRAMS_KEPT = 8;
const PROBE_ROW = 1024;
const CONE_TEXTURE_UNIT = 1;

type Failure = Extract<RenderResult, { ok: false }>;

/** Programs by key, the most recently used last, the oldest disposed beyond `limit`. */
class ProgramCache {
  private readonly entries = new Map<string, Compiled>();

  constructor(private readonly limit: number) {}

  get(key: string): Compiled | undefined {
    const cached = this.entries.get(key);
    if (cached) {
      this.entries.delete(key);
      this.entries.set(key, cached);
    }
    return cached;
  }

  add(key: string, compiled: Compiled): void {
    this.entries.set(key, compiled);
    if (this.entries.size <= this.limit) return;
    const [oldestKey, oldest] = this.entries.entries().next().value as [string, Compiled];
    oldest.program.dispose();
    this.entries.delete(oldestKey);
  }

  /** After a lost context the programs are gone with it: nothing to dispose. */
  clear(): void {
    this.entries.clear();
  }
}

function compileFailure(shader: GeneratedShader, built: Extract<BuildResult, { ok: false }>): Failure {
  const { node, line } = compileErrorPlace(shader, built.log);
  const where = node ? ` at node ${node}` : '';
  return {
    ok: false,
    node,
    line,
    message: `The GPU could not compile the shader for this scene${where} (${built.stage} stage): ${built.log.trim().split('\n')[0]}`,
  };
}

export class SceneRenderer {
  private readonly programs = new ProgramCache(PROGRAMS_KEPT);
  /** Specialised image programs, keyed by their source, which holds every number. */
  private readonly specialisedPrograms = new ProgramCache(PROGRAMS_KEPT);
  /** Uniform programs being built without blocking the page, by key (see `programsReady`). */
  private readonly building = new Map<string, { shader: GeneratedShader; build: PendingBuild }>();
  /** At most one specialised build at a time: a newer scene's replaces it. */
  private pending: { source: string; shader: GeneratedShader; build: PendingBuild } | undefined;
  /** Sources whose specialised build failed: the uniform program stays their final one. */
  private readonly failedSources = new Set<string>();
  private coneTarget: FloatTarget | undefined;
  private meshTarget: FloatTarget | undefined;
  /** Image draws made, and whether the last was the specialised program's (for `stats()`). */
  draws = 0;
  lastDrawSpecialised = false;
  /** What the cone target holds now: the tiles and samples of one frame share one cone pass. */
  private coneKey: string | undefined;
  /** The last specialised source made, by the scene's numbers: every tile and sample of a frame asks for it. */
  private lastSpecialised: { key: string; shader: GeneratedShader; source: string } | undefined;

  constructor(private readonly surface: Surface) {}

  /** Programs and targets die with a lost context; the next render builds them again. */
  forgetPrograms(): void {
    this.programs.clear();
    this.building.clear();
    this.specialisedPrograms.clear();
    this.pending = undefined;
    this.failedSources.clear();
    this.coneTarget = undefined;
    this.meshTarget = undefined;
    this.coneKey = undefined;
  }

  private compiled(scene: Scene, pass: ShaderPass): Compiled | Failure {
    const key = shaderKey(scene, pass);
    const cached = this.programs.get(key);
    if (cached) return cached;
    const shader = generateShader(scene, { pass });
    const available = this.surface.maxFragmentUniformVectors() - CORE_UNIFORM_VECTORS;
    if (shader.paramVectors > available) {
      return {
        ok: false,
        message: `This scene has too many parameters for this GPU (${shader.paramVectors} uniform vectors, at most ${available} here). Remove some nodes.`,
      };
    }
    const built = this.surface.build(shader.fragment);
    if (!built.ok) return compileFailure(shader, built);
    const compiled = { shader, program: built.program };
    this.programs.add(key, compiled);
    return compiled;
  }

  /**
   * Starts building the uniform programs the scene's image needs (the image pass, and the cone
   * pass with a cone method) without blocking the page, and says whether they are built: a
   * frame waits for them rather than the page waiting for the compiler. A build that failed
   * counts as done; `render` then builds it once more and reports its error. Other passes
   * (the mesh export's) may be named instead.
   */
  programsReady(
    scene: Scene,
    passes: readonly ShaderPass[] = usesCone(scene.march.method) ? ['image', 'cone'] : ['image'],
  ): boolean {
    return passes.every((pass) => {
      const key = shaderKey(scene, pass);
      if (this.programs.get(key)) return true;
      let entry = this.building.get(key);
      if (!entry) {
        const shader = generateShader(scene, { pass });
        const started = this.surface.startBuild(shader.fragment);
        if (!(started instanceof PendingBuild)) return true;
        entry = { shader, build: started };
        this.building.set(key, entry);
      }
      if (!entry.build.done) return false;
      this.building.delete(key);
      const built = entry.build.finish();
      if (built.ok) this.programs.add(key, { shader: entry.shader, program: built.program });
      return true;
    });
  }

  /** The specialised image program's source: node numbers from codegen, the rest baked here. */
  private specialisedSource(scene: Scene): { shader: GeneratedShader; source: string } {
    const key = JSON.stringify([scene.camera, scene.march, scene.render, scene.root]);
    if (this.lastSpecialised?.key !== key) {
      const shader = generateShader(scene, { pass: 'image', specialised: true });
      const source = bakeUniforms(shader.fragment, sceneUniforms(scene, shader, this.wholeCanvas()), LIVE_UNIFORMS);
      this.lastSpecialised = { key, shader, source };
    }
    return this.lastSpecialised;
  }

  /**
   * Builds the scene's specialised image program without blocking the page (call again on
   * later frames until it says 'ready'); a build for another scene is dropped.
   */
  specialise(scene: Scene): SpecialiseState {
    const { shader, source } = this.specialisedSource(scene);
    if (this.specialisedPrograms.get(source)) return 'ready';
    if (this.failedSources.has(source)) return 'failed';
    if (this.pending?.source !== source) {
      this.pending?.build.cancel();
      const started = this.surface.startBuild(source);
      if (!(started instanceof PendingBuild)) {
        this.failedSources.add(source);
        return 'failed';
      }
      this.pending = { source, shader, build: started };
    }
    const pending = this.pending;
    if (!pending.build.done) return 'pending';
    this.pending = undefined;
    const built = pending.build.finish();
    if (!built.ok) {
      // The uniform program drew this scene, so a failure here is the driver's, not the user's.
      console.warn(compileFailure(pending.shader, built).message);
      this.failedSources.add(source);
      return 'failed';
    }
    this.specialisedPrograms.add(source, { shader: pending.shader, program: built.program });
    return 'ready';
  }

  /** The program for the image: the specialised one where it is built (or demanded), else the uniform one. */
  private imageProgram(
    scene: Scene,
    choice: ProgramChoice,
  ): { compiled: Compiled; specialised: boolean; final: boolean } | Failure {
    let failed = false;
    if (choice !== 'uniform') {
      const { shader, source } = this.specialisedSource(scene);
      let specialised = this.specialisedPrograms.get(source);
      if (!specialised && choice === 'specialised') {
        const built = this.surface.build(source);
        if (!built.ok) return compileFailure(shader, built);
        specialised = { shader, program: built.program };
        this.specialisedPrograms.add(source, specialised);
      }
      if (specialised) return { compiled: specialised, specialised: true, final: true };
      failed = this.failedSources.has(source);
    }
    const compiled = this.compiled(scene, 'image');
    return 'ok' in compiled ? compiled : { compiled, specialised: false, final: failed };
  }

  /**
   * With the cone method: marches the view's cones into the cone target and binds it for the
   * passes that follow. Always the uniform program, so both image programs start every ray
   * from the very same t.
   */
  private prepareConeStart(scene: Scene, view: View): Failure | undefined {
    if (!usesCone(scene.march.method)) return undefined;
    const compiled = this.compiled(scene, 'cone');
    if ('ok' in compiled) return compiled;
    const gl = this.surface.gl;
    this.coneTarget ??= new FloatTarget(gl);
    const width = Math.ceil(view.width / CONE_BLOCK);
    const height = Math.ceil(view.height / CONE_BLOCK);
    if (!this.coneTarget.resize(width, height)) {
      return {
        ok: false,
        message:
          'This GPU cannot render to float targets (EXT_color_buffer_float), which the cone march method needs; choose the sphere method.',
      };
    }
    // A cone holds every ray through its block, sub-pixel samples too: one pass serves them all.
    const key = `${view.width}x${view.height}:${JSON.stringify([scene.camera, scene.march, scene.root])}`;
    if (key !== this.coneKey) this.drawCones(scene, view, compiled, width, height);
    this.coneKey = key;
    gl.activeTexture(gl.TEXTURE0 + CONE_TEXTURE_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, this.coneTarget.texture);
    gl.activeTexture(gl.TEXTURE0);
    return undefined;
  }

  private drawCones(scene: Scene, view: View, compiled: Compiled, width: number, height: number): void {
    const gl = this.surface.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.coneTarget!.framebuffer);
    gl.viewport(0, 0, width, height);
    gl.useProgram(compiled.program.handle);
    this.setSceneUniforms(compiled.program, scene, compiled.shader, {
      x: 0,
      y: 0,
      width: view.width,
      height: view.height,
    });
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  private setSceneUniforms(
    p: ShaderProgram,
    scene: Scene,
    shader: GeneratedShader,
    view: View = this.wholeCanvas(),
    /** A specialised program: all but the live uniforms are constants in its source. */
    baked = false,
  ): void {
    for (const uniform of sceneUniforms(scene, shader, view))
      if (!baked || LIVE_UNIFORMS.has(uniform.name)) p.set(uniform.name, uniform.type, uniform.value);
    if (shader.startsFromCone) p.set('uConeStart', 'int', CONE_TEXTURE_UNIT);
  }

  private wholeCanvas(): View {
    return { x: 0, y: 0, width: this.surface.canvas.width, height: this.surface.canvas.height };
  }

  /**
   * Renders the scene into the view (all the canvas by default); on a compile error the canvas
   * keeps its last image. With a scissor only part of the view is drawn (a tile), each pixel
   * as a draw of the whole view has it.
   */
  render(scene: Scene, view: View = this.wholeCanvas(), options: DrawOptions = {}): RenderResult {
    const chosen = this.imageProgram(scene, options.program ?? 'best');
    if ('ok' in chosen) return chosen;
    const coneFailure = this.prepareConeStart(scene, view);
    if (coneFailure) return coneFailure;
    const { compiled, specialised, final } = chosen;
    const [dx, dy] = options.jitter ?? [0, 0];
    // The camera's ray goes through gl_FragCoord − uViewportOrigin: an origin moved back by the jitter moves every ray forward by it.
    const rays = { ...view, x: view.x - dx, y: view.y - dy };
    drawInto(this.surface.gl, options, () =>
      this.surface.drawFullscreen(
        compiled.program,
        (p) => this.setSceneUniforms(p, scene, compiled.shader, rays, specialised),
        view,
      ),
    );
    this.draws++;
    this.lastDrawSpecialised = specialised;
    return { ok: true, specialised, final };
  }

  /** How every pixel's march went, for a view of the given size: the steps view's statistics. */
  trace(scene: Scene, width: number, height: number): TraceResult {
    const compiled = this.compiled(scene, 'trace');
    if ('ok' in compiled) return compiled;
    const coneFailure = this.prepareConeStart(scene, { x: 0, y: 0, width, height });
    if (coneFailure) return coneFailure;
    const gl = this.surface.gl;
    try {
      const out = runFloatPass(gl, compiled.program, width, height, (p) =>
        this.setSceneUniforms(p, scene, compiled.shader, { x: 0, y: 0, width, height }),
      );
      let total = 0;
      let max = 0;
      for (let i = 0; i < out.length; i += 4) {
        total += out[i]!;
        max = Math.max(max, out[i]!);
      }
      return { ok: true, meanSteps: total / (width * height), maxSteps: max };
    } catch (error) {
      return { ok: false, message: error instanceof Error ? error.message : String(error) };
    }
  }

  /**
   * One pixel's ray, step by step, from the ray pass. `pixel` is the pixel's centre in the
   * canvas's device pixels, origin bottom-left, as gl_FragCoord has it.
   */
  traceRay(scene: Scene, pixel: [number, number]): RayTraceResult {
    const compiled = this.compiled(scene, 'ray');
    if ('ok' in compiled) return compiled;
    const coneFailure = this.prepareConeStart(scene, this.wholeCanvas());
    if (coneFailure) return coneFailure;
    const gl = this.surface.gl;
    // At least 4 texels: row 2 holds the summary in its first four.
    const width = Math.max(4, Math.min(scene.march.iterations, MAX_INSPECTED_STEPS));
    try {
      const out = runFloatPass(gl, compiled.program, width, 3, (p) => {
        this.setSceneUniforms(p, scene, compiled.shader);
        p.set('uPickPixel', 'vec2', pixel);
      });
      const row = (y: number, x: number) => out.subarray((y * width + x) * 4, (y * width + x) * 4 + 4);
      const summary = [row(2, 0), row(2, 1), row(2, 2), row(2, 3)] as const;
      const totalSteps = summary[2][3]!;
      const steps: RayStep[] = [];
      for (let i = 0; i < Math.min(totalSteps, MAX_INSPECTED_STEPS); i++) {
        const state = row(0, i);
        const point = row(1, i);
        steps.push({ t: state[0]!, h: state[1]!, point: [point[0]!, point[1]!, point[2]!] });
      }
      return {
        ok: true,
        trace: {
          direction: [summary[0][0]!, summary[0][1]!, summary[0][2]!],
          outcome: OUTCOMES[summary[0][3]!] ?? 'hit',
          t: summary[1][3]!,
          normal: [summary[1][0]!, summary[1][1]!, summary[1][2]!],
          color: [summary[2][0]!, summary[2][1]!, summary[2][2]!],
          totalSteps,
          startT: summary[3][0]!,
          sharedSteps: summary[3][1]!,
          steps,
        },
      };
    } catch (error) {
      return { ok: false, message: error instanceof Error ? error.message : String(error) };
    }
  }

  /**
   * A pass of the mesh export (src/mesh/) over a float target of `size`, read without waiting
   * on the GPU (`idle` is awaited between looks), with its own uniforms and, for meshSurface and
   * probe, its points: xyz and w a texel (w = −1 for probe's whole scene), as many as the target.
   */
  async meshPass(
    scene: Scene,
    pass: 'meshGrid' | 'meshSurface' | 'probe',
    size: [number, number],
    uniforms: readonly SceneUniform[],
    idle: () => Promise<void>,
    points?: Float32Array,
  ): Promise<Float32Array | Failure> {
    const compiled = this.compiled(scene, pass);
    if ('ok' in compiled) return compiled;
    const gl = this.surface.gl;
    this.meshTarget ??= new FloatTarget(gl);
    if (!this.meshTarget.resize(size[0], size[1]))
      return {
        ok: false,
        message: 'This GPU cannot render to float targets (EXT_color_buffer_float), which the mesh export needs.',
      };
    const texture = points && uploadFloatTexture(gl, size[0], size[1], points);
    try {
      const setUniforms = (p: ShaderProgram): void => {
        this.setSceneUniforms(p, scene, compiled.shader);
        for (const uniform of uniforms) p.set(uniform.name, uniform.type, uniform.value);
        if (!texture) return;
        gl.activeTexture(gl.TEXTURE0);
        gl.bindTexture(gl.TEXTURE_2D, texture);
        p.set('uProbePoints', 'int', 0);
      };
      return await runFloatPassLater(gl, compiled.program, this.meshTarget, setUniforms, idle);
    } catch (error) {
      return { ok: false, message: error instanceof Error ? error.message : String(error) };
    } finally {
      if (texture) gl.deleteTexture(texture);
    }
  }

  /**
   * The scene's distance and colour at each point, as the GPU computes them. A fourth
   * coordinate, a primitive's pre-order index, asks for that primitive's distance alone.
   */
  probe(scene: Scene, points: readonly ProbePoint[]): ProbeResult {
    const compiled = this.compiled(scene, 'probe');
    if ('ok' in compiled) return compiled;
    const gl = this.surface.gl;
    const width = Math.max(1, Math.min(points.length, PROBE_ROW));
    const height = Math.max(1, Math.ceil(points.length / width));
    const input = new Float32Array(width * height * 4);
    for (const [i, p] of points.entries()) input.set([p[0], p[1], p[2], p[3] ?? -1], i * 4);
    const texture = uploadFloatTexture(gl, width, height, input);
    try {
      const output = runFloatPass(gl, compiled.program, width, height, (p) => {
        this.setSceneUniforms(p, scene, compiled.shader);
        gl.activeTexture(gl.TEXTURE0);
        gl.bindTexture(gl.TEXTURE_2D, texture);
        p.set('uProbePoints', 'int', 0);
      });
      const samples = points.map((_, i) => ({
        distance: output[i * 4]!,
        color: [output[i * 4 + 1]!, output[i * 4 + 2]!, output[i * 4 + 3]!] as Vec3,
      }));
      return { ok: true, samples };
    } catch (error) {
      return { ok: false, message: error instanceof Error ? error.message : String(error) };
    } finally {
      gl.deleteTexture(texture);
    }
  }
}

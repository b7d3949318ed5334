// Draws a Scene on a Surface with two kinds of program made from the same generated scene
// functions. The uniform program is compiled when the tree's shape (or the look, or the march
// method) changes; every number is a uniform, so edits while dragging never recompile. Once
// the scene holds still the app asks for the specialised program, with the numbers baked in
// as constants, built without blocking the page; it draws the same pixels, faster. The camera
// stays a uniform in both. Every pass (the image, the probe, the trace) shares the scene code.

import {
  CONE_BLOCK,
  type GeneratedShader,
  generateShader,
  type ShaderPass,
  shaderKey,
  usesCone,
} from '../codegen/codegen';
import { runFloatPass, uploadFloatTexture } from '../gl/float-pass';
import { FloatTarget } from '../gl/float-target';
import { type DrawTarget, drawInto } from '../gl/frame-buffers';
import { PendingBuild } from '../gl/program';
import type { Surface } from '../gl/surface';
import { errorText } from '../i18n/errors';
import { t } from '../i18n/i18n';
import type { Scene } from '../model/types';
import { type MeshPass, type MeshPassRequest, runMeshPass } from './mesh-pass';
import { type Compiled, compileFailure, type Failure, ProgramCache } from './program-cache';
import {
  decodeRayTrace,
  MAX_INSPECTED_STEPS,
  type ProbePoint,
  type ProbeResult,
  probeInput,
  probeSamples,
  type RayTraceResult,
  stepStatistics,
  type TraceResult,
} from './readback';
import { SpecialisedPrograms, type SpecialiseState } from './specialised-programs';
import { CONE_TEXTURE_UNIT, setSceneUniforms, type View } from './uniforms';

/** Which program draws: the specialised one where it is built ('best'), or the one named. */
export type ProgramChoice = 'best' | 'uniform' | 'specialised';

/**
 * `specialised`: drawn by the specialised program; `final`: no better program is to come
 * (it is the specialised one, or that one could not be built).
 */
export type RenderResult = { ok: true; specialised: boolean; final: boolean } | Failure;

export type { View } from './uniforms';

/** Where and how `render` draws; by default into the canvas, every pixel of the view, through pixel centres. */
export interface DrawOptions extends DrawTarget {
  /** Offset of every ray from its pixel's centre, in pixels: an anti-aliasing sample. */
  jitter?: readonly [number, number];
  /** Which image program draws (by default the specialised one where it is built). */
  program?: ProgramChoice;
}

// Uniform vectors the core shader declares besides uParams (core/uniforms.glsl), with room to spare.
const CORE_UNIFORM_VECTORS = 16;
const PROGRAMS_KEPT = 8;
const PROBE_ROW = 1024;

export class SceneRenderer {
  private readonly programs = new ProgramCache(PROGRAMS_KEPT);
  private readonly specialised: SpecialisedPrograms;
  /** Uniform programs being built without blocking the page, by key (see `programsReady`). */
  private readonly building = new Map<string, { shader: GeneratedShader; build: PendingBuild }>();
  private coneTarget: FloatTarget | undefined;
  /** Image draws made, and whether the last was the specialised program's (for `stats()`). */
  draws = 0;
  lastDrawSpecialised = false;
  /** What the cone target holds now: the tiles and samples of one frame share one cone pass. */
  private coneKey: string | undefined;

  constructor(private readonly surface: Surface) {
    this.specialised = new SpecialisedPrograms(surface, PROGRAMS_KEPT);
  }

  /** Programs and targets die with a lost context; the next render builds them again. */
  forgetPrograms(): void {
    this.programs.clear();
    this.building.clear();
    this.specialised.clear();
    this.coneTarget = undefined;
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
        message: t('gpu.tooManyParameters', { needed: shader.paramVectors, available }),
      };
    }
    const built = this.surface.build(shader.fragment);
    if (!built.ok) return compileFailure(shader, built);
    const compiled = { shader, program: built.program };
    this.programs.add(key, compiled);
    return compiled;
  }

  /**
   * Starts building the uniform programs of `passes` (by default what the scene's image needs:
   * the image pass, and the cone pass with a cone method) without blocking the page, and says
   * whether they are built: a frame waits for them rather than the page waiting for the
   * compiler. A build that failed counts as done; `render` builds it again and reports its error.
   */
  programsReady(scene: Scene, passes?: readonly ShaderPass[]): boolean {
    const wanted = passes ?? (usesCone(scene.march.method) ? ['image', 'cone'] : ['image']);
    return wanted.every((pass) => {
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

  /**
   * Builds the scene's specialised image program without blocking the page (call again on
   * later frames until it says 'ready'); a build for another scene is dropped.
   */
  specialise(scene: Scene): SpecialiseState {
    return this.specialised.build(scene, this.wholeCanvas());
  }

  /** The program for the image: the specialised one where it is built (or demanded), else the uniform one. */
  private imageProgram(
    scene: Scene,
    choice: ProgramChoice,
  ): { compiled: Compiled; specialised: boolean; final: boolean } | Failure {
    let failed = false;
    if (choice !== 'uniform') {
      const found = this.specialised.find(scene, this.wholeCanvas(), choice === 'specialised');
      if (found && 'ok' in found) return found;
      if (found) return { compiled: found, specialised: true, final: true };
      failed = this.specialised.failed(scene, this.wholeCanvas());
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
        message: t('gpu.noFloatCone'),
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
    setSceneUniforms(compiled.program, scene, compiled.shader, { ...view, x: 0, y: 0 });
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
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
        (p) => setSceneUniforms(p, scene, compiled.shader, rays, specialised, this.surface),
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
        setSceneUniforms(p, scene, compiled.shader, { x: 0, y: 0, width, height }),
      );
      return { ok: true, ...stepStatistics(out, width * height) };
    } catch (error) {
      return { ok: false, message: errorText(error) };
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
        setSceneUniforms(p, scene, compiled.shader, this.wholeCanvas());
        p.set('uPickPixel', 'vec2', pixel);
      });
      return { ok: true, trace: decodeRayTrace(out, width) };
    } catch (error) {
      return { ok: false, message: errorText(error) };
    }
  }

  /** A pass of the mesh export (src/mesh/): see `runMeshPass`. */
  meshPass(scene: Scene, pass: MeshPass, request: MeshPassRequest): Promise<Float32Array | Failure> {
    return runMeshPass(this.compiled(scene, pass), this.surface.gl, { scene, view: this.wholeCanvas() }, request);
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
    const texture = uploadFloatTexture(gl, width, height, probeInput(points, width * height));
    try {
      const output = runFloatPass(gl, compiled.program, width, height, (p) => {
        setSceneUniforms(p, scene, compiled.shader, this.wholeCanvas());
        gl.activeTexture(gl.TEXTURE0);
        gl.bindTexture(gl.TEXTURE_2D, texture);
        p.set('uProbePoints', 'int', 0);
      });
      return { ok: true, samples: probeSamples(output, points.length) };
    } catch (error) {
      return { ok: false, message: errorText(error) };
    } finally {
      gl.deleteTexture(texture);
    }
  }
}

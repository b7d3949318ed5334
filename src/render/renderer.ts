// Draws a Scene on a Surface: generates and compiles the shader when the tree's shape
// changes, and otherwise only uploads uniforms. Every pass (the image, the probe) is made
// from the same generated scene functions.

import { compileErrorPlace, generateShader, shaderKey, type GeneratedShader, type ShaderPass } from '../codegen/codegen';
import { runFloatPass, uploadFloatTexture } from '../gl/float-pass';
import { drawInto, type DrawTarget } from '../gl/frame-buffers';
import type { ShaderProgram } from '../gl/program';
import type { Surface } from '../gl/surface';
import type { Scene, Vec3 } from '../scene/types';
import { sceneUniforms, type View } from './uniforms';

/** A failure may name the node and the line of the generated source that the compiler rejected. */
export type RenderResult = { ok: true } | { ok: false; message: string; node?: string; line?: number };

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
  totalSteps: number;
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

export class SceneRenderer {
  private readonly programs = new Map<string, Compiled>();

  constructor(private readonly surface: Surface) {}

  /** Programs die with a lost context; the next render builds them again. */
  forgetPrograms(): void {
    this.programs.clear();
  }

  private compiled(scene: Scene, pass: ShaderPass): Compiled | Extract<RenderResult, { ok: false }> {
    const key = shaderKey(scene.root, pass);
    const cached = this.programs.get(key);
    if (cached) {
      // Most recently used last, so the oldest is evicted first.
      this.programs.delete(key);
      this.programs.set(key, cached);
      return cached;
    }
    const shader = generateShader(scene.root, pass);
    const available = this.surface.maxFragmentUniformVectors() - CORE_UNIFORM_VECTORS;
    if (shader.paramVectors > available) {
      return { ok: false, message: `This scene has too many parameters for this GPU (${shader.paramVectors} uniform vectors, at most ${available} here). Remove some nodes.` };
    }
    const built = this.surface.build(shader.fragment);
    if (!built.ok) {
      const { node, line } = compileErrorPlace(shader, built.log);
      const where = node ? ` at node ${node}` : '';
      return {
        ok: false, node, line,
        message: `The GPU could not compile the shader for this scene${where} (${built.stage} stage): ${built.log.trim().split('\n')[0]}`,
      };
    }
    this.programs.set(key, { shader, program: built.program });
    if (this.programs.size > PROGRAMS_KEPT) {
      const [oldestKey, oldest] = this.programs.entries().next().value as [string, Compiled];
      oldest.program.dispose();
      this.programs.delete(oldestKey);
    }
    return { shader, program: built.program };
  }

  private setSceneUniforms(p: ShaderProgram, scene: Scene, shader: GeneratedShader, view: View = this.wholeCanvas()): void {
    for (const uniform of sceneUniforms(scene, shader, view)) p.set(uniform.name, uniform.type, uniform.value);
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
    const compiled = this.compiled(scene, 'image');
    if ('ok' in compiled) return compiled;
    const [dx, dy] = options.jitter ?? [0, 0];
    // The camera's ray goes through gl_FragCoord − uViewportOrigin: an origin moved back by the jitter moves every ray forward by it.
    const rays = { ...view, x: view.x - dx, y: view.y - dy };
    drawInto(this.surface.gl, options, () =>
      this.surface.drawFullscreen(compiled.program, (p) => this.setSceneUniforms(p, scene, compiled.shader, rays), view));
    return { ok: true };
  }

  /** How every pixel's march went, for a view of the given size: the steps view's statistics. */
  trace(scene: Scene, width: number, height: number): TraceResult {
    const compiled = this.compiled(scene, 'trace');
    if ('ok' in compiled) return compiled;
    const gl = this.surface.gl;
    try {
      const out = runFloatPass(gl, compiled.program, width, height, (p) =>
        this.setSceneUniforms(p, scene, compiled.shader, { x: 0, y: 0, width, height }));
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
    const gl = this.surface.gl;
    // At least 3 texels: row 2 holds the summary in its first three.
    const width = Math.max(3, Math.min(scene.march.iterations, MAX_INSPECTED_STEPS));
    try {
      const out = runFloatPass(gl, compiled.program, width, 3, (p) => {
        this.setSceneUniforms(p, scene, compiled.shader);
        p.set('uPickPixel', 'vec2', pixel);
      });
      const row = (y: number, x: number) => out.subarray((y * width + x) * 4, (y * width + x) * 4 + 4);
      const summary = [row(2, 0), row(2, 1), row(2, 2)] as const;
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
          steps,
        },
      };
    } catch (error) {
      return { ok: false, message: error instanceof Error ? error.message : String(error) };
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
    points.forEach((p, i) => input.set([p[0], p[1], p[2], p[3] ?? -1], i * 4));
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

// The specialised image programs: the scene's source with every number baked in as a
// constant (see specialise.ts), built without blocking the page, one at a time, and kept by
// their source. A scene whose build failed keeps the uniform program as its final one.

import type { GeneratedShader } from '../codegen/codegen';
import { generateShader } from '../codegen/codegen';
import { PendingBuild } from '../gl/program';
import type { Surface } from '../gl/surface';
import type { Scene } from '../model/types';
import { type Compiled, compileFailure, type Failure, ProgramCache } from './program-cache';
import { bakeUniforms, LIVE_UNIFORMS } from './specialise';
import { sceneUniforms, type View } from './uniforms';

/** How far the specialised program of a scene has got. */
export type SpecialiseState = 'ready' | 'pending' | 'failed';

export class SpecialisedPrograms {
  /** Keyed by their source, which holds every number. */
  private readonly programs: ProgramCache;
  /** At most one build at a time: a newer scene's replaces it. */
  private pending: { source: string; shader: GeneratedShader; build: PendingBuild } | undefined;
  private readonly failedSources = new Set<string>();
  /** The last source made, by the scene's numbers: every tile and sample of a frame asks for it. */
  private last: { key: string; shader: GeneratedShader; source: string } | undefined;

  constructor(
    private readonly surface: Surface,
    kept: number,
  ) {
    this.programs = new ProgramCache(kept);
  }

  /** After a lost context the programs are gone with it. */
  clear(): void {
    this.programs.clear();
    this.pending = undefined;
    this.failedSources.clear();
  }

  /** The specialised image program's source: node numbers from codegen, the rest baked here. */
  private source(scene: Scene, canvas: View): { shader: GeneratedShader; source: string } {
    const key = JSON.stringify([scene.camera, scene.march, scene.render, scene.root]);
    if (this.last?.key !== key) {
      const shader = generateShader(scene, { pass: 'image', specialised: true });
      const source = bakeUniforms(shader.fragment, sceneUniforms(scene, shader, canvas, this.surface), LIVE_UNIFORMS);
      this.last = { key, shader, source };
    }
    return this.last;
  }

  /** Starts or checks the scene's build; a build for another scene is dropped. */
  build(scene: Scene, canvas: View): SpecialiseState {
    const { shader, source } = this.source(scene, canvas);
    if (this.programs.get(source)) return 'ready';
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
    this.programs.add(source, { shader: pending.shader, program: built.program });
    return 'ready';
  }

  /** The scene's built program; with `demand`, built now (blocking) where it is not. */
  find(scene: Scene, canvas: View, demand: boolean): Compiled | Failure | undefined {
    const { shader, source } = this.source(scene, canvas);
    const found = this.programs.get(source);
    if (found || !demand) return found;
    const built = this.surface.build(source);
    if (!built.ok) return compileFailure(shader, built);
    const compiled = { shader, program: built.program };
    this.programs.add(source, compiled);
    return compiled;
  }

  failed(scene: Scene, canvas: View): boolean {
    return this.failedSources.has(this.source(scene, canvas).source);
  }
}

// Image programs with numbers baked in as constants, built without blocking the page, one at
// a time, and kept by their source: the specialised programs (every number baked, see
// specialise.ts) and the live ones (every number but those about to change, see
// live-programs.ts). A scene whose build failed keeps the uniform program.

import type { GeneratedShader } from '../codegen/codegen';
import { PendingBuild } from '../gl/program';
import type { Surface } from '../gl/surface';
import type { Scene } from '../model/types';
import { type Compiled, compileFailure, type Failure, ProgramCache } from './program-cache';
import type { View } from './uniforms';

/** How far a scene's baked program has got. */
export type SpecialiseState = 'ready' | 'pending' | 'failed';

/** A scene's baked source: made only when `key` (cheaper to compute) differs from the last one. */
export interface BakedSource {
  key: string;
  /** The shape the source is for (shaderKey): a build for the same shape but other numbers is stale. */
  shape: string;
  /** The uniforms the source has as constants. */
  baked: (name: string) => boolean;
  make(): { shader: GeneratedShader; source: string };
}

interface Made {
  key: string;
  shape: string;
  baked: (name: string) => boolean;
  shader: GeneratedShader;
  source: string;
}

export class BakedPrograms {
  /** Keyed by their source, which holds the baked numbers. */
  private readonly programs: ProgramCache;
  private pending: { made: Made; build: PendingBuild } | undefined;
  private readonly failedSources = new Set<string>();
  /** The last source made: every tile and sample of a frame asks for it. */
  private last: Made | undefined;

  constructor(
    private readonly surface: Surface,
    kept: number,
    private readonly sourceOf: (scene: Scene, canvas: View) => BakedSource,
  ) {
    this.programs = new ProgramCache(kept);
  }

  /** After a lost context the programs are gone with it. */
  clear(): void {
    this.programs.clear();
    this.pending = undefined;
    this.failedSources.clear();
  }

  private source(scene: Scene, canvas: View): Made {
    const { key, shape, baked, make } = this.sourceOf(scene, canvas);
    if (this.last?.key !== key) this.last = { key, shape, baked, ...make() };
    return this.last;
  }

  /**
   * Starts or checks the scene's build. A pending build for another scene is dropped, or with
   * `finishFirst` waited for: then 'stale' says that it finished for the same shape with other
   * numbers, which are moving.
   */
  build(scene: Scene, canvas: View, finishFirst = false): SpecialiseState | 'stale' {
    const made = this.source(scene, canvas);
    if (this.programs.get(made.source)) return 'ready';
    if (this.failedSources.has(made.source)) return 'failed';
    if (this.pending && this.pending.made.source !== made.source) {
      if (!finishFirst) {
        this.pending.build.cancel();
        this.pending = undefined;
      } else if (!this.pending.build.done) {
        return 'pending';
      } else {
        const sameShape = this.pending.made.shape === made.shape;
        this.finish();
        if (sameShape) return 'stale';
      }
    }
    if (!this.pending) {
      const started = this.surface.startBuild(made.source);
      if (!(started instanceof PendingBuild)) {
        this.failedSources.add(made.source);
        return 'failed';
      }
      this.pending = { made, build: started };
    }
    if (!this.pending.build.done) return 'pending';
    return this.finish() ? 'ready' : 'failed';
  }

  /** Takes the pending build's program into the cache; false where it failed. */
  private finish(): boolean {
    const { made, build } = this.pending!;
    this.pending = undefined;
    const built = build.finish();
    if (!built.ok) {
      // The uniform program draws the scene instead, and says in words what the compiler refused.
      console.warn(compileFailure(made.shader, built).message);
      this.failedSources.add(made.source);
      return false;
    }
    this.programs.add(made.source, { shader: made.shader, program: built.program, baked: made.baked });
    return true;
  }

  /** The scene's built program; with `demand`, built now (blocking) where it is not. */
  find(scene: Scene, canvas: View, demand: boolean): Compiled | Failure | undefined {
    const { shader, source, baked } = this.source(scene, canvas);
    const found = this.programs.get(source);
    if (found || !demand) return found;
    const built = this.surface.build(source);
    if (!built.ok) return compileFailure(shader, built);
    const compiled = { shader, program: built.program, baked };
    this.programs.add(source, compiled);
    return compiled;
  }

  failed(scene: Scene, canvas: View): boolean {
    return this.failedSources.has(this.source(scene, canvas).source);
  }
}

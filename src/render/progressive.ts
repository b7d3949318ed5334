// Draws frames within a budget. A frame is drawn as a ladder of resolutions: first the finest
// one whose whole frame fits one animation frame's budget (a tiny probe while the scene's cost
// is unknown), then ever finer ones, each cut into tiles that fit the budget, until the full
// resolution, and then its anti-aliasing samples; while the user interacts, only the first.
// Each tick (an animation frame while the user interacts, a short timer once the picture is
// still) draws one batch of tiles and a fence. The page never waits on a fence: later ticks
// look at it, learn from the GPU's timer what each tile cost, and plan the next batches, with
// at most IN_FLIGHT batches queued on the GPU. A new request cancels the frame.
// The arithmetic is in frame-budget.ts.

import { FrameBuffers, ImageTarget } from '../gl/frame-buffers';
import { GpuTimer } from '../gl/gpu-timer';
import type { Surface } from '../gl/surface';
import type { Scene } from '../model/types';
import {
  BUDGET,
  type CostKey,
  CostMap,
  costChange,
  costKey,
  firstDivisor,
  intersect,
  keyText,
  ladderPixels,
  levelSize,
  nextDivisor,
  predictLevel,
  type Rect,
  samplePosition,
  scaleRect,
  TilePlanner,
} from './frame-budget';
import type { RenderResult, SceneRenderer } from './renderer';

/** One scene drawn into a rectangle of the frame (the compare view has four). */
export interface FramePart {
  scene: Scene;
  /** In full-resolution pixels, origin bottom-left. */
  view: Rect;
}

export interface FrameSpec {
  parts: FramePart[];
  width: number;
  height: number;
  samples: number;
}

export interface FrameProgress {
  /** Share of the frame's pixels drawn, 0…1. */
  done: number;
  /** What the output shows: 1/divisor of the full resolution. */
  divisor: number;
  /** Anti-aliasing samples in the image shown, of `samples`. */
  sample: number;
  samples: number;
  /** GPU milliseconds of the last batch of draws. */
  batchMs: number;
  elapsedMs: number;
  /** About how long until the frame is final, once that can be told. */
  remainingMs: number | undefined;
  /** Set when the frame cannot be finished here: what one tile, or the next resolution in all, would take. */
  tooHeavy: { tileMs: number } | { levelMs: number } | undefined;
  /** The document asks for samples, but this GPU cannot sum them. */
  noAccumulation: boolean;
  final: boolean;
}

export interface FrameEvents {
  /** What to draw now (called when a requested frame starts). */
  describe(): FrameSpec;
  progress(progress: FrameProgress): void;
  /** The output holds the whole frame; `final`: drawn by the scene's final programs only. */
  finished(final: boolean): void;
  failed(result: Extract<RenderResult, { ok: false }>): void;
}

// A scene whose numbers moved a little is predicted from the last one's costs, raised by this.
const SIMILAR_SAFETY = 1.5;
const MAPS_KEPT = 16;
// Batches the GPU may hold at once, since a fence is seen only tens of milliseconds after it
// is passed: fewer while the user interacts, so that a new frame waits less for the old one.
const IN_FLIGHT = { interacting: 2, still: 3 };
/** Requests closer together than this are an interaction (a drag, a slider, keys, Play). */
const INTERACTION_MS = 300;
// Tiles reach the output this often at most: each change of the canvas makes the browser copy
// all of it, which on a CPU costs as much as drawing many tiles.
const DISPLAY_MS = 250;

interface Level {
  divisor: number;
  width: number;
  height: number;
  planner: TilePlanner;
  started: boolean;
}

interface ImageRequest {
  spec: FrameSpec;
  resolve(pixels: Uint8ClampedArray<ArrayBuffer>): void;
  reject(error: Error): void;
}

interface Job {
  spec: FrameSpec;
  /** The spec as text, to tell an unchanged request from a new one. */
  text: string;
  map: CostMap;
  output: WebGLFramebuffer | null;
  /** Coarser levels are shown on the output (the view, not a PNG). */
  preview: boolean;
  image?: ImageRequest & { target: ImageTarget };
  samples: number;
  accumulate: boolean;
  noAccumulation: boolean;
  level: Level;
  samplesDone: number;
  /** The finest level complete on the output. */
  shown: number;
  /** Every draw was made by the scene's final program (see SceneRenderer.render). */
  final: boolean;
  /** The same picture again, by better programs: nothing reaches the output until it is whole. */
  quiet: boolean;
  allIssued: boolean;
  failed: boolean;
  tooHeavy: FrameProgress['tooHeavy'];
  startedAt: number;
  pixelsDone: number;
  gpuMs: number;
  /** Probes drawn: the first ones of a scene may wait for its program to compile. */
  probes: number;
  /** What the last tiles of the smallest size took, when they took longer than a draw may. */
  overLimit: number[];
  /** Tiles drawn but not yet on the output, with the samples summed in each (0: a plain copy). */
  pending: { rect: Rect; divisor: number; samples: number }[];
  displayedAt: number;
}

interface BatchTile {
  rect: Rect;
  width: number;
  height: number;
  query: WebGLQuery | undefined;
  /** Undefined for a probe, whose cost was not known. */
  predicted: number | undefined;
}

interface Batch {
  job: Job;
  tiles: BatchTile[];
  /** Reduced-resolution frames scaled up onto the output: their cost is the output's size, not the scene's. */
  copies: { query: WebGLQuery | undefined; pixels: number }[];
  fence: WebGLSync | null;
  issuedAt: number;
}

export class FrameScheduler {
  private readonly maps = new Map<string, { key: CostKey; map: CostMap }>();
  private lastKey: CostKey | undefined;
  private readonly buffers: FrameBuffers;
  private timer: GpuTimer;
  private job: Job | undefined;
  private readonly batches: Batch[] = [];
  /** When the last batch was seen done: without the GPU's timer, a batch's time counts from then. */
  private lastDoneAt = 0;
  private readonly images: ImageRequest[] = [];
  /** The spec of the frame complete on the canvas, and whether final programs drew all of it. */
  private finishedText: string | undefined;
  private finishedFinal = false;
  /** The next frame only swaps programs (see `redraw`). */
  private quietNext = false;
  private requested = false;
  private lastRequestAt = -Infinity;
  private scheduled = false;
  private lastBatchMs = 0;
  /** What scaling a frame up onto the output costs, per output pixel (a full-canvas copy is not free on a CPU). */
  private copyMsPerPixel = 0;

  constructor(
    private readonly surface: Surface,
    private readonly renderer: SceneRenderer,
    private readonly events: FrameEvents,
  ) {
    this.buffers = new FrameBuffers(surface.gl);
    this.timer = new GpuTimer(surface.gl);
  }

  /** The frame must be drawn again: it starts at the next animation frame, cancelling the one underway. */
  request(): void {
    this.quietNext = false;
    this.requested = true;
    this.lastRequestAt = performance.now();
    this.schedule();
  }

  private get interacting(): boolean {
    return performance.now() - this.lastRequestAt < INTERACTION_MS;
  }

  /**
   * The scene's final programs are built: the same frame is drawn again with them, off the
   * screen until it is whole, so the picture does not flicker through coarser or fewer samples.
   */
  redraw(): void {
    this.finishedText = undefined;
    this.quietNext = true;
    this.requested = true;
    this.schedule();
  }

  /** Something else drew on the canvas: the next request draws even an unchanged frame. */
  invalidate(): void {
    this.finishedText = undefined;
  }

  /**
   * The finest resolution, as a divisor, at which a whole frame of `spec` is predicted to take
   * at most `ms` in one draw: for passes over the frame that are not drawn in tiles.
   */
  affordableDivisor(spec: FrameSpec, ms: number): number {
    const map = this.maps.get(keyText(costKey(spec.parts.map((p) => p.scene))))?.map;
    return map ? firstDivisor(map, spec.width, spec.height, ms) : 1;
  }

  /** Renders `spec` off screen, at full resolution with every sample, over as many frames as it takes. */
  renderImage(spec: FrameSpec): Promise<Uint8ClampedArray<ArrayBuffer>> {
    return new Promise((resolve, reject) => {
      this.images.push({ spec, resolve, reject });
      this.schedule();
    });
  }

  /** The context was lost or restored: its objects are gone, and what was underway is given up. */
  forget(): void {
    this.buffers.forget();
    this.timer = new GpuTimer(this.surface.gl);
    this.batches.length = 0;
    const lost = new Error('The graphics context was lost.');
    this.job?.image?.reject(lost);
    for (const image of this.images.splice(0)) image.reject(lost);
    this.job = undefined;
    this.finishedText = undefined;
  }

  private schedule(): void {
    if (this.scheduled) return;
    this.scheduled = true;
    if (this.interacting) requestAnimationFrame(this.tick);
    else setTimeout(this.tick, 4);
  }

  private readonly tick = (): void => {
    this.scheduled = false;
    // The restored context's handler requests the frame again.
    if (this.surface.lost) return;
    while (this.batches.length > 0 && this.collect(this.batches[0]!)) this.batches.shift();
    const job = this.nextJob();
    if (job && !job.allIssued && this.batches.length < (this.interacting ? IN_FLIGHT.interacting : IN_FLIGHT.still))
      this.runBatch(job);
    if (this.batches.length > 0 || this.requested || this.images.length > 0 || (this.job && !this.job.allIssued))
      this.schedule();
  };

  private nextJob(): Job | undefined {
    const image = this.job?.image ? undefined : this.images.shift();
    if (image) {
      // A view frame underway starts again once the image is done.
      if (this.job) this.requested = true;
      const target = new ImageTarget(this.surface.gl, image.spec.width, image.spec.height);
      this.job = this.start(image.spec, '', target.framebuffer, { ...image, target });
    } else if (this.requested && !this.job?.image) {
      this.requested = false;
      const spec = this.events.describe();
      const text = JSON.stringify(spec);
      const quiet = this.quietNext;
      this.quietNext = false;
      if (this.job?.text !== text || quiet) {
        this.job = undefined;
        if (text === this.finishedText) {
          this.events.finished(this.finishedFinal);
        } else {
          this.finishedText = undefined;
          this.job = this.start(spec, text, null, undefined, quiet);
        }
      } else if (this.job.tooHeavy) {
        this.events.progress(this.progress(this.job));
      }
    }
    return this.job;
  }

  private mapFor(key: CostKey): CostMap {
    const text = keyText(key);
    let entry = this.maps.get(text);
    if (!entry) {
      const previous = this.lastKey && this.maps.get(keyText(this.lastKey));
      const similar = previous && costChange(previous.key, key) === 'similar';
      entry = { key, map: similar ? previous.map.copy(SIMILAR_SAFETY) : new CostMap() };
    }
    // Most recently used last, so the oldest is dropped first.
    this.maps.delete(text);
    this.maps.set(text, entry);
    if (this.maps.size > MAPS_KEPT) this.maps.delete(this.maps.keys().next().value!);
    this.lastKey = key;
    return entry.map;
  }

  private start(
    spec: FrameSpec,
    text: string,
    output: WebGLFramebuffer | null,
    image?: Job['image'],
    quiet = false,
  ): Job {
    const map = this.mapFor(costKey(spec.parts.map((p) => p.scene)));
    map.age();
    const accumulate = spec.samples > 1 && this.buffers.canAccumulate();
    // A PNG starts at full resolution, after a probe if the cost is unknown.
    const divisor = !image || !map.measured ? firstDivisor(map, spec.width, spec.height, this.levelBudget(spec)) : 1;
    return {
      spec,
      text,
      map,
      output,
      image,
      quiet,
      preview: !image && !quiet,
      final: true,
      samples: accumulate ? spec.samples : 1,
      accumulate,
      noAccumulation: spec.samples > 1 && !accumulate,
      level: this.level(spec, divisor),
      samplesDone: 0,
      shown: Infinity,
      allIssued: false,
      failed: false,
      tooHeavy: undefined,
      startedAt: performance.now(),
      pixelsDone: 0,
      gpuMs: 0,
      probes: 0,
      overLimit: [],
      pending: [],
      displayedAt: performance.now(),
    };
  }

  /** What a whole reduced-resolution frame may cost: an interacting frame's budget, less scaling it up. */
  private levelBudget(spec: FrameSpec): number {
    return Math.max(BUDGET.batchMs / 4, BUDGET.batchMs - this.copyMsPerPixel * spec.width * spec.height);
  }

  private level(spec: FrameSpec, divisor: number): Level {
    const size = levelSize(spec.width, spec.height, divisor);
    return { divisor, ...size, planner: new TilePlanner(size.width, size.height), started: false };
  }

  /** Issues tiles until the budget of this animation frame is spent, then a fence. */
  private runBatch(job: Job): void {
    // A new shape's programs are still being compiled: this tick draws nothing, the page goes on.
    if (!job.spec.parts.every((part) => this.renderer.programsReady(part.scene))) return;
    const tiles: BatchTile[] = [];
    const copies: Batch['copies'] = [];
    const budget = this.interacting ? BUDGET.batchMs : BUDGET.stillBatchMs;
    let spent = 0;
    let issued = false;
    while (!job.allIssued) {
      const level = job.level;
      // While nothing is known of the cost, the level (a tiny one) is drawn whole, alone, and measured before going on.
      const probing = !job.map.measured;
      if (level.planner.done) {
        if (probing) break;
        this.finishLevel(job, copies);
        issued = true;
        continue;
      }
      // While the user interacts, a frame goes no finer than its first level: it would be cancelled anyway.
      if (!level.started && Number.isFinite(job.shown) && this.interacting) break;
      level.started = true;
      // Each tile is cut to what is left of the budget; a batch with little left ends.
      const left = budget - spent;
      if (tiles.length > 0 && left < budget / 4) break;
      const next = probing
        ? level.planner.next(() => 0, 0)!
        : level.planner.next((r) => job.map.predict(r, level.width, level.height), left)!;
      const predicted = probing ? budget : next.predicted;
      // Too heavy only once two tiles of the smallest size were measured over the limit, not on a prediction alone.
      if (predicted > BUDGET.drawLimitMs && job.overLimit.length >= 2) {
        job.tooHeavy = { tileMs: Math.min(...job.overLimit) };
        job.allIssued = true;
        break;
      }
      if (tiles.length > 0 && (predicted > left || predicted > BUDGET.drawLimitMs)) {
        level.planner.putBack(next.rect);
        break;
      }
      spent += predicted;
      if (probing) job.probes++;
      const failure = this.drawTile(job, next.rect, tiles, probing ? undefined : predicted);
      if (failure) {
        job.failed = true;
        job.allIssued = true;
        if (job.image) job.image.reject(new Error(failure.message));
        else this.events.failed(failure);
      }
    }
    if (job.pending.length > 0 && !job.quiet && performance.now() - job.displayedAt > DISPLAY_MS) this.display(job);
    if (tiles.length === 0 && !issued && !job.allIssued) return;
    this.batches.push({ job, tiles, copies, fence: this.timer.fence(), issuedAt: performance.now() });
    // The progress shown is the picture's, not a PNG's.
    if (!job.failed && !job.image) this.events.progress(this.progress(job));
  }

  private drawTile(
    job: Job,
    rect: Rect,
    tiles: BatchTile[],
    predicted: number | undefined,
  ): Extract<RenderResult, { ok: false }> | undefined {
    const { divisor, width, height } = job.level;
    const colour = this.buffers.colourTarget(job.spec.width, job.spec.height);
    const jitter = samplePosition(divisor === 1 ? job.samplesDone : 0);
    const query = this.timer.start();
    tiles.push({ rect, width, height, query, predicted });
    job.pixelsDone += rect.width * rect.height;
    try {
      for (const part of job.spec.parts) {
        const view = scaleRect(part.view, divisor);
        const scissor = intersect(rect, view);
        if (!scissor) continue;
        const result = this.renderer.render(part.scene, view, { framebuffer: colour, scissor, jitter });
        if (!result.ok) return result;
        job.final &&= result.final;
      }
      if (divisor === 1 && job.accumulate) this.buffers.accumulate(rect, job.samplesDone === 0);
    } finally {
      this.timer.stop(query);
    }
    // A whole reduced frame is shown when done; tiles, in blocks, when next displayed.
    const samples = divisor === 1 && job.accumulate ? job.samplesDone + 1 : 0;
    if (divisor === 1 || (job.preview && (rect.width < width || rect.height < height)))
      job.pending.push({ rect, divisor, samples });
    return undefined;
  }

  /** Puts the tiles drawn since last time on the output. */
  private display(job: Job): void {
    for (const { rect, divisor, samples } of job.pending) {
      if (samples > 0) this.buffers.resolve(rect, samples, job.output);
      else this.buffers.copy(rect, divisor, job.output, false);
    }
    job.pending = [];
    job.displayedAt = performance.now();
  }

  /** The level's tiles are all drawn: show it whole, and go on to the next level or sample. */
  private finishLevel(job: Job, copies: Batch['copies']): void {
    const { divisor, width, height } = job.level;
    const { width: fullWidth, height: fullHeight } = job.spec;
    if (divisor === 1) {
      // A quiet frame shows only its last sample's tiles, which hold the sum of all of them.
      if (!job.quiet || job.samplesDone + 1 >= job.samples) this.display(job);
      else job.pending = [];
      job.shown = 1;
      job.samplesDone++;
      if (job.samplesDone < job.samples) job.level = this.level(job.spec, 1);
      else job.allIssued = true;
      return;
    }
    // The whole level, smooth, covers its tiles.
    job.pending = [];
    if (job.preview) {
      const query = this.timer.start();
      this.buffers.copy({ x: 0, y: 0, width, height }, divisor, job.output, true);
      this.timer.stop(query);
      copies.push({ query, pixels: fullWidth * fullHeight });
      job.shown = divisor;
    }
    // What this level measured predicts the next one, finer, once corrected by its first tiles.
    job.map.age();
    const next = job.preview ? nextDivisor(job.map, fullWidth, fullHeight, divisor, this.levelBudget(job.spec)) : 1;
    const levelMs = predictLevel(job.map, fullWidth, fullHeight, next);
    if (levelMs > BUDGET.refineLimitMs) {
      job.tooHeavy = { levelMs };
      job.allIssued = true;
      return;
    }
    job.level = this.level(job.spec, next);
  }

  /** Whether the batch is done; if so, what each tile cost is learnt, and a finished job reported. */
  private collect(batch: Batch): boolean {
    if (!this.timer.done(batch.fence)) return false;
    const times = batch.tiles.map((tile) => this.timer.elapsed(tile.query));
    const copyTimes = batch.copies.map((copy) => this.timer.elapsed(copy.query));
    if (times.includes(undefined) || copyTimes.includes(undefined)) return false;
    batch.copies.forEach((copy, i) => {
      const ms = copyTimes[i];
      if (typeof ms === 'number') this.copyMsPerPixel = (this.copyMsPerPixel + ms / copy.pixels) / 2;
    });
    this.timer.release(batch.fence);
    const wallMs = performance.now() - Math.max(batch.issuedAt, this.lastDoneAt);
    this.lastDoneAt = performance.now();
    const pixels = batch.tiles.reduce((sum, t) => sum + t.rect.width * t.rect.height, 0);
    let batchMs = 0;
    const { job } = batch;
    batch.tiles.forEach((tile, i) => {
      // Without the GPU's timer, the batch's time is shared out by pixels.
      const ms = times[i] ?? (wallMs * tile.rect.width * tile.rect.height) / pixels;
      batchMs += ms;
      if (tile.predicted !== undefined) {
        if (tile.predicted > BUDGET.drawLimitMs)
          job.overLimit = ms > BUDGET.drawLimitMs ? [...job.overLimit, ms].slice(-2) : [];
        // A far slower tile may have waited for a program to compile, or a busy machine: it counts as 3 times its prediction at most.
        job.map.record(tile.rect, tile.width, tile.height, Math.min(ms, 3 * tile.predicted));
      } else if (ms > BUDGET.drawLimitMs && job.probes < 3) {
        // The first draws of a scene may include compiling its program: probe again.
        job.level = this.level(job.spec, job.level.divisor);
      } else {
        job.map.record(tile.rect, tile.width, tile.height, ms);
      }
    });
    job.gpuMs += batchMs;
    this.lastBatchMs = batchMs;
    if (job.allIssued) this.complete(job);
    return true;
  }

  private complete(job: Job): void {
    if (job.image) {
      const { target } = job.image;
      // A failed image was refused when it failed.
      if (job.tooHeavy) job.image.reject(new Error('this scene is too heavy to render at that size on this GPU'));
      else if (!job.failed) job.image.resolve(target.read());
      target.dispose();
      // The targets were sized for the image; the view's frame makes its own again.
      this.buffers.dispose();
      this.job = undefined;
      return;
    }
    if (this.job !== job) return;
    if (job.failed) {
      this.job = undefined;
      return;
    }
    this.events.progress(this.progress(job));
    if (job.tooHeavy) return;
    this.job = undefined;
    this.finishedText = job.text;
    this.finishedFinal = job.final;
    this.events.finished(job.final);
  }

  private progress(job: Job): FrameProgress {
    const { width, height } = job.spec;
    const full = width * height;
    const { divisor, planner } = job.level;
    const later =
      divisor > 1
        ? ladderPixels(width, height, Math.floor(divisor / 2)) + (job.samples - 1) * full
        : (job.samples - job.samplesDone - 1) * full;
    const remaining = job.allIssued ? 0 : planner.remaining + later;
    const elapsedMs = performance.now() - job.startedAt;
    // The GPU's time per pixel, stretched by how much of the time the GPU had.
    const gpuPerPixel = predictLevel(job.map, width, height, 1) / full;
    const remainingMs =
      job.gpuMs > 0 && Number.isFinite(gpuPerPixel)
        ? remaining * gpuPerPixel * Math.max(1, elapsedMs / job.gpuMs)
        : undefined;
    return {
      done: job.pixelsDone / Math.max(1, job.pixelsDone + remaining),
      divisor: Number.isFinite(job.shown) ? job.shown : divisor,
      sample: job.shown === 1 ? job.samplesDone : 0,
      samples: job.samples,
      batchMs: this.lastBatchMs,
      elapsedMs,
      remainingMs,
      tooHeavy: job.tooHeavy,
      noAccumulation: job.noAccumulation,
      final: job.allIssued && !job.tooHeavy && !job.failed,
    };
  }
}

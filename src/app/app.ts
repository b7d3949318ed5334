// The page: one scene, drawn on demand into canvas#view (see picture.ts), with the controls
// that edit it.

import { inverseRotationRows } from '../catalogue/entries';
import { Classroom, type ClassroomElements } from '../classroom/classroom';
import { generateShader } from '../codegen/codegen';
import { shadertoySource } from '../export/shadertoy';
import { Surface } from '../gl/surface';
import { scenePayloadOfHash } from '../link/link';
import { sceneFromPayload, sceneToPayload } from '../link/scene-link';
import { attachMeshExport } from '../mesh/mesh-panel';
import { PRESETS, presetById } from '../presets';
import { LESSONS } from '../presets/lessons';
import {
  type ProbePoint,
  type ProbeResult,
  type RenderResult,
  SceneRenderer,
  type TraceResult,
} from '../render/renderer';
import { frame } from '../scene/camera';
import { type SceneDocument, sceneToDocument } from '../scene/document';
import {
  addNode,
  deleteNode,
  duplicateNode,
  type EditResult,
  moveNode,
  type NodePath,
  nodeAt,
  pathText,
  relabelNode,
  reparentNode,
  wrapNode,
} from '../scene/edit';
import { FOG_RANGE, formatSceneError, MARCH_RANGES, parseScene, parseSceneText, SAMPLES_RANGE } from '../scene/parse';
import { type Camera, MARCH_METHODS, RENDER_MODES, type RenderMode, type Scene, type Vec3 } from '../scene/types';
import { add } from '../scene/vec';
import { attachCameraControls } from '../ui/camera-controls';
import { h } from '../ui/dom';
import type { FrameStatusElements } from '../ui/frame-status';
import { IoPanel } from '../ui/io-panel';
import { MARCH_METHOD_NAMES } from '../ui/march-names';
import { renderNodePanel } from '../ui/node-panel';
import { createSlider } from '../ui/slider';
import { type TreeAction, TreePanel } from '../ui/tree-panel';
import { defaultScene, newScene } from './default-scene';
import { History } from './history';
import { Picture } from './picture';
import { loadAutosave, saveAutosave } from './storage';

export interface AppElements {
  canvas: HTMLCanvasElement;
  alert: HTMLElement;
  title: HTMLElement;
  share: HTMLButtonElement;
  gallery: HTMLSelectElement;
  classroomToggle: HTMLButtonElement;
  presentToggle: HTMLButtonElement;
  classroom: ClassroomElements;
  shareStatus: HTMLElement;
  marchPanel: HTMLElement;
  treePanel: HTMLElement;
  nodePanel: HTMLElement;
  cameraPanel: HTMLElement;
  codePanel: HTMLElement;
  exportPanel: HTMLElement;
  undo: HTMLButtonElement;
  redo: HTMLButtonElement;
  newScene: HTMLButtonElement;
  largeText: HTMLButtonElement;
  frame: FrameStatusElements;
}

// The address bar follows edits this long after the last one, so a slider drag writes it once.
const ADDRESS_BAR_DELAY_MS = 300;
// The specialised program is asked for once the scene has held still this long, so that a
// drag (a slider, a node's number, Play's steps) draws with the uniform program throughout.
const SETTLE_MS = 250;

const MODE_NAMES: Record<RenderMode, string> = {
  flat: 'Flat colour (no lighting)',
  phong: 'Phong lighting',
  steps: 'Steps per pixel',
  normals: 'Normals',
  depth: 'Depth',
};

export class App {
  private scene: Scene;
  private readonly surface: Surface;
  private readonly renderer: SceneRenderer;
  private readonly classroom: Classroom;
  private readonly picture: Picture;
  /** The alert shows a render error that the next good frame should clear. */
  private renderFailed = false;
  private addressBarTimer: number | undefined;
  /** Bumped by every scene change, so a link encoded for an older scene is not written. */
  private sceneVersion = 0;
  private selection: NodePath = [];
  private readonly history = new History();
  /** The camera as the scene was opened, for Reset view. */
  private openedCamera: Camera | undefined;
  private readonly tree: TreePanel;
  private shownOnce = false;
  /** The sentence of the lesson on screen, if the scene is one. */
  private lesson = '';
  private readonly io: IoPanel;
  private settleTimer: number | undefined;
  /** Frames drawn, and the scene version the last one showed (for `stats()`). */
  private framesDrawn = 0;
  private drawnVersion = -1;
  /** A pointer is down: a drag (an orbit, a slider) may go on after a pause, so nothing compiles. */
  private pointerHeld = false;

  constructor(private readonly ui: AppElements) {
    this.scene = defaultScene();
    this.surface = new Surface(ui.canvas, {
      lost: () => {
        this.picture.lost();
        this.showAlert(
          'The graphics context was lost (the GPU was reset or is busy); marchlab is waiting for it to come back.',
        );
      },
      restored: () => {
        this.renderer.forgetPrograms();
        this.clearAlert();
        this.picture.restored();
      },
    });
    this.renderer = new SceneRenderer(this.surface);
    this.classroom = new Classroom(
      { scene: () => this.scene, renderer: this.renderer, canvas: ui.canvas, redraw: () => this.requestFrame() },
      ui.classroom,
    );
    this.picture = new Picture(this.surface, this.renderer, this.classroom, ui.frame, {
      scene: () => this.scene,
      classroomOpen: () => !ui.classroom.panel.hidden,
      drawn: (result) => this.drawn(result),
    });
    this.bindToggle(ui.classroomToggle, (on) => {
      ui.classroom.panel.hidden = !on;
      this.requestFrame();
    });
    this.bindToggle(ui.presentToggle, (on) => {
      document.body.classList.toggle('presenting', on);
      // Fullscreen needs a user gesture and may be refused (in an iframe, say): the layout works either way.
      if (on) document.documentElement.requestFullscreen?.().catch(() => undefined);
      else if (document.fullscreenElement) void document.exitFullscreen();
      this.requestFrame();
    });
    this.bindToggle(ui.largeText, (on) => document.body.classList.toggle('large-text', on));
    this.tree = new TreePanel((action) => this.onTreeAction(action));
    ui.treePanel.replaceChildren(this.tree.element);
    this.io = new IoPanel(ui.codePanel, ui.exportPanel, {
      glsl: () => generateShader(this.scene).fragment,
      png: (width, height) => this.picture.exportPng(width, height),
      json: () => `${JSON.stringify(sceneToDocument(this.scene), null, 2)}\n`,
      open: (text) => this.importText(text),
      shadertoy: () => shadertoySource(this.scene),
      say: (message) => this.tree.showHint(message),
    });
    attachMeshExport(ui.exportPanel, { scene: () => this.scene, renderer: this.renderer, canvas: ui.canvas });
    attachCameraControls({
      canvas: ui.canvas,
      camera: () => this.scene.camera,
      change: (camera) =>
        this.edit((s) => {
          s.camera = camera;
        }, 'camera'),
      arrowsTaken: () => !ui.classroom.panel.hidden,
    });
    this.buildCameraPanel();
    ui.undo.addEventListener('click', () => this.undo());
    ui.redo.addEventListener('click', () => this.redo());
    ui.newScene.addEventListener('click', () => this.replaceScene(newScene()));
    window.addEventListener('keydown', (event) => {
      if (!(event.ctrlKey || event.metaKey) || (event.key.toLowerCase() !== 'z' && event.key.toLowerCase() !== 'y'))
        return;
      // Text fields keep their own undo.
      const target = event.target as HTMLElement;
      if (target.matches('input[type="text"], input[type="number"], input[type="search"], textarea')) return;
      event.preventDefault();
      if (event.key.toLowerCase() === 'y' || event.shiftKey) this.redo();
      else this.undo();
    });
    new ResizeObserver(() => this.requestFrame()).observe(ui.canvas);
    window.addEventListener(
      'pointerdown',
      () => {
        this.pointerHeld = true;
      },
      true,
    );
    // A release outside the window may never arrive: leaving the window ends the drag too.
    for (const end of ['pointerup', 'pointercancel', 'blur'] as const)
      window.addEventListener(
        end,
        () => {
          this.pointerHeld = false;
        },
        true,
      );
    window.addEventListener('hashchange', () => void this.openFromLocation());
    ui.share.addEventListener('click', () => void this.share());
    this.buildGallery();
  }

  private buildGallery(): void {
    const groups = new Map<string, HTMLOptGroupElement>();
    const placeholder = h('option', { value: '' }, 'Open a preset…');
    for (const preset of PRESETS) {
      let group = groups.get(preset.group);
      if (!group) {
        group = h('optgroup', { label: preset.group });
        groups.set(preset.group, group);
      }
      group.append(h('option', { value: preset.id }, preset.title));
    }
    this.ui.gallery.replaceChildren(placeholder, ...groups.values());
    this.ui.gallery.addEventListener('change', () => {
      const id = this.ui.gallery.value;
      this.ui.gallery.value = '';
      if (id) void this.openPreset(id);
    });
  }

  /** Shows a preset like a link: the address bar holds it, the autosave waits for an edit. */
  async openPreset(id: string): Promise<void> {
    const preset = presetById(id);
    const parsed = preset ? parseScene(preset.document) : undefined;
    if (!parsed?.ok) {
      this.showAlert(`The preset "${id}" cannot be opened${parsed ? `: ${formatSceneError(parsed.errors[0]!)}` : ''}.`);
      return;
    }
    this.clearAlert();
    this.show(parsed.scene, LESSONS[id] ?? '');
    window.history.replaceState(window.history.state, '', await this.currentLink());
  }

  private bindToggle(button: HTMLButtonElement, apply: (on: boolean) => void): void {
    button.addEventListener('click', () => {
      const on = button.getAttribute('aria-pressed') !== 'true';
      button.setAttribute('aria-pressed', String(on));
      apply(on);
    });
  }

  /** The address of the current scene: this page with `#scene=` and its payload. */
  private async currentLink(): Promise<string> {
    const url = new URL(window.location.href);
    url.hash = `scene=${await sceneToPayload(this.scene)}`;
    return url.href;
  }

  private async share(): Promise<void> {
    const link = await this.currentLink();
    window.history.replaceState(window.history.state, '', link);
    try {
      await navigator.clipboard.writeText(link);
      this.ui.shareStatus.textContent = `Link copied (${link.length} characters).`;
    } catch {
      this.ui.shareStatus.textContent =
        'The browser did not allow copying: copy the address bar, which holds the link.';
    }
  }

  private followInAddressBar(): void {
    window.clearTimeout(this.addressBarTimer);
    const version = this.sceneVersion;
    this.addressBarTimer = window.setTimeout(async () => {
      const link = await this.currentLink();
      // replaceState: no history entry per edit, and no hashchange event back into the app.
      if (version === this.sceneVersion) window.history.replaceState(window.history.state, '', link);
    }, ADDRESS_BAR_DELAY_MS);
  }

  async start(): Promise<void> {
    await this.openFromLocation();
  }

  /** The current scene as a document (for export and for tests). */
  document(): SceneDocument {
    return sceneToDocument(this.scene);
  }

  /**
   * Full-resolution frame times, for `npm run bench` (see Picture.timeFrames): with the
   * program on screen now, or the one named.
   */
  timeFrames(count: number, program?: 'uniform' | 'specialised'): number[] {
    return this.picture.timeFrames(count, program ?? (this.renderer.lastDrawSpecialised ? 'specialised' : 'uniform'));
  }

  /** How every pixel's march went for the scene on screen: mean and maximum steps per pixel. */
  trace(): TraceResult {
    const { width, height } = this.ui.canvas;
    return this.renderer.trace(this.classroom.viewScene(this.scene), width, height);
  }

  /**
   * Which program made the last draw, how many image draws were made (tiles and samples
   * included), how many whole frames were finished, and which scene version the last one showed.
   */
  stats(): {
    program: 'uniform' | 'specialised' | 'none';
    draws: number;
    framesDrawn: number;
    drawnVersion: number;
    sceneVersion: number;
  } {
    const { draws, lastDrawSpecialised } = this.renderer;
    const program = draws === 0 ? 'none' : lastDrawSpecialised ? 'specialised' : 'uniform';
    return {
      program,
      draws,
      framesDrawn: this.framesDrawn,
      drawnVersion: this.drawnVersion,
      sceneVersion: this.sceneVersion,
    };
  }

  /** The current scene's distance and colour at each point, evaluated on the GPU. */
  probe(points: readonly ProbePoint[]): ProbeResult {
    return this.renderer.probe(this.scene, points);
  }

  private async openFromLocation(): Promise<void> {
    const payload = scenePayloadOfHash(window.location.hash);
    const problems: string[] = [];
    if (payload !== undefined) {
      this.picture.setStatus('loading');
      const result = await sceneFromPayload(payload);
      if (result.ok) {
        this.show(result.scene);
        this.clearAlert();
        return;
      }
      problems.push(`${result.message} Showing your last scene instead.`);
    }
    const saved = loadAutosave();
    if (saved.problem) problems.push(saved.problem);
    this.show(saved.scene ?? defaultScene());
    if (problems.length) this.showAlert(problems.join(' '));
    else this.clearAlert();
  }

  /**
   * Shows a scene opened from a link, a preset or the autosave. It is not autosaved (only
   * edits are), but it is an undo step: Undo brings back the scene that was on screen.
   */
  private show(scene: Scene, lesson = ''): void {
    if (this.shownOnce) this.history.record(() => this.snapshot());
    this.shownOnce = true;
    this.scene = scene;
    this.adopt(lesson);
    this.sceneVersion++;
    window.clearTimeout(this.addressBarTimer);
    this.ui.title.textContent = scene.title ?? 'Untitled scene';
    this.buildPanels();
    this.updateHistoryButtons();
    this.requestFrame();
  }

  /** What a newly opened scene starts with: nothing selected, its own camera to reset to, its lesson. */
  private adopt(lesson: string, openedCamera: Camera = structuredClone(this.scene.camera)): void {
    this.selection = [];
    this.openedCamera = openedCamera;
    this.lesson = lesson;
    this.classroom.reset(lesson);
  }

  /** An undo step: the scene, and what it was opened with (Reset view's camera, its lesson). */
  private snapshot(): string {
    return JSON.stringify({
      document: sceneToDocument(this.scene),
      openedCamera: this.openedCamera,
      lesson: this.lesson,
    });
  }

  /**
   * Every change the user makes goes through here: it is recorded for undo, drawn and
   * autosaved. Only edits save, so a scene opened from a link never overwrites the autosave
   * until it is edited. Edits with the same `mergeKey` in quick succession (a slider's drag,
   * an orbit) are one undo step. `rebuild` redraws the panels (for edits not made in them).
   */
  private edit(change: (scene: Scene) => void, mergeKey?: string, rebuild = false): void {
    this.history.record(() => this.snapshot(), mergeKey);
    change(this.scene);
    this.afterChange(rebuild);
  }

  private afterChange(rebuild: boolean): void {
    if (rebuild) {
      this.ui.title.textContent = this.scene.title ?? 'Untitled scene';
      this.buildPanels();
    }
    this.updateHistoryButtons();
    this.sceneVersion++;
    const problem = saveAutosave(this.scene);
    if (problem) this.showAlert(problem);
    this.ui.shareStatus.textContent = '';
    this.followInAddressBar();
    this.requestFrame();
  }

  private buildPanels(): void {
    const march = this.scene.march;
    const r = MARCH_RANGES;
    const sliders = [
      createSlider({
        label: 'MARCHING_ITERATIONS',
        min: r.iterations.min,
        max: r.iterations.max,
        value: march.iterations,
        integer: true,
        log: true,
        description: 'The most steps a ray may take.',
        onInput: (v) =>
          this.edit((s) => {
            s.march.iterations = v;
          }, 'march.iterations'),
      }),
      createSlider({
        label: 'threshold',
        min: r.threshold.min,
        max: r.threshold.max,
        value: march.threshold,
        log: true,
        description: 'A ray hits once the distance is below this.',
        onInput: (v) =>
          this.edit((s) => {
            s.march.threshold = v;
          }, 'march.threshold'),
      }),
      createSlider({
        label: 'ZFAR',
        min: r.zfar.min,
        max: r.zfar.max,
        value: march.zfar,
        log: true,
        description: 'A ray misses once it has gone this far.',
        onInput: (v) =>
          this.edit((s) => {
            s.march.zfar = v;
          }, 'march.zfar'),
      }),
      createSlider({
        label: 'relaxation',
        min: r.relaxation.min,
        max: r.relaxation.max,
        value: march.relaxation,
        description: 'Step = relaxation × distance; above 1 is over-relaxed sphere tracing, with its safeguard.',
        onInput: (v) =>
          this.edit((s) => {
            s.march.relaxation = v;
          }, 'march.relaxation'),
      }),
    ];
    const method = h(
      'select',
      { 'aria-label': 'March method', id: 'march-method' },
      ...MARCH_METHODS.map((m) => h('option', { value: m, selected: m === march.method }, MARCH_METHOD_NAMES[m])),
    );
    method.addEventListener('change', () =>
      this.edit((s) => {
        s.march.method = MARCH_METHODS.find((m) => m === method.value) ?? s.march.method;
      }),
    );
    const mode = h(
      'select',
      { 'aria-label': 'Render mode', id: 'mode' },
      ...RENDER_MODES.map((m) => h('option', { value: m, selected: m === this.scene.render.mode }, MODE_NAMES[m])),
    );
    mode.addEventListener('change', () =>
      this.edit((s) => {
        s.render.mode = mode.value as RenderMode;
      }),
    );
    const toggle = (name: 'shadows' | 'occlusion', label: string): HTMLElement => {
      const box = h('input', { type: 'checkbox', checked: this.scene.render[name] });
      box.addEventListener('change', () =>
        this.edit((s) => {
          s.render[name] = box.checked;
        }),
      );
      return h('label', { class: 'control toggle' }, box, label);
    };
    const fog = createSlider({
      label: 'fog',
      min: FOG_RANGE.min,
      max: FOG_RANGE.max,
      value: this.scene.render.fog,
      description: 'Density of the fog toward the background (phong mode).',
      onInput: (v) =>
        this.edit((s) => {
          s.render.fog = v;
        }, 'render.fog'),
    });
    const samples = createSlider({
      label: 'anti-aliasing samples',
      min: SAMPLES_RANGE.min,
      max: SAMPLES_RANGE.max,
      value: this.scene.render.samples,
      integer: true,
      log: true,
      description: 'Jittered samples per pixel, added up once the picture is still (1: none).',
      onInput: (v) =>
        this.edit((s) => {
          s.render.samples = v;
        }, 'render.samples'),
    });
    this.ui.marchPanel.replaceChildren(
      ...sliders.map((s) => s.element),
      h('label', { class: 'control' }, h('span', { class: 'control-label' }, 'method'), method),
      h('label', { class: 'control' }, h('span', { class: 'control-label' }, 'mode'), mode),
      toggle('shadows', 'Soft shadows (phong)'),
      toggle('occlusion', 'Ambient occlusion (phong)'),
      fog.element,
      samples.element,
      this.picture.status.hudToggle,
    );
    this.buildTreePanels();
  }

  private buildTreePanels(): void {
    // Renaming redraws the panel: the label field keeps the focus it had.
    const labelFocused = document.activeElement?.id === 'node-label';
    if (!nodeAt(this.scene.root, this.selection)) this.selection = [];
    this.tree.render(this.scene.root, this.selection);
    const path = pathText(this.selection);
    renderNodePanel(this.ui.nodePanel, nodeAt(this.scene.root, this.selection)!, path, {
      edit: (node, param, value) =>
        this.edit(() => {
          node.params[param] = value;
        }, `${path}.${param}`),
      rename: (label) => this.applyTreeEdit((s) => relabelNode(s, this.selection, label)),
    });
    if (labelFocused) this.ui.nodePanel.querySelector<HTMLInputElement>('#node-label')?.focus();
    this.io.showCode();
  }

  private updateHistoryButtons(): void {
    this.ui.undo.disabled = !this.history.canUndo;
    this.ui.redo.disabled = !this.history.canRedo;
  }

  private restore(snapshot: string | undefined): void {
    if (snapshot === undefined) return;
    const { document, openedCamera, lesson } = JSON.parse(snapshot) as {
      document: unknown;
      openedCamera: Camera;
      lesson: string;
    };
    const parsed = parseScene(document);
    if (!parsed.ok) return;
    this.scene = parsed.scene;
    // Undo across an opened scene brings back what that scene was opened with.
    if (lesson !== this.lesson || JSON.stringify(openedCamera) !== JSON.stringify(this.openedCamera))
      this.adopt(lesson, openedCamera);
    this.afterChange(true);
  }

  private undo(): void {
    this.restore(this.history.undo(this.snapshot()));
  }

  private redo(): void {
    this.restore(this.history.redo(this.snapshot()));
  }

  /** Applies a tree edit on a copy, so a refused edit leaves the scene and the history alone. */
  private applyTreeEdit(operation: (scene: Scene) => EditResult): void {
    const draft = structuredClone(this.scene);
    const result = operation(draft);
    if (!result.ok) {
      this.tree.showHint(result.hint);
      return;
    }
    this.tree.showHint('');
    this.edit(
      (s) => {
        s.root = draft.root;
      },
      undefined,
      false,
    );
    this.selection = result.select;
    this.buildTreePanels();
  }

  private onTreeAction(action: TreeAction): void {
    const at = this.selection;
    switch (action.kind) {
      case 'select':
        this.selection = action.path;
        this.buildTreePanels();
        return;
      case 'add':
        this.applyTreeEdit((s) => addNode(s, at, action.type));
        return;
      case 'wrap':
        this.applyTreeEdit((s) => wrapNode(s, at, action.type));
        return;
      case 'delete':
        this.applyTreeEdit((s) => deleteNode(s, at));
        return;
      case 'duplicate':
        this.applyTreeEdit((s) => duplicateNode(s, at));
        return;
      case 'move':
        this.applyTreeEdit((s) => moveNode(s, at, action.offset));
        return;
      case 'reparent':
        this.applyTreeEdit((s) => reparentNode(s, action.from, action.to));
        return;
      case 'rename':
        this.ui.nodePanel.querySelector<HTMLInputElement>('#node-label')?.focus();
        return;
    }
  }

  private buildCameraPanel(): void {
    const reset = h('button', { type: 'button' }, 'Reset view');
    reset.addEventListener('click', () => {
      const camera = this.openedCamera;
      if (camera)
        this.edit((s) => {
          s.camera = structuredClone(camera);
        });
    });
    const frameSelection = h('button', { type: 'button' }, 'Frame selection');
    frameSelection.addEventListener('click', () => {
      const { point, size } = this.selectionPlace();
      this.edit((s) => {
        s.camera = frame(s.camera, point, Math.max(size, 0.1) * 3);
      });
    });
    this.ui.cameraPanel.replaceChildren(
      h('div', { class: 'control-row' }, reset, frameSelection),
      h(
        'p',
        { class: 'hint' },
        'Drag the picture to orbit, wheel or pinch to zoom, right-drag, shift-drag or two fingers to pan. With the picture focused: arrows orbit, shift+arrows pan, + and − zoom.',
      ),
    );
  }

  /**
   * Where the selected node's origin is in the world, following the translations, rotations
   * and scales above it (nearest first), and a rough size from its largest parameter.
   */
  private selectionPlace(): { point: Vec3; size: number } {
    let point: Vec3 = [0, 0, 0];
    let size = 1;
    const node = nodeAt(this.scene.root, this.selection)!;
    const sizes = Object.values(node.params).flatMap((v) => (typeof v === 'number' ? [v] : Array.isArray(v) ? v : []));
    if (node.children.length === 0 && sizes.length) size = Math.min(100, Math.max(...sizes.map(Math.abs)));
    for (let depth = this.selection.length - 1; depth >= 0; depth--) {
      const ancestor = nodeAt(this.scene.root, this.selection.slice(0, depth))!;
      if (ancestor.type === 'translate') point = add(point, ancestor.params.offset as Vec3);
      if (ancestor.type === 'rotate') {
        // The rows are those of the inverse rotation, so the rotation's own rows are its columns.
        const rows = inverseRotationRows(ancestor.params.axis as Vec3, ancestor.params.angle as number);
        point = [0, 1, 2].map(
          (i) => rows[0]![i]! * point[0] + rows[1]![i]! * point[1] + rows[2]![i]! * point[2],
        ) as Vec3;
      }
      if (ancestor.type === 'scale') {
        const factor = ancestor.params.factor as number;
        point = point.map((c) => c * factor) as Vec3;
        size *= factor;
      }
    }
    return { point, size };
  }

  private importText(text: string): void {
    const parsed = parseSceneText(text);
    if (!parsed.ok) {
      this.showAlert(`The scene cannot be opened: ${parsed.errors.map(formatSceneError).join('; ')}`);
      return;
    }
    this.clearAlert();
    this.replaceScene(parsed.scene);
  }

  /** Replaces the whole scene (New scene, Import) as one edit: undo brings the old one back. */
  private replaceScene(next: Scene): void {
    this.edit(
      (s) => {
        delete s.title;
        Object.assign(s, next);
        this.adopt('');
      },
      undefined,
      true,
    );
  }

  private showAlert(message: string): void {
    this.ui.alert.textContent = message;
    this.ui.alert.hidden = false;
  }

  private clearAlert(): void {
    this.ui.alert.textContent = '';
    this.ui.alert.hidden = true;
  }

  private requestFrame(): void {
    this.picture.request();
  }

  /**
   * Once the scene has held still for SETTLE_MS (and no pointer is held, and Play is not
   * stepping), builds the specialised programs of the frame without blocking the page, one
   * after the other, then has the frame drawn again with them.
   */
  private specialiseWhenStill(): void {
    window.clearTimeout(this.settleTimer);
    const version = this.sceneVersion;
    const poll = (): void => {
      if (version !== this.sceneVersion) return;
      if (this.classroom.playing || this.pointerHeld) {
        this.settleTimer = window.setTimeout(poll, SETTLE_MS);
        return;
      }
      // One build at a time: the renderer drops a pending build when asked for another scene's.
      const pending = this.picture.scenes().some((scene) => this.renderer.specialise(scene) === 'pending');
      if (pending) requestAnimationFrame(poll);
      else this.picture.redraw();
    };
    this.settleTimer = window.setTimeout(poll, SETTLE_MS);
  }

  /** After each frame: a render error is shown, in the alert, the tree and the code, until a frame succeeds. */
  private drawn(result: RenderResult): void {
    if (result.ok) {
      if (this.renderFailed) {
        this.clearAlert();
        this.tree.markError(undefined);
        this.io.markErrorLine(undefined);
      }
      this.renderFailed = false;
      this.framesDrawn++;
      this.drawnVersion = this.sceneVersion;
      // The contract's `ready` waits for the program swap: a frame of the uniform program is not final.
      if (!result.final) this.specialiseWhenStill();
    } else {
      this.renderFailed = true;
      this.showAlert(`${result.message} The last good image stays on screen.`);
      this.tree.markError(result.node);
      if (result.line) this.io.markErrorLine(result.line);
    }
  }
}

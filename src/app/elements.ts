// The page's elements the app drives (main.ts finds them in index.html), and the switches
// that change only how the page looks.

import type { ClassroomElements } from '../classroom/classroom';
import type { FrameStatusElements } from '../ui/frame-status';
import { bindToggle } from '../ui/toggle';
import { newScene } from './default-scene';
import type { Session } from './session';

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
  timeline: HTMLElement;
}

/** Classroom, Present (fullscreen, large picture) and Large text. */
export function bindViewToggles(ui: AppElements, redraw: () => void): void {
  bindToggle(ui.classroomToggle, (on) => {
    ui.classroom.panel.hidden = !on;
    redraw();
  });
  bindToggle(ui.presentToggle, (on) => {
    document.body.classList.toggle('presenting', on);
    // Fullscreen needs a user gesture and may be refused (in an iframe, say): the layout works either way.
    if (on) document.documentElement.requestFullscreen?.().catch(() => undefined);
    else if (document.fullscreenElement) void document.exitFullscreen();
    redraw();
  });
  bindToggle(ui.largeText, (on) => document.body.classList.toggle('large-text', on));
}

/**
 * The Undo, Redo and New scene buttons, and the keys: Ctrl/Cmd+Z undoes, Ctrl/Cmd+Y and
 * Ctrl/Cmd+Shift+Z redo; text fields keep their own undo.
 */
export function bindHistoryControls(session: Session, buttons: Pick<AppElements, 'undo' | 'redo' | 'newScene'>): void {
  buttons.undo.addEventListener('click', () => session.undo());
  buttons.redo.addEventListener('click', () => session.redo());
  buttons.newScene.addEventListener('click', () => session.replace(newScene()));
  window.addEventListener('keydown', (event) => {
    const key = event.key.toLowerCase();
    if (!(event.ctrlKey || event.metaKey) || (key !== 'z' && key !== 'y')) return;
    const target = event.target as HTMLElement;
    if (target.matches('input[type="text"], input[type="number"], input[type="search"], textarea')) return;
    event.preventDefault();
    if (key === 'y' || event.shiftKey) session.redo();
    else session.undo();
  });
}

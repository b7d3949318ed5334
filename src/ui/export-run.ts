// What the mesh and video exports share: a file handed to the browser as a download, and one
// run of an export with its Start and Cancel buttons, progress bar and status line.

import { showLiveText } from '../i18n/dom';
import { h } from './dom';

/** Hands `blob` to the browser as a download named `name`. */
export function download(name: string, blob: Blob, keepMs = 60_000): void {
  const url = URL.createObjectURL(blob);
  const link = h('a', { href: url, download: name });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), keepMs);
}

export interface ExportControls {
  start: HTMLButtonElement;
  cancel: HTMLButtonElement;
  progress: HTMLProgressElement;
  status: HTMLElement;
}

export interface ExportWords {
  cancelled(): string;
  failed(reason: string): string;
}

/**
 * Wires Cancel to the run underway and returns `run`: it shows the controls as running (Start
 * disabled, Cancel and the progress bar shown), does `work`, and says in the status line that
 * it was cancelled or why it failed.
 */
export function exportRunner(
  controls: ExportControls,
  words: ExportWords,
): (work: (signal: AbortSignal) => Promise<void>) => Promise<void> {
  const { start, cancel, progress, status } = controls;
  let running: AbortController | undefined;
  cancel.addEventListener('click', () => running?.abort());
  return async (work) => {
    const controller = new AbortController();
    running = controller;
    start.disabled = true;
    cancel.hidden = false;
    progress.hidden = false;
    progress.value = 0;
    try {
      await work(controller.signal);
    } catch (error) {
      const reason = error instanceof Error ? error.message : String(error);
      const aborted = controller.signal.aborted;
      showLiveText(status, () => (aborted ? words.cancelled() : words.failed(reason)));
    } finally {
      running = undefined;
      start.disabled = false;
      cancel.hidden = true;
      progress.hidden = true;
    }
  };
}

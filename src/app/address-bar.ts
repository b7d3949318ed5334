// The share link and the address bar: the address follows edits, Share copies it, and the
// page opens what the address (or else the autosave) holds.

import { scenePayloadOfHash } from '../link/link';
import { sceneFromPayload, sceneToPayload } from '../link/scene-link';
import type { Scene } from '../model/types';
import { loadAutosave } from './storage';

// The address bar follows edits this long after the last one, so a slider drag writes it once.
const ADDRESS_BAR_DELAY_MS = 300;

export interface Opened {
  scene: Scene | undefined;
  /** What went wrong, in words, on the way (a bad link, a corrupt autosave). */
  problems: string[];
}

export class AddressBar {
  private timer: number | undefined;

  constructor(private readonly session: { readonly scene: Scene; readonly version: number }) {}

  /** The address of the current scene: this page with `#scene=` and its payload. */
  async link(): Promise<string> {
    const url = new URL(window.location.href);
    url.hash = `scene=${await sceneToPayload(this.session.scene)}`;
    return url.href;
  }

  /** replaceState: no history entry per edit, and no hashchange event back into the app. */
  async showCurrent(): Promise<string> {
    const link = await this.link();
    window.history.replaceState(window.history.state, '', link);
    return link;
  }

  /** Writes the link once edits pause; an edit made meanwhile makes the pending link stale. */
  follow(): void {
    window.clearTimeout(this.timer);
    const version = this.session.version;
    this.timer = window.setTimeout(async () => {
      const link = await this.link();
      if (version === this.session.version) window.history.replaceState(window.history.state, '', link);
    }, ADDRESS_BAR_DELAY_MS);
  }

  cancel(): void {
    window.clearTimeout(this.timer);
  }

  /** Copies the link; returns what to tell the user. */
  async share(): Promise<string> {
    const link = await this.showCurrent();
    try {
      await navigator.clipboard.writeText(link);
      return `Link copied (${link.length} characters).`;
    } catch {
      return 'The browser did not allow copying: copy the address bar, which holds the link.';
    }
  }

  /** The scene the address holds, or else the autosaved one; `before` runs once a link is being decoded. */
  async open(before: () => void): Promise<Opened> {
    const payload = scenePayloadOfHash(window.location.hash);
    const problems: string[] = [];
    if (payload !== undefined) {
      before();
      const result = await sceneFromPayload(payload);
      if (result.ok) return { scene: result.scene, problems };
      problems.push(`${result.message} Showing your last scene instead.`);
    }
    const saved = loadAutosave();
    if (saved.problem) problems.push(saved.problem);
    return { scene: saved.scene, problems };
  }
}

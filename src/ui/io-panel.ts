// The generated GLSL with line numbers, and export and import: PNG at a chosen size, the
// scene's JSON (download, file or paste), and a Shadertoy shader.

import { h } from './dom';

export interface IoEvents {
  glsl(): string;
  png(width: number, height: number): Promise<Blob>;
  json(): string;
  open(text: string): void;
  shadertoy(): string;
  say(message: string): void;
}

function download(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const link = h('a', { href: url, download: name });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

async function copy(text: string, say: (message: string) => void, what: string): Promise<void> {
  try {
    await navigator.clipboard.writeText(text);
    say(`${what} copied.`);
  } catch {
    say(`The browser did not allow copying the ${what.toLowerCase()}; use the download instead.`);
  }
}

export class IoPanel {
  // Focusable, so that keyboard users can scroll the code too.
  readonly code = h('ol', { class: 'code', 'aria-label': 'Generated GLSL', tabindex: '0' });
  private readonly codeBox = h('details', { class: 'code-panel', id: 'code-panel' });
  /** The line the last compile error named, kept until the shader compiles again. */
  private errorLine: number | undefined;

  constructor(
    container: HTMLElement,
    exportContainer: HTMLElement,
    private readonly events: IoEvents,
  ) {
    const copyCode = h('button', { type: 'button' }, 'Copy GLSL');
    copyCode.addEventListener('click', () => void copy(events.glsl(), events.say, 'GLSL'));
    this.codeBox.append(h('summary', {}, 'Generated GLSL'), copyCode, this.code);
    this.codeBox.addEventListener('toggle', () => this.showCode());
    container.replaceChildren(this.codeBox);

    const width = h('input', {
      type: 'number',
      min: '16',
      max: '4096',
      value: '1920',
      'aria-label': 'PNG width in pixels',
    });
    const height = h('input', {
      type: 'number',
      min: '16',
      max: '4096',
      value: '1080',
      'aria-label': 'PNG height in pixels',
    });
    const png = h('button', { type: 'button' }, 'Export PNG');
    png.addEventListener('click', async () => {
      const w = Math.round(Number(width.value));
      const hgt = Math.round(Number(height.value));
      if (!(w >= 16 && w <= 4096 && hgt >= 16 && hgt <= 4096)) {
        events.say('A PNG is 16 to 4096 pixels wide and high.');
        return;
      }
      try {
        download(`marchlab-${w}x${hgt}.png`, await events.png(w, hgt));
      } catch (error) {
        events.say(`No PNG was made: ${error instanceof Error ? error.message : String(error)}`);
      }
    });
    const json = h('button', { type: 'button' }, 'Download JSON');
    json.addEventListener('click', () =>
      download('scene.json', new Blob([events.json()], { type: 'application/json' })),
    );
    const file = h('input', { type: 'file', accept: '.json,application/json', 'aria-label': 'Import a scene file' });
    file.addEventListener('change', async () => {
      const chosen = file.files?.[0];
      if (chosen) events.open(await chosen.text());
      file.value = '';
    });
    const paste = h('textarea', {
      rows: '3',
      'aria-label': 'Paste a scene document',
      placeholder: 'Paste a scene’s JSON here',
    });
    const openPasted = h('button', { type: 'button' }, 'Open pasted JSON');
    openPasted.addEventListener('click', () => events.open(paste.value));
    const shadertoy = h('button', { type: 'button' }, 'Download for Shadertoy');
    shadertoy.addEventListener('click', () =>
      download('marchlab-shadertoy.glsl', new Blob([events.shadertoy()], { type: 'text/plain' })),
    );
    const copyShadertoy = h('button', { type: 'button' }, 'Copy for Shadertoy');
    copyShadertoy.addEventListener('click', () => void copy(events.shadertoy(), events.say, 'Shadertoy shader'));
    exportContainer.replaceChildren(
      h('div', { class: 'control-row' }, width, h('span', {}, '×'), height, png),
      h('div', { class: 'control-row' }, json, file),
      paste,
      h('div', { class: 'control-row' }, openPasted),
      h('div', { class: 'control-row' }, shadertoy, copyShadertoy),
    );
  }

  /** Shows the current GLSL, if the panel is open, marking the line a compile error pointed at. */
  showCode(): void {
    if (!this.codeBox.open) return;
    const errorLine = this.errorLine;
    const lines = this.events.glsl().split('\n');
    this.code.replaceChildren(
      ...lines.map((text, i) => h('li', { class: i + 1 === errorLine ? 'error-line' : '' }, text || ' ')),
    );
    this.code.querySelector('.error-line')?.scrollIntoView({ block: 'center' });
  }

  /** Opens the code at the line a compile error names, or clears the mark (undefined). */
  markErrorLine(line: number | undefined): void {
    this.errorLine = line;
    if (line !== undefined) this.codeBox.open = true;
    this.showCode();
  }
}

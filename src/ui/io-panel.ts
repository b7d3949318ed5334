// The generated GLSL with line numbers, and export and import: PNG at a chosen size, the
// scene's JSON (download, file or paste), and a Shadertoy shader.

import { localized, type PlainKey } from '../i18n/dom';
import { t } from '../i18n/i18n';
import { h } from './dom';
import { download } from './export-run';

export interface IoEvents {
  glsl(): string;
  png(width: number, height: number): Promise<Blob>;
  json(): string;
  open(text: string): void;
  shadertoy(): string;
  say(message: string): void;
}

async function copy(
  text: string,
  say: (message: string) => void,
  words: { copied: PlainKey; refused: PlainKey },
): Promise<void> {
  try {
    await navigator.clipboard.writeText(text);
    say(t(words.copied));
  } catch {
    say(t(words.refused));
  }
}

const button = (text: PlainKey) => localized(h('button', { type: 'button' }), { text });

export class IoPanel {
  // Focusable, so that keyboard users can scroll the code too.
  // GLSL is code, nothing to translate.
  readonly code = localized(h('ol', { class: 'code', tabindex: '0', translate: 'no' }), {
    attributes: { 'aria-label': 'io.code' },
  });
  private readonly codeBox = h('details', { class: 'code-panel', id: 'code-panel' });
  /** The line the last compile error named, kept until the shader compiles again. */
  private errorLine: number | undefined;

  constructor(
    container: HTMLElement,
    exportContainer: HTMLElement,
    private readonly events: IoEvents,
  ) {
    const copyCode = button('io.copyCode');
    copyCode.addEventListener(
      'click',
      () => void copy(events.glsl(), events.say, { copied: 'io.codeCopied', refused: 'io.codeRefused' }),
    );
    this.codeBox.append(localized(h('summary'), { text: 'io.code' }), copyCode, this.code);
    this.codeBox.addEventListener('toggle', () => this.showCode());
    container.replaceChildren(this.codeBox);

    const width = localized(h('input', { type: 'number', min: '16', max: '4096', value: '1920' }), {
      attributes: { 'aria-label': 'io.pngWidth' },
    });
    const height = localized(h('input', { type: 'number', min: '16', max: '4096', value: '1080' }), {
      attributes: { 'aria-label': 'io.pngHeight' },
    });
    const png = button('io.png');
    png.addEventListener('click', async () => {
      const w = Math.round(Number(width.value));
      const hgt = Math.round(Number(height.value));
      if (!(w >= 16 && w <= 4096 && hgt >= 16 && hgt <= 4096)) {
        events.say(t('io.pngSize'));
        return;
      }
      try {
        download(`marchlab-${w}x${hgt}.png`, await events.png(w, hgt));
      } catch (error) {
        events.say(t('io.pngFailed', { reason: error instanceof Error ? error.message : String(error) }));
      }
    });
    const json = button('io.json');
    json.addEventListener('click', () =>
      download('scene.json', new Blob([events.json()], { type: 'application/json' })),
    );
    const file = localized(h('input', { type: 'file', accept: '.json,application/json' }), {
      attributes: { 'aria-label': 'io.file' },
    });
    file.addEventListener('change', async () => {
      const chosen = file.files?.[0];
      if (chosen) events.open(await chosen.text());
      file.value = '';
    });
    const paste = localized(h('textarea', { rows: '3' }), {
      attributes: { 'aria-label': 'io.paste', placeholder: 'io.pastePlaceholder' },
    });
    const openPasted = button('io.openPasted');
    openPasted.addEventListener('click', () => events.open(paste.value));
    const shadertoy = button('io.shadertoy');
    shadertoy.addEventListener('click', () =>
      download('marchlab-shadertoy.glsl', new Blob([events.shadertoy()], { type: 'text/plain' })),
    );
    const copyShadertoy = button('io.copyShadertoy');
    copyShadertoy.addEventListener(
      'click',
      () => void copy(events.shadertoy(), events.say, { copied: 'io.shadertoyCopied', refused: 'io.shadertoyRefused' }),
    );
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

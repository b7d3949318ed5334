// The document's optional `embed` section, read as strictly as the rest: what an embedded
// scene (`?embed`) offers besides the picture. `sliders` names at most MAX_EMBED_SLIDERS
// numbers of this very scene by their paths (as the animation names them), each once; a
// vector is not a slider.

import { t } from '../i18n/i18n';
import { type Embed, MAX_EMBED_SLIDERS, type Scene } from '../model/types';
import { resolvePath } from './animated-values';
import { isRecord, type Json, valueText } from './scene-errors';
import type { ValueReader } from './value-reader';

function readSlider(
  reader: ValueReader,
  value: Json,
  path: string,
  scene: Scene,
  earlier: string[],
): string | undefined {
  if (typeof value !== 'string') {
    reader.fail(path, 'parse.embedExpectedPath', { value: () => valueText(value) });
    return undefined;
  }
  const resolved = resolvePath(scene, value);
  if (!resolved.ok) {
    reader.fail(path, 'parse.embedUnknownPath', { path: value, problem: resolved.problem });
    return undefined;
  }
  if (resolved.value.kind !== 'number') {
    reader.fail(path, 'parse.embedNotNumber', { path: value });
    return undefined;
  }
  const twin = earlier.indexOf(value);
  if (twin >= 0) {
    reader.fail(path, 'parse.embedDuplicate', { path: value, index: twin });
    return undefined;
  }
  return value;
}

/** Reads `embed` after the rest of the document (its paths name the scene's own numbers). */
export function readEmbed(reader: ValueReader, value: Json, scene: Scene): Embed | undefined {
  if (value === undefined) return undefined;
  if (!isRecord(value)) {
    reader.fail('embed', 'parse.expectedObject', { value: () => valueText(value) });
    return undefined;
  }
  reader.knownFields(value, 'embed', ['sliders'], () => t('parse.embedOwner'));
  const sliders = value.sliders ?? [];
  if (!Array.isArray(sliders) || sliders.length > MAX_EMBED_SLIDERS) {
    if (Array.isArray(sliders))
      reader.fail('embed.sliders', 'parse.embedTooManySliders', { max: MAX_EMBED_SLIDERS, got: sliders.length });
    else reader.fail('embed.sliders', 'parse.embedExpectedSliders', { value: () => valueText(sliders) });
    return undefined;
  }
  const read: string[] = [];
  for (const [i, slider] of sliders.entries()) {
    const path = readSlider(reader, slider, `embed.sliders[${i}]`, scene, read);
    if (path !== undefined) read.push(path);
  }
  return { sliders: read };
}

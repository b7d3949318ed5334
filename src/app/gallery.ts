// The gallery: the presets in a select, grouped, opened when picked, and named in the page's
// language (the menu, and the title of a scene that is a preset).

import { localized, showLiveText } from '../i18n/dom';
import { onLanguageChange, t } from '../i18n/i18n';
import { PRESETS, presetTitle } from '../presets';
import { h } from '../ui/dom';

function fillGallery(select: HTMLSelectElement): void {
  const groups = new Map<string, HTMLOptGroupElement>();
  for (const preset of PRESETS) {
    let group = groups.get(preset.group);
    if (!group) {
      group = h('optgroup', { label: t(preset.group) });
      groups.set(preset.group, group);
    }
    group.append(h('option', { value: preset.id }, presetTitle(preset)));
  }
  const placeholder = localized(h('option', { value: '' }), { text: 'page.galleryPlaceholder' });
  select.replaceChildren(placeholder, ...groups.values());
}

export function buildGallery(select: HTMLSelectElement, open: (id: string) => void): void {
  fillGallery(select);
  onLanguageChange(() => fillGallery(select));
  select.addEventListener('change', () => {
    const id = select.value;
    // The select goes back to its placeholder, so picking the same preset again opens it again.
    select.value = '';
    if (id) open(id);
  });
}

/**
 * The scene's title: a preset's in the page's language, or the user's own as written (marked
 * as nothing to translate), or "Untitled scene".
 */
export function showSceneTitle(element: HTMLElement, title: string | undefined): void {
  const preset = PRESETS.find((p) => p.title === title);
  element.translate = title === undefined || preset !== undefined;
  showLiveText(element, () => (preset ? presetTitle(preset) : (title ?? t('page.untitled'))));
}

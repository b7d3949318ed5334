// The gallery: the presets in a select, grouped, opened when picked.

import { PRESETS } from '../presets';
import { h } from '../ui/dom';

export function buildGallery(select: HTMLSelectElement, open: (id: string) => void): void {
  const groups = new Map<string, HTMLOptGroupElement>();
  for (const preset of PRESETS) {
    let group = groups.get(preset.group);
    if (!group) {
      group = h('optgroup', { label: preset.group });
      groups.set(preset.group, group);
    }
    group.append(h('option', { value: preset.id }, preset.title));
  }
  select.replaceChildren(h('option', { value: '' }, 'Open a preset…'), ...groups.values());
  select.addEventListener('change', () => {
    const id = select.value;
    // The select goes back to its placeholder, so picking the same preset again opens it again.
    select.value = '';
    if (id) open(id);
  });
}

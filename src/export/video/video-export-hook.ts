// The page's one hook for the video export: a place in the export panel, filled with the
// panel's controls when the export panel is first opened; mediabunny and the exporter load
// only when a video is exported. So the page's first load carries none of it.

import type { Scene } from '../../model/types';
import { h } from '../../ui/dom';
import type { RenderPixels } from './export-video';

export interface VideoSource {
  /** The scene's document, its animation and all. */
  scene(): Scene;
  /** The timeline's time: the moment a turntable holds. */
  time(): number;
  /** The scene rendered off screen at exactly width × height with all its samples (the PNG export's renderer). */
  render: RenderPixels;
}

export function attachVideoExport(container: HTMLElement, source: VideoSource): void {
  const place = h('div', { class: 'video-export-place' });
  container.append(place);
  const fold = container.closest('details');
  const load = (): void => {
    void import('./video-panel').then(({ showVideoPanel }) => showVideoPanel(place, source));
  };
  if (!fold || fold.open) load();
  else fold.addEventListener('toggle', load, { once: true });
}

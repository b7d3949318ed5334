// A small play/pause button for an animated scene, driven by whatever plays it (the
// timeline): it shows only while the scene is animated, and says what a press will do.

import { localized } from '../i18n/dom';
import { h } from './dom';

export interface PlayControl {
  animated(): boolean;
  playing(): boolean;
  toggle(): void;
}

export interface PlayButton {
  element: HTMLButtonElement;
  /** Shows the control's state again (after a scene change, or the animation started or stopped). */
  update(): void;
}

export function createPlayButton(control: PlayControl): PlayButton {
  const element = h('button', { type: 'button', class: 'play-button' });
  const update = (): void => {
    element.hidden = !control.animated();
    const playing = control.playing();
    element.dataset.playing = String(playing);
    localized(element, { text: playing ? 'embed.pause' : 'embed.play', attributes: { title: 'embed.playLabel' } });
  };
  element.addEventListener('click', () => {
    control.toggle();
    update();
  });
  update();
  return { element, update };
}

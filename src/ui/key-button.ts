// The keyframe button beside an animatable number: hollow when the number is still, half-filled
// when it moves but has no key at the timeline's time, filled when a key is there.

import { t } from '../i18n/i18n';
import { h } from './dom';
import { secondsText } from './timeline-bar';

export type KeyState = 'still' | 'animated' | 'keyed';

export interface KeyControls {
  state(param: string): KeyState;
  /** Keys the parameter's value at the timeline's time, or removes the key there. */
  toggle(param: string): void;
  time(): number;
}

const SYMBOL: Record<KeyState, string> = { still: '◇', animated: '◈', keyed: '◆' };

export function keyButton(name: string, param: string, keys: KeyControls): { element: HTMLElement; update(): void } {
  const button = h('button', { type: 'button', class: 'key-button', 'data-param': param });
  const update = (): void => {
    const state = keys.state(param);
    const time = secondsText(keys.time());
    button.textContent = SYMBOL[state];
    button.dataset.state = state;
    button.setAttribute('aria-pressed', String(state === 'keyed'));
    const label =
      state === 'keyed'
        ? t('key.remove', { name, time })
        : t(state === 'still' ? 'key.start' : 'key.add', { name, time });
    button.setAttribute('aria-label', label);
    button.title = label;
  };
  button.addEventListener('click', () => keys.toggle(param));
  update();
  return { element: button, update };
}

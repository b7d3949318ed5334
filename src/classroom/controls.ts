// The classroom's controls: the step-through buttons, and the compare view's settings for B.

import { localized, type PlainKey } from '../i18n/dom';
import { onLanguageChange } from '../i18n/i18n';
import { MARCH_METHODS, type March } from '../model/types';
import { MARCH_RANGES } from '../scene/defaults';
import { h } from '../ui/dom';
import { marchMethodName } from '../ui/march-names';

export interface StepActions {
  first(): void;
  previous(): void;
  next(): void;
  last(): void;
  play(): void;
}

/** First, previous, next, last, play, and the sentence that says which step is shown. */
export function stepControls(actions: StepActions, stepText: HTMLElement): HTMLElement {
  const button = (label: PlainKey, symbol: string, action: () => void) => {
    const b = localized(h('button', { type: 'button' }, symbol), { attributes: { 'aria-label': label, title: label } });
    b.addEventListener('click', action);
    return b;
  };
  const play = localized(h('button', { type: 'button' }), { text: 'steps.play' });
  play.addEventListener('click', actions.play);
  return localized(
    h(
      'div',
      { class: 'step-controls', role: 'group' },
      button('steps.first', '|◀', actions.first),
      button('steps.previous', '◀', actions.previous),
      button('steps.next', '▶', actions.next),
      button('steps.last', '▶|', actions.last),
      play,
      stepText,
    ),
    { attributes: { 'aria-label': 'steps.group' } },
  );
}

/** The compare view's switch and B's relaxation and method; `changed` gets B's settings, or null when off. */
export function compareControls(changed: (compare: Partial<March> | null) => void): HTMLElement {
  const toggle = h('input', { type: 'checkbox', id: 'compare-toggle' });
  const { min, max } = MARCH_RANGES.relaxation;
  const relaxation = localized(
    h('input', { type: 'number', min: String(min), max: String(max), step: '0.05', value: '1.6' }),
    { attributes: { 'aria-label': 'compare.relaxation' } },
  );
  const sameMethod = localized(h('option', { value: '' }), { text: 'compare.sameMethod' });
  const methods = MARCH_METHODS.map((m) => h('option', { value: m }, marchMethodName(m)));
  onLanguageChange(() => {
    for (const [i, option] of methods.entries()) option.textContent = marchMethodName(MARCH_METHODS[i]!);
  });
  const method = localized(h('select', {}, sameMethod, ...methods), { attributes: { 'aria-label': 'compare.method' } });
  const apply = () => {
    const omega = Math.min(max, Math.max(min, Number(relaxation.value) || 1.6));
    const chosen = MARCH_METHODS.find((m) => m === method.value);
    changed(toggle.checked ? { relaxation: omega, ...(chosen ? { method: chosen } : {}) } : null);
  };
  for (const input of [toggle, relaxation, method]) input.addEventListener('change', apply);
  return h(
    'div',
    { class: 'compare-controls' },
    h('label', { for: 'compare-toggle' }, toggle, localized(h('span'), { text: 'compare.toggle' })),
    relaxation,
    h('label', {}, localized(h('span'), { text: 'compare.and' }), method),
  );
}

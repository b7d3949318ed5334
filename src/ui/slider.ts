// A labelled slider with a number field beside it. The slider moves on a curve that suits
// the range: logarithmic where the range spans decades above zero, cubic where it spans
// decades from zero (fine steps near zero), linear otherwise. The number field takes any
// value of the full range, typed exactly.

import { parseInRange } from '../model/range';
import { h, uniqueId } from './dom';

export interface SliderOptions {
  label: string;
  min: number;
  max: number;
  value: number;
  integer?: boolean;
  log?: boolean;
  description?: string;
  onInput: (value: number) => void;
}

export interface Slider {
  element: HTMLElement;
}

const POSITIONS = 1000;

interface Curve {
  toValue(position: number): number;
  toPosition(value: number): number;
}

function curveFor(min: number, max: number, log: boolean): Curve {
  if (log && min > 0) {
    const ratio = Math.log(max / min);
    return {
      toValue: (s) => min * Math.exp(ratio * s),
      toPosition: (v) => Math.log(v / min) / ratio,
    };
  }
  const spansDecades = (min === 0 && max >= 10) || (max === -min && max >= 100);
  if (spansDecades && min === 0) {
    return { toValue: (s) => max * s ** 3, toPosition: (v) => Math.cbrt(v / max) };
  }
  if (spansDecades) {
    return {
      toValue: (s) => max * (2 * s - 1) ** 3,
      toPosition: (v) => (Math.cbrt(v / max) + 1) / 2,
    };
  }
  return { toValue: (s) => min + (max - min) * s, toPosition: (v) => (v - min) / (max - min) };
}

/** Short display: at most 4 significant digits, no exponent for everyday sizes. */
export function formatNumber(value: number): string {
  if (value === 0) return '0';
  const magnitude = Math.abs(value);
  if (magnitude >= 1e-3 && magnitude < 1e6) return String(Number(value.toPrecision(4)));
  return value.toExponential(2).replace('e+', 'e');
}

export function createSlider(options: SliderOptions): Slider {
  const { min, max, integer = false } = options;
  const curve = curveFor(min, max, options.log ?? false);
  const id = uniqueId('slider');
  const range = h('input', {
    type: 'range',
    id,
    min: '0',
    max: String(POSITIONS),
    step: '1',
    'aria-label': options.label,
  });
  const field = h('input', {
    type: 'text',
    inputmode: 'decimal',
    class: 'number',
    'aria-label': `${options.label} value`,
    spellcheck: 'false',
  });
  const hint = h('span', { class: 'field-hint', 'aria-live': 'polite' });
  let current = options.value;

  const clampToRange = (v: number): number => {
    const clamped = Math.min(max, Math.max(min, v));
    return integer ? Math.round(clamped) : clamped;
  };
  const show = (value: number): void => {
    current = value;
    range.value = String(Math.round(curve.toPosition(value) * POSITIONS));
    field.value = integer ? String(value) : formatNumber(value);
    range.setAttribute('aria-valuetext', field.value);
    field.removeAttribute('aria-invalid');
    hint.textContent = '';
  };

  range.addEventListener('input', () => {
    const value = clampToRange(curve.toValue(Number(range.value) / POSITIONS));
    if (value === current) return;
    show(value);
    options.onInput(value);
  });
  const commitField = (): void => {
    const value = parseInRange(field.value, { min, max, integer });
    if (value === undefined) {
      field.setAttribute('aria-invalid', 'true');
      hint.textContent = `${integer ? 'An integer' : 'A number'} from ${formatNumber(min)} to ${formatNumber(max)}`;
      return;
    }
    if (value !== current) {
      show(value);
      options.onInput(value);
    } else {
      show(value);
    }
  };
  field.addEventListener('change', commitField);
  field.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') commitField();
    if (event.key === 'Escape') show(current);
  });

  show(options.value);
  const label = h('label', { for: id }, options.label);
  if (options.description) label.title = options.description;
  const element = h('div', { class: 'control slider' }, label, range, field, hint);
  return { element };
}

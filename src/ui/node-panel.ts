// The parameters of the selected node, as controls: sliders with number fields, vector
// fields, colour pickers and choices. None of them recompiles the shader.

import { catalogueEntry } from '../catalogue/entries';
import type { ParamSpec } from '../catalogue/types';
import { parseInRange } from '../model/range';
import { MAX_LABEL_LENGTH, type ParamValue, type SceneNode, type Vec3 } from '../model/types';
import { MIN_DIRECTION_LENGTH } from '../scene/parse';
import { h } from './dom';
import { createSlider, formatNumber } from './slider';

export type ParamEdit = (node: SceneNode, param: string, value: ParamValue) => void;

const toHex = (c: Vec3): string =>
  `#${c
    .map((v) =>
      Math.round(v * 255)
        .toString(16)
        .padStart(2, '0'),
    )
    .join('')}`;
const fromHex = (hex: string): Vec3 => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255) as Vec3;

function vectorControl(spec: ParamSpec & { kind: 'vec3' }, node: SceneNode, onEdit: ParamEdit): HTMLElement {
  const value = node.params[spec.name] as Vec3;
  const fields = (['x', 'y', 'z'] as const).map((axis, i) => {
    const field = h('input', {
      type: 'text',
      inputmode: 'decimal',
      class: 'number',
      'aria-label': `${spec.name} ${axis}`,
      value: formatNumber(value[i]!),
    });
    field.addEventListener('change', () => {
      const next = parseInRange(field.value, spec);
      const candidate = [...(node.params[spec.name] as Vec3)] as Vec3;
      candidate[i] = next ?? Number.NaN;
      const valid = next !== undefined && !(spec.direction && Math.hypot(...candidate) < MIN_DIRECTION_LENGTH);
      field.toggleAttribute('aria-invalid', !valid);
      field.title = valid
        ? ''
        : `${spec.integer ? 'A whole number' : 'A number'} from ${formatNumber(spec.min)} to ${formatNumber(spec.max)}${spec.direction ? ', not all three (nearly) zero' : ''}`;
      if (valid) onEdit(node, spec.name, candidate);
    });
    return field;
  });
  return h(
    'div',
    { class: 'control vector', role: 'group', 'aria-label': spec.name, title: spec.doc },
    h('span', { class: 'control-label' }, spec.name),
    ...fields,
  );
}

function paramControl(spec: ParamSpec, node: SceneNode, onEdit: ParamEdit): HTMLElement {
  switch (spec.kind) {
    case 'float':
    case 'int':
      return createSlider({
        label: spec.name,
        min: spec.min,
        max: spec.max,
        value: node.params[spec.name] as number,
        integer: spec.kind === 'int',
        log: spec.kind === 'float' && spec.log,
        description: spec.doc,
        onInput: (value) => onEdit(node, spec.name, value),
      }).element;
    case 'vec3':
      return vectorControl(spec, node, onEdit);
    case 'color': {
      const input = h('input', { type: 'color', value: toHex(node.params.color as Vec3), 'aria-label': 'color' });
      input.addEventListener('input', () => onEdit(node, spec.name, fromHex(input.value)));
      return h('label', { class: 'control color' }, h('span', { class: 'control-label' }, 'color'), input);
    }
    case 'enum': {
      const select = h(
        'select',
        { 'aria-label': spec.name },
        ...spec.options.map((option) =>
          h('option', { value: option, selected: option === node.params[spec.name] }, option),
        ),
      );
      select.addEventListener('change', () => onEdit(node, spec.name, select.value));
      return h('label', { class: 'control' }, h('span', { class: 'control-label' }, spec.name), select);
    }
  }
}

export interface NodePanelEvents {
  edit: ParamEdit;
  rename: (label: string) => void;
}

/** The selected node: what it is, its label and a control for each of its parameters. */
export function renderNodePanel(container: HTMLElement, node: SceneNode, path: string, events: NodePanelEvents): void {
  const entry = catalogueEntry(node.type)!;
  const label = h('input', {
    type: 'text',
    id: 'node-label',
    maxlength: String(MAX_LABEL_LENGTH),
    value: node.label ?? '',
    placeholder: 'optional name',
    'aria-label': 'Label of the selected node',
  });
  label.addEventListener('change', () => events.rename(label.value));
  const exactness =
    entry.kind === 'combine'
      ? ''
      : entry.exact
        ? ' Exact distance.'
        : ' A bound: it never overestimates, so steps are safe but may be short.';
  container.replaceChildren(
    h(
      'div',
      { class: 'node-heading' },
      h('span', { class: 'node-type' }, node.type),
      h('span', { class: 'node-path' }, path),
    ),
    h('p', { class: 'hint' }, `${entry.summary}${exactness}`),
    h('label', { class: 'control' }, h('span', { class: 'control-label' }, 'label'), label),
    ...entry.params.map((spec) => paramControl(spec, node, events.edit)),
  );
}

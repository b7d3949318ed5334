// The march panel: a slider for each number of the march and the render, made from the
// parser's ranges, and the method, mode and lighting choices.

import { MARCH_METHODS, RENDER_MODES, type RenderMode, type Scene } from '../model/types';
import { FOG_RANGE, MARCH_RANGES, SAMPLES_RANGE } from '../scene/parse';
import { h } from '../ui/dom';
import { MARCH_METHOD_NAMES } from '../ui/march-names';
import { createSlider } from '../ui/slider';
import type { Session } from './session';

const MODE_NAMES: Record<RenderMode, string> = {
  flat: 'Flat colour (no lighting)',
  phong: 'Phong lighting',
  steps: 'Steps per pixel',
  normals: 'Normals',
  depth: 'Depth',
};

type NumberSetting =
  | { section: 'march'; key: keyof typeof MARCH_RANGES }
  | { section: 'render'; key: 'fog' | 'samples' };

interface SliderSetting {
  setting: NumberSetting;
  label: string;
  range: { readonly min: number; readonly max: number; readonly integer?: boolean };
  log?: boolean;
  description: string;
}

const SLIDERS: readonly SliderSetting[] = [
  {
    setting: { section: 'march', key: 'iterations' },
    label: 'MARCHING_ITERATIONS',
    range: MARCH_RANGES.iterations,
    log: true,
    description: 'The most steps a ray may take.',
  },
  {
    setting: { section: 'march', key: 'threshold' },
    label: 'threshold',
    range: MARCH_RANGES.threshold,
    log: true,
    description: 'A ray hits once the distance is below this.',
  },
  {
    setting: { section: 'march', key: 'zfar' },
    label: 'ZFAR',
    range: MARCH_RANGES.zfar,
    log: true,
    description: 'A ray misses once it has gone this far.',
  },
  {
    setting: { section: 'march', key: 'relaxation' },
    label: 'relaxation',
    range: MARCH_RANGES.relaxation,
    description: 'Step = relaxation × distance; above 1 is over-relaxed sphere tracing, with its safeguard.',
  },
];

const RENDER_SLIDERS: readonly SliderSetting[] = [
  {
    setting: { section: 'render', key: 'fog' },
    label: 'fog',
    range: FOG_RANGE,
    description: 'Density of the fog toward the background (phong mode).',
  },
  {
    setting: { section: 'render', key: 'samples' },
    label: 'anti-aliasing samples',
    range: SAMPLES_RANGE,
    log: true,
    description: 'Jittered samples per pixel, added up once the picture is still (1: none).',
  },
];

function read(scene: Scene, setting: NumberSetting): number {
  return setting.section === 'march' ? scene.march[setting.key] : scene.render[setting.key];
}

function write(scene: Scene, setting: NumberSetting, value: number): void {
  if (setting.section === 'march') scene.march[setting.key] = value;
  else scene.render[setting.key] = value;
}

function slider(session: Session, { setting, label, range, log, description }: SliderSetting): HTMLElement {
  return createSlider({
    label,
    min: range.min,
    max: range.max,
    value: read(session.scene, setting),
    integer: range.integer ?? false,
    log: log ?? false,
    description,
    onInput: (v) => session.edit((s) => write(s, setting, v), `${setting.section}.${setting.key}`),
  }).element;
}

interface Choice<T extends string> {
  label: string;
  ariaLabel: string;
  id: string;
  options: readonly T[];
  names: Record<T, string>;
  current: T;
  apply: (scene: Scene, value: T) => void;
}

function choice<T extends string>(
  session: Session,
  { label, ariaLabel, id, options, names, current, apply }: Choice<T>,
) {
  const select = h(
    'select',
    { 'aria-label': ariaLabel, id },
    ...options.map((o) => h('option', { value: o, selected: o === current }, names[o])),
  );
  select.addEventListener('change', () => {
    const value = options.find((o) => o === select.value);
    if (value) session.edit((s) => apply(s, value));
  });
  return h('label', { class: 'control' }, h('span', { class: 'control-label' }, label), select);
}

function toggle(session: Session, name: 'shadows' | 'occlusion', label: string): HTMLElement {
  const box = h('input', { type: 'checkbox', checked: session.scene.render[name] });
  box.addEventListener('change', () =>
    session.edit((s) => {
      s.render[name] = box.checked;
    }),
  );
  return h('label', { class: 'control toggle' }, box, label);
}

/** The panel's controls for the session's scene; `extra` goes at the end (the HUD switch). */
export function marchPanelControls(session: Session, extra: HTMLElement): HTMLElement[] {
  const { march, render } = session.scene;
  return [
    ...SLIDERS.map((s) => slider(session, s)),
    choice(session, {
      label: 'method',
      ariaLabel: 'March method',
      id: 'march-method',
      options: MARCH_METHODS,
      names: MARCH_METHOD_NAMES,
      current: march.method,
      apply: (s, v) => {
        s.march.method = v;
      },
    }),
    choice(session, {
      label: 'mode',
      ariaLabel: 'Render mode',
      id: 'mode',
      options: RENDER_MODES,
      names: MODE_NAMES,
      current: render.mode,
      apply: (s, v) => {
        s.render.mode = v;
      },
    }),
    toggle(session, 'shadows', 'Soft shadows (phong)'),
    toggle(session, 'occlusion', 'Ambient occlusion (phong)'),
    ...RENDER_SLIDERS.map((s) => slider(session, s)),
    extra,
  ];
}

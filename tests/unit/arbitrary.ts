// fast-check generators of valid scene documents, drawn from the catalogue's own ranges.

import fc from 'fast-check';
import { CATALOGUE } from '../../src/catalogue/entries';
import type { ParamSpec } from '../../src/catalogue/types';
import { MARCH_METHODS, MAX_TITLE_LENGTH, RENDER_MODES } from '../../src/model/types';
import { FOG_RANGE, MARCH_RANGES, SAMPLES_RANGE } from '../../src/scene/defaults';
import { MIN_DIRECTION_LENGTH } from '../../src/scene/parse';
import { formulaText } from './formula-arbitrary';

const float = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const vec3 = (min: number, max: number) => fc.tuple(float(min, max), float(min, max), float(min, max));

function paramArbitrary(spec: ParamSpec): fc.Arbitrary<unknown> {
  switch (spec.kind) {
    case 'float':
      return float(spec.min, spec.max);
    case 'int':
      return fc.integer({ min: spec.min, max: spec.max });
    case 'vec3': {
      if (spec.integer)
        return fc.tuple(
          ...([0, 1, 2].map(() => fc.integer({ min: spec.min, max: spec.max })) as [
            fc.Arbitrary<number>,
            fc.Arbitrary<number>,
            fc.Arbitrary<number>,
          ]),
        );
      return spec.direction ? vec3(spec.min, spec.max).filter(isDirection) : vec3(spec.min, spec.max);
    }
    case 'color':
      return vec3(0, 1);
    case 'enum':
      return fc.constantFrom(...spec.options);
    case 'expression':
      return formulaText(spec.role);
  }
}

const isDirection = (v: number[]) => Math.hypot(...v) >= MIN_DIRECTION_LENGTH;
const text = (max: number) => fc.string({ maxLength: max, unit: 'grapheme' }).filter((s) => s.length <= max);

export const nodeArbitrary: fc.Arbitrary<Record<string, unknown>> = fc.letrec<{ node: Record<string, unknown> }>(
  (tie) => ({
    node: fc.oneof(
      { depthSize: 'small', withCrossShrink: true },
      ...CATALOGUE.map((entry) => {
        const params = fc.record(Object.fromEntries(entry.params.map((spec) => [spec.name, paramArbitrary(spec)])), {
          requiredKeys: [],
        });
        const label = fc.option(text(60), { nil: undefined });
        const children =
          entry.kind === 'primitive'
            ? fc.constant(undefined)
            : entry.kind === 'modifier'
              ? tie('node').map((child) => [child])
              : fc.array(tie('node'), { minLength: entry.minChildren, maxLength: 3 });
        return fc.tuple(params, label, children).map(([p, l, c]) => {
          const node: Record<string, unknown> = { type: entry.type, ...p };
          if (l !== undefined) node.label = l;
          if (c !== undefined) node.children = c;
          return node;
        });
      }),
    ),
  }),
).node;

const camera = fc
  .record({ position: vec3(-100, 100), target: vec3(-100, 100), up: vec3(-1, 1), focal: float(0.05, 20) })
  .filter(({ position, target, up }) => {
    const f = [target[0] - position[0], target[1] - position[1], target[2] - position[2]];
    const lengthF = Math.hypot(f[0]!, f[1]!, f[2]!);
    const c = [up[1] * f[2]! - up[2] * f[1]!, up[2] * f[0]! - up[0] * f[2]!, up[0] * f[1]! - up[1] * f[0]!];
    return isDirection(up) && lengthF > 1e-3 && Math.hypot(c[0]!, c[1]!, c[2]!) > 1e-3 * lengthF * Math.hypot(...up);
  });

export const sceneArbitrary = fc.record(
  {
    version: fc.constant(1),
    title: text(MAX_TITLE_LENGTH),
    camera,
    march: fc.record(
      {
        iterations: fc.integer(MARCH_RANGES.iterations),
        threshold: float(MARCH_RANGES.threshold.min, MARCH_RANGES.threshold.max),
        zfar: float(MARCH_RANGES.zfar.min, MARCH_RANGES.zfar.max),
        relaxation: float(MARCH_RANGES.relaxation.min, MARCH_RANGES.relaxation.max),
        method: fc.constantFrom(...MARCH_METHODS),
      },
      { requiredKeys: [] },
    ),
    render: fc.record(
      {
        mode: fc.constantFrom(...RENDER_MODES),
        background: vec3(0, 1),
        light: vec3(-1000, 1000).filter(isDirection),
        shadows: fc.boolean(),
        occlusion: fc.boolean(),
        fog: float(FOG_RANGE.min, FOG_RANGE.max),
        samples: fc.integer(SAMPLES_RANGE),
      },
      { requiredKeys: [] },
    ),
    root: nodeArbitrary,
  },
  { requiredKeys: ['version', 'root'] },
);

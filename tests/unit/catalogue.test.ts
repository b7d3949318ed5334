// The catalogue's definitions are typed by their parameter names: each line marked with a
// ts-expect-error directive must fail the type check (npm run typecheck fails if one stops failing).

import { describe, expect, it } from 'vitest';
import { combiner, modifier, primitive } from '../../src/catalogue/build';
import { CATALOGUE, duplicateTypes } from '../../src/catalogue/entries';
import { size } from '../../src/catalogue/params';
import type { NodeType } from '../../src/model/types';

describe('typed definitions', () => {
  it('types the GLSL arguments, derived values and checks by the parameters’ names', () => {
    const sphere = primitive({
      type: 'sphere',
      summary: 'A test sphere.',
      exact: true,
      params: [size('radius', 1, 'Radius.')],
      chunks: [],
      // @ts-expect-error: a misspelt parameter name is not an argument
      distance: (p, u) => `sdSphere(${p}, ${u.raduis})`,
    });
    const grown = modifier({
      type: 'round',
      group: 'modifier',
      summary: 'A test modifier.',
      exact: true,
      params: [size('radius', 0.1, 'Radius.')],
      chunks: [],
      derived: {
        uniforms: [{ name: 'grow', kind: 'float' }],
        // @ts-expect-error: derived values read parameters by their names
        values: (params) => ({ grow: params.radus }),
      },
      // @ts-expect-error: with derived uniforms, the GLSL sees their names, not the parameters'
      distance: (d, _p, u) => `${d} - ${u.radius}`,
    });
    const blend = combiner({
      type: 'smoothUnion',
      summary: 'A test combiner.',
      minChildren: 1,
      params: [size('k', 0.25, 'Blend.')],
      chunks: [],
      // @ts-expect-error: a check names a parameter of the entry
      check: () => ({ param: 'kk', message: 'no' }),
      combine: (a, b, u) => `opSmoothUnion(${a}, ${b}, ${u.k})`,
    });
    expect(sphere.distance('p', { radius: 'r' })).toBe('sdSphere(p, undefined)');
    expect(grown.kind).toBe('modifier');
    expect(blend.combine('a', 'b', { k: '0.5' })).toBe('opSmoothUnion(a, b, 0.5)');
  });

  it('derives the usual distance from a GLSL function name, with the uniforms in order', () => {
    const capsule = primitive({
      type: 'capsule',
      summary: 'A test capsule.',
      exact: true,
      params: [size('radius', 1, 'Radius.'), size('halfHeight', 1, 'Half height.')],
      chunks: [],
      glslFunction: 'sdTest',
    });
    expect(capsule.distance('q', { radius: 'A', halfHeight: 'B', color: 'C' })).toBe('sdTest(q, A, B)');
  });

  it('refuses a word parameter that no derived uniform turns into numbers', () => {
    expect(() =>
      modifier({
        type: 'mirror',
        group: 'modifier',
        summary: 'A test mirror.',
        exact: true,
        params: [{ name: 'axis', kind: 'enum', default: 'x', options: ['x', 'y'], doc: 'Axis.' }],
        chunks: [],
        point: (p) => p,
      }),
    ).toThrow(/"axis" needs derived uniforms/);
  });
});

describe('the catalogue', () => {
  it('has one entry for each node type, and node types are the entries’ names', () => {
    expect(duplicateTypes()).toEqual([]);
    const sphere: NodeType = 'sphere';
    // @ts-expect-error: a name no entry has is not a node type
    const misspelt: NodeType = 'spehre';
    expect(CATALOGUE.map((e) => e.type)).toContain(sphere);
    expect(CATALOGUE.map((e) => e.type)).not.toContain(misspelt);
  });

  it('gives every enum parameter derived uniforms', () => {
    for (const entry of CATALOGUE)
      if (entry.params.some((p) => p.kind === 'enum')) expect(entry.derived, entry.type).toBeDefined();
  });
});

// Facts that TypeScript and GLSL must agree on, read from both sides: the render modes, the
// ray outcomes and the uniforms' names and types. A change made on one side only (two values
// swapped, a name spelt anew) fails here instead of drawing the wrong thing in silence.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { chunk } from '../../src/codegen/chunks';
import { generateShader, type ShaderPass } from '../../src/codegen/codegen';
import { RENDER_MODES, type RenderMode, type Scene } from '../../src/model/types';
import { OUTCOMES } from '../../src/render/readback';
import { sceneUniforms } from '../../src/render/uniforms';
import { parseScene } from '../../src/scene/parse';

function scene(document: Record<string, unknown>): Scene {
  const parsed = parseScene({ version: 1, root: { type: 'sphere' }, ...document });
  if (!parsed.ok) throw new Error(JSON.stringify(parsed.errors));
  return parsed.scene;
}

/** `const int NAME = value;` declarations of the text, NAME starting with prefix. */
function intConstants(text: string, prefix: string): Record<string, number> {
  const pattern = new RegExp(`const\\s+int\\s+(${prefix}\\w+)\\s*=\\s*(\\d+)\\s*;`, 'g');
  return Object.fromEntries([...text.matchAll(pattern)].map((m) => [m[1]!, Number(m[2])]));
}

describe('render modes', () => {
  const branches = [...chunk('core/shade').matchAll(/RENDER_MODE\s*==\s*(MODE_\w+)/g)].map((m) => m[1]!);

  it.each(RENDER_MODES.map((mode) => [mode]))(
    '%s: the shader selects the mode by the constant codegen declares for it',
    (mode: RenderMode) => {
      const source = generateShader(scene({ render: { mode } })).fragment;
      const constants = intConstants(source, 'MODE_');
      expect(constants).toEqual(Object.fromEntries(RENDER_MODES.map((m, i) => [`MODE_${m.toUpperCase()}`, i])));
      const selected = /const\s+int\s+RENDER_MODE\s*=\s*(MODE_\w+)\s*;/.exec(source)?.[1];
      expect(RENDER_MODES[constants[selected!]!]).toBe(mode);
    },
  );

  it('shade.glsl branches on every mode but one (phong, what is left) and on nothing else', () => {
    const known = RENDER_MODES.map((m) => `MODE_${m.toUpperCase()}`);
    expect(branches.filter((name) => !known.includes(name))).toEqual([]);
    expect(known.filter((name) => !branches.includes(name))).toEqual(['MODE_PHONG']);
    expect(new Set(branches).size).toBe(branches.length);
  });
});

describe('ray outcomes', () => {
  it('OUTCOMES in render/readback.ts lists the outcomes by their RAY_* values in core/march.glsl', () => {
    const values = intConstants(chunk('core/march'), 'RAY_');
    expect(values).toEqual(Object.fromEntries(OUTCOMES.map((outcome, i) => [`RAY_${outcome.toUpperCase()}`, i])));
  });
});

describe('uniforms', () => {
  /** GLSL type by uniform name, over every pass of a scene that uses the cone pre-pass. */
  function declared(): Map<string, string> {
    const withCone = scene({ march: { method: 'coneAuto' } });
    const passes: ShaderPass[] = ['image', 'probe', 'trace', 'ray', 'cone'];
    const sources = [
      ...passes.map((pass) => generateShader(withCone, { pass }).fragment),
      chunk('frame/accumulate'),
      chunk('frame/resolve'),
    ];
    const types = new Map<string, string>();
    for (const source of sources) {
      for (const m of source.matchAll(
        /^\s*uniform\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+(\w+)\s*(\[\s*\d+\s*\])?\s*;/gm,
      )) {
        const type = m[3] ? `${m[1]}[]` : m[1]!;
        expect(types.get(m[2]!) ?? type, `${m[2]} is declared with two types`).toBe(type);
        types.set(m[2]!, type);
      }
    }
    return types;
  }

  /** Type by name of what TypeScript sets: sceneUniforms, and each pass's own `set('u…', type)` calls. */
  function set(): Map<string, string> {
    const withCone = scene({ march: { method: 'coneAuto' } });
    const shader = generateShader(withCone);
    const types = new Map(
      sceneUniforms(withCone, shader, { x: 0, y: 0, width: 8, height: 8 }).map((u) => [u.name, u.type as string]),
    );
    for (const file of ['src/render/renderer.ts', 'src/render/uniforms.ts', 'src/gl/frame-buffers.ts']) {
      for (const m of readFileSync(file, 'utf8').matchAll(/\.set\(\s*'(u\w+)'\s*,\s*'([\w[\]]+)'/g))
        types.set(m[1]!, m[2]!);
    }
    return types;
  }

  // A sampler is set to its texture unit, an int.
  const glslTypeOf = (type: string): string => (type.endsWith('sampler2D') ? 'int' : type);

  it('every uniform the shaders declare is set from TypeScript under its name and type, and nothing else is', () => {
    const shaders = declared();
    const typescript = set();
    expect([...shaders.keys()].sort()).toEqual([...typescript.keys()].sort());
    for (const [name, type] of shaders) expect(typescript.get(name), name).toBe(glslTypeOf(type));
  });
});

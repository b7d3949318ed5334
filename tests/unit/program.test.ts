import { describe, expect, it } from 'vitest';
import { declaredUniforms, ShaderProgram } from '../../src/gl/program';

/** Just enough of a WebGL2 context for ShaderProgram.set: the compiler kept only `kept`. */
function fakeGl(kept: readonly string[]) {
  const calls: string[] = [];
  const gl = {
    getUniformLocation: (_program: unknown, name: string) => (kept.includes(name) ? { name } : null),
    uniform1f: (location: { name: string }, value: number) => calls.push(`${location.name}=${value}`),
  };
  return { gl: gl as unknown as WebGL2RenderingContext, calls };
}

describe('ShaderProgram.set', () => {
  const source = `
uniform vec2 uResolution;
uniform highp sampler2D uConeStart;
uniform vec4 uParams[12];
  uniform float uFog;
// uniform float uCommentedOut;`;

  it('reads the uniforms a source declares, with precisions and arrays', () => {
    expect([...declaredUniforms(source)]).toEqual(['uResolution', 'uConeStart', 'uParams', 'uFog']);
  });

  it('refuses a uniform the program does not declare, in development and tests', () => {
    const { gl } = fakeGl(['uFog']);
    const program = new ShaderProgram(gl, {} as WebGLProgram, declaredUniforms(source), true);
    expect(() => program.set('uFogg', 'float', 1)).toThrow(/declares no uniform uFogg/);
  });

  it('skips a declared uniform the compiler removed, and sets a kept one', () => {
    const { gl, calls } = fakeGl(['uFog']);
    const program = new ShaderProgram(gl, {} as WebGLProgram, declaredUniforms(source), true);
    program.set('uResolution', 'float', 2);
    program.set('uFog', 'float', 0.5);
    expect(calls).toEqual(['uFog=0.5']);
  });

  it('skips an undeclared uniform in production', () => {
    const { gl, calls } = fakeGl([]);
    const program = new ShaderProgram(gl, {} as WebGLProgram, declaredUniforms(source), false);
    expect(() => program.set('uNothing', 'float', 1)).not.toThrow();
    expect(calls).toEqual([]);
  });
});

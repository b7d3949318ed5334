// One self-contained GLSL for Shadertoy: the image pass with mainImage, every uniform baked
// in as a constant (so the scene is frozen as it is now), and the resolution from iResolution.

import { generateShader } from '../codegen/codegen';
import { sceneUniforms, type SceneUniform } from '../render/uniforms';
import type { Scene } from '../scene/types';

/** A GLSL float literal that keeps the float's value. */
export function glslFloat(value: number): string {
  return Number.isInteger(value) ? value.toFixed(1) : String(value);
}

function constant(uniform: SceneUniform, length?: number): string {
  const values = typeof uniform.value === 'number' ? [uniform.value] : Array.from(uniform.value);
  switch (uniform.type) {
    case 'bool': return `const bool ${uniform.name} = ${values[0] ? 'true' : 'false'};`;
    case 'int': return `const int ${uniform.name} = ${values[0]};`;
    case 'float': return `const float ${uniform.name} = ${glslFloat(values[0]!)};`;
    case 'vec2':
    case 'vec3': return `const ${uniform.type} ${uniform.name} = ${uniform.type}(${values.map(glslFloat).join(', ')});`;
    case 'vec4[]': {
      const vectors = Array.from({ length: length! }, (_, i) => `vec4(${values.slice(i * 4, i * 4 + 4).map(glslFloat).join(', ')})`);
      return `const vec4 ${uniform.name}[${length}] = vec4[${length}](\n  ${vectors.join(',\n  ')});`;
    }
  }
}

export function shadertoySource(scene: Scene): string {
  const shader = generateShader(scene.root, 'shadertoy');
  const uniforms = new Map(sceneUniforms(scene, shader, { x: 0, y: 0, width: 1, height: 1 }).map((u) => [u.name, u]));
  const lines = shader.fragment.split('\n').flatMap((line) => {
    if (line.startsWith('#version') || line.startsWith('precision ')) return [];
    const declaration = /^uniform \w+ (\w+)(?:\[(\d+)\])?;$/.exec(line);
    if (!declaration) return [line];
    const name = declaration[1]!;
    if (name === 'uResolution') return ['#define uResolution iResolution.xy'];
    const uniform = uniforms.get(name);
    if (!uniform) throw new Error(`no value for uniform ${name}`);
    return [constant(uniform, declaration[2] ? Number(declaration[2]) : undefined)];
  });
  // No text of the document (its title, say) goes into the source, not even into a comment.
  return ['// Exported from marchlab: paste into a new Shadertoy shader.', ...lines].join('\n');
}

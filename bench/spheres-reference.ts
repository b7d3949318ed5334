// The hand-written GLSL a Shadertoy author would write for bench/spheres.ts's union of N
// spheres. Vitest only: it needs the app's GLSL literals, which come through Vite.

import { glslFloat } from '../src/codegen/slots';
import { cameraBasis } from '../src/scene/camera';
import { SPHERE_CAMERA, SPHERE_MARCH, SPHERE_RENDER, type SphereMode, type SphereSpec, sphereLayout } from './spheres';

const vec3 = (v: readonly number[]): string => `vec3(${v.map(glslFloat).join(', ')})`;

/**
 * The hand-written reference for the same picture: every number a literal, the spheres written
 * out one per line, as a Shadertoy author writes a scene of a few dozen objects. (A loop over
 * constant arrays of centres and colours gives the same pixels, but SwiftShader runs it about
 * ten times slower than straight-line code, so it would flatter marchlab.)
 */
export function sphereReferenceGlsl(count: number, mode: SphereMode): string {
  const [first, ...rest] = sphereLayout(count) as [SphereSpec, ...SphereSpec[]];
  const basis = cameraBasis(SPHERE_CAMERA);
  const phong = mode === 'phong';
  return `#version 300 es
// Hand-written reference for bench/scenes/spheres${count}-${mode}.json: ${count} spheres, ${phong ? 'Phong lighting without shadows or occlusion' : 'flat colour'}.
// Written out by bench/spheres-reference.ts; a unit test keeps this file equal to it.
precision highp float;
precision highp int;

uniform vec2 uResolution;
out vec4 fragColor;

const vec3 RO = ${vec3(SPHERE_CAMERA.position)};
const vec3 FORWARD = ${vec3(basis.forward)};
const vec3 RIGHT = ${vec3(basis.right)};
const vec3 UP = ${vec3(basis.up)};
const float FOCAL = ${glslFloat(SPHERE_CAMERA.focal)};

const int ITERATIONS = ${SPHERE_MARCH.iterations};
const float THRESHOLD = ${glslFloat(SPHERE_MARCH.threshold)};
const float ZFAR = ${glslFloat(SPHERE_MARCH.zfar)};

const vec3 BACKGROUND = ${vec3(SPHERE_RENDER.background)};${phong ? `\nconst vec3 LIGHT = normalize(${vec3(SPHERE_RENDER.light)});` : ''}

const float RADIUS = ${glslFloat(first.radius)};

float map(vec3 p) {
  float d = length(p - ${vec3(first.offset)}) - RADIUS;
${rest.map((s) => `  d = min(d, length(p - ${vec3(s.offset)}) - RADIUS);`).join('\n')}
  return d;
}

// The colour of the nearest sphere (the first of equals).
vec3 colourAt(vec3 p) {
  float d = length(p - ${vec3(first.offset)}) - RADIUS;
  vec3 colour = ${vec3(first.color)};
  float di;
${rest.map((s) => `  di = length(p - ${vec3(s.offset)}) - RADIUS; if (di < d) { d = di; colour = ${vec3(s.color)}; }`).join('\n')}
  return colour;
}
${
  phong
    ? `
vec3 normalAt(vec3 p, float t) {
  float e = max(${glslFloat(Math.max(0.5 * SPHERE_MARCH.threshold, 1e-4))}, 2e-4 * t);
  vec2 k = vec2(e, 0.0);
  return normalize(vec3(
    map(p + k.xyy) - map(p - k.xyy),
    map(p + k.yxy) - map(p - k.yxy),
    map(p + k.yyx) - map(p - k.yyx)));
}
`
    : ''
}
void main() {
  vec2 uv = (2.0 * gl_FragCoord.xy - uResolution) / uResolution.y;
  vec3 rd = normalize(uv.x * RIGHT + uv.y * UP + FOCAL * FORWARD);
  float t = 0.0;
  for (int i = 0; i < ITERATIONS; i++) {
    float h = map(RO + t * rd);
    if (h < THRESHOLD || t > ZFAR) break;
    t += h;
  }
  // Past ZFAR is a miss however the loop ended; out of iterations counts as a hit.
  if (t > ZFAR) {
    fragColor = vec4(BACKGROUND, 1.0);
    return;
  }
  vec3 p = RO + t * rd;${
    phong
      ? `
  vec3 n = normalAt(p, t);
  float diffuse = max(dot(n, LIGHT), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(reflect(-LIGHT, n), -rd), 0.0), 32.0) : 0.0;
  float ambient = 0.1 + 0.08 * n.y;
  vec3 lit = colourAt(p) * (ambient + 0.9 * diffuse) + vec3(0.3 * specular);
  fragColor = vec4(pow(clamp(lit, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);`
      : `
  fragColor = vec4(colourAt(p), 1.0);`
  }
}
`;
}

#version 300 es
// Hand-written reference for bench/scenes/terrain-phong.json: the Perlin terrain of Fig. 7
// (height 2.2, scale 3, 6 octaves, seed 7), 400 steps, Phong lighting without shadows or
// occlusion, fog toward the sky.
precision highp float;
precision highp int;

uniform vec2 uResolution;
out vec4 fragColor;

const vec3 RO = vec3(0.0, 1.6, -6.0);
const vec3 FORWARD = vec3(0.0, -0.13864784453440623, 0.9903417466743302);
const vec3 RIGHT = vec3(1.0, 0.0, 0.0);
const vec3 UP = vec3(0.0, 0.9903417466743302, 0.13864784453440623);
const float FOCAL = 1.2;

const int ITERATIONS = 400;
const float THRESHOLD = 0.002;
const float ZFAR = 60.0;

const vec3 BACKGROUND = vec3(0.55, 0.68, 0.85);
const vec3 LIGHT = normalize(vec3(0.7, 0.5, 0.4));
const float FOG = 0.035;
const vec3 COLOUR = vec3(0.45, 0.42, 0.36);

const float HEIGHT = 2.2;
const float SCALE = 3.0;
const int OCTAVES = 6;
const int SEED = 7;
// 1 / sqrt(1 + L²), L = |height| / scale · 0.5 · 2.5 · octaves: the height field's slope bound.
const float INVERSE_LIPSCHITZ = 0.17888543819998318;

// pcg3d (Jarzynski & Olano).
uvec3 pcg3d(uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  return v;
}

vec2 gradient(ivec2 cell, int seed) {
  float angle = float(pcg3d(uvec3(ivec3(cell, seed))).x) * (6.28318530718 / 4294967296.0);
  return vec2(cos(angle), sin(angle));
}

// 2D Perlin gradient noise with the quintic fade.
float perlin(vec2 p, int seed) {
  vec2 cellFloor = floor(p);
  vec2 f = p - cellFloor;
  ivec2 c = ivec2(cellFloor);
  vec2 fade = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  float n00 = dot(gradient(c, seed), f);
  float n10 = dot(gradient(c + ivec2(1, 0), seed), f - vec2(1.0, 0.0));
  float n01 = dot(gradient(c + ivec2(0, 1), seed), f - vec2(0.0, 1.0));
  float n11 = dot(gradient(c + ivec2(1, 1), seed), f - vec2(1.0, 1.0));
  return mix(mix(n00, n10, fade.x), mix(n01, n11, fade.x), fade.y);
}

float fbm(vec2 p) {
  const mat2 TURN = mat2(1.6, 1.2, -1.2, 1.6);
  float sum = 0.0;
  float amplitude = 0.5;
  for (int i = 0; i < OCTAVES; i++) {
    sum += amplitude * perlin(p, SEED + i * 7919);
    p = TURN * p;
    amplitude *= 0.5;
  }
  return sum;
}

float map(vec3 p) {
  float h = HEIGHT * fbm(p.xz / SCALE);
  return max((p.y - h) * INVERSE_LIPSCHITZ, p.y - HEIGHT * 0.70710678);
}

vec3 normalAt(vec3 p, float t) {
  float e = max(0.001, 2e-4 * t);
  vec2 k = vec2(e, 0.0);
  return normalize(vec3(
    map(p + k.xyy) - map(p - k.xyy),
    map(p + k.yxy) - map(p - k.yxy),
    map(p + k.yyx) - map(p - k.yyx)));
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
  vec3 p = RO + t * rd;
  vec3 n = normalAt(p, t);
  float diffuse = max(dot(n, LIGHT), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(reflect(-LIGHT, n), -rd), 0.0), 32.0) : 0.0;
  float ambient = 0.1 + 0.08 * n.y;
  vec3 lit = pow(clamp(COLOUR * (ambient + 0.9 * diffuse) + vec3(0.3 * specular), 0.0, 1.0), vec3(1.0 / 2.2));
  fragColor = vec4(mix(BACKGROUND, lit, exp(-FOG * t)), 1.0);
}

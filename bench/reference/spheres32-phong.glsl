#version 300 es
// Hand-written reference for bench/scenes/spheres32-phong.json: 32 spheres, Phong lighting without shadows or occlusion.
// Written out by bench/spheres-reference.ts; a unit test keeps this file equal to it.
precision highp float;
precision highp int;

uniform vec2 uResolution;
out vec4 fragColor;

const vec3 RO = vec3(0.0, 0.0, -5.0);
const vec3 FORWARD = vec3(0.0, 0.0, 1.0);
const vec3 RIGHT = vec3(1.0, 0.0, 0.0);
const vec3 UP = vec3(0.0, 1.0, 0.0);
const float FOCAL = 1.0;

const int ITERATIONS = 128;
const float THRESHOLD = 0.001;
const float ZFAR = 100.0;

const vec3 BACKGROUND = vec3(0.08, 0.09, 0.11);
const vec3 LIGHT = normalize(vec3(0.6, 0.8, -0.4));

const float RADIUS = 0.2333;

float map(vec3 p) {
  float d = length(p - vec3(-1.6667, 1.6667, 0.0)) - RADIUS;
  d = min(d, length(p - vec3(-1.0, 1.6667, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-0.3333, 1.6667, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(0.3333, 1.6667, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.0, 1.6667, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.6667, 1.6667, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.6667, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.0, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-0.3333, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(0.3333, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.0, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.6667, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.6667, 0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.0, 0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-0.3333, 0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(0.3333, 0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.0, 0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.6667, 0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.6667, -0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.0, -0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-0.3333, -0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(0.3333, -0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.0, -0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.6667, -0.3333, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.6667, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.0, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-0.3333, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(0.3333, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.0, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.6667, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.6667, -1.6667, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.0, -1.6667, 0.0)) - RADIUS);
  return d;
}

// The colour of the nearest sphere (the first of equals).
vec3 colourAt(vec3 p) {
  float d = length(p - vec3(-1.6667, 1.6667, 0.0)) - RADIUS;
  vec3 colour = vec3(0.9, 0.315, 0.315);
  float di;
  di = length(p - vec3(-1.0, 1.6667, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.315, 0.486, 0.9); }
  di = length(p - vec3(-0.3333, 1.6667, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.656, 0.9, 0.315); }
  di = length(p - vec3(0.3333, 1.6667, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.9, 0.315, 0.827); }
  di = length(p - vec3(1.0, 1.6667, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.315, 0.9, 0.802); }
  di = length(p - vec3(1.6667, 1.6667, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.9, 0.631, 0.315); }
  di = length(p - vec3(-1.6667, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.461, 0.315, 0.9); }
  di = length(p - vec3(-1.0, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.34, 0.9, 0.315); }
  di = length(p - vec3(-0.3333, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.9, 0.315, 0.511); }
  di = length(p - vec3(0.3333, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.315, 0.681, 0.9); }
  di = length(p - vec3(1.0, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.852, 0.9, 0.315); }
  di = length(p - vec3(1.6667, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.777, 0.315, 0.9); }
  di = length(p - vec3(-1.6667, 0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.315, 0.9, 0.607); }
  di = length(p - vec3(-1.0, 0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.9, 0.436, 0.315); }
  di = length(p - vec3(-0.3333, 0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.315, 0.365, 0.9); }
  di = length(p - vec3(0.3333, 0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.536, 0.9, 0.315); }
  di = length(p - vec3(1.0, 0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.9, 0.315, 0.706); }
  di = length(p - vec3(1.6667, 0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.315, 0.877, 0.9); }
  di = length(p - vec3(-1.6667, -0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.9, 0.752, 0.315); }
  di = length(p - vec3(-1.0, -0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.582, 0.315, 0.9); }
  di = length(p - vec3(-0.3333, -0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.315, 0.9, 0.411); }
  di = length(p - vec3(0.3333, -0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.9, 0.315, 0.39); }
  di = length(p - vec3(1.0, -0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.315, 0.56, 0.9); }
  di = length(p - vec3(1.6667, -0.3333, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.731, 0.9, 0.315); }
  di = length(p - vec3(-1.6667, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.898, 0.315, 0.9); }
  di = length(p - vec3(-1.0, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.315, 0.9, 0.727); }
  di = length(p - vec3(-0.3333, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.9, 0.557, 0.315); }
  di = length(p - vec3(0.3333, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.386, 0.315, 0.9); }
  di = length(p - vec3(1.0, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.415, 0.9, 0.315); }
  di = length(p - vec3(1.6667, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.9, 0.315, 0.585); }
  di = length(p - vec3(-1.6667, -1.6667, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.315, 0.756, 0.9); }
  di = length(p - vec3(-1.0, -1.6667, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.9, 0.873, 0.315); }
  return colour;
}

vec3 normalAt(vec3 p, float t) {
  float e = max(0.0005, 2e-4 * t);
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
  vec3 lit = colourAt(p) * (ambient + 0.9 * diffuse) + vec3(0.3 * specular);
  fragColor = vec4(pow(clamp(lit, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}

#version 300 es
// Hand-written reference for bench/scenes/menger-flat.json: the Menger sponge (half size 1,
// 4 levels) from the camera of Fig. 5, 200 steps, flat colour.
precision highp float;
precision highp int;

uniform vec2 uResolution;
out vec4 fragColor;

const vec3 RO = vec3(2.3, 1.9, -2.9);
const vec3 FORWARD = vec3(-0.5497658927038489, -0.4661058655532632, 0.693183082104853);
const vec3 RIGHT = vec3(0.7834976790895339, 0.0, 0.6213947110020441);
const vec3 UP = vec3(-0.28963571962182766, 0.8847289540287713, 0.3651928638710001);
const float FOCAL = 1.7;

const int ITERATIONS = 200;
const float THRESHOLD = 0.0005;
const float ZFAR = 30.0;

const vec3 BACKGROUND = vec3(0.09, 0.1, 0.13);
const vec3 COLOUR = vec3(0.85, 0.62, 0.42);

float sdBox(vec3 p, vec3 b) {
  vec3 q = abs(p) - b;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}

// The unit cube minus a cross of square holes at each level, each three times finer.
float map(vec3 p) {
  float d = sdBox(p, vec3(1.0));
  float s = 1.0;
  for (int level = 0; level < 4; level++) {
    vec3 a = mod(p * s, 2.0) - 1.0;
    s *= 3.0;
    vec3 r = abs(1.0 - 3.0 * abs(a));
    float da = max(r.x, r.y);
    float db = max(r.y, r.z);
    float dc = max(r.z, r.x);
    d = max(d, (min(da, min(db, dc)) - 1.0) / s);
  }
  return d;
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
  fragColor = vec4(t > ZFAR ? BACKGROUND : COLOUR, 1.0);
}

#version 300 es
// Hand-written reference for bench/scenes/mandelbulb-flat.json: the Mandelbulb (power 8,
// 8 iterations of the estimator) from the camera of Fig. 8, 256 steps, flat colour.
precision highp float;
precision highp int;

uniform vec2 uResolution;
out vec4 fragColor;

const vec3 RO = vec3(1.3, 1.25, -1.9);
const vec3 FORWARD = vec3(-0.491705158406952, -0.491705158406952, 0.7186460007486222);
const vec3 RIGHT = vec3(0.8253072612498318, 0.0, 0.5646839155919902);
const vec3 UP = vec3(-0.27765799416601744, 0.8707617568520074, 0.40580783762725625);
const float FOCAL = 1.7;

const int ITERATIONS = 256;
const float THRESHOLD = 0.002;
const float ZFAR = 20.0;

const vec3 BACKGROUND = vec3(0.06, 0.06, 0.09);
const vec3 COLOUR = vec3(0.8, 0.5, 0.9);

// 0.5·|z|·log|z| / |dz|, with dz carried through z -> z^8 + p in spherical coordinates.
float map(vec3 p) {
  float bound = length(p) - 2.0;
  if (bound > 0.5) return bound;
  vec3 z = p;
  float dr = 1.0;
  float r = length(z);
  for (int i = 0; i < 8; i++) {
    r = length(z);
    if (r > 2.0) break;
    r = max(r, 1e-9);
    float theta = acos(clamp(z.z / r, -1.0, 1.0)) * 8.0;
    float phi = atan(z.y, z.x) * 8.0;
    dr = pow(r, 7.0) * 8.0 * dr + 1.0;
    z = pow(r, 8.0) * vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta)) + p;
    r = length(z);
  }
  r = max(r, 1e-9);
  return 0.5 * log(r) * r / dr;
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

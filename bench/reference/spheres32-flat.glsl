#version 300 es
// Hand-written reference for bench/scenes/spheres32-flat.json: 32 spheres, flat colour.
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
const float THRESHOLD = 0.0010000000474974513;
const float ZFAR = 100.0;

const vec3 BACKGROUND = vec3(0.07999999821186066, 0.09000000357627869, 0.10999999940395355);

const float RADIUS = 0.23330000042915344;

float map(vec3 p) {
  float d = length(p - vec3(-1.666700005531311, 1.666700005531311, 0.0)) - RADIUS;
  d = min(d, length(p - vec3(-1.0, 1.666700005531311, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-0.33329999446868896, 1.666700005531311, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(0.33329999446868896, 1.666700005531311, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.0, 1.666700005531311, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.666700005531311, 1.666700005531311, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.666700005531311, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.0, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-0.33329999446868896, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(0.33329999446868896, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.0, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.666700005531311, 1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.666700005531311, 0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.0, 0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-0.33329999446868896, 0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(0.33329999446868896, 0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.0, 0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.666700005531311, 0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.666700005531311, -0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.0, -0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-0.33329999446868896, -0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(0.33329999446868896, -0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.0, -0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.666700005531311, -0.33329999446868896, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.666700005531311, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.0, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-0.33329999446868896, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(0.33329999446868896, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.0, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(1.666700005531311, -1.0, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.666700005531311, -1.666700005531311, 0.0)) - RADIUS);
  d = min(d, length(p - vec3(-1.0, -1.666700005531311, 0.0)) - RADIUS);
  return d;
}

// The colour of the nearest sphere (the first of equals).
vec3 colourAt(vec3 p) {
  float d = length(p - vec3(-1.666700005531311, 1.666700005531311, 0.0)) - RADIUS;
  vec3 colour = vec3(0.8999999761581421, 0.3149999976158142, 0.3149999976158142);
  float di;
  di = length(p - vec3(-1.0, 1.666700005531311, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.3149999976158142, 0.4860000014305115, 0.8999999761581421); }
  di = length(p - vec3(-0.33329999446868896, 1.666700005531311, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.656000018119812, 0.8999999761581421, 0.3149999976158142); }
  di = length(p - vec3(0.33329999446868896, 1.666700005531311, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8999999761581421, 0.3149999976158142, 0.8270000219345093); }
  di = length(p - vec3(1.0, 1.666700005531311, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.3149999976158142, 0.8999999761581421, 0.8019999861717224); }
  di = length(p - vec3(1.666700005531311, 1.666700005531311, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8999999761581421, 0.6309999823570251, 0.3149999976158142); }
  di = length(p - vec3(-1.666700005531311, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.460999995470047, 0.3149999976158142, 0.8999999761581421); }
  di = length(p - vec3(-1.0, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.3400000035762787, 0.8999999761581421, 0.3149999976158142); }
  di = length(p - vec3(-0.33329999446868896, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8999999761581421, 0.3149999976158142, 0.5109999775886536); }
  di = length(p - vec3(0.33329999446868896, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.3149999976158142, 0.6809999942779541, 0.8999999761581421); }
  di = length(p - vec3(1.0, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8519999980926514, 0.8999999761581421, 0.3149999976158142); }
  di = length(p - vec3(1.666700005531311, 1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.7770000100135803, 0.3149999976158142, 0.8999999761581421); }
  di = length(p - vec3(-1.666700005531311, 0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.3149999976158142, 0.8999999761581421, 0.6069999933242798); }
  di = length(p - vec3(-1.0, 0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8999999761581421, 0.4359999895095825, 0.3149999976158142); }
  di = length(p - vec3(-0.33329999446868896, 0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.3149999976158142, 0.36500000953674316, 0.8999999761581421); }
  di = length(p - vec3(0.33329999446868896, 0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.5360000133514404, 0.8999999761581421, 0.3149999976158142); }
  di = length(p - vec3(1.0, 0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8999999761581421, 0.3149999976158142, 0.7059999704360962); }
  di = length(p - vec3(1.666700005531311, 0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.3149999976158142, 0.8769999742507935, 0.8999999761581421); }
  di = length(p - vec3(-1.666700005531311, -0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8999999761581421, 0.7519999742507935, 0.3149999976158142); }
  di = length(p - vec3(-1.0, -0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.5820000171661377, 0.3149999976158142, 0.8999999761581421); }
  di = length(p - vec3(-0.33329999446868896, -0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.3149999976158142, 0.8999999761581421, 0.41100001335144043); }
  di = length(p - vec3(0.33329999446868896, -0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8999999761581421, 0.3149999976158142, 0.38999998569488525); }
  di = length(p - vec3(1.0, -0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.3149999976158142, 0.5600000023841858, 0.8999999761581421); }
  di = length(p - vec3(1.666700005531311, -0.33329999446868896, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.7310000061988831, 0.8999999761581421, 0.3149999976158142); }
  di = length(p - vec3(-1.666700005531311, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8980000019073486, 0.3149999976158142, 0.8999999761581421); }
  di = length(p - vec3(-1.0, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.3149999976158142, 0.8999999761581421, 0.7269999980926514); }
  di = length(p - vec3(-0.33329999446868896, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8999999761581421, 0.5569999814033508, 0.3149999976158142); }
  di = length(p - vec3(0.33329999446868896, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.38600000739097595, 0.3149999976158142, 0.8999999761581421); }
  di = length(p - vec3(1.0, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.41499999165534973, 0.8999999761581421, 0.3149999976158142); }
  di = length(p - vec3(1.666700005531311, -1.0, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8999999761581421, 0.3149999976158142, 0.5849999785423279); }
  di = length(p - vec3(-1.666700005531311, -1.666700005531311, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.3149999976158142, 0.7559999823570251, 0.8999999761581421); }
  di = length(p - vec3(-1.0, -1.666700005531311, 0.0)) - RADIUS; if (di < d) { d = di; colour = vec3(0.8999999761581421, 0.8730000257492065, 0.3149999976158142); }
  return colour;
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
  fragColor = vec4(colourAt(p), 1.0);
}

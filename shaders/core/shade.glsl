// What each render mode makes of a marched ray. RENDER_MODE, SHADOWS and OCCLUSION are
// constants written by codegen, so only the code the look needs is compiled.
// use: core/march

// The normal is the gradient of the SDF (the paper's partial derivatives, by central
// differences); the step is no finer than the threshold, and grows with distance, so that
// detail the march cannot resolve does not turn into noise. The six taps are one loop that the
// compiler cannot unroll, so the scene is compiled once for them, not six times (32 spheres,
// Phong, SwiftShader: compiled 2.3× and drawn 1.4× faster, the same pixels).
vec3 sceneNormal(vec3 p, float t) {
  float e = max(max(0.5 * uThreshold, 1e-4), 2e-4 * t);
  vec3 gradient = vec3(0.0);
  for (int tap = LOOP_FROM_ZERO; tap < 6; tap++) {
    int axis = tap / 2;
    bool ahead = tap % 2 == 0;
    vec3 k = vec3(0.0);
    k[axis] = ahead ? e : -e;
    float d = sceneDistance(p + k);
    gradient[axis] += ahead ? d : -d;
  }
  return normalize(gradient);
}

// Soft shadow toward the light: the nearest miss along the shadow ray, relative to its
// length, says how much of the light is hidden (Inigo Quilez).
float softShadow(vec3 p, vec3 l) {
  float lit = 1.0;
  float t = 0.02;
  float tmax = min(uZfar, 30.0);
  for (int i = 0; i < 64 && t < tmax; i++) {
    float h = sceneDistance(p + t * l);
    lit = min(lit, 10.0 * h / t);
    if (lit < 0.002) break;
    t += clamp(h, 0.01, 0.4);
  }
  return clamp(lit, 0.0, 1.0);
}

// Ambient occlusion: how far the field falls short of the distance along the normal.
float ambientOcclusion(vec3 p, vec3 n) {
  float occlusion = 0.0;
  float weight = 1.0;
  for (int i = LOOP_FROM_ZERO; i < 5; i++) {
    float h = 0.01 + 0.15 * float(i) / 4.0;
    occlusion += (h - sceneDistance(p + h * n)) * weight;
    weight *= 0.9;
  }
  return clamp(1.0 - 2.5 * occlusion, 0.0, 1.0);
}

// Phong: ambient, diffuse and specular terms with the light towards uLight, shadowed and
// occluded when those are on.
vec3 phong(vec3 p, vec3 n, vec3 rd, vec3 albedo) {
  vec3 l = normalize(uLight);
  float diffuse = max(dot(n, l), 0.0);
  float shadow = SHADOWS && diffuse > 0.0 ? softShadow(p + n * max(2.0 * uThreshold, 1e-3), l) : 1.0;
  float occlusion = OCCLUSION ? ambientOcclusion(p, n) : 1.0;
  float specular = diffuse > 0.0 ? pow(max(dot(reflect(-l, n), -rd), 0.0), 32.0) : 0.0;
  float ambient = 0.1 + 0.08 * n.y;
  return albedo * (ambient * occlusion + 0.9 * diffuse * shadow) + vec3(0.3 * specular * shadow);
}

// The steps heat map: a piecewise-linear ramp through five stops, shared with the legend
// (src/classroom/heatmap.ts holds the same stops, for the legend).
vec3 heatmap(float x) {
  const vec3 c0 = vec3(0.05, 0.03, 0.28);
  const vec3 c1 = vec3(0.38, 0.10, 0.55);
  const vec3 c2 = vec3(0.80, 0.22, 0.40);
  const vec3 c3 = vec3(0.98, 0.55, 0.10);
  const vec3 c4 = vec3(0.99, 0.98, 0.60);
  float s = clamp(x, 0.0, 1.0) * 4.0;
  if (s < 1.0) return mix(c0, c1, s);
  if (s < 2.0) return mix(c1, c2, s - 1.0);
  if (s < 3.0) return mix(c2, c3, s - 2.0);
  return mix(c3, c4, s - 3.0);
}

vec3 shadeSteps(MarchResult m) {
  if (m.outcome == RAY_EXHAUSTED) return vec3(1.0, 0.0, 1.0);
  vec3 heat = heatmap((float(m.steps) + m.sharedSteps) / float(max(uIterations, 1)));
  return m.outcome == RAY_MISSED ? heat * 0.35 : heat;
}

// The ray's colour, and in alpha how much of it is the scene rather than the background: 0 for
// a miss, fading with the fog; the steps heat map covers every pixel.
vec4 shadeRay(vec3 ro, vec3 rd, MarchStart start) {
  MarchResult m = march(ro, rd, start, uIterations);
  if (RENDER_MODE == MODE_STEPS) return vec4(shadeSteps(m), 1.0);
  if (m.outcome == RAY_MISSED) return vec4(uBackground, 0.0);
  vec3 p = ro + m.t * rd;
  if (RENDER_MODE == MODE_FLAT) return vec4(sceneMaterial(p).rgb, 1.0);
  if (RENDER_MODE == MODE_DEPTH) return vec4(vec3(1.0 - log(1.0 + m.t) / log(1.0 + uZfar)), 1.0);
  vec3 n = sceneNormal(p, m.t);
  if (RENDER_MODE == MODE_NORMALS) return vec4(n * 0.5 + 0.5, 1.0);
  vec3 lit = pow(clamp(phong(p, n, rd, sceneMaterial(p).rgb), 0.0, 1.0), vec3(1.0 / 2.2));
  // Fog toward the background as it is shown, so the far scene melts into it.
  float seen = exp(-uFog * m.t);
  return vec4(mix(uBackground, lit, seen), seen);
}

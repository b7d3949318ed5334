// A height field y = height·fbm(xz/scale). p.y − h is not a distance: dividing it by the
// field's Lipschitz bound sqrt(1 + L²) (computed on the CPU from height, scale and octaves)
// makes a step that can never tunnel through a peak. Far above the highest possible peak
// the plain height difference is a better bound. xz is multiplied by 1/scale, as a compiler
// does with a literal divisor, so every program draws the very same field.
// use: noise/perlin
float sdTerrain(vec3 p, float height, float scale, int octaves, int seed, float inverseLipschitz) {
  float h = height * perlinFbm(p.xz * (1.0 / scale), octaves, seed);
  float aboveAllPeaks = p.y - abs(height) * 0.70710678;
  return max((p.y - h) * inverseLipschitz, aboveAllPeaks);
}

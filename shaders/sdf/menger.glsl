// A bound: the cube minus a cross of square holes at each level, each level three times
// finer (Inigo Quilez's Menger sponge).
// use: sdf/box
float sdMenger(vec3 p, float halfSize, int iterations) {
  vec3 q = p / halfSize;
  float d = sdBox(q, vec3(1.0));
  float s = 1.0;
  for (int level = 0; level < iterations; level++) {
    vec3 a = mod(q * s, 2.0) - 1.0;
    s *= 3.0;
    vec3 r = abs(1.0 - 3.0 * abs(a));
    float da = max(r.x, r.y);
    float db = max(r.y, r.z);
    float dc = max(r.z, r.x);
    d = max(d, (min(da, min(db, dc)) - 1.0) / s);
  }
  return d * halfSize;
}

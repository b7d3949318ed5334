// Exact, unsigned: the distance to the triangle abc, a surface with no inside
// (Inigo Quilez's udTriangle).
// use: math/dot2
float udTriangle(vec3 p, vec3 a, vec3 b, vec3 c) {
  vec3 ba = b - a; vec3 pa = p - a;
  vec3 cb = c - b; vec3 pb = p - b;
  vec3 ac = a - c; vec3 pc = p - c;
  vec3 nor = cross(ba, ac);
  // Outside the prism over the triangle: the nearest edge; inside it: the plane.
  bool outside = sign(dot(cross(ba, nor), pa)) + sign(dot(cross(cb, nor), pb)) + sign(dot(cross(ac, nor), pc)) < 2.0;
  float edges = min(min(
    dot2(ba * clamp(dot(ba, pa) / max(dot2(ba), 1e-12), 0.0, 1.0) - pa),
    dot2(cb * clamp(dot(cb, pb) / max(dot2(cb), 1e-12), 0.0, 1.0) - pb)),
    dot2(ac * clamp(dot(ac, pc) / max(dot2(ac), 1e-12), 0.0, 1.0) - pc));
  return sqrt(outside ? edges : dot(nor, pa) * dot(nor, pa) / max(dot2(nor), 1e-24));
}

// Exact, unsigned: the distance to the planar convex quad abcd (Inigo Quilez's udQuad).
float udQuad(vec3 p, vec3 a, vec3 b, vec3 c, vec3 d) {
  vec3 ba = b - a; vec3 pa = p - a;
  vec3 cb = c - b; vec3 pb = p - b;
  vec3 dc = d - c; vec3 pc = p - c;
  vec3 ad = a - d; vec3 pd = p - d;
  vec3 nor = cross(ba, ad);
  bool outside = sign(dot(cross(ba, nor), pa)) + sign(dot(cross(cb, nor), pb))
    + sign(dot(cross(dc, nor), pc)) + sign(dot(cross(ad, nor), pd)) < 3.0;
  float edges = min(min(min(
    dot2(ba * clamp(dot(ba, pa) / max(dot2(ba), 1e-12), 0.0, 1.0) - pa),
    dot2(cb * clamp(dot(cb, pb) / max(dot2(cb), 1e-12), 0.0, 1.0) - pb)),
    dot2(dc * clamp(dot(dc, pc) / max(dot2(dc), 1e-12), 0.0, 1.0) - pc)),
    dot2(ad * clamp(dot(ad, pd) / max(dot2(ad), 1e-12), 0.0, 1.0) - pd));
  return sqrt(outside ? edges : dot(nor, pa) * dot(nor, pa) / max(dot2(nor), 1e-24));
}

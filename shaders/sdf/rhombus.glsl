// Exact: a rhombus in the xz plane (half-diagonals la along x, lb along z) grown by radius and
// extruded by halfHeight along y (Inigo Quilez's sdRhombus).
// use: math/dot2
float sdRhombus(vec3 p, float la, float lb, float halfHeight, float radius) {
  p = abs(p);
  vec2 b = vec2(la, lb);
  float f = clamp(ndot(b, b - 2.0 * p.xz) / max(dot(b, b), 1e-12), -1.0, 1.0);
  vec2 q = vec2(
    length(p.xz - 0.5 * b * vec2(1.0 - f, 1.0 + f)) * sign(p.x * b.y + p.z * b.x - b.x * b.y) - radius,
    p.y - halfHeight);
  return min(max(q.x, q.y), 0.0) + length(max(q, 0.0));
}

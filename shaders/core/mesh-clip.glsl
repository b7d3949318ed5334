// The mesh export's field: the scene cut by the export region's box, so that a mesh of an
// unbounded scene (a plane, a terrain) is closed where the box cuts it.
uniform vec3 uClipMin;
uniform vec3 uClipMax;
out vec4 fragColor;

float clippedDistance(vec3 p) {
  vec3 q = abs(p - 0.5 * (uClipMin + uClipMax)) - 0.5 * (uClipMax - uClipMin);
  float box = length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
  return max(sceneDistance(p), box);
}

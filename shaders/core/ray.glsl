// The ray pass, for the inspector: one pixel's ray, step by step, from the same march() as
// the image, stopped after i + 1 evaluations. Texel (i, 0) holds step i's (t_i, h_i, steps
// taken, outcome), texel (i, 1) its point P_i. Row 2 holds the whole march: (rd, outcome),
// (normal at the end point, t), (its colour, steps), (start t, share of a pre-pass's steps).
// use: core/camera
// use: core/march
// use: core/shade
uniform vec2 uPickPixel;
out vec4 fragColor;

void main() {
  loadSceneParams();
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec3 ro = uCameraPosition;
  vec3 rd = cameraRay(uPickPixel);
  MarchStart start = marchStart(uPickPixel);
  if (texel.y < 2) {
    MarchResult m = march(ro, rd, start, min(texel.x + 1, uIterations));
    fragColor = texel.y == 0 ? vec4(m.tLast, m.h, float(m.steps), float(m.outcome)) : vec4(ro + m.tLast * rd, 0.0);
    return;
  }
  MarchResult m = march(ro, rd, start, uIterations);
  vec3 p = ro + m.t * rd;
  if (texel.x == 0) fragColor = vec4(rd, float(m.outcome));
  else if (texel.x == 1) fragColor = vec4(sceneNormal(p, m.t), m.t);
  else if (texel.x == 2) fragColor = vec4(sceneMaterial(p).rgb, float(m.steps));
  else fragColor = vec4(start.t, start.sharedSteps, 0.0, 0.0);
}

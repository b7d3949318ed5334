// The trace pass: for every pixel, how its ray's loop went: (steps, outcome, t, h), the steps
// counting the pixel's share of a pre-pass. The steps view's mean and maximum are read from here.
// use: core/camera
// use: core/march
out vec4 fragColor;

void main() {
  loadSceneParams();
  vec2 fragCoord = viewFragCoord();
  MarchResult m = march(uCameraPosition, cameraRay(fragCoord), marchStart(fragCoord), uIterations);
  fragColor = vec4(float(m.steps) + m.sharedSteps, float(m.outcome), m.t, m.h);
}

// The image pass: each pixel's ray, marched and shaded.
// use: core/camera
// use: core/march
// use: core/shade
out vec4 fragColor;

void main() {
  loadSceneParams();
  vec2 fragCoord = viewFragCoord();
  fragColor = vec4(shadeRay(uCameraPosition, cameraRay(fragCoord), marchStart(fragCoord)), 1.0);
}

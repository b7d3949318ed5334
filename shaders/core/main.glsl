out vec4 fragColor;

void main() {
  loadSceneParams();
  vec2 fragCoord = viewFragCoord();
  fragColor = vec4(shadeRay(uCameraPosition, cameraRay(fragCoord), marchStart(fragCoord)), 1.0);
}

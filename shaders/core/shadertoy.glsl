// Shadertoy's entry point: its page declares iResolution and iTime and calls mainImage.
// use: core/camera
// use: core/march
// use: core/shade
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  loadSceneParams();
  fragColor = vec4(shadeRay(uCameraPosition, cameraRay(fragCoord), marchStart(fragCoord)).rgb, 1.0);
}

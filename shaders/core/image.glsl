// The image pass: each pixel's ray, marched and shaded.
// use: core/camera
// use: core/march
// use: core/shade
out vec4 fragColor;

void main() {
  loadSceneParams();
  vec2 fragCoord = viewFragCoord();
  vec4 shaded = shadeRay(uCameraPosition, cameraRay(fragCoord), marchStart(fragCoord));
  // A see-through background (?embed&transparent): the colour less the background's share,
  // premultiplied by the scene's, so a miss is (0, 0, 0, 0). Otherwise every pixel is opaque.
  fragColor = uTransparent > 0.5
    ? vec4(max(shaded.rgb - uBackground * (1.0 - shaded.a), 0.0), shaded.a)
    : vec4(shaded.rgb, 1.0);
}

// The paper's camera: uv = (2·fragCoord − res) / res.y, rd = normalize(uv.x·r + uv.y·u + focal·f).

vec3 cameraRay(vec2 fragCoord) {
  vec2 uv = (2.0 * fragCoord - uResolution) / uResolution.y;
  return normalize(uv.x * uCameraRight + uv.y * uCameraUp + uFocal * uCameraForward);
}

vec2 viewFragCoord() {
  return gl_FragCoord.xy - uViewportOrigin;
}

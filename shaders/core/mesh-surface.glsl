// The mesh export's Hermite data: at points near the surface (given one per texel), the
// clipped field's gradient, by tetrahedral differences, and its value: (gradient, distance).
// use: core/mesh-clip
uniform highp sampler2D uProbePoints;
uniform float uGradientStep;

void main() {
  loadSceneParams();
  vec3 p = texelFetch(uProbePoints, ivec2(gl_FragCoord.xy), 0).xyz;
  vec2 k = vec2(1.0, -1.0);
  float h = uGradientStep;
  vec3 gradient = (k.xyy * clippedDistance(p + h * k.xyy) + k.yyx * clippedDistance(p + h * k.yyx) +
    k.yxy * clippedDistance(p + h * k.yxy) + k.xxx * clippedDistance(p + h * k.xxx)) / (4.0 * h);
  fragColor = vec4(gradient, clippedDistance(p));
}

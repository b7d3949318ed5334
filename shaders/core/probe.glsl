// The probe pass: evaluates the scene at points given in a float texture, one per texel,
// and writes (distance, rgb colour) to a float target, so tests and the inspector read the
// very numbers the image is made from. A texel whose w is a node's index gets that
// primitive's own distance instead (w < 0: the whole scene).
uniform highp sampler2D uProbePoints;
out vec4 fragColor;

void main() {
  loadSceneParams();
  vec4 point = texelFetch(uProbePoints, ivec2(gl_FragCoord.xy), 0);
  vec3 p = point.xyz;
  float d = point.w < 0.0 ? sceneDistance(p) : sceneNodeDistance(p, int(point.w));
  fragColor = vec4(d, sceneMaterial(p).rgb);
}

// The cone pre-pass of the cone march method: one ray through the centre of each block of
// CONE_BLOCK × CONE_BLOCK pixels, marched as a cone wide enough to hold every pixel ray of
// the block (and every sub-pixel sample). While the ball of radius h around P holds the
// cone's cross-section with a margin of the threshold, no ray of the block can hit before
// t; each of them then starts there instead of at 0. Writes (start t, evaluations, h at t).
// use: core/camera
out vec4 fragColor;

// tan of the widest angle between the centre ray and a ray through a corner of the block.
float coneSlope(vec2 centre, vec3 rd) {
  float slope = 0.0;
  for (int corner = 0; corner < 4; corner++) {
    vec2 offset = (vec2(corner & 1, corner >> 1) - 0.5) * float(CONE_BLOCK);
    vec3 edge = cameraRay(centre + offset);
    slope = max(slope, length(cross(rd, edge)) / dot(rd, edge));
  }
  // Float rounding of the directions: a little wider is still safe.
  return slope * 1.01 + 1e-6;
}

void main() {
  loadSceneParams();
  vec2 centre = (floor(gl_FragCoord.xy - uViewportOrigin) + 0.5) * float(CONE_BLOCK);
  vec3 ro = uCameraPosition;
  vec3 rd = cameraRay(centre);
  float slope = coneSlope(centre, rd);
  float t = 0.0;
  float h = 0.0;
  int steps = 0;
  for (int i = 0; i < uIterations; i++) {
    h = sceneDistance(ro + t * rd);
    steps++;
    // Free room around the cone's axis beyond its radius and the threshold.
    float room = h - t * slope - uThreshold;
    if (room <= 0.0 || t > uZfar) break;
    // The ball's edge is nearer the cone's rim further along: this step keeps the rim inside.
    t += room / (1.0 + slope);
  }
  fragColor = vec4(t, float(steps), h, 0.0);
}

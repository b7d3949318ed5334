// The mesh export's sampling pass: texel (x, y) holds the clipped distance at grid points
// (x, y, z) … (x, y, z + 3), four slices a draw, so a 256³ grid is 64 draws and readbacks.
// use: core/mesh-clip
uniform vec3 uGridOrigin;
uniform float uGridCell;
uniform float uGridSlice;

void main() {
  loadSceneParams();
  vec3 p = uGridOrigin + uGridCell * vec3(floor(gl_FragCoord.xy), uGridSlice);
  vec3 dz = vec3(0.0, 0.0, uGridCell);
  fragColor = vec4(clippedDistance(p), clippedDistance(p + dz), clippedDistance(p + 2.0 * dz),
    clippedDistance(p + 3.0 * dz));
}

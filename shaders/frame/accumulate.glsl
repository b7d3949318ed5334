#version 300 es
// Adds one anti-aliasing sample, drawn into an RGBA8 target, to the float sum of the samples
// (with additive blending). It adds the sample's bytes, whole numbers, so that a pixel whose
// samples all agree sums exactly and resolves to the very byte a single draw shows.
precision highp float;
uniform highp sampler2D uSample;
out vec4 fragColor;

void main() {
  fragColor = floor(texelFetch(uSample, ivec2(gl_FragCoord.xy), 0) * 255.0 + 0.5);
}

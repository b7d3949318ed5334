#version 300 es
// The mean of the samples summed so far (in bytes, see accumulate.glsl), as a colour: alpha
// too, premultiplied, so a see-through background's edges are smooth (opaque: exactly 1).
precision highp float;
uniform highp sampler2D uSum;
uniform float uCount;
out vec4 fragColor;

void main() {
  fragColor = texelFetch(uSum, ivec2(gl_FragCoord.xy), 0) / uCount / 255.0;
}

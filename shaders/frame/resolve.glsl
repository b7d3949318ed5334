#version 300 es
// The mean of the samples summed so far (in bytes, see accumulate.glsl), as a colour.
precision highp float;
uniform highp sampler2D uSum;
uniform float uCount;
out vec4 fragColor;

void main() {
  fragColor = vec4(texelFetch(uSum, ivec2(gl_FragCoord.xy), 0).rgb / uCount / 255.0, 1.0);
}

// The timing harness's fixed cost (src/measure/fragment-bench.ts): the same draws as every
// variant, with a fragment shader that only writes one colour. What the GPU spends on these
// fragments (rasterising, starting the shader, writing the pixel) is spent by every variant too,
// so it is measured on its own and subtracted: what is left is what the variant's shading costs.
precision highp float;

out vec4 fragColor;

void main() {
  fragColor = vec4(0.5, 0.5, 0.5, 1.0);
}

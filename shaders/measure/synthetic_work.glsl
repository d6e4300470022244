// needs: vec2 v_uv; vec4 fragColor; void labMain() (the lab's main, renamed); SYNTHETIC_ITERATIONS.
// gives: main().
// The harness's proof that it can see a difference (src/measure/probes.ts): the lab's reference
// shader, then a loop of SYNTHETIC_ITERATIONS steps of arithmetic that depends on the fragment,
// so no compiler can fold it away. Its result is added to the colour a ten-millionth at a time:
// the picture stays the same, the work has to be done.
float syntheticWork(vec2 seed) {
  float x = fract(seed.x * 12.9898 + seed.y * 78.233);
  for (int i = 0; i < SYNTHETIC_ITERATIONS; i++) {
    x = fract(x * 1.61803 + 0.31831);
  }
  return x;
}

void main() {
  labMain();
  fragColor.rgb += 1e-7 * syntheticWork(v_uv);
}

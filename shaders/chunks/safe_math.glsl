// needs: nothing. gives: vec3 safeNormalize(vec3 v, vec3 fallback)
// normalize() of a zero vector divides by zero: NaN, which then spreads to every pixel it
// touches. It happens for real: a degenerate triangle's interpolated normal, a tangent parallel
// to the normal after re-orthogonalisation, a mesh at 1e-6 scale whose vectors shrink with it.
// Only a length that truly is zero (below 1e-30) falls back; tiny but real vectors are kept.
vec3 safeNormalize(vec3 v, vec3 fallback) {
  float lengthSquared = dot(v, v);
  return lengthSquared > 1e-30 ? v * inversesqrt(lengthSquared) : fallback;
}

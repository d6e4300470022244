// needs: nothing. gives: vec3 normalFromXY(vec2 texelXY)
// The Z-stripped map stores only x and y; z comes back from x² + y² + z² = 1.
// Compression can push (x, y) just outside the unit disk, and sqrt of a negative is NaN,
// so 1 − x² − y² is clamped at 0 first (such a normal lies in the surface plane).
vec3 normalFromXY(vec2 texelXY) {
  vec2 xy = texelXY * 2.0 - 1.0;
  return vec3(xy, sqrt(max(0.0, 1.0 - dot(xy, xy))));
}

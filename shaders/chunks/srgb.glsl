// needs: nothing. gives: vec3 linearToSrgb(vec3)
// Lighting is computed in linear light; the default framebuffer stores sRGB values, so the
// final colour is encoded here (the sRGB transfer function, IEC 61966-2-1).
vec3 linearToSrgb(vec3 linearColour) {
  vec3 c = clamp(linearColour, 0.0, 1.0);
  vec3 low = c * 12.92;
  vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(low, high, step(vec3(0.0031308), c));
}

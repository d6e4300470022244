// The difference view: each pixel of the frame drawn with a side's map against the same pixel
// of the frame drawn with the uncompressed map, per channel, as |shown − reference| × k.
// Both frames hold what the canvas would show (8-bit sRGB values), so a difference of d levels
// out of 255 comes out as min(255, k·d) levels: at k = 16, white means 16 levels or more.
precision highp float;

uniform sampler2D tex_shown;      // unit 3: the frame with each side's map
uniform sampler2D tex_reference;  // unit 4: the frame with the uncompressed map
uniform float u_scale;            // k

out vec4 fragColor;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy); // the targets are the canvas's size: one texel per pixel
  vec3 shown = texelFetch(tex_shown, pixel, 0).rgb;
  vec3 reference = texelFetch(tex_reference, pixel, 0).rgb;
  fragColor = vec4(min(abs(shown - reference) * u_scale, vec3(1.0)), 1.0);
}

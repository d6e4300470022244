// Step 1 — the colour texel alone. Your exercise: read the colour texture.
// The colour texture is bound to texture unit 0; the program set tex_diffuse to 0 once, at start-up.
precision highp float;

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;

out vec4 fragColor;

uniform sampler2D tex_diffuse; // unit 0: the colour texture (sRGB; the sampler decodes it to linear)

#include <srgb>

void main() {
  // TODO: read the colour texel at v_uv from tex_diffuse, instead of this flat stand-in.
  vec3 albedo = vec3(0.6, 0.45, 0.3);
  fragColor = vec4(linearToSrgb(albedo), 1.0);
}

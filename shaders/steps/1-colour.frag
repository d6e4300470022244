// Step 1 — the colour texel alone.
// The colour texture is bound to texture unit 0; the program set tex_diffuse to 0 once, at start-up.
precision highp float;

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;

out vec4 fragColor;

#ifdef SHOW_MISTAKE
// The course text's slip: the shader says tex_image, the program looks up "tex_diffuse".
uniform sampler2D tex_image;
#define COLOUR_TEXTURE tex_image
#else
uniform sampler2D tex_diffuse; // unit 0: the colour texture (sRGB; the sampler decodes it to linear)
#define COLOUR_TEXTURE tex_diffuse
#endif

#include <srgb>

void main() {
  vec3 albedo = texture(COLOUR_TEXTURE, v_uv).rgb;
  fragColor = vec4(linearToSrgb(albedo), 1.0);
}

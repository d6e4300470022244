//@shader.colour.header
//@shader.colour.header
precision highp float;

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;

out vec4 fragColor;

#ifdef SHOW_MISTAKE
//@shader.colour.course-slip
uniform sampler2D tex_image;
#define COLOUR_TEXTURE tex_image
#else
uniform sampler2D tex_diffuse; //@shader.shared.unit-0-colour
#define COLOUR_TEXTURE tex_diffuse
#endif

#include <srgb>

void main() {
  vec3 albedo = texture(COLOUR_TEXTURE, v_uv).rgb;
  fragColor = vec4(linearToSrgb(albedo), 1.0);
}

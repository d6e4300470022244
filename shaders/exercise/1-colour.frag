//@shader.colour.starter.header
//@shader.colour.starter.header
precision highp float;

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;

out vec4 fragColor;

uniform sampler2D tex_diffuse; //@shader.shared.unit-0-colour

#include <srgb>

void main() {
  //@shader.colour.starter.todo
  vec3 albedo = vec3(0.6, 0.45, 0.3);
  fragColor = vec4(linearToSrgb(albedo), 1.0);
}

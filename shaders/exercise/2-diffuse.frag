//@shader.diffuse.starter.header
precision highp float;

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;

out vec4 fragColor;

uniform sampler2D tex_diffuse;  //@shader.shared.unit-0
uniform vec3 u_lightDirection;  //@shader.shared.light-direction
uniform float u_ambient;

#include <srgb>

void main() {
  vec3 albedo = texture(tex_diffuse, v_uv).rgb;
  //@shader.diffuse.starter.todo
  //@shader.diffuse.starter.todo
  float diffuse = 1.0;
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
  fragColor = vec4(linearToSrgb(colour), 1.0);   //@shader.shared.screen-expects-srgb
}

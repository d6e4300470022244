//@shader.tbn.starter.header
precision highp float;

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;

out vec4 fragColor;

uniform sampler2D tex_diffuse;  //@shader.shared.unit-0
uniform sampler2D tex_normals;  //@shader.shared.unit-1
uniform vec3 u_lightDirection;
uniform float u_ambient;

#include <srgb>

void main() {
  vec3 albedo = texture(tex_diffuse, v_uv).rgb;
  vec3 n = texture(tex_normals, v_uv).rgb * 2.0 - 1.0;   //@shader.tbn.starter.not-normalised
  //@shader.tbn.starter.todo
  //@shader.tbn.starter.todo
  //@shader.tbn.starter.todo
  vec3 N = n;
  float diffuse = max(dot(N, u_lightDirection), 0.0);
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
  fragColor = vec4(linearToSrgb(colour), 1.0);
}

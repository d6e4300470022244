//@shader.tbn.header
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
  vec3 N = normalize(v_normal);
  vec3 T = normalize(v_tangent);
#ifdef SHOW_MISTAKE
  vec3 B = cross(T, N);   //@shader.tbn.mistake
#else
  vec3 B = cross(N, T);   //@shader.tbn.along-v
#endif
  mat3 TBN = mat3(T, B, N);
  vec3 n = texture(tex_normals, v_uv).rgb * 2.0 - 1.0;   //@shader.tbn.not-normalised
  N = TBN * n;
  float diffuse = max(dot(N, u_lightDirection), 0.0);
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
  fragColor = vec4(linearToSrgb(colour), 1.0);
}

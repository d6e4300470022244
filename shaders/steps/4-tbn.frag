// Step 4 — tangent space to world space: TBN = mat3(T, B, N) with B = cross(N, T).
precision highp float;

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;

out vec4 fragColor;

uniform sampler2D tex_diffuse;  // unit 0
uniform sampler2D tex_normals;  // unit 1
uniform vec3 u_lightDirection;
uniform float u_ambient;

#include <srgb>

void main() {
  vec3 albedo = texture(tex_diffuse, v_uv).rgb;
  vec3 N = normalize(v_normal);
  vec3 T = normalize(v_tangent);
#ifdef SHOW_MISTAKE
  vec3 B = cross(T, N);   // the factors swapped: B points down the picture, every bump is lit upside down
#else
  vec3 B = cross(N, T);   // along +v, for right-handed UVs
#endif
  mat3 TBN = mat3(T, B, N);
  vec3 n = texture(tex_normals, v_uv).rgb * 2.0 - 1.0;   // not yet normalised: the next step
  N = TBN * n;
  float diffuse = max(dot(N, u_lightDirection), 0.0);
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
  fragColor = vec4(linearToSrgb(colour), 1.0);
}

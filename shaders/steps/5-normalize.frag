// Step 5 — unpack and normalise, as the lesson writes it: N = normalize(texel × 2 − 1), then N = TBN · N.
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
  vec3 B = cross(N, T);
  mat3 TBN = mat3(T, B, N);
  vec3 n = texture(tex_normals, v_uv).rgb * 2.0 - 1.0;   // [0, 1] → [−1, 1]
#ifndef SHOW_MISTAKE
  n = normalize(n);   // 8-bit and DXT1 texels are not unit vectors; filtering shortens them further
#endif
  N = TBN * n;        // TBN is orthonormal: a unit n stays unit, a short one stays short
  float diffuse = max(dot(N, u_lightDirection), 0.0);
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
  fragColor = vec4(linearToSrgb(colour), 1.0);
}

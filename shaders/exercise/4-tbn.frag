// Step 4 — tangent space to world space. Your exercise: build TBN and take the map's normal through it.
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
  vec3 n = texture(tex_normals, v_uv).rgb * 2.0 - 1.0;   // tangent space (not normalised yet: the next step)
  // TODO: N and T arrive from the vertex in world space (renormalise both); B completes the
  // basis; the matrix with columns T, B, N takes n to world space. Until then n is used as it
  // is, as in step 3: right only on the +Z face.
  vec3 N = n;
  float diffuse = max(dot(N, u_lightDirection), 0.0);
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
  fragColor = vec4(linearToSrgb(colour), 1.0);
}

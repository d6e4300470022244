// Step 3 — the normal map read without TBN. Your exercise: take N from the normal map.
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
  // TODO: read N from tex_normals instead: its texels hold [0, 1]; a direction needs [−1, 1],
  // and unit length. (Use it as if it were a world direction: this step shows why that is wrong.)
  vec3 N = normalize(v_normal);
  float diffuse = max(dot(N, u_lightDirection), 0.0);
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
  fragColor = vec4(linearToSrgb(colour), 1.0);
}

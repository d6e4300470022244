// Step 3 — the normal map read without TBN: the texel's normal used as if it were in world space.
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
  // The map stores directions in the face's own frame: x along u, y along v, z out of the face.
  vec3 N = normalize(texture(tex_normals, v_uv).rgb * 2.0 - 1.0);
  // Wrong: this treats them as world directions, which is right only on the +Z face.
  float diffuse = max(dot(N, u_lightDirection), 0.0);
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
  fragColor = vec4(linearToSrgb(colour), 1.0);
}

// Step 6 — the extra objective: DXT1 on the left, Z-stripped DXT1 on the right.
// The right half is compiled with Z_FROM_XY: its map has no blue. Your exercise: rebuild z there.
// With SPECULAR (on when the step opens) a Blinn–Phong highlight is added: DXT1's blocks show in it.
precision highp float;

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;
in vec3 v_worldPosition;

out vec4 fragColor;

uniform sampler2D tex_diffuse;  // unit 0
uniform sampler2D tex_normals;  // unit 1
uniform vec3 u_lightDirection;
uniform float u_ambient;
#ifdef SPECULAR
uniform vec3 u_cameraPosition;  // world space
uniform float u_shininess;      // the highlight's exponent
#endif

#include <srgb>

void main() {
  vec3 albedo = texture(tex_diffuse, v_uv).rgb;
  vec3 N = normalize(v_normal);
  vec3 T = normalize(v_tangent);
  mat3 TBN = mat3(T, cross(N, T), N);
  vec4 texel = texture(tex_normals, v_uv);
#ifdef Z_FROM_XY
  vec2 xy = texel.rg * 2.0 - 1.0;
  // TODO: a unit normal has x² + y² + z² = 1: rebuild z from x and y. (Compression can leave
  // (x, y) just outside the unit circle: mind what a square root does with a negative.)
  vec3 n = vec3(xy, 1.0);
#else
  vec3 n = normalize(texel.rgb * 2.0 - 1.0);
#endif
  N = normalize(TBN * n);
  float diffuse = max(dot(N, u_lightDirection), 0.0);
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
#ifdef SPECULAR
  // The half vector between the light and the eye: every error of the map shows in the highlight.
  vec3 V = normalize(u_cameraPosition - v_worldPosition);
  vec3 H = normalize(u_lightDirection + V);
  float highlight = diffuse > 0.0 ? pow(max(dot(N, H), 0.0), u_shininess) * (u_shininess + 8.0) / 8.0 : 0.0;
  colour += vec3(0.35 * highlight);
#endif
  fragColor = vec4(linearToSrgb(colour), 1.0);
}

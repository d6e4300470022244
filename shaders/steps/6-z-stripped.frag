//@shader.z-stripped.header
//@shader.z-stripped.header
//@shader.z-stripped.header
precision highp float;

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;
in vec3 v_worldPosition;

out vec4 fragColor;

uniform sampler2D tex_diffuse;  //@shader.shared.unit-0
uniform sampler2D tex_normals;  //@shader.shared.unit-1
uniform vec3 u_lightDirection;
uniform float u_ambient;
#ifdef SPECULAR
uniform vec3 u_cameraPosition;  //@shader.shared.world-space
uniform float u_shininess;      //@shader.shared.shininess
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
#ifdef SHOW_MISTAKE
  vec3 n = vec3(xy, sqrt(1.0 - dot(xy, xy)));            //@shader.z-stripped.mistake
#else
  vec3 n = vec3(xy, sqrt(max(0.0, 1.0 - dot(xy, xy))));  //@shader.z-stripped.clamped
#endif
#else
  vec3 n = normalize(texel.rgb * 2.0 - 1.0);
#endif
  N = normalize(TBN * n);
  float diffuse = max(dot(N, u_lightDirection), 0.0);
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
#ifdef SPECULAR
  //@shader.z-stripped.half-vector
  //@shader.z-stripped.half-vector
  //@shader.z-stripped.half-vector
  vec3 V = normalize(u_cameraPosition - v_worldPosition);
  vec3 H = normalize(u_lightDirection + V);
  float highlight = diffuse > 0.0 ? pow(max(dot(N, H), 0.0), u_shininess) * (u_shininess + 8.0) / 8.0 : 0.0;
  colour += vec3(0.35 * highlight);
#endif
  fragColor = vec4(linearToSrgb(colour), 1.0);
}

// Step 2 — diffuse light with the vertex normal. Your exercise: colour × (ambient + max(N·L, 0)).
precision highp float;

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_tangent;

out vec4 fragColor;

uniform sampler2D tex_diffuse;  // unit 0
uniform vec3 u_lightDirection;  // world space, unit, towards the light
uniform float u_ambient;

#include <srgb>

void main() {
  vec3 albedo = texture(tex_diffuse, v_uv).rgb;
  // TODO: N is the vertex normal (interpolation shortens it: renormalise it), and the light on
  // the surface is max(N·L, 0). Until then every pixel gets the full light.
  float diffuse = 1.0;
  vec3 colour = albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
  fragColor = vec4(linearToSrgb(colour), 1.0);   // the screen expects sRGB
}

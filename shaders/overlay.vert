// The tangent-frame overlay: one line from each vertex (or face centre) along T, B and N,
// each transformed the way the lesson's shader transforms it.
precision highp float;

in vec3 a_position;
in vec3 a_direction;
in vec3 a_colour;
in float a_kind; //  0: T, 1: B, 2: N
in float a_end;  //  0 at the vertex, 1 at the tip

uniform mat4 u_model;
uniform mat4 u_viewProjection;
uniform mat3 u_normalMatrix;   // mat3(model) itself when the scene uses the lesson's transform
uniform float u_length;        // world units

out vec3 v_colour;

#include <safe_math>

void main() {
  vec3 base = (u_model * vec4(a_position, 1.0)).xyz;
  vec3 direction = a_kind > 1.5 ? u_normalMatrix * a_direction : mat3(u_model) * a_direction;
  vec3 tip = base + safeNormalize(direction, vec3(0.0)) * u_length * a_end;
  v_colour = a_colour;
  gl_Position = u_viewProjection * vec4(tip, 1.0);
}

// The lesson's vertex shader: position to clip space; T and N to world orientation.
// Attribute locations are bound by the program from src/mesh/vertex-layout.ts.
precision highp float;

in vec3 a_position;
in vec2 a_uv;
in vec3 a_normal;
in vec3 a_tangent;

uniform mat4 u_model;
uniform mat4 u_viewProjection;

out vec2 v_uv;
out vec3 v_normal;
out vec3 v_tangent;

void main() {
  // As in the lesson: mat3(model) turns T and N with the model. That is right only for
  // rotations and uniform scale; a non-uniform scale needs the inverse transpose for N.
  mat3 model3x3 = mat3(u_model);
  v_normal = model3x3 * a_normal;
  v_tangent = model3x3 * a_tangent;
  v_uv = a_uv;
  gl_Position = u_viewProjection * u_model * vec4(a_position, 1.0);
}

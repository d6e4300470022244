// The lesson's vertex shader: position to clip space; T and N to world orientation.
// Attribute locations are bound by the program from src/mesh/vertex-layout.ts.
precision highp float;

in vec3 a_position;
in vec2 a_uv;
in vec3 a_normal;
// xyz: the tangent; w: the handedness sign (−1 where UVs are mirrored). The lesson's cube
// gives only xyz, and an attribute with fewer components reads w = 1.
in vec4 a_tangent;

uniform mat4 u_model;
uniform mat4 u_viewProjection;
#ifdef NORMAL_MATRIX
uniform mat3 u_normalMatrix; // inverse transpose of the model's 3×3
#endif

out vec2 v_uv;
out vec3 v_normal;
out vec3 v_tangent;
out float v_bitangentSign;
out vec3 v_worldPosition; // for the tangent frame from screen-space derivatives
#ifdef GBUFFER
out vec3 v_objectNormal;  // the accuracy measurement: which face, before any model transform
#endif

void main() {
  mat3 model3x3 = mat3(u_model);
#ifdef NORMAL_MATRIX
  // Normals are not directions along the surface but perpendicular to it: under a non-uniform
  // scale they transform with the inverse transpose. T lies in the surface and goes with the model.
  v_normal = u_normalMatrix * a_normal;
#else
  // As in the lesson: mat3(model). Right only for rotations and uniform scale.
  v_normal = model3x3 * a_normal;
#endif
  v_tangent = model3x3 * a_tangent.xyz;
  v_bitangentSign = a_tangent.w < 0.0 ? -1.0 : 1.0;
  v_uv = a_uv;
#ifdef GBUFFER
  v_objectNormal = a_normal;
#endif
  vec4 world = u_model * vec4(a_position, 1.0);
  v_worldPosition = world.xyz;
  gl_Position = u_viewProjection * world;
}

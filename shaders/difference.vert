// The difference view's one triangle over the whole target: three corners from gl_VertexID,
// no attribute, clipped to the canvas (−1…3 covers −1…1).
precision highp float;

void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1)) - 1.0;
  gl_Position = vec4(corner, 0.0, 1.0);
}

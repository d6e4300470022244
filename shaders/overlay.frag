// The overlay's colour: T red, B green (darker where the handedness is −1), N blue.
precision highp float;

in vec3 v_colour;
out vec4 fragColor;

void main() {
  fragColor = vec4(v_colour, 1.0);
}

/**
 * A texture decoded by the GPU itself, for the formats the lesson has no CPU decoder for (ASTC,
 * BC7 of other modes than 6): level 0 drawn texel for texel (texelFetch at gl_FragCoord, no
 * filtering) into an RGBA32F target (src/gl/float-target.ts) and read back. The values are the
 * GPU's own decode, unrounded; rows come back in the order the texture holds them (row 0, the
 * first row uploaded, first). Loaded only when someone brings such a file.
 */
import { readFloatTarget } from './float-target';

const VERTEX = `#version 300 es
void main() {
  // One triangle over the whole target: (−1, −1), (3, −1), (−1, 3).
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}`;

const FRAGMENT = `#version 300 es
precision highp float;
uniform highp sampler2D map;
out vec4 colour;
void main() {
  colour = texelFetch(map, ivec2(gl_FragCoord.xy), 0);
}`;

function compile(gl: WebGL2RenderingContext, type: GLenum, source: string): WebGLShader {
  const shader = gl.createShader(type);
  if (!shader) throw new Error('createShader returned null (is the context lost?)');
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
    const log = gl.getShaderInfoLog(shader) ?? '';
    gl.deleteShader(shader);
    throw new Error(`The GPU decoder's shader does not compile: ${log}`);
  }
  return shader;
}

/** Level 0 of `texture` (width × height) as the GPU decodes it: RGBA floats 0..1, rows as stored. */
export function decodeTextureOnGPU(gl: WebGL2RenderingContext, texture: WebGLTexture, width: number, height: number): Float32Array {
  const vertex = compile(gl, gl.VERTEX_SHADER, VERTEX);
  let fragment: WebGLShader | null = null;
  const program = gl.createProgram();
  const vao = gl.createVertexArray();
  try {
    fragment = compile(gl, gl.FRAGMENT_SHADER, FRAGMENT);
    gl.attachShader(program, vertex);
    gl.attachShader(program, fragment);
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS))
      throw new Error(`The GPU decoder's program does not link: ${gl.getProgramInfoLog(program) ?? ''}`);
    return readFloatTarget(gl, width, height, () => {
      gl.viewport(0, 0, width, height);
      gl.disable(gl.SCISSOR_TEST);
      gl.disable(gl.DEPTH_TEST);
      gl.disable(gl.BLEND);
      gl.useProgram(program);
      gl.bindVertexArray(vao);
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.uniform1i(gl.getUniformLocation(program, 'map'), 0);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      const error = gl.getError();
      if (error !== gl.NO_ERROR) throw new Error(`GL error ${error} while the GPU decoded the texture.`);
    });
  } finally {
    gl.bindVertexArray(null);
    gl.useProgram(null);
    gl.deleteVertexArray(vao);
    gl.deleteProgram(program);
    gl.deleteShader(vertex);
    if (fragment) gl.deleteShader(fragment);
  }
}

/** GPU-decoded floats as RGBA8, rows top first: what the lesson's statistics and error pictures take. */
export function toRGBA8TopDown(decoded: Float32Array, width: number, height: number, rowsTopDown: boolean): Uint8Array {
  const out = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    const from = (rowsTopDown ? y : height - 1 - y) * width * 4;
    for (let i = 0; i < width * 4; i++) out[y * width * 4 + i] = Math.min(255, Math.max(0, Math.round(decoded[from + i] * 255)));
  }
  return out;
}

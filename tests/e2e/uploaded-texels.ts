/**
 * Level 0 of a texture the page uploaded, read back from the GPU: what the GPU decoded of it (the
 * ASTC and BC7 checks compare it with astcenc's decode and with ours).
 */
import type { Page } from '@playwright/test';

/**
 * Level 0 of the texture the page uploaded for `format`, drawn texel for texel (texelFetch) into
 * an RGBA8 framebuffer on the page's own context and read back: rows in the order the texture
 * holds them (row 0 first).
 */
export async function uploadedTexels(
  page: Page,
  format: string,
): Promise<{ width: number; height: number; rgba: number[]; path: string; internalFormat: string }> {
  return page.evaluate((format) => {
    const lab = window.normalMapLab!;
    const answer = lab.renderer.offscreen.lend((gpu, source) => {
      const pass = {
        from: 0,
        tangents: 'own' as const,
        to: 1,
        format: format as 'astc',
        reads: { colour: false, normalMap: true, errorImage: false },
        defines: {},
        uniforms: [],
      };
      const texture = gpu.textures.forPasses([pass], source)?.[0].normalMap;
      const image = source.normalMap(format as 'astc');
      if (!texture || !image) throw new Error(`No ${format} texture on the GPU.`);
      const { width, height } = image;
      const gl = gpu.gl;
      const shader = (type: number, text: string) => {
        const s = gl.createShader(type)!;
        gl.shaderSource(s, text);
        gl.compileShader(s);
        return s;
      };
      const program = gl.createProgram();
      gl.attachShader(
        program,
        shader(
          gl.VERTEX_SHADER,
          '#version 300 es\nvoid main() { vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }',
        ),
      );
      gl.attachShader(
        program,
        shader(
          gl.FRAGMENT_SHADER,
          '#version 300 es\nprecision highp float; uniform highp sampler2D map; out vec4 colour; void main() { colour = texelFetch(map, ivec2(gl_FragCoord.xy), 0); }',
        ),
      );
      gl.linkProgram(program);
      const target = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, target);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, width, height);
      const framebuffer = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
      gl.viewport(0, 0, width, height);
      gl.disable(gl.SCISSOR_TEST);
      gl.disable(gl.DEPTH_TEST);
      gl.useProgram(program);
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, texture.texture);
      gl.uniform1i(gl.getUniformLocation(program, 'map'), 0);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      const rgba = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, rgba);
      const error = gl.getError();
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.deleteFramebuffer(framebuffer);
      gl.deleteTexture(target);
      gl.deleteProgram(program);
      if (error !== gl.NO_ERROR) throw new Error(`GL error ${error}`);
      return { width, height, rgba: Array.from(rgba), path: texture.path, internalFormat: texture.internalFormat };
    });
    lab.renderer.requestFrame(); // the borrowed state is the renderer's to set again
    if (!answer) throw new Error('No context.');
    return answer;
  }, format);
}

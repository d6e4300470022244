/**
 * Draws into a framebuffer of its own (a colour texture and a depth buffer) and reads back what
 * was drawn, never touching the canvas: RGBA32F for checks that must see NaN and Infinity, which
 * an 8-bit canvas clamps away (needs EXT_color_buffer_float), RGBA8 for views that want the bytes
 * the canvas would show (the loupe). Everything it creates, it deletes.
 */
type Rect = { x: number; y: number; width: number; height: number };

function drawOffscreen<T>(
  gl: WebGL2RenderingContext,
  internalFormat: GLenum,
  size: { width: number; height: number },
  draw: () => void,
  read: () => T,
): T {
  const colour = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, colour);
  gl.texStorage2D(gl.TEXTURE_2D, 1, internalFormat, size.width, size.height);
  const depth = gl.createRenderbuffer();
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, size.width, size.height);
  const framebuffer = gl.createFramebuffer();
  try {
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, colour, 0);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error('The off-screen framebuffer is incomplete.');
    draw();
    return read();
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.deleteFramebuffer(framebuffer);
    gl.deleteRenderbuffer(depth);
    gl.deleteTexture(colour);
  }
}

/** Every pixel of a frame drawn into RGBA32F, rows bottom first. */
export function readFloatTarget(gl: WebGL2RenderingContext, width: number, height: number, draw: () => void): Float32Array {
  if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('This GPU cannot render to a float target (EXT_color_buffer_float).');
  return drawOffscreen(gl, gl.RGBA32F, { width, height }, draw, () => {
    const data = new Float32Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, data);
    return data;
  });
}

/** One rectangle of a frame drawn into RGBA8 of `size`, rows bottom first as GL gives them. */
export function readColourRegion(
  gl: WebGL2RenderingContext,
  size: { width: number; height: number },
  rect: Rect,
  draw: () => void,
): Uint8Array {
  return drawOffscreen(gl, gl.RGBA8, size, draw, () => {
    const data = new Uint8Array(rect.width * rect.height * 4);
    gl.readPixels(rect.x, rect.y, rect.width, rect.height, gl.RGBA, gl.UNSIGNED_BYTE, data);
    return data;
  });
}

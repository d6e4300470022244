/**
 * The difference view on the GPU: the scene drawn twice into targets of the canvas's size, once
 * with each side's map and once with the uncompressed map (src/scene/scene.ts, planDifference,
 * says why the shaded colour is what is compared), then |shown − reference| × k into whatever
 * framebuffer was bound: the canvas, or the loupe's off-screen frame. Everything here is made
 * the first time the view is on, and only then; this module (and its shaders) is loaded then too,
 * never in the first load (src/scene/gpu-resources.ts). dispose() is safe to call twice.
 */
import differenceFragment from '../../shaders/difference.frag?raw';
import differenceVertex from '../../shaders/difference.vert?raw';
import { buildProgram, type BuiltProgram } from '../gl/program';
import { composeShader } from '../shader/compose';
import { CHUNKS, type ShaderFile } from '../shader/lesson-shaders';

const DIFFERENCE_VERTEX: ShaderFile = { name: 'difference.vert', source: differenceVertex };
const DIFFERENCE_FRAGMENT: ShaderFile = { name: 'difference.frag', source: differenceFragment };

type Unit = 'shown' | 'reference';

interface Targets {
  width: number;
  height: number;
  colours: [WebGLTexture, WebGLTexture];
  depth: WebGLRenderbuffer;
  framebuffers: [WebGLFramebuffer, WebGLFramebuffer];
}

export class DifferenceView {
  private program: BuiltProgram | null = null;
  /** An empty vertex array: the triangle's corners come from gl_VertexID. */
  private vao: WebGLVertexArrayObject | null = null;
  private targets: Targets | null = null;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    /** The texture unit each frame is read from (src/scene/gpu-resources.ts, UNITS). */
    private readonly units: Readonly<Record<Unit, number>>,
  ) {}

  /**
   * Draws `shown` and `reference` (each draws a whole frame into the bound framebuffer) into
   * targets of `size`, then their difference × `scale` into the framebuffer bound at the call.
   */
  draw(size: { width: number; height: number }, scale: number, shown: () => void, reference: () => void): void {
    const { gl } = this;
    const target = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
    const targets = this.targetsOf(size);
    try {
      gl.bindFramebuffer(gl.FRAMEBUFFER, targets.framebuffers[0]);
      shown();
      gl.bindFramebuffer(gl.FRAMEBUFFER, targets.framebuffers[1]);
      reference();
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, target);
    }
    const program = this.programOf();
    gl.viewport(0, 0, size.width, size.height);
    gl.disable(gl.SCISSOR_TEST);
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.CULL_FACE);
    gl.useProgram(program.program);
    gl.uniform1f(program.uniforms.get('u_scale') ?? null, scale);
    this.bind('shown', targets.colours[0]);
    this.bind('reference', targets.colours[1]);
    gl.bindVertexArray(this.vao);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindVertexArray(null);
    // Unbound at once: a texture still bound while it is a framebuffer's target is a feedback loop waiting to happen.
    this.bind('shown', null);
    this.bind('reference', null);
    gl.enable(gl.DEPTH_TEST);
  }

  dispose(): void {
    const { gl } = this;
    if (this.program) gl.deleteProgram(this.program.program);
    gl.deleteVertexArray(this.vao);
    this.freeTargets();
    this.program = null;
    this.vao = null;
  }

  /** Our own shaders: a failure here is a bug, and throws. */
  private programOf(): BuiltProgram {
    if (this.program) return this.program;
    const { gl } = this;
    const program = buildProgram(gl, {
      vertex: composeShader({ name: DIFFERENCE_VERTEX.name, source: DIFFERENCE_VERTEX.source, chunks: CHUNKS }),
      fragment: composeShader({ name: DIFFERENCE_FRAGMENT.name, source: DIFFERENCE_FRAGMENT.source, chunks: CHUNKS }),
      attributeLocations: {},
    });
    gl.useProgram(program.program);
    gl.uniform1i(program.uniforms.get('tex_shown') ?? null, this.units.shown);
    gl.uniform1i(program.uniforms.get('tex_reference') ?? null, this.units.reference);
    this.vao = gl.createVertexArray();
    this.program = program;
    return program;
  }

  /** Two RGBA8 colour targets sharing one depth buffer (they are drawn one after the other), remade when the size changes. */
  private targetsOf(size: { width: number; height: number }): Targets {
    if (this.targets && this.targets.width === size.width && this.targets.height === size.height) return this.targets;
    this.freeTargets();
    const { gl } = this;
    const colour = () => {
      const texture = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, size.width, size.height);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.bindTexture(gl.TEXTURE_2D, null);
      return texture;
    };
    const colours: [WebGLTexture, WebGLTexture] = [colour(), colour()];
    const depth = gl.createRenderbuffer();
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, size.width, size.height);
    const framebuffer = (texture: WebGLTexture) => {
      const made = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, made);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
      return made;
    };
    const previous = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
    const framebuffers: [WebGLFramebuffer, WebGLFramebuffer] = [framebuffer(colours[0]), framebuffer(colours[1])];
    const complete = gl.checkFramebufferStatus(gl.FRAMEBUFFER) === gl.FRAMEBUFFER_COMPLETE;
    gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
    this.targets = { width: size.width, height: size.height, colours, depth, framebuffers };
    if (!complete) {
      this.freeTargets();
      throw new Error('The difference view’s off-screen framebuffer is incomplete.');
    }
    return this.targets;
  }

  private bind(unit: Unit, texture: WebGLTexture | null): void {
    this.gl.activeTexture(this.gl.TEXTURE0 + this.units[unit]);
    this.gl.bindTexture(this.gl.TEXTURE_2D, texture);
  }

  private freeTargets(): void {
    const targets = this.targets;
    if (!targets) return;
    const { gl } = this;
    for (const framebuffer of targets.framebuffers) gl.deleteFramebuffer(framebuffer);
    for (const texture of targets.colours) gl.deleteTexture(texture);
    gl.deleteRenderbuffer(targets.depth);
    this.targets = null;
  }
}

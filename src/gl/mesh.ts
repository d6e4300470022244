/**
 * A mesh on the GPU: one interleaved vertex buffer, one index buffer, one VAO, and a
 * vertexAttribPointer per attribute of its vertex type (the lesson's, or the general one).
 */
import type { VertexLayout } from '../mesh/vertex-layout';

export class GpuMesh {
  private vao: WebGLVertexArrayObject | null;
  private vertexBuffer: WebGLBuffer | null;
  private indexBuffer: WebGLBuffer | null;
  readonly indexCount: number;

  private readonly indexType: number;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    vertices: Float32Array,
    indices: Uint16Array | Uint32Array,
    layout: VertexLayout,
  ) {
    this.indexCount = indices.length;
    this.indexType = indices instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
    this.vao = gl.createVertexArray();
    this.vertexBuffer = gl.createBuffer();
    this.indexBuffer = gl.createBuffer();
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.vertexBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, vertices, gl.STATIC_DRAW);
    for (const attribute of layout.attributes) {
      gl.enableVertexAttribArray(attribute.location);
      gl.vertexAttribPointer(attribute.location, attribute.size, gl.FLOAT, false, layout.stride, attribute.offset);
    }
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.indexBuffer); // recorded in the VAO
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STATIC_DRAW);
    gl.bindVertexArray(null);
  }

  draw(mode: number = this.gl.TRIANGLES): void {
    const gl = this.gl;
    gl.bindVertexArray(this.vao);
    gl.drawElements(mode, this.indexCount, this.indexType, 0);
    gl.bindVertexArray(null);
  }

  /** Safe to call twice, and after the context is lost (deleting dead objects is a no-op). */
  dispose(): void {
    this.gl.deleteVertexArray(this.vao);
    this.gl.deleteBuffer(this.vertexBuffer);
    this.gl.deleteBuffer(this.indexBuffer);
    this.vao = this.vertexBuffer = this.indexBuffer = null;
  }
}

/**
 * The tangent-frame overlay: T, B and N as line segments at each vertex or triangle centre,
 * transformed the way the mesh's shader transforms them. It owns its program (built the first
 * time the overlay is on) and borrows the line buffers from the GeometryCache.
 */
import { mat3, type mat4 } from 'gl-matrix';
import { OVERLAY_ATTRIBUTES } from '../gl/overlay';
import { buildProgram, type BuiltProgram } from '../gl/program';
import { composeShader } from '../shader/compose';
import { CHUNKS, OVERLAY_FRAGMENT, OVERLAY_VERTEX } from '../shader/lesson-shaders';
import type { GeometryCache } from './geometry-cache';
import { normalMatrixOf, type DrawItem } from './meshes';
import type { OverlayOptions } from './scene';

export class OverlayRenderer {
  private program: BuiltProgram | null = null;
  private readonly normalMatrix = mat3.create();

  constructor(private readonly gl: WebGL2RenderingContext, private readonly geometries: GeometryCache) {}

  /** Draws over the bound framebuffer; `inverseTranspose` as the mesh's shader does (NORMAL_MATRIX), else mat3(model). */
  draw(items: readonly DrawItem[], options: OverlayOptions, viewProjection: mat4, inverseTranspose: boolean): void {
    const { gl } = this;
    // Our own shaders: a failure here is a bug, and throws.
    this.program ??= buildProgram(gl, {
      vertex: composeShader({ name: OVERLAY_VERTEX.name, source: OVERLAY_VERTEX.source, chunks: CHUNKS }),
      fragment: composeShader({ name: OVERLAY_FRAGMENT.name, source: OVERLAY_FRAGMENT.source, chunks: CHUNKS }),
      attributeLocations: Object.fromEntries(OVERLAY_ATTRIBUTES.map((a) => [a.name, a.location])),
    });
    const u = this.program.uniforms;
    gl.useProgram(this.program.program);
    gl.uniformMatrix4fv(u.get('u_viewProjection') ?? null, false, viewProjection);
    gl.uniform1f(u.get('u_length') ?? null, options.length);
    if (options.onTop) gl.disable(gl.DEPTH_TEST);
    for (const item of items) {
      gl.uniformMatrix4fv(u.get('u_model') ?? null, false, item.model);
      const normal = inverseTranspose ? normalMatrixOf(this.normalMatrix, item.model) : mat3.fromMat4(this.normalMatrix, item.model);
      gl.uniformMatrix3fv(u.get('u_normalMatrix') ?? null, false, normal);
      this.geometries.overlay(item.geometry, options.at).draw();
    }
    gl.enable(gl.DEPTH_TEST);
  }

  /** Safe to call twice. */
  dispose(): void {
    if (this.program) this.gl.deleteProgram(this.program.program);
    this.program = null;
  }
}

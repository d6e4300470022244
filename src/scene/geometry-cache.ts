/**
 * The GPU side of the scene's geometry: a GpuMesh per Geometry, and, only once the overlay
 * effect is on, its line buffers (per anchor) and the overlay's program. Everything is created
 * on first use and owned here; dispose() frees it all.
 */
import { GpuMesh } from '../gl/mesh';
import { GpuOverlay, OVERLAY_ATTRIBUTES, overlayLines, type OverlayAnchor } from '../gl/overlay';
import { buildProgram, type BuiltProgram } from '../gl/program';
import { composeShader } from '../shader/compose';
import { CHUNKS, OVERLAY_FRAGMENT, OVERLAY_VERTEX } from '../shader/lesson-shaders';
import type { Geometry } from './meshes';

export class GeometryCache {
  private readonly meshes = new Map<Geometry, GpuMesh>();
  private readonly overlays = new Map<Geometry, Map<OverlayAnchor, GpuOverlay>>();
  private program: BuiltProgram | null = null;

  constructor(private readonly gl: WebGL2RenderingContext) {}

  mesh(geometry: Geometry): GpuMesh {
    let mesh = this.meshes.get(geometry);
    if (!mesh) {
      mesh = new GpuMesh(this.gl, geometry.vertices, geometry.indices, geometry.layout);
      this.meshes.set(geometry, mesh);
    }
    return mesh;
  }

  overlay(geometry: Geometry, anchor: OverlayAnchor): GpuOverlay {
    let byAnchor = this.overlays.get(geometry);
    if (!byAnchor) this.overlays.set(geometry, (byAnchor = new Map()));
    let overlay = byAnchor.get(anchor);
    if (!overlay) {
      overlay = new GpuOverlay(this.gl, overlayLines(geometry, anchor));
      byAnchor.set(anchor, overlay);
    }
    return overlay;
  }

  /** The overlay's program; our own shaders, so a failure here is a bug and throws. */
  overlayProgram(): BuiltProgram {
    this.program ??= buildProgram(this.gl, {
      vertex: composeShader({ name: OVERLAY_VERTEX.name, source: OVERLAY_VERTEX.source, chunks: CHUNKS }),
      fragment: composeShader({ name: OVERLAY_FRAGMENT.name, source: OVERLAY_FRAGMENT.source, chunks: CHUNKS }),
      attributeLocations: Object.fromEntries(OVERLAY_ATTRIBUTES.map((a) => [a.name, a.location])),
    });
    return this.program;
  }

  /** Safe to call twice. */
  dispose(): void {
    for (const mesh of this.meshes.values()) mesh.dispose();
    for (const byAnchor of this.overlays.values()) for (const overlay of byAnchor.values()) overlay.dispose();
    if (this.program) this.gl.deleteProgram(this.program.program);
    this.meshes.clear();
    this.overlays.clear();
    this.program = null;
  }
}

/**
 * A mesh ready for the GPU: its interleaved vertices in a layout, its indices, and the tangent
 * frames per vertex that the overlay draws.
 */
import type { TangentMesh } from './tangents';
import type { VertexLayout } from './vertex-layout';

export interface Geometry {
  vertices: Float32Array;
  layout: VertexLayout;
  indices: Uint16Array | Uint32Array;
  /** The frames per vertex, for the overlay: xyz normals, xyzw tangents. */
  frames: Pick<TangentMesh, 'positions' | 'normals' | 'tangents' | 'indices'>;
}

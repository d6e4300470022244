/**
 * The lesson's tangent frame, per face: N and T from three corners of each quad.
 *
 * For corners p0, p1, p2 with UVs w0, w1, w2:
 *   e1 = p1 − p0, e2 = p2 − p0, Δ1 = w1 − w0, Δ2 = w2 − w0
 *   N  = normalize(e1 × e2)
 *   T  = normalize(f · (Δ2.v · e1 − Δ1.v · e2)),  f = 1 / (Δ1.u · Δ2.v − Δ2.u · Δ1.v)
 * T solves e1 = Δ1.u·T + Δ1.v·B, e2 = Δ2.u·T + Δ2.v·B for T: the direction in which u grows.
 * Because no corner is shared with another face, all four corners of a face get the same T and N.
 *
 * The lesson's code would divide by zero when a face's UVs are degenerate (f = 1/0) and
 * produce NaN; here such a face gets a tangent perpendicular to N instead, chosen from the
 * face's first edge, so nothing downstream ever sees a NaN.
 */
import type { Cube } from './cube';

export interface FaceFrames {
  /** Per vertex, vec3: the face's unit normal. */
  normals: Float32Array;
  /** Per vertex, vec3: the face's unit tangent. */
  tangents: Float32Array;
}

/** Smallest |det| of the UV edges that still defines a tangent (UV units²). */
const MIN_UV_AREA = 1e-12;

export function computeFaceFrames(mesh: Pick<Cube, 'positions' | 'uvs'>, verticesPerFace = 4): FaceFrames {
  const { positions, uvs } = mesh;
  const vertexCount = positions.length / 3;
  const normals = new Float32Array(vertexCount * 3);
  const tangents = new Float32Array(vertexCount * 3);
  for (let first = 0; first + verticesPerFace <= vertexCount; first += verticesPerFace) {
    const [i0, i1, i2] = [first, first + 1, first + 2];
    const e1 = sub3(positions, i1, i0);
    const e2 = sub3(positions, i2, i0);
    const du1 = uvs[2 * i1] - uvs[2 * i0],
      dv1 = uvs[2 * i1 + 1] - uvs[2 * i0 + 1];
    const du2 = uvs[2 * i2] - uvs[2 * i0],
      dv2 = uvs[2 * i2 + 1] - uvs[2 * i0 + 1];
    const n = normalize3(cross3(e1, e2), [0, 0, 1]);
    const det = du1 * dv2 - du2 * dv1;
    let t: number[];
    if (Math.abs(det) > MIN_UV_AREA) {
      const f = 1 / det;
      t = [0, 1, 2].map((c) => f * (dv2 * e1[c] - dv1 * e2[c]));
    } else {
      t = e1; // degenerate UVs: any direction in the face's plane is as good as another
    }
    // Gram–Schmidt against N, so T ⟂ N holds even when rounding or skewed UVs bend it.
    const tn = t[0] * n[0] + t[1] * n[1] + t[2] * n[2];
    t = normalize3([t[0] - tn * n[0], t[1] - tn * n[1], t[2] - tn * n[2]], anyPerpendicular(n));
    for (let v = first; v < first + verticesPerFace; v++) {
      normals.set(n, 3 * v);
      tangents.set(t, 3 * v);
    }
  }
  return { normals, tangents };
}

function sub3(p: Float32Array, a: number, b: number): number[] {
  return [p[3 * a] - p[3 * b], p[3 * a + 1] - p[3 * b + 1], p[3 * a + 2] - p[3 * b + 2]];
}

function cross3(a: number[], b: number[]): number[] {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** The unit vector along v, or `fallback` when v has no usable direction. */
function normalize3(v: number[], fallback: number[]): number[] {
  const length = Math.hypot(v[0], v[1], v[2]);
  if (!(length > 1e-30) || !Number.isFinite(length)) return fallback;
  return [v[0] / length, v[1] / length, v[2] / length];
}

/** A unit vector perpendicular to unit n. */
function anyPerpendicular(n: number[]): number[] {
  const axis = Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  return normalize3(cross3(axis, n), [1, 0, 0]);
}

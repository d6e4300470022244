/**
 * General per-vertex tangents, for meshes that share vertices between triangles (spheres,
 * knots, anything an artist exports), where the lesson's per-face formula no longer suffices.
 *
 * For each triangle, the lesson's T (and B) from its edges and UV deltas; then per vertex:
 * 1. each triangle's T and B are accumulated with the triangle's angle at that corner as the
 *    weight (so a vertex's frame does not depend on how finely its neighbourhood is split);
 * 2. Gram–Schmidt against the vertex normal: T = normalize(T − N (N·T));
 * 3. the handedness w = sign((N × T) · B): −1 where the UVs are mirrored. Shaders then build
 *    B = w · cross(N, T).
 * A vertex shared by triangles of both handedness (where mirrored UVs meet) is split in two,
 * one copy per side, so neither side's frame is averaged into nonsense.
 *
 * Nothing here may produce NaN or Infinity, whatever the input: triangles whose positions or
 * UVs are degenerate, non-finite or zero-area contribute nothing; a vertex left with no
 * usable tangent (or a normal of zero length) gets the documented fallback: a normal from its
 * triangles or +Z, and a tangent from `perpendicular`, w = +1. Scale never matters: every
 * direction is rescaled by its largest component before it is normalised, so 1e−20 and 1e20
 * behave like 1.
 */

export interface Mesh {
  positions: Float32Array;
  normals: Float32Array;
  uvs: Float32Array;
  indices?: Uint32Array;
}

export interface TangentMesh extends Required<Mesh> {
  /** xyzw per vertex; xyz unit and ⟂ normal, w = ±1. */
  tangents: Float32Array;
}

type Vec3 = [number, number, number];

/** v / |v|, computed without overflow or underflow; null when v has no direction. */
export function safeNormalize(x: number, y: number, z: number): Vec3 | null {
  if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) return null;
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (!(m > 0)) return null;
  const a = x / m, b = y / m, c = z / m;
  const length = Math.sqrt(a * a + b * b + c * c);
  return [a / length, b / length, c / length];
}

/**
 * A unit vector perpendicular to unit n, continuous except where n.z = −1 (Duff et al., "Building
 * an Orthonormal Basis, Revisited", JCGT 2017): the fallback tangent.
 */
export function perpendicular(n: Vec3): Vec3 {
  const sign = n[2] >= 0 ? 1 : -1;
  const a = -1 / (sign + n[2]);
  const b = n[0] * n[1] * a;
  return [1 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]];
}

/** Angle at corner p of triangle (p, q, r), radians; 0 when an edge has no length. */
function cornerAngle(p: Vec3, q: Vec3, r: Vec3): number {
  const u = safeNormalize(q[0] - p[0], q[1] - p[1], q[2] - p[2]);
  const v = safeNormalize(r[0] - p[0], r[1] - p[1], r[2] - p[2]);
  if (!u || !v) return 0;
  return Math.acos(Math.min(1, Math.max(-1, u[0] * v[0] + u[1] * v[1] + u[2] * v[2])));
}

const at3 = (a: ArrayLike<number>, i: number): Vec3 => [a[3 * i], a[3 * i + 1], a[3 * i + 2]];

interface TriangleFrame {
  tangent: Vec3;
  bitangent: Vec3;
  /** +1 for right-handed UVs, −1 for mirrored, 0 when the triangle gives no frame. */
  handedness: number;
}

/** The lesson's formula for one triangle, guarded; directions only (unnormalised is fine). */
function triangleFrame(p0: Vec3, p1: Vec3, p2: Vec3, w0: [number, number], w1: [number, number], w2: [number, number]): TriangleFrame {
  const none: TriangleFrame = { tangent: [0, 0, 0], bitangent: [0, 0, 0], handedness: 0 };
  // Rescale positions and UVs so that products neither overflow nor underflow.
  const e1 = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
  const e2 = [p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]];
  const ps = Math.max(...e1.map(Math.abs), ...e2.map(Math.abs));
  const du1 = w1[0] - w0[0], dv1 = w1[1] - w0[1], du2 = w2[0] - w0[0], dv2 = w2[1] - w0[1];
  const us = Math.max(Math.abs(du1), Math.abs(dv1), Math.abs(du2), Math.abs(dv2));
  if (!(ps > 0) || !(us > 0) || !Number.isFinite(ps) || !Number.isFinite(us)) return none;
  const a1 = du1 / us, b1 = dv1 / us, a2 = du2 / us, b2 = dv2 / us;
  const det = a1 * b2 - a2 * b1;
  // Relative test: the UV triangle's area against the lengths of its sides.
  if (!(Math.abs(det) > 1e-9 * (Math.abs(a1 * b2) + Math.abs(a2 * b1)))) return none;
  const f = 1 / det;
  const tangent = [0, 1, 2].map((c) => f * (b2 * (e1[c] / ps) - b1 * (e2[c] / ps))) as Vec3;
  const bitangent = [0, 1, 2].map((c) => f * (a1 * (e2[c] / ps) - a2 * (e1[c] / ps))) as Vec3;
  if (!tangent.every(Number.isFinite) || !bitangent.every(Number.isFinite)) return none;
  return { tangent, bitangent, handedness: det > 0 ? 1 : -1 };
}

export function generateTangents(mesh: Mesh): TangentMesh {
  const vertexCount = Math.floor(mesh.positions.length / 3);
  const indices = mesh.indices ?? Uint32Array.from({ length: vertexCount - (vertexCount % 3) }, (_, i) => i);
  const triangleCount = Math.floor(indices.length / 3);
  const uv = (i: number): [number, number] => [mesh.uvs[2 * i] ?? NaN, mesh.uvs[2 * i + 1] ?? NaN];

  // 1. Per triangle: its frame, and the geometric normal for vertices whose own normal is unusable.
  const frames: TriangleFrame[] = [];
  const geometric: Array<Vec3 | null> = [];
  for (let t = 0; t < triangleCount; t++) {
    const [i0, i1, i2] = [indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]];
    const valid = i0 < vertexCount && i1 < vertexCount && i2 < vertexCount;
    const [p0, p1, p2] = valid ? [at3(mesh.positions, i0), at3(mesh.positions, i1), at3(mesh.positions, i2)] : [[0, 0, 0], [0, 0, 0], [0, 0, 0]] as Vec3[];
    frames.push(valid ? triangleFrame(p0, p1, p2, uv(i0), uv(i1), uv(i2)) : { tangent: [0, 0, 0], bitangent: [0, 0, 0], handedness: 0 });
    const e1 = safeNormalize(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]);
    const e2 = safeNormalize(p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]);
    geometric.push(e1 && e2 ? safeNormalize(e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]) : null);
  }

  // 2. Split vertices where triangles of both handedness meet: the mirrored side gets a copy.
  const sides = new Uint8Array(vertexCount); // bit 1: right-handed triangles use it, bit 2: mirrored ones
  for (let t = 0; t < triangleCount; t++) {
    const bit = frames[t].handedness < 0 ? 2 : frames[t].handedness > 0 ? 1 : 0;
    for (let k = 0; k < 3; k++) if (indices[3 * t + k] < vertexCount) sides[indices[3 * t + k]] |= bit;
  }
  const copyOf = new Int32Array(vertexCount).fill(-1);
  let total = vertexCount;
  for (let v = 0; v < vertexCount; v++) if (sides[v] === 3) copyOf[v] = total++;
  const outIndices = new Uint32Array(indices.length);
  for (let t = 0; t < triangleCount; t++) {
    for (let k = 0; k < 3; k++) {
      const v = indices[3 * t + k];
      outIndices[3 * t + k] = frames[t].handedness < 0 && v < vertexCount && copyOf[v] >= 0 ? copyOf[v] : Math.min(v, Math.max(0, vertexCount - 1));
    }
  }
  const source = new Uint32Array(total);
  for (let v = 0; v < vertexCount; v++) {
    source[v] = v;
    if (copyOf[v] >= 0) source[copyOf[v]] = v;
  }

  // 3. Accumulate each triangle's frame at its corners, weighted by the corner's angle.
  const accT = new Float64Array(total * 3);
  const accB = new Float64Array(total * 3);
  const accN = new Float64Array(total * 3);
  for (let t = 0; t < triangleCount; t++) {
    const corners = [outIndices[3 * t], outIndices[3 * t + 1], outIndices[3 * t + 2]];
    const p = corners.map((v) => at3(mesh.positions, source[v]));
    for (let k = 0; k < 3; k++) {
      const weight = cornerAngle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
      if (!(weight > 0)) continue;
      const v = corners[k];
      const frame = frames[t];
      const tn = safeNormalize(...frame.tangent);
      const bn = safeNormalize(...frame.bitangent);
      const g = geometric[t];
      for (let c = 0; c < 3; c++) {
        if (tn) accT[3 * v + c] += weight * tn[c];
        if (bn) accB[3 * v + c] += weight * bn[c];
        if (g) accN[3 * v + c] += weight * g[c];
      }
    }
  }

  // 4. Per vertex: a usable normal, Gram–Schmidt, handedness; the fallback where nothing is left.
  const positions = new Float32Array(total * 3);
  const normals = new Float32Array(total * 3);
  const uvs = new Float32Array(total * 2);
  const tangents = new Float32Array(total * 4);
  for (let v = 0; v < total; v++) {
    const s = source[v];
    for (let c = 0; c < 3; c++) positions[3 * v + c] = Number.isFinite(mesh.positions[3 * s + c]) ? mesh.positions[3 * s + c] : 0;
    for (let c = 0; c < 2; c++) uvs[2 * v + c] = Number.isFinite(mesh.uvs[2 * s + c]) ? mesh.uvs[2 * s + c] : 0;
    const n =
      safeNormalize(mesh.normals[3 * s], mesh.normals[3 * s + 1], mesh.normals[3 * s + 2]) ??
      safeNormalize(accN[3 * v], accN[3 * v + 1], accN[3 * v + 2]) ??
      [0, 0, 1];
    const [tx, ty, tz] = [accT[3 * v], accT[3 * v + 1], accT[3 * v + 2]];
    const d = n[0] * tx + n[1] * ty + n[2] * tz;
    let tangent = safeNormalize(tx - d * n[0], ty - d * n[1], tz - d * n[2]);
    // A tangent almost parallel to N keeps only rounding noise after Gram–Schmidt: not a direction.
    const tLength = Math.hypot(tx, ty, tz);
    if (tangent && !(Math.hypot(tx - d * n[0], ty - d * n[1], tz - d * n[2]) > 1e-6 * tLength)) tangent = null;
    let w = 1;
    if (tangent) {
      const c = [n[1] * tangent[2] - n[2] * tangent[1], n[2] * tangent[0] - n[0] * tangent[2], n[0] * tangent[1] - n[1] * tangent[0]];
      const side = c[0] * accB[3 * v] + c[1] * accB[3 * v + 1] + c[2] * accB[3 * v + 2];
      w = side < 0 ? -1 : 1;
    } else {
      tangent = perpendicular(n);
      // Reorthogonalise the fallback too: it is exact in theory, not always in float.
      const e = n[0] * tangent[0] + n[1] * tangent[1] + n[2] * tangent[2];
      tangent = safeNormalize(tangent[0] - e * n[0], tangent[1] - e * n[1], tangent[2] - e * n[2]) ?? [1, 0, 0];
    }
    normals.set(n, 3 * v);
    tangents.set([tangent[0], tangent[1], tangent[2], w], 4 * v);
  }
  return { positions, normals, uvs, indices: outIndices, tangents };
}

/**
 * How accurate a shader variant is, per pixel over the visible cube: the angle between the
 * normal it shaded and a reference normal computed here in double precision from the source
 * (uncompressed) map, and how far its diffuse term N·L is from the reference's.
 *
 * Inputs are two float renders of the same view: the G-buffer (uv and the face, from the
 * GBUFFER variant) and the variant's own output (N and N·L, from FLOAT_TARGET). The reference
 * samples the source map as the GPU samples level 0 — bilinear, REPEAT, texel centres at
 * (i + ½) / size — and takes it through the face's TBN. Both renders sample level 0 (the
 * SAMPLE_LEVEL0 define), so mip selection does not count as error.
 *
 * Under a model matrix M the reference frame is the deformed surface's own, made orthonormal:
 * N = M⁻ᵀn (the surface normal, exactly), T = M t with its N part removed, B = N × T (with the
 * handedness M gives). The map's detail keeps its shape on the stretched surface, as every
 * engine treats a normal map. (Carrying the whole perturbed normal by M⁻ᵀ instead, as if the
 * bumps stretched with the object, is another model: none of the shader choices follows it.)
 */
import { createCube } from '../mesh/cube';
import { computeFaceFrames } from '../mesh/face-tangents';

export interface FloatImage {
  width: number;
  height: number;
  data: ArrayLike<number>;
}

/** An RGBA8 normal map, rows top first as in the file. */
export interface SourceMap {
  width: number;
  height: number;
  rgba: Uint8Array;
}

export interface AccuracyResult {
  pixels: number;
  meanAngle: number;
  maxAngle: number;
  /** |N·L − N_ref·L|, as a fraction of full light. */
  meanDiffuseError: number;
  maxDiffuseError: number;
}

type V3 = [number, number, number];
const DEG = 180 / Math.PI;

interface Frame {
  t: V3;
  b: V3;
  n: V3;
}

/**
 * The surface a measurement knows exactly: for each G-buffer pixel (its uv and the face code,
 * 4·Nx + 2·Ny + Nz of its normal in object space) the orthonormal tangent frame there, in world
 * space. Null for a pixel it cannot place.
 */
export interface ReferenceSurface {
  frameAt(u: number, v: number, faceCode: number): Frame | null;
}

const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/**
 * The lesson's cube under `model` (column-major, as GL takes it): each face's frame from the
 * lesson's own per-face formula, taken to the world once per face (see the header).
 */
export function cubeSurface(model: ArrayLike<number> = IDENTITY): ReferenceSurface {
  const normalMatrix = inverseTranspose3(model);
  const cube = createCube();
  const { normals, tangents } = computeFaceFrames(cube);
  const frames = new Map<number, Frame>();
  for (let face = 0; face < 6; face++) {
    const v = face * 4;
    const n: V3 = [normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]];
    const t: V3 = [tangents[3 * v], tangents[3 * v + 1], tangents[3 * v + 2]];
    const b: V3 = [n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0]];
    frames.set(Math.round(4 * n[0] + 2 * n[1] + n[2]), worldFrame({ t, b, n }, model, normalMatrix));
  }
  // A code between two faces' is a pixel that straddles an edge.
  return { frameAt: (_u, _v, code) => (Math.abs(code - Math.round(code)) < 1e-3 ? (frames.get(Math.round(code)) ?? null) : null) };
}

/**
 * The smooth sphere that three.js's SphereGeometry approximates (drawn unmoved: its frame is
 * the world's), at the pixel's uv: φ = 2πu
 * around y, θ = π(1 − v) from the north pole; P = (−cos φ sin θ, cos θ, sin φ sin θ). T follows
 * ∂P/∂u, B follows ∂P/∂v (= N × T: handedness +1), N = P. The mesh's interpolated frames are
 * measured against it, so the error counts the tessellation as well as the shader.
 */
export function sphereSurface(): ReferenceSurface {
  return {
    frameAt: (u, v) => {
      const phi = 2 * Math.PI * u,
        theta = Math.PI * (1 - v);
      const n: V3 = [-Math.cos(phi) * Math.sin(theta), Math.cos(theta), Math.sin(phi) * Math.sin(theta)];
      const t: V3 = [Math.sin(phi), 0, Math.cos(phi)];
      const b: V3 = [Math.cos(phi) * Math.cos(theta), Math.sin(theta), -Math.sin(phi) * Math.cos(theta)];
      return { t, b, n };
    },
  };
}

/** The map's texel at GL texel coordinates (row 0 at the bottom: the upload flips the file). */
function texel(map: SourceMap, x: number, y: number, out: number[]): void {
  const w = map.width,
    h = map.height;
  const column = ((x % w) + w) % w;
  const row = h - 1 - (((y % h) + h) % h);
  const i = 4 * (row * w + column);
  out[0] = (map.rgba[i] / 255) * 2 - 1;
  out[1] = (map.rgba[i + 1] / 255) * 2 - 1;
  out[2] = (map.rgba[i + 2] / 255) * 2 - 1;
}

/** Bilinear sample of the unpacked map at (u, v), in double precision. */
export function sampleBilinear(map: SourceMap, u: number, v: number, out: number[]): void {
  const x = u * map.width - 0.5,
    y = v * map.height - 0.5;
  const x0 = Math.floor(x),
    y0 = Math.floor(y);
  const fx = x - x0,
    fy = y - y0;
  const a = [0, 0, 0],
    b = [0, 0, 0],
    c = [0, 0, 0],
    d = [0, 0, 0];
  texel(map, x0, y0, a);
  texel(map, x0 + 1, y0, b);
  texel(map, x0, y0 + 1, c);
  texel(map, x0 + 1, y0 + 1, d);
  for (let k = 0; k < 3; k++) out[k] = (a[k] * (1 - fx) + b[k] * fx) * (1 - fy) + (c[k] * (1 - fx) + d[k] * fx) * fy;
}

/** The inverse transpose of a column-major 4×4's upper 3×3, row-major, in double precision. */
export function inverseTranspose3(m: ArrayLike<number>): number[] {
  const a = m[0],
    b = m[4],
    c = m[8],
    d = m[1],
    e = m[5],
    f = m[9],
    g = m[2],
    h = m[6],
    i = m[10];
  const cofactors = [
    e * i - f * h,
    f * g - d * i,
    d * h - e * g,
    c * h - b * i,
    a * i - c * g,
    b * g - a * h,
    b * f - c * e,
    c * d - a * f,
    a * e - b * d,
  ];
  const determinant = a * cofactors[0] + b * cofactors[1] + c * cofactors[2];
  if (!determinant) throw new RangeError('The model matrix has no inverse.');
  return cofactors.map((v) => v / determinant);
}

const unit = (v: number[]): V3 => {
  const length = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / length, v[1] / length, v[2] / length];
};
const cross3 = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot3 = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** An object-space frame on the surface deformed by `model`, orthonormal (see the header). */
function worldFrame(frame: Frame, model: ArrayLike<number>, normalMatrix: readonly number[]): Frame {
  const carry = (v: V3) => [0, 1, 2].map((r) => model[r] * v[0] + model[4 + r] * v[1] + model[8 + r] * v[2]);
  const n = unit([0, 1, 2].map((r) => dot3(normalMatrix.slice(3 * r, 3 * r + 3), frame.n)));
  const along = carry(frame.t);
  const t = unit([0, 1, 2].map((c) => along[c] - n[c] * dot3(n, along)));
  const b = cross3(n, t);
  return { t, b: dot3(b, carry(frame.b)) < 0 ? [-b[0], -b[1], -b[2]] : b, n };
}

/** `surface`: where the exact frames come from (the lesson's unscaled cube if left out). */
export function measureAccuracy(
  gbuffer: FloatImage,
  shaded: FloatImage,
  map: SourceMap,
  light: V3,
  surface: ReferenceSurface = cubeSurface(),
): AccuracyResult {
  const sample = [0, 0, 0];
  let pixels = 0,
    angleSum = 0,
    angleMax = 0,
    diffuseSum = 0,
    diffuseMax = 0;
  for (let p = 0; p < gbuffer.width * gbuffer.height; p++) {
    if (gbuffer.data[4 * p + 3] !== 1) continue; // background
    const frame = surface.frameAt(gbuffer.data[4 * p], gbuffer.data[4 * p + 1], gbuffer.data[4 * p + 2]);
    if (!frame) continue;
    sampleBilinear(map, gbuffer.data[4 * p], gbuffer.data[4 * p + 1], sample);
    const length = Math.hypot(sample[0], sample[1], sample[2]);
    const n = sample.map((s) => s / length);
    const ref: V3 = [0, 1, 2].map((c) => frame.t[c] * n[0] + frame.b[c] * n[1] + frame.n[c] * n[2]) as V3;
    const got: V3 = [shaded.data[4 * p], shaded.data[4 * p + 1], shaded.data[4 * p + 2]];
    const cross = [got[1] * ref[2] - got[2] * ref[1], got[2] * ref[0] - got[0] * ref[2], got[0] * ref[1] - got[1] * ref[0]];
    const angle = Math.atan2(Math.hypot(cross[0], cross[1], cross[2]), got[0] * ref[0] + got[1] * ref[1] + got[2] * ref[2]) * DEG;
    const diffuse = Math.abs(
      Math.max(0, got[0] * light[0] + got[1] * light[1] + got[2] * light[2]) -
        Math.max(0, ref[0] * light[0] + ref[1] * light[1] + ref[2] * light[2]),
    );
    pixels++;
    angleSum += angle;
    diffuseSum += diffuse;
    if (angle > angleMax) angleMax = angle;
    if (diffuse > diffuseMax) diffuseMax = diffuse;
  }
  return { pixels, meanAngle: angleSum / pixels, maxAngle: angleMax, meanDiffuseError: diffuseSum / pixels, maxDiffuseError: diffuseMax };
}

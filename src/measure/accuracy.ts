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

/** The cube's face frames by the G-buffer's face code (4·Nx + 2·Ny + Nz of the face normal). */
function faceFrames(): Map<number, { t: V3; b: V3; n: V3 }> {
  const cube = createCube();
  const { normals, tangents } = computeFaceFrames(cube);
  const frames = new Map<number, { t: V3; b: V3; n: V3 }>();
  for (let face = 0; face < 6; face++) {
    const v = face * 4;
    const n: V3 = [normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]];
    const t: V3 = [tangents[3 * v], tangents[3 * v + 1], tangents[3 * v + 2]];
    const b: V3 = [n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0]];
    frames.set(Math.round(4 * n[0] + 2 * n[1] + n[2]), { t, b, n });
  }
  return frames;
}

/** The map's texel at GL texel coordinates (row 0 at the bottom: the upload flips the file). */
function texel(map: SourceMap, x: number, y: number, out: number[]): void {
  const w = map.width, h = map.height;
  const column = ((x % w) + w) % w;
  const row = h - 1 - (((y % h) + h) % h);
  const i = 4 * (row * w + column);
  out[0] = (map.rgba[i] / 255) * 2 - 1;
  out[1] = (map.rgba[i + 1] / 255) * 2 - 1;
  out[2] = (map.rgba[i + 2] / 255) * 2 - 1;
}

/** Bilinear sample of the unpacked map at (u, v), in double precision. */
export function sampleBilinear(map: SourceMap, u: number, v: number, out: number[]): void {
  const x = u * map.width - 0.5, y = v * map.height - 0.5;
  const x0 = Math.floor(x), y0 = Math.floor(y);
  const fx = x - x0, fy = y - y0;
  const a = [0, 0, 0], b = [0, 0, 0], c = [0, 0, 0], d = [0, 0, 0];
  texel(map, x0, y0, a); texel(map, x0 + 1, y0, b); texel(map, x0, y0 + 1, c); texel(map, x0 + 1, y0 + 1, d);
  for (let k = 0; k < 3; k++) out[k] = (a[k] * (1 - fx) + b[k] * fx) * (1 - fy) + (c[k] * (1 - fx) + d[k] * fx) * fy;
}

export function measureAccuracy(gbuffer: FloatImage, shaded: FloatImage, map: SourceMap, light: V3): AccuracyResult {
  const frames = faceFrames();
  const sample = [0, 0, 0];
  let pixels = 0, angleSum = 0, angleMax = 0, diffuseSum = 0, diffuseMax = 0;
  for (let p = 0; p < gbuffer.width * gbuffer.height; p++) {
    if (gbuffer.data[4 * p + 3] !== 1) continue; // background
    const frame = frames.get(Math.round(gbuffer.data[4 * p + 2]));
    if (!frame) continue; // a pixel that straddles an edge
    sampleBilinear(map, gbuffer.data[4 * p], gbuffer.data[4 * p + 1], sample);
    const length = Math.hypot(sample[0], sample[1], sample[2]);
    const n = sample.map((s) => s / length);
    const ref: V3 = [0, 1, 2].map((c) => frame.t[c] * n[0] + frame.b[c] * n[1] + frame.n[c] * n[2]) as V3;
    const got: V3 = [shaded.data[4 * p], shaded.data[4 * p + 1], shaded.data[4 * p + 2]];
    const cross = [got[1] * ref[2] - got[2] * ref[1], got[2] * ref[0] - got[0] * ref[2], got[0] * ref[1] - got[1] * ref[0]];
    const angle = Math.atan2(Math.hypot(cross[0], cross[1], cross[2]), got[0] * ref[0] + got[1] * ref[1] + got[2] * ref[2]) * DEG;
    const diffuse = Math.abs(Math.max(0, got[0] * light[0] + got[1] * light[1] + got[2] * light[2]) - Math.max(0, ref[0] * light[0] + ref[1] * light[1] + ref[2] * light[2]));
    pixels++;
    angleSum += angle;
    diffuseSum += diffuse;
    if (angle > angleMax) angleMax = angle;
    if (diffuse > diffuseMax) diffuseMax = diffuse;
  }
  return { pixels, meanAngle: angleSum / pixels, maxAngle: angleMax, meanDiffuseError: diffuseSum / pixels, maxDiffuseError: diffuseMax };
}

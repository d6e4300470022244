/**
 * From a surface described as a function (height and colour at any point) to a tiling normal map
 * and its colour texture, the way a baker does it:
 *
 * 1. sample the height `supersample` times finer than the map, on a grid that wraps;
 * 2. take central differences on that fine grid (wrapping, so a tiling height gives a tiling
 *    map) and make one unit normal per fine sample: for a surface z = h(x, y) the normal is
 *    normalize(−∂h/∂x, −∂h/∂y, 1); rows go down the picture while +v (green) goes up, so the
 *    green component is +∂h/∂row;
 * 3. average each texel's supersample² normals and renormalise: a box filter, so a sharp crease
 *    comes out anti-aliased, the way a baked map's edges are, instead of jagged.
 *
 * Heights are in texels: a slope of 1 leans the normal 45°. The colour is averaged in linear
 * light, then encoded to sRGB (IEC 61966-2-1), as an artist's texture is stored.
 */
import type { NormalField } from '../texture/normals/normal-map';

/** What a surface function writes for one point: its height and its linear albedo. */
export interface SurfaceSample {
  /** Texels above the lowest point. */
  height: number;
  /** Linear albedo, 0…1 per channel. */
  red: number;
  green: number;
  blue: number;
}

/** The surface at (x, y) in texels, x to the right, y down the picture; must repeat every `size`. */
export type SurfaceFunction = (x: number, y: number, out: SurfaceSample) => void;

export interface BakeOptions {
  /** Texels per side of the square map. */
  size: number;
  /** Samples per texel side (the fine grid is size × supersample per side). */
  supersample: number;
  surface: SurfaceFunction;
  /** false: skip the colour texture (the page needs only the normals). */
  colour?: boolean;
}

export interface BakedMap {
  normals: NormalField;
  /** RGBA8, sRGB, rows top first; empty when `colour: false`. */
  colour: Uint8Array;
  /** Each texel's mean height, texels; rows top first. */
  height: Float64Array;
}

/** IEC 61966-2-1's sRGB transfer function, linear 0…1 to an 8-bit code. */
export function linearToSRGBByte(linear: number): number {
  const c = Math.min(1, Math.max(0, linear));
  const encoded = c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055;
  return Math.round(encoded * 255);
}

/** sRGB 8-bit code to linear 0…1 (the inverse of linearToSRGBByte, before rounding). */
export function sRGBByteToLinear(code: number): number {
  const c = code / 255;
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}

export function bakeSurface(options: BakeOptions): BakedMap {
  const { size, supersample: ss, surface } = options;
  if (!Number.isInteger(size) || size < 1 || !Number.isInteger(ss) || ss < 1) {
    throw new RangeError(`bakeSurface needs whole positive sizes, not ${size} × ${ss}.`);
  }
  const withColour = options.colour !== false;
  const fine = size * ss;
  const heights = new Float64Array(fine * fine);
  const albedo = withColour ? new Float64Array(size * size * 3) : null;
  const meanHeight = new Float64Array(size * size);
  const sample: SurfaceSample = { height: 0, red: 0, green: 0, blue: 0 };
  const perTexel = 1 / (ss * ss);

  for (let j = 0; j < fine; j++) {
    const y = (j + 0.5) / ss;
    const texelRow = Math.floor(j / ss) * size;
    for (let i = 0; i < fine; i++) {
      surface((i + 0.5) / ss, y, sample);
      heights[j * fine + i] = sample.height;
      const t = texelRow + Math.floor(i / ss);
      meanHeight[t] += sample.height * perTexel;
      if (albedo) {
        albedo[3 * t] += sample.red * perTexel;
        albedo[3 * t + 1] += sample.green * perTexel;
        albedo[3 * t + 2] += sample.blue * perTexel;
      }
    }
  }

  const sums = new Float64Array(size * size * 3);
  const toSlope = ss / 2; // central difference over two fine steps of 1/ss texel
  for (let j = 0; j < fine; j++) {
    const up = ((j + fine - 1) % fine) * fine,
      here = j * fine,
      down = ((j + 1) % fine) * fine;
    const texelRow = Math.floor(j / ss) * size;
    for (let i = 0; i < fine; i++) {
      const left = (i + fine - 1) % fine,
        right = (i + 1) % fine;
      const nx = -(heights[here + right] - heights[here + left]) * toSlope;
      const ny = (heights[down + i] - heights[up + i]) * toSlope;
      const inverseLength = 1 / Math.sqrt(nx * nx + ny * ny + 1);
      const t = 3 * (texelRow + Math.floor(i / ss));
      sums[t] += nx * inverseLength;
      sums[t + 1] += ny * inverseLength;
      sums[t + 2] += inverseLength;
    }
  }

  const normals = new Float32Array(size * size * 3);
  for (let t = 0; t < size * size; t++) {
    // z of every fine normal is > 0, so the sum never vanishes.
    const x = sums[3 * t],
      y = sums[3 * t + 1],
      z = sums[3 * t + 2];
    const length = Math.sqrt(x * x + y * y + z * z);
    normals[3 * t] = x / length;
    normals[3 * t + 1] = y / length;
    normals[3 * t + 2] = z / length;
  }

  let colour = new Uint8Array(0);
  if (albedo) {
    colour = new Uint8Array(size * size * 4);
    for (let t = 0; t < size * size; t++) {
      colour[4 * t] = linearToSRGBByte(albedo[3 * t]);
      colour[4 * t + 1] = linearToSRGBByte(albedo[3 * t + 1]);
      colour[4 * t + 2] = linearToSRGBByte(albedo[3 * t + 2]);
      colour[4 * t + 3] = 255;
    }
  }
  return { normals: { width: size, height: size, normals }, colour, height: meanHeight };
}

/**
 * The lesson's own wavy normal map (the course's data/wavy.jpg is not available, so we make one).
 *
 * A height field of a few sine waves with whole-number frequencies, so the map tiles, and its
 * normal from the analytic gradient: for a surface z = s·h(u, v) the normal is
 * normalize(−s·∂h/∂u, −s·∂h/∂v, 1). Texel (column, row) sits at u = (column + ½) / width and
 * v = 1 − (row + ½) / height: the file's top row is v ≈ 1, so green (+y) is "up in the picture".
 */
import type { NormalField } from '../texture/normals/normal-map';

export interface Wave {
  /** Cycles across the map along u and along v. */
  u: number;
  v: number;
  amplitude: number;
  phase: number;
}

export const WAVY_WAVES: readonly Wave[] = [
  { u: 2, v: 1, amplitude: 1.0, phase: 0 },
  { u: -1, v: 3, amplitude: 0.6, phase: 1.3 },
  { u: 5, v: 4, amplitude: 0.25, phase: 0.4 },
];

/** Height of the surface relative to the map's width, per unit of wave amplitude. */
export const WAVY_STRENGTH = 0.035;

/** The unit normal of the wavy surface at (u, v), into out[offset..offset+2]. */
export function wavyNormalAt(
  u: number,
  v: number,
  out: Float32Array | number[],
  offset = 0,
  waves = WAVY_WAVES,
  strength = WAVY_STRENGTH,
): void {
  let dhdu = 0;
  let dhdv = 0;
  for (const wave of waves) {
    const slope = wave.amplitude * 2 * Math.PI * Math.cos(2 * Math.PI * (wave.u * u + wave.v * v) + wave.phase);
    dhdu += slope * wave.u;
    dhdv += slope * wave.v;
  }
  const x = -strength * dhdu;
  const y = -strength * dhdv;
  const length = Math.hypot(x, y, 1);
  out[offset] = x / length;
  out[offset + 1] = y / length;
  out[offset + 2] = 1 / length;
}

export function wavyNormals(width = 512, height = 512, waves = WAVY_WAVES, strength = WAVY_STRENGTH): NormalField {
  const normals = new Float32Array(width * height * 3);
  for (let row = 0; row < height; row++) {
    const v = 1 - (row + 0.5) / height;
    for (let column = 0; column < width; column++) {
      wavyNormalAt((column + 0.5) / width, v, normals, 3 * (row * width + column), waves, strength);
    }
  }
  return { width, height, normals };
}

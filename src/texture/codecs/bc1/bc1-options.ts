/**
 * What a caller of the BC1 encoder chooses: how hard it searches (BC1Quality), what "error"
 * means when two candidate blocks are compared (BC1Metric) and, for normals, how the angles of a
 * block's 16 texels add up to one number (BC1Objective). bc1-encoder.ts exports these again.
 */

export type BC1Quality = 'fast' | 'high';

/**
 * What "error" means when the encoder compares candidate blocks:
 * - `rgb`: the weighted squared error of the colour channels (`weights`);
 * - `normal`: the texels are normals; the angle between each source normal and the decoded
 *   entry after ×2−1 and normalising (see BC1Objective for how the angles add up);
 * - `normal-xy`: the same, with z rebuilt from x and y as the Z-stripped shader does.
 */
export type BC1Metric = 'rgb' | 'normal' | 'normal-xy';

/**
 * How the angles of a block's 16 texels add up, for the normal metrics:
 * - `mean` (the default): their sum, so the encoder minimises the mean angular error, which is
 *   what the benchmark and the workbench measure. Each angle θ is taken as the chord
 *   ‖n − n̂‖ = 2·sin(θ/2) = sqrt(2 − 2·cos θ), a square root instead of an arccosine, within
 *   θ²/24 of θ relatively (0.03 % at 5°);
 * - `worst`: Σ (1 − cos θ) plus WORST_WEIGHT times the block's worst texel, which trades a
 *   higher mean for a smaller worst texel at sharp rims (the cost is in `npm run bench:encode`).
 */
export type BC1Objective = 'mean' | 'worst';

export interface BC1EncodeOptions {
  /** Effort: `fast` (axis, inset, one refit) or `high` (cluster fit, more refits, a 565 search). */
  quality?: BC1Quality;
  /** Weights of the channels, for the principal axis and the `rgb` metric; [1, 1, 0] ignores blue. */
  weights?: readonly [number, number, number];
  metric?: BC1Metric;
  objective?: BC1Objective;
  /** For BC3's colour half, which GPUs always decode in four-colour mode. */
  fourColourOnly?: boolean;
  /** Called every few block rows with the fraction of the image done. */
  onProgress?: (fraction: number) => void;
  /**
   * The unit normals the texels were made from (width × height × 3), for the normal metrics:
   * the encoder then aims at them rather than at their 8-bit rounding.
   */
  normals?: Float32Array;
}

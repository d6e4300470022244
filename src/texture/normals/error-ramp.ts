/**
 * Angular error as colour: a perceptually ordered ramp (close to matplotlib's viridis) from
 * 0° to a fixed top value, so the two sides of the split view and every map share one legend.
 * Errors above the top value take the last colour.
 */
export const ERROR_RAMP_TOP_DEGREES = 3;

const STOPS: ReadonlyArray<readonly [number, number, number]> = [
  [68, 1, 84],
  [59, 82, 139],
  [33, 145, 140],
  [94, 201, 98],
  [253, 231, 37],
];

/** The ramp's colour at t ∈ [0, 1] (clamped), as 8-bit sRGB. */
export function rampColour(t: number): [number, number, number] {
  const x = Math.min(1, Math.max(0, Number.isFinite(t) ? t : 1)) * (STOPS.length - 1);
  const i = Math.min(STOPS.length - 2, Math.floor(x));
  const f = x - i;
  const a = STOPS[i],
    b = STOPS[i + 1];
  return [0, 1, 2].map((c) => Math.round(a[c] + (b[c] - a[c]) * f)) as [number, number, number];
}

/** CSS gradient stops for the legend, the same colours the texels get. */
export function rampGradientCSS(): string {
  return `linear-gradient(to right, ${STOPS.map((s, i) => `rgb(${s.join(' ')}) ${(100 * i) / (STOPS.length - 1)}%`).join(', ')})`;
}

/** Per-texel degrees → RGBA8 image (rows as given). */
export function errorImage(degrees: Float32Array, top = ERROR_RAMP_TOP_DEGREES): Uint8Array {
  const rgba = new Uint8Array(degrees.length * 4);
  for (let i = 0; i < degrees.length; i++) {
    const [r, g, b] = rampColour(degrees[i] / top);
    rgba[4 * i] = r;
    rgba[4 * i + 1] = g;
    rgba[4 * i + 2] = b;
    rgba[4 * i + 3] = 255;
  }
  return rgba;
}

/**
 * The BC1 encoder's state for the block in hand, shared by its parts (the module allocates it
 * once when it starts and never again): the options of the image being encoded, the block's
 * texels and target normals, the best pair so far, and the real-valued endpoints the search
 * rounds. The names are those of the TypeScript encoder's fields (src/texture/codecs/bc1/).
 */

export class State {
  /** `normal-xy` (z rebuilt, blue ignored) rather than `normal`. */
  xy: bool = false;
  high: bool = false;
  /** The `worst` objective's weight of the worst texel; 0 for the mean. */
  worstWeight: f64 = 0;
  /** While a block is polished: the weight of the worst chord's excess (bc1-worst-texel.ts). */
  polishWeight: f64 = 0;
  /** The channels' weights (1, 1, 1 or 1, 1, 0) and their square roots. */
  w0: f64 = 1;
  w1: f64 = 1;
  w2: f64 = 1;
  sr: f64 = 1;
  sg: f64 = 1;
  sb: f64 = 1;
  bestError: f64 = Infinity;
  bestColour0: i32 = 0;
  bestColour1: i32 = 0;
  /** The largest exact angle of the block exactAngles last measured. */
  worstAngle: f64 = 0;
  /** `fast`'s block, which `high` starts from and may go back to. */
  fastColour0: i32 = 0;
  fastColour1: i32 = 0;
  fastError: f64 = Infinity;
  /** The mean's block while the polish searches. */
  savedColour0: i32 = 0;
  savedColour1: i32 = 0;
  savedError: f64 = Infinity;
}

export const state = new State();

/** The block's 16 texels as bytes, r g b each (blue 0 for `normal-xy`). */
export const texels = new StaticArray<f64>(48);
/** The block's source normals, by component. */
export const tx = new StaticArray<f64>(16);
export const ty = new StaticArray<f64>(16);
export const tz = new StaticArray<f64>(16);
/** Each texel's nearest entry from the last pair measured, and those of the best pair. */
export const indices = new StaticArray<i32>(16);
export const bestIndices = new StaticArray<i32>(16);
export const fastIndices = new StaticArray<i32>(16);
export const savedIndices = new StaticArray<i32>(16);
/** Real-valued endpoints (0..255 per channel) before they are rounded to 565. */
export const e0 = new StaticArray<f64>(3);
export const e1 = new StaticArray<f64>(3);
/** The texels' positions along the principal axis. */
export const projections = new StaticArray<f64>(16);

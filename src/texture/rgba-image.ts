/** An 8-bit RGBA picture, rows top to bottom like the files (whoever uploads it flips it for GL). */
export interface RGBAImage {
  width: number;
  height: number;
  rgba: Uint8Array;
}

/**
 * A normal map encoded by basis_universal's encoder (its WebAssembly, handed in as a module:
 * the workbench's Basis Worker and the tests instantiate it) into a Basis Universal KTX2 file
 * as the lesson's Basis files are made (scripts/lib/basisu.ts: `-normal_map
 * -separate_rg_to_color_alpha -mipmap`): the normal-map preset (linear metrics, no selector or
 * endpoint RDO), x in the colour and y in alpha, mips made by the encoder, a linear transfer
 * function in the file's DFD (the encoder's wrapper defaults to sRGB, wrong for normals); UASTC
 * with zstd, or ETC1S with BasisLZ at basisu's default quality (128). Pure: no DOM, no GL.
 *
 * basis_universal reports no progress while it encodes (one blocking call for every level), so
 * `onStage` says only what happens between: the source handed in, the file written.
 */
export type BasisCodec = 'uastc' | 'etc1s';

/** The calls of basis_universal's `BasisEncoder` (webgl/encoder/basis_wrappers.cpp) this module makes. */
export interface BasisEncoderObject {
  setDebug(on: boolean): void;
  setStatusOutput(on: boolean): void;
  setCreateKTX2File(on: boolean): void;
  setUASTC(on: boolean): void;
  setKTX2UASTCSupercompression(on: boolean): void;
  setNormalMapPreset(): void;
  setSwizzle(r: number, g: number, b: number, a: number): void;
  setMipGen(on: boolean): void;
  setMipSRGB(on: boolean): void;
  setPerceptual(on: boolean): void;
  setKTX2AndBasisSRGBTransferFunc(on: boolean): void;
  setQualityLevel(level: number): void;
  setCheckForAlpha(on: boolean): void;
  setForceAlpha(on: boolean): void;
  setTexType(type: number): void;
  setSliceSourceImage(slice: number, rgba: Uint8Array, width: number, height: number, kind: number): boolean;
  encode(output: Uint8Array): number;
  delete(): void;
}

/** The instantiated encoder module (after `initializeBasis()`). */
export interface BasisEncoderModule {
  BasisEncoder: new () => BasisEncoderObject;
}

/** basisu's default ETC1S quality level (1 to 255), what the lesson's ETC1S files were made with. */
export const ETC1S_QUALITY = 128;

/** What happened so far, for a coarse progress bar: the source handed in, the file written. */
export type BasisEncodeStage = 'source' | 'encoded';

export class BasisEncodeError extends Error {
  override name = 'BasisEncodeError';
}

/** The KTX2 bytes of `rgba` (x, y, z in red, green, blue; rows top first), `width` × `height`, in `codec`. */
export function encodeBasisNormalMap(
  basis: BasisEncoderModule,
  rgba: Uint8Array,
  width: number,
  height: number,
  codec: BasisCodec,
  onStage: (stage: BasisEncodeStage) => void = () => {},
): Uint8Array {
  if (rgba.length !== width * height * 4) throw new BasisEncodeError(`${rgba.length} bytes are not ${width} × ${height} RGBA texels.`);
  const encoder = new basis.BasisEncoder();
  try {
    encoder.setDebug(false);
    encoder.setStatusOutput(false); // else it prints every slice to the console
    encoder.setCreateKTX2File(true);
    encoder.setTexType(0); // cBASISTexType2D
    encoder.setUASTC(codec === 'uastc');
    if (codec === 'uastc') encoder.setKTX2UASTCSupercompression(true);
    else encoder.setQualityLevel(ETC1S_QUALITY);
    // -normal_map, then what basisu's tool also sets with it: linear metrics and mips, no sRGB.
    encoder.setNormalMapPreset();
    encoder.setPerceptual(false);
    encoder.setMipSRGB(false);
    encoder.setKTX2AndBasisSRGBTransferFunc(false);
    // -separate_rg_to_color_alpha: red (x) to the colour, green (y) to alpha, so alpha is always there.
    encoder.setSwizzle(0, 0, 0, 1);
    encoder.setForceAlpha(true);
    encoder.setMipGen(true);
    if (encoder.setSliceSourceImage(0, rgba, width, height, 0 /* raw RGBA */) === false) {
      throw new BasisEncodeError(`The encoder refused the ${width} × ${height} source.`);
    }
    onStage('source');
    // Room for every level uncompressed: more than either codec ever writes.
    const output = new Uint8Array(Math.ceil(width * height * 4 * (4 / 3)) + 65_536);
    const written = encoder.encode(output);
    if (!(written > 0)) throw new BasisEncodeError(`The encoder wrote nothing (${codec.toUpperCase()}, ${width} × ${height}).`);
    onStage('encoded');
    return output.slice(0, written);
  } finally {
    encoder.delete();
  }
}

/**
 * The ways the lesson stores a normal map, from the course's DXT1 to the formats that truly fix
 * its blockiness: each format's encoder and decoder, run from its descriptor
 * (src/texture/normal-formats/, one module each; the shader reads it back by its layout's define).
 *
 * | format   | GPU format           | bits/texel | stores          | shader rebuilds        |
 * |----------|----------------------|-----------:|-----------------|------------------------|
 * | `rgba8`  | RGBA8                |         32 | x y z           | normalize(rgb × 2 − 1) |
 * | `bc1`    | DXT1                 |          4 | x y z           | normalize(rgb × 2 − 1) |
 * | `bc1-xy` | DXT1, blue zeroed    |          4 | x y             | z from x² + y² + z² = 1 |
 * | `bc3n`   | DXT5 ("DXT5nm")      |          8 | x in a, y in g  | z from x and y         |
 * | `bc5`    | RGTC2 / ATI2         |          8 | x in r, y in g  | z from x and y         |
 * | `etc2`   | ETC2 RGB             |          4 | x y z           | normalize(rgb × 2 − 1) |
 * | `etc2-xy`| ETC2 RGB, blue free  |          4 | x y             | z from x and y         |
 * | `eac-rg` | EAC RG11             |          8 | x in r, y in g  | z from x and y (11 bit) |
 * | `astc`   | ASTC 4×4 LDR         |          8 | x in rgb, y in a | z from x and y        |
 * | `bc7`    | BC7 (BPTC), mode 6   |          8 | x y z           | normalize(rgb × 2 − 1) |
 *
 * ASTC is made by ARM's astcenc (`npm run assets`: `-cl … 4x4 -medium -normal`): the page has no
 * ASTC encoder nor CPU decoder, so `encodeNormalLevel` refuses it (NoEncoderError) and its figures
 * come from astcenc's own decoder (`-dl`), or, for a file someone brings, from the GPU's.
 * BC7 comes from our mode-6 encoder (src/texture/codecs/bc7/bc7-mode6.ts), whose blocks, having one subset,
 * the lab can turn over for GL (src/texture/flip.ts) and decode on the CPU.
 *
 * The encoders minimise what matters for a normal: BC1 compares the angle between the source
 * normal and each candidate's decoded (for `bc1-xy`, rebuilt) normal; the BC4-style channels of
 * BC3 and BC5 code x and y each to the least squared error.
 */
import { EncodeCancelled } from './encode-cancelled';
import { encodeBC1, encodeBC1Normals, type BC1Objective } from './codecs/bc1/bc1-encoder';
import { decodeEAC11 } from './codecs/eac/eac';
import { encodeEACChannel } from './codecs/eac/eac-encoder';
import { decodeToRGBA8 } from './decode';
import { encodeETC2 } from './codecs/etc2/etc2-encoder';
import { encodeBC4Channel, interleaveBlocks } from './codecs/bc4/bc4-encoder';
import { encodeBC7Mode6 } from './codecs/bc7/bc7-mode6';
import { PhrasedError } from '../i18n/phrase';
import type { DDSImage } from './containers/dds';
import { MIP_CHAINS, type MipChainId } from './normals/mip-chains';
import { encodeNormalsRGBA8, type NormalField } from './normals/normal-map';
import { NORMAL_FORMATS, type EncodeQuality, type NormalEncoder, type NormalFormat, type NormalLayout } from './normal-formats/registry';

export {
  NORMAL_FORMAT_NAMES,
  NORMAL_FORMATS,
  type EncodeQuality,
  type NormalFormat,
  type NormalFormatDescriptor,
  type NormalLayout,
} from './normal-formats/registry';

/** A format the page reads from other tools' files but cannot encode itself (ASTC: astcenc makes it). */
export class NoEncoderError extends PhrasedError {
  override readonly name = 'NoEncoderError';
}

const byte = (c: number) => Math.min(255, Math.max(0, Math.round((c * 0.5 + 0.5) * 255)));

/** The texels an encoder starts from: x, y, z as bytes, moved where the layout wants them (z zeroed when rebuilt). */
function packForLayout(field: NormalField, layout: NormalLayout): Uint8Array {
  if (layout !== 'xy-ag') return encodeNormalsRGBA8(field, { zeroBlue: layout !== 'xyz' });
  const { width, height, normals } = field;
  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    rgba[4 * i + 1] = byte(normals[3 * i + 1]); // y in green, the 6-bit channel
    rgba[4 * i + 3] = byte(normals[3 * i]); //     x in alpha, its own 8-bit block
  }
  return rgba;
}

interface EncodeJob {
  field: NormalField;
  /** The normals as bytes in the format's layout (empty for BC1, which makes its texels block by block). */
  texels: Uint8Array;
  quality: EncodeQuality;
  objective: BC1Objective;
  onProgress: (fraction: number) => void;
}

/** Each encoder a descriptor can name (src/texture/normal-formats/descriptor.ts, NormalEncoder). */
const ENCODERS: { readonly [C in NormalEncoder['codec']]: (job: EncodeJob, encoder: Extract<NormalEncoder, { codec: C }>) => Uint8Array } =
  {
    rgba8: ({ texels, onProgress }) => {
      onProgress(1);
      return texels;
    },
    'bc7-mode6': ({ texels, field, onProgress }) => {
      const blocks = encodeBC7Mode6(texels, field.width, field.height);
      onProgress(1);
      return blocks;
    },
    bc1: ({ field, quality, objective, onProgress }, { metric }) => encodeBC1Normals(field, { quality, metric, objective, onProgress }),
    bc3n: ({ field: { width, height }, texels, quality, onProgress }) => {
      const alpha = encodeBC4Channel(texels, width, height, 3, quality, (f) => onProgress(f / 2));
      const colour = encodeBC1(texels, width, height, {
        quality,
        weights: [0, 1, 0],
        metric: 'rgb',
        fourColourOnly: true,
        onProgress: (f) => onProgress(0.5 + f / 2),
      });
      return interleaveBlocks(alpha, colour);
    },
    bc5: ({ field: { width, height }, texels, quality, onProgress }) =>
      interleaveBlocks(
        encodeBC4Channel(texels, width, height, 0, quality, (f) => onProgress(f / 2)),
        encodeBC4Channel(texels, width, height, 1, quality, (f) => onProgress(0.5 + f / 2)),
      ),
    etc2: ({ field, texels, quality, onProgress }, { metric }) =>
      encodeETC2(texels, field.width, field.height, { quality, metric, normals: field.normals, onProgress }),
    'eac-rg': ({ field, quality, onProgress }) => {
      // From the float normals, not the 8-bit texels: EAC keeps 11 bits.
      const values = eacTargets(field);
      return interleaveBlocks(
        encodeEACChannel(values, field.width, field.height, { channel: 0, channels: 2, quality, onProgress: (f) => onProgress(f / 2) }),
        encodeEACChannel(values, field.width, field.height, {
          channel: 1,
          channels: 2,
          quality,
          onProgress: (f) => onProgress(0.5 + f / 2),
        }),
      );
    },
  };

/**
 * Encodes one level with the format's encoder. Returns the bytes of that level in the format's
 * GPU layout. `onProgress` hears the fraction of the level done, every few block rows.
 */
export function encodeNormalLevel(
  field: NormalField,
  format: NormalFormat,
  quality: EncodeQuality = 'high',
  onProgress: (fraction: number) => void = () => {},
  /** How BC1's angles add up: the mean (default) or with the worst texel weighed in. */
  objective: BC1Objective = 'mean',
): Uint8Array {
  const { encoder, layout } = NORMAL_FORMATS[format];
  if (encoder === null) throw new NoEncoderError({ key: `format.noEncoder.${format}` });
  // BC1 and EAC make their texels from the float normals, without this image.
  const texels = encoder.codec === 'bc1' || encoder.codec === 'eac-rg' ? new Uint8Array(0) : packForLayout(field, layout);
  const run = ENCODERS[encoder.codec] as (job: EncodeJob, encoder: NormalEncoder) => Uint8Array;
  return run({ field, texels, quality, objective, onProgress }, encoder);
}

/** x and y of each normal as EAC's 11-bit values, (c + 1) / 2 · 2047, two per texel. */
function eacTargets(field: NormalField): Float32Array {
  const values = new Float32Array(field.width * field.height * 2);
  for (let i = 0; i < field.width * field.height; i++) {
    values[2 * i] = (field.normals[3 * i] * 0.5 + 0.5) * 2047;
    values[2 * i + 1] = (field.normals[3 * i + 1] * 0.5 + 0.5) * 2047;
  }
  return values;
}

/** EAC RG11 to normals at the 11 bits the GPU samples (value / 2047), z rebuilt. */
function decodeEACNormals(data: Uint8Array, width: number, height: number): NormalField {
  const values = decodeEAC11(data, width, height, 2);
  const normals = new Float32Array(width * height * 3);
  for (let i = 0; i < width * height; i++) {
    const x = (values[2 * i] / 2047) * 2 - 1;
    const y = (values[2 * i + 1] / 2047) * 2 - 1;
    const z = Math.sqrt(Math.max(0, 1 - x * x - y * y));
    const length = Math.hypot(x, y, z);
    normals[3 * i] = x / length;
    normals[3 * i + 1] = y / length;
    normals[3 * i + 2] = z / length;
  }
  return { width, height, normals };
}

/** Decodes one level to the normals the shader would see (unit vectors). */
export function decodeNormalLevel(data: Uint8Array, width: number, height: number, format: NormalFormat): NormalField {
  const info = NORMAL_FORMATS[format];
  if (info.texture === 'eac-rg') return decodeEACNormals(data, width, height);
  return unpackNormals(decodeToRGBA8(info.texture, width, height, data), width, height, info.layout);
}

/** RGBA8 texels to unit normals, for a layout: what the fragment shader does per texel. */
export function unpackNormals(rgba: Uint8Array, width: number, height: number, layout: NormalLayout): NormalField {
  const normals = new Float32Array(width * height * 3);
  const xChannel = layout === 'xy-ag' ? 3 : 0;
  const yChannel = layout === 'xy-ra' ? 3 : 1;
  for (let i = 0; i < width * height; i++) {
    const x = (rgba[4 * i + xChannel] / 255) * 2 - 1;
    const y = (rgba[4 * i + yChannel] / 255) * 2 - 1;
    // Compression can push (x, y) outside the unit disk: clamp, or sqrt gives NaN.
    const z = layout === 'xyz' ? (rgba[4 * i + 2] / 255) * 2 - 1 : Math.sqrt(Math.max(0, 1 - x * x - y * y));
    const length = Math.hypot(x, y, z);
    if (length > 1e-9) {
      normals[3 * i] = x / length;
      normals[3 * i + 1] = y / length;
      normals[3 * i + 2] = z / length;
    } else {
      normals[3 * i + 2] = 1;
    }
  }
  return { width, height, normals };
}

export interface EncodeNormalMapOptions {
  format: NormalFormat;
  quality?: EncodeQuality;
  /** BC1 formats: `mean` (default) or `worst` (see BC1Objective). */
  objective?: BC1Objective;
  /** false: level 0 only. */
  mips?: boolean;
  /**
   * How the levels are made (src/texture/normals/mip-chains.ts): averaged and renormalised, the
   * lab's default; filtered from the source; for the two-channel layouts, x and y filtered…
   * Each level's vectors are encoded as they are, the layout deciding what is stored.
   */
  chain?: MipChainId;
  /** Called after each level with the fraction done (by texels). Return false to stop. */
  onProgress?: (fraction: number) => boolean | void;
}

/**
 * A normal map, from unit normals to a DDS image with its mip chain — the job the course did
 * with GIMP. Each level is made from the float normals (averaged and renormalised, unless
 * `chain` says otherwise), then encoded.
 */
export function encodeNormalMap(field: NormalField, options: EncodeNormalMapOptions): DDSImage {
  const chain = options.mips === false ? [field] : MIP_CHAINS[options.chain ?? 'averaged-renormalised'].build(field);
  const total = chain.reduce((sum, level) => sum + level.width * level.height, 0);
  let done = 0;
  const levels = chain.map((level) => {
    const texels = level.width * level.height;
    const data = encodeNormalLevel(
      level,
      options.format,
      options.quality ?? 'high',
      (fraction) => {
        options.onProgress?.((done + fraction * texels) / total);
      },
      options.objective,
    );
    done += texels;
    if (options.onProgress?.(done / total) === false) throw new EncodeCancelled('Encoding was cancelled.');
    return { width: level.width, height: level.height, data };
  });
  return { format: NORMAL_FORMATS[options.format].texture, width: field.width, height: field.height, levels, srgb: false };
}

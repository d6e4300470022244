/**
 * Textures on the GPU: the DDS, KTX2 and .astc normal maps (compressed when the GPU can sample
 * them and their rows are, or can be put, in GL's order; decoded on the CPU otherwise, where the
 * lesson has a decoder) and the sRGB colour texture.
 *
 * Both are flipped vertically on the way (see src/texture/flip.ts): files store the top row
 * first, GL puts the first row at v = 0. An image whose rows already run bottom first (the
 * lesson's ASTC files, encoded from the picture turned over, KTXorientation "ru") goes as it is;
 * so does one whose blocks cannot be turned over (ETC2, ASTC, BC7 of other modes than 6) when the
 * GPU samples it: then its rows stay top first and `rowsTopDown` says so, for a lookup at 1 − v.
 */
import type { DDSImage } from '../texture/containers/dds';
import { isBC7Mode6Only } from '../texture/codecs/bc7/bc7-mode6';
import { canFlipLevel, flipLevelVertically, flipRows } from '../texture/flip';
import { STORAGES, type TextureFormat } from '../texture/storage';

export interface CompressionSupport {
  s3tc: WEBGL_compressed_texture_s3tc | null;
  s3tcSrgb: WEBGL_compressed_texture_s3tc_srgb | null;
  rgtc: EXT_texture_compression_rgtc | null;
  /** ETC2 and EAC (the phones' formats): sampled compressed only where the lab can flip them, EAC. */
  etc: WEBGL_compressed_texture_etc | null;
  /** BC7 (BPTC): desktop GPUs. */
  bptc: EXT_texture_compression_bptc | null;
  /** ASTC LDR: phones (ASTC 4×4 is what the lesson reads). */
  astc: WEBGL_compressed_texture_astc | null;
}

export function queryCompressionSupport(gl: WebGL2RenderingContext): CompressionSupport {
  return {
    s3tc: gl.getExtension('WEBGL_compressed_texture_s3tc'),
    s3tcSrgb: gl.getExtension('WEBGL_compressed_texture_s3tc_srgb'),
    rgtc: gl.getExtension('EXT_texture_compression_rgtc'),
    etc: gl.getExtension('WEBGL_compressed_texture_etc'),
    // Asked for here, before any upload: a context answers INVALID_ENUM for their formats until then.
    bptc: gl.getExtension('EXT_texture_compression_bptc'),
    astc: gl.getExtension('WEBGL_compressed_texture_astc'),
  };
}

export interface UploadedTexture {
  texture: WebGLTexture;
  /**
   * How the texels reached the GPU, for the page to say; `unavailable`: this GPU cannot sample
   * the format and the lesson has no CPU decoder for it (ASTC, BC7 of other modes than 6), so the
   * texture is one flat normal (0, 0, 1) and the page says why.
   */
  path: 'compressed' | 'cpu-decoded' | 'uncompressed' | 'unavailable';
  /**
   * The texture's rows run top first (row 0 at v = 0): a compressed image whose blocks cannot be
   * turned over, uploaded as the file holds it. A lookup must read it at (u, 1 − v).
   */
  rowsTopDown?: boolean;
  /** For `unavailable`: the extension this GPU lacks. */
  missingExtension?: string;
  /**
   * Why a compressed image was decoded on the CPU: this GPU lacks its extension, or its blocks
   * cannot be turned upside down without decoding (the lab flips every texture to GL's
   * bottom-row-first order; ETC2, EAC, BC7 and ASTC blocks are not made of rows it can move).
   */
  decodedBecause?: 'no-extension' | 'not-flippable';
  /** The GL internal format's name, e.g. "COMPRESSED_RGB_S3TC_DXT1_EXT". */
  internalFormat: string;
  /** Bytes the texture takes on the GPU, all levels. */
  gpuBytes: number;
}

/** The compressed internal format for a DDS image, or null when this GPU cannot sample it. */
function compressedFormat(format: TextureFormat, srgb: boolean, support: CompressionSupport): [number, string] | null {
  const gl = STORAGES[format].gl;
  if (!gl) return null;
  // Storages without an sRGB form (BC4, BC5, ETC2 RGB, EAC) read sRGB data as linear.
  const { extension, internalFormat } = srgb && gl.srgb ? gl.srgb : gl;
  const enums = support[extension] as unknown as Readonly<Record<string, number>> | null;
  return enums && [enums[internalFormat], internalFormat];
}

function setSampling(gl: WebGL2RenderingContext, levels: number): void {
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, levels > 1 ? gl.LINEAR_MIPMAP_LINEAR : gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, levels - 1);
}

function createTexture(gl: WebGL2RenderingContext): WebGLTexture {
  const texture = gl.createTexture();
  if (!texture) throw new Error('createTexture returned null (is the context lost?)');
  return texture;
}

/** The CPU decoders and BC7's flip, not part of the page's first load (src/texture/cpu-decoders.ts). */
export type CPUDecoders = typeof import('../texture/cpu-decoders');

/** Whether the lesson decodes the level on the CPU: every format but ASTC, and BC7 when all mode 6 (src/texture/decode.ts). */
const decodableOnCPU = (format: TextureFormat, data: Uint8Array) => {
  const { cpuDecoder } = STORAGES[format];
  return cpuDecoder === 'always' || (cpuDecoder === 'bc7-mode6' && isBC7Mode6Only(data));
};

/** How an image reaches the GPU: as it is, turned over block by block, decoded, or not at all. */
function planUpload(image: DDSImage, support: CompressionSupport) {
  const compressed = compressedFormat(image.format, image.srgb, support);
  const bottomUp = image.rowsBottomUp === true;
  const flippable = bottomUp || image.levels.every((level) => canFlipLevel(image.format, level.height, level.data));
  const decodable = image.levels.every((level) => decodableOnCPU(image.format, level.data));
  // ETC2 is decoded rather than read upside down: the CPU decoder is exact, and every shader then
  // reads it as it reads the rest. ASTC, and BC7 unless all mode 6, have no such way round.
  const topDown = compressed !== null && !flippable && !decodable;
  const path = compressed && (flippable || topDown) ? 'compressed' : decodable ? 'cpu-decoded' : 'unavailable';
  return { compressed, bottomUp, flippable, topDown, path } as const;
}

/** Whether uploading `image` needs the CPU decoders' module: to decode it, or to turn BC7 blocks over. */
export function needsCPUDecoders(image: DDSImage, support: CompressionSupport): boolean {
  const plan = planUpload(image, support);
  return plan.path === 'cpu-decoded' || (plan.path === 'compressed' && image.format === 'bc7' && !plan.bottomUp && !plan.topDown);
}

/**
 * Uploads every mip level of a DDS image to a new texture bound on TEXTURE_2D. `decoders` must be
 * given where needsCPUDecoders says so.
 */
export function uploadDDS(
  gl: WebGL2RenderingContext,
  image: DDSImage,
  support: CompressionSupport,
  decoders: CPUDecoders | null = null,
): UploadedTexture {
  if (!decoders && needsCPUDecoders(image, support))
    throw new Error(`Uploading this ${image.format} image needs the CPU decoders (src/texture/cpu-decoders.ts).`);
  const texture = createTexture(gl);
  try {
    return fillDDS(gl, texture, image, support, decoders);
  } catch (error) {
    gl.deleteTexture(texture); // nothing half-made stays on the GPU
    throw error;
  }
}

function fillDDS(
  gl: WebGL2RenderingContext,
  texture: WebGLTexture,
  image: DDSImage,
  support: CompressionSupport,
  decoders: CPUDecoders | null,
): UploadedTexture {
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  const { compressed, bottomUp, flippable, topDown, path } = planUpload(image, support);
  let gpuBytes = 0;
  if (path === 'compressed' && compressed) {
    const [internalFormat, name] = compressed;
    image.levels.forEach((level, i) => {
      const data =
        bottomUp || topDown
          ? level.data
          : image.format === 'bc7'
            ? decoders!.flipBC7Level(level.width, level.height, level.data)
            : flipLevelVertically(image.format, level.width, level.height, level.data);
      gl.compressedTexImage2D(gl.TEXTURE_2D, i, internalFormat, level.width, level.height, 0, data);
      gpuBytes += data.byteLength;
    });
    setSampling(gl, image.levels.length);
    return { texture, path: 'compressed', internalFormat: name, gpuBytes, ...(topDown ? { rowsTopDown: true } : {}) };
  }
  if (path === 'unavailable') {
    // No extension, no CPU decoder: one flat normal, and the page says the format is not available here.
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 1, 1, 0, gl.RGBA, gl.UNSIGNED_BYTE, FLAT_NORMAL);
    setSampling(gl, 1);
    return {
      texture,
      path: 'unavailable',
      internalFormat: 'RGBA8',
      gpuBytes: 4,
      decodedBecause: 'no-extension',
      missingExtension: STORAGES[image.format].gl?.extensionName,
    };
  }
  const internalFormat = image.srgb ? gl.SRGB8_ALPHA8 : gl.RGBA8;
  image.levels.forEach((level, i) => {
    const rgba = decoders!.decodeToRGBA8(image.format, level.width, level.height, level.data);
    const data = bottomUp ? rgba : flipLevelVertically('rgba8', level.width, level.height, rgba);
    gl.texImage2D(gl.TEXTURE_2D, i, internalFormat, level.width, level.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
    gpuBytes += data.byteLength;
  });
  setSampling(gl, image.levels.length);
  const decodedBecause = compressed && !flippable ? 'not-flippable' : 'no-extension';
  return { texture, path: 'cpu-decoded', internalFormat: image.srgb ? 'SRGB8_ALPHA8' : 'RGBA8', gpuBytes, decodedBecause };
}

/** The normal (0, 0, 1) in every layout the lab reads: 128 where x or y may sit (red, green, alpha), 255 in blue for z. */
const FLAT_NORMAL = Uint8Array.of(128, 128, 255, 128);

/**
 * Uploads an RGBA8 image given top row first (flipped on the way). `nearest` samples without
 * filtering or mips, so every texel shows as the block it is: for data views such as the error map.
 */
export function uploadRGBA(
  gl: WebGL2RenderingContext,
  image: { width: number; height: number; rgba: Uint8Array },
  options: { nearest?: boolean } = {},
): UploadedTexture {
  const texture = createTexture(gl);
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  const data = flipLevelVertically('rgba8', image.width, image.height, image.rgba);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, image.width, image.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
  if (options.nearest) {
    setSampling(gl, 1);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  } else {
    gl.generateMipmap(gl.TEXTURE_2D);
    setSampling(gl, Math.floor(Math.log2(Math.max(image.width, image.height))) + 1);
  }
  return { texture, path: 'uncompressed', internalFormat: 'RGBA8', gpuBytes: data.byteLength };
}

/**
 * Uploads one byte per texel as R8 (the shader reads `.r`), every level given, filtered as a
 * normal map is (trilinear, repeat); rows top first unless `rowsBottomUp` (then as they are),
 * flipped on the way as the maps are: Toksvig's kept length.
 */
export function uploadR8(
  gl: WebGL2RenderingContext,
  image: { levels: ReadonlyArray<{ width: number; height: number; data: Uint8Array }>; rowsBottomUp?: boolean },
): UploadedTexture {
  const texture = createTexture(gl);
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  let gpuBytes = 0;
  image.levels.forEach((level, i) => {
    const data = image.rowsBottomUp ? level.data : flipRows(level.data, level.width, level.height);
    gl.texImage2D(gl.TEXTURE_2D, i, gl.R8, level.width, level.height, 0, gl.RED, gl.UNSIGNED_BYTE, data);
    gpuBytes += data.byteLength;
  });
  setSampling(gl, image.levels.length);
  return { texture, path: 'uncompressed', internalFormat: 'R8', gpuBytes };
}

/**
 * Uploads a colour image as SRGB8_ALPHA8 with a generated mip chain: the sampler then decodes
 * sRGB to linear before filtering, so lighting maths sees linear colour. The image must
 * already be flipped (createImageBitmap with imageOrientation: 'flipY').
 */
export function uploadColourImage(gl: WebGL2RenderingContext, image: TexImageSource): UploadedTexture {
  const texture = createTexture(gl);
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.SRGB8_ALPHA8, gl.RGBA, gl.UNSIGNED_BYTE, image);
  gl.generateMipmap(gl.TEXTURE_2D);
  const width = (image as { width: number }).width;
  const height = (image as { height: number }).height;
  setSampling(gl, Math.floor(Math.log2(Math.max(width, height))) + 1);
  return { texture, path: 'uncompressed', internalFormat: 'SRGB8_ALPHA8', gpuBytes: Math.round((width * height * 4 * 4) / 3) };
}

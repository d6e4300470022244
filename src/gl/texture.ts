/**
 * Textures on the GPU: the DDS and KTX2 normal maps (compressed when the GPU can sample them and
 * the lab can flip their blocks, decoded on the CPU otherwise) and the sRGB colour texture.
 *
 * Both are flipped vertically on the way (see src/texture/flip.ts): files store the top row
 * first, GL puts the first row at v = 0.
 */
import type { DDSImage } from '../texture/dds';
import { decodeToRGBA8 } from '../texture/decode';
import { canFlipBlocks, flipLevelVertically } from '../texture/flip';
import type { TextureFormat } from '../texture/formats';

export interface CompressionSupport {
  s3tc: WEBGL_compressed_texture_s3tc | null;
  s3tcSrgb: WEBGL_compressed_texture_s3tc_srgb | null;
  rgtc: EXT_texture_compression_rgtc | null;
  /** ETC2 and EAC (the phones' formats): sampled compressed only where the lab can flip them, EAC. */
  etc: WEBGL_compressed_texture_etc | null;
}

export function queryCompressionSupport(gl: WebGL2RenderingContext): CompressionSupport {
  return {
    s3tc: gl.getExtension('WEBGL_compressed_texture_s3tc'),
    s3tcSrgb: gl.getExtension('WEBGL_compressed_texture_s3tc_srgb'),
    rgtc: gl.getExtension('EXT_texture_compression_rgtc'),
    etc: gl.getExtension('WEBGL_compressed_texture_etc'),
  };
}

export interface UploadedTexture {
  texture: WebGLTexture;
  /** How the texels reached the GPU, for the page to say. */
  path: 'compressed' | 'cpu-decoded' | 'uncompressed';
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

/** Formats whose blocks the lab cannot flip for GL without decoding them (src/texture/flip.ts). */
const NOT_FLIPPABLE: ReadonlySet<TextureFormat> = new Set<TextureFormat>(['etc2-rgb', 'bc7', 'astc-4x4']);

/** The compressed internal format for a DDS image, or null when this GPU cannot sample it. */
function compressedFormat(format: TextureFormat, srgb: boolean, support: CompressionSupport): [number, string] | null {
  const { s3tc, s3tcSrgb, rgtc, etc } = support;
  switch (format) {
    case 'bc1':
      if (srgb) return s3tcSrgb && [s3tcSrgb.COMPRESSED_SRGB_S3TC_DXT1_EXT, 'COMPRESSED_SRGB_S3TC_DXT1_EXT'];
      return s3tc && [s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT, 'COMPRESSED_RGB_S3TC_DXT1_EXT'];
    case 'bc3':
      if (srgb) return s3tcSrgb && [s3tcSrgb.COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT, 'COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT'];
      return s3tc && [s3tc.COMPRESSED_RGBA_S3TC_DXT5_EXT, 'COMPRESSED_RGBA_S3TC_DXT5_EXT'];
    case 'bc4':
      return rgtc && [rgtc.COMPRESSED_RED_RGTC1_EXT, 'COMPRESSED_RED_RGTC1_EXT'];
    case 'bc5':
      return rgtc && [rgtc.COMPRESSED_RED_GREEN_RGTC2_EXT, 'COMPRESSED_RED_GREEN_RGTC2_EXT'];
    case 'rgba8':
      return null;
    case 'eac-r11':
      return etc && [etc.COMPRESSED_R11_EAC, 'COMPRESSED_R11_EAC'];
    case 'eac-rg11':
      return etc && [etc.COMPRESSED_RG11_EAC, 'COMPRESSED_RG11_EAC'];
    // Their blocks cannot be flipped without decoding (see NOT_FLIPPABLE): ETC2 goes through the
    // CPU decoder; BC7 and ASTC have none, so decodeToRGBA8 throws NoCPUDecoderError for them.
    case 'etc2-rgb':
    case 'bc7':
    case 'astc-4x4':
      return null;
  }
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

/** Uploads every mip level of a DDS image to a new texture bound on TEXTURE_2D. */
export function uploadDDS(gl: WebGL2RenderingContext, image: DDSImage, support: CompressionSupport): UploadedTexture {
  const texture = createTexture(gl);
  try {
    return fillDDS(gl, texture, image, support);
  } catch (error) {
    gl.deleteTexture(texture); // nothing half-made stays on the GPU
    throw error;
  }
}

function fillDDS(gl: WebGL2RenderingContext, texture: WebGLTexture, image: DDSImage, support: CompressionSupport): UploadedTexture {
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  const compressed = compressedFormat(image.format, image.srgb, support);
  const flippable = image.levels.every((level) => canFlipBlocks(level.height));
  let gpuBytes = 0;
  if (compressed && flippable) {
    const [internalFormat, name] = compressed;
    image.levels.forEach((level, i) => {
      const data = flipLevelVertically(image.format, level.width, level.height, level.data);
      gl.compressedTexImage2D(gl.TEXTURE_2D, i, internalFormat, level.width, level.height, 0, data);
      gpuBytes += data.byteLength;
    });
    setSampling(gl, image.levels.length);
    return { texture, path: 'compressed', internalFormat: name, gpuBytes };
  }
  const internalFormat = image.srgb ? gl.SRGB8_ALPHA8 : gl.RGBA8;
  image.levels.forEach((level, i) => {
    const rgba = decodeToRGBA8(image.format, level.width, level.height, level.data);
    const data = flipLevelVertically('rgba8', level.width, level.height, rgba);
    gl.texImage2D(gl.TEXTURE_2D, i, internalFormat, level.width, level.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
    gpuBytes += data.byteLength;
  });
  setSampling(gl, image.levels.length);
  const decodedBecause = NOT_FLIPPABLE.has(image.format) || (compressed && !flippable) ? 'not-flippable' : 'no-extension';
  return { texture, path: 'cpu-decoded', internalFormat: image.srgb ? 'SRGB8_ALPHA8' : 'RGBA8', gpuBytes, decodedBecause };
}

/**
 * Uploads an RGBA8 image given top row first (flipped on the way). `nearest` samples without
 * filtering or mips, so every texel shows as the block it is: for data views such as the error map.
 */
export function uploadRGBA(gl: WebGL2RenderingContext, image: { width: number; height: number; rgba: Uint8Array }, options: { nearest?: boolean } = {}): UploadedTexture {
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
  return { texture, path: 'uncompressed', internalFormat: 'SRGB8_ALPHA8', gpuBytes: Math.round(width * height * 4 * 4 / 3) };
}

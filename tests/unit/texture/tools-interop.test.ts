/**
 * Files from tools we did not write, read and decoded here; our files read and decoded by those
 * tools. Debian packages: imagemagick (`convert`), libnvtt-bin (`nvcompress`, `nvdecompress`,
 * NVIDIA Texture Tools 2.0), astcenc (ARM's ASTC encoder). A tool that is not installed skips
 * its tests and says which package brings it.
 *
 * Tolerances: the BC1/BC3/BC5 decoders of ImageMagick 6 and NVTT 2.0 agree with ours to the
 * bit (0 levels) on these maps; BC5 has no blue, which NVTT fills with z and we leave 0, so only
 * red and green are compared. Nothing here decodes ETC2/EAC (see codecs/etc2/etc2.test.ts for the
 * reference-decoder fixture) or KTX2; ASTC has no CPU decoder here, so its blocks are checked to
 * pass through our containers unchanged and astcenc's own decode of them is compared.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { delimiter, join } from 'node:path';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { wavyNormals } from '../../../src/assets/wavy';
import { writeASTCFile } from '../../../src/texture/containers/astc-file';
import { readDDS, writeDDS } from '../../../src/texture/containers/dds';
import { decodeToRGBA8 } from '../../../src/texture/decode';
import { readKTX2, writeKTX2 } from '../../../src/texture/containers/ktx2';
import { compareNormals } from '../../../src/texture/normals/normal-error';
import { encodeNormalMap, unpackNormals } from '../../../src/texture/normal-codec';
import { encodeNormalsRGBA8 } from '../../../src/texture/normals/normal-map';
import { readTextureFile } from '../../../src/texture/containers/texture-file';

const PACKAGES: Record<string, string> = {
  convert: 'imagemagick',
  nvcompress: 'libnvtt-bin',
  nvdecompress: 'libnvtt-bin',
  astcenc: 'astcenc',
};
const has = (tool: string) => (process.env.PATH ?? '').split(delimiter).some((dir) => existsSync(join(dir, tool)));
const missing = Object.keys(PACKAGES).filter((tool) => !has(tool));
if (missing.length > 0) {
  console.warn(
    `tools-interop: skipping the tests of ${missing.join(', ')}: not installed (sudo apt-get install ${[...new Set(missing.map((t) => PACKAGES[t]))].join(' ')}).`,
  );
}

const dir = mkdtempSync(join(tmpdir(), 'nml-tools-'));
const SIZE = 64;
const field = wavyNormals(SIZE, SIZE);
const source = encodeNormalsRGBA8(field);
const png = join(dir, 'wavy.png');
{
  const image = new PNG({ width: SIZE, height: SIZE });
  image.data = Buffer.from(source);
  writeFileSync(png, PNG.sync.write(image));
}
const run = (tool: string, ...args: string[]) => execFileSync(tool, args, { stdio: ['ignore', 'pipe', 'pipe'] });
const file = (name: string) => join(dir, name);
const bytesOf = (name: string) => new Uint8Array(readFileSync(file(name)));

/** ImageMagick's decode of any image, level 0, as RGBA8. */
const magick = (path: string) => new Uint8Array(run('convert', `${path}[0]`, '-depth', '8', 'rgba:-'));

/** An uncompressed TGA (what nvdecompress writes) as RGBA8, rows top first. */
function readTGA(path: string): Uint8Array {
  const b = readFileSync(path);
  expect(b[2]).toBe(2); // uncompressed true colour
  const [w, h, bpp, top] = [b.readUInt16LE(12), b.readUInt16LE(14), b[16] / 8, (b[17] & 0x20) !== 0];
  const out = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const s = 18 + b[0] + ((top ? y : h - 1 - y) * w + x) * bpp;
      out.set([b[s + 2], b[s + 1], b[s], bpp === 4 ? b[s + 3] : 255], (y * w + x) * 4);
    }
  }
  return out;
}

/**
 * Largest difference over the given channels, in 8-bit levels; a channel may be a pair
 * [channel of a, channel of b] where the two hold the same thing in different places.
 */
function maxDifference(a: Uint8Array, b: Uint8Array, channels: ReadonlyArray<number | readonly [number, number]> = [0, 1, 2, 3]): number {
  expect(a.length).toBe(b.length);
  let max = 0;
  for (let i = 0; i < a.length; i += 4) {
    for (const c of channels) {
      const [ca, cb] = typeof c === 'number' ? [c, c] : c;
      max = Math.max(max, Math.abs(a[i + ca] - b[i + cb]));
    }
  }
  return max;
}

const level0 = (bytes: Uint8Array) => {
  const image = readTextureFile(bytes);
  return decodeToRGBA8(image.format, image.levels[0].width, image.levels[0].height, image.levels[0].data);
};

describe.skipIf(!has('convert'))('ImageMagick (imagemagick)', () => {
  it('its uncompressed 24-bit RGB DDS with mips is read, level 0 equal to the PNG it came from', () => {
    run('convert', png, '-alpha', 'off', '-define', 'dds:compression=none', file('im-rgb24.dds'));
    const bytes = bytesOf('im-rgb24.dds');
    expect(new DataView(bytes.buffer).getUint32(88, true)).toBe(24); // really the 24-bit layout
    const image = readDDS(bytes);
    expect(image).toMatchObject({ format: 'rgba8', width: SIZE, height: SIZE });
    expect(image.levels).toHaveLength(7);
    expect(maxDifference(image.levels[0].data, source)).toBe(0);
  });

  it('its 32-bit BGRA DDS is read exactly', () => {
    run('convert', png, '-define', 'dds:compression=none', file('im-bgra.dds'));
    expect(maxDifference(readDDS(bytesOf('im-bgra.dds')).levels[0].data, source)).toBe(0);
  });

  it.each(['dxt1', 'dxt5'])('its %s DDS decodes here exactly as ImageMagick decodes it', (compression) => {
    run('convert', png, '-define', `dds:compression=${compression}`, file(`im-${compression}.dds`));
    expect(maxDifference(level0(bytesOf(`im-${compression}.dds`)), magick(file(`im-${compression}.dds`)))).toBe(0);
  });

  it('reads our DXT1, DXT5nm and BGRA-ordered RGBA8 DDS files as our decoder does', () => {
    for (const format of ['bc1', 'bc3n', 'rgba8'] as const) {
      const name = `ours-${format}.dds`;
      // ImageMagick 6 reads every 32-bit DDS as BGRA whatever its masks say, so the
      // uncompressed map goes out in the byte order most readers assume.
      writeFileSync(file(name), writeDDS(encodeNormalMap(field, { format, quality: 'fast' }), { uncompressedOrder: 'bgra' }));
      expect(maxDifference(magick(file(name)), level0(bytesOf(name)))).toBe(0);
    }
  });
});

describe.skipIf(!has('nvcompress') || !has('nvdecompress'))('NVIDIA Texture Tools 2.0 (libnvtt-bin)', () => {
  it.each([
    ['-bc1', 'bc1', [0, 1, 2]],
    // DXT5nm: nvcompress marks its file as a normal map (DDPF_NORMAL), and nvdecompress then
    // writes the normal back as RGB: our alpha (x) is its red, green (y) its green.
    ['-bc3n', 'bc3', [[3, 0], 1]],
    ['-bc5', 'bc5', [0, 1]],
    ['-rgb', 'rgba8', [0, 1, 2]],
  ] as const)(
    'nvcompress %s: read as %s with its mip chain, decoded as nvdecompress decodes it',
    (option, format, channels: ReadonlyArray<number | readonly [number, number]>) => {
      const name = `nv${option}.dds`;
      run('nvcompress', option, ...(option === '-bc5' || option === '-bc3n' ? ['-normal'] : []), png, file(name));
      const image = readDDS(bytesOf(name));
      expect(image).toMatchObject({ format, width: SIZE, height: SIZE });
      expect(image.levels).toHaveLength(7);
      run('nvdecompress', file(name));
      expect(maxDifference(level0(bytesOf(name)), readTGA(file(`nv${option}.tga`)), channels)).toBe(0);
    },
  );

  it('nvdecompress decodes our DXT1, DXT5nm and BC5 (ATI2) files as our decoder does', () => {
    for (const [format, channels] of [
      ['bc1', [0, 1, 2]],
      ['bc3n', [0, 1, 2]],
      ['bc5', [0, 1]],
    ] as const) {
      const name = `ours-nv-${format}.dds`;
      writeFileSync(file(name), writeDDS(encodeNormalMap(field, { format, quality: 'fast' })));
      run('nvdecompress', file(name));
      expect(maxDifference(readTGA(file(`ours-nv-${format}.tga`)), level0(bytesOf(name)), [...channels])).toBe(0);
    }
  });
});

describe.skipIf(!has('astcenc'))('ARM astcenc (astcenc)', () => {
  it('its 4×4 .astc file is read as ASTC blocks, which pass through our KTX2 and .astc writers unchanged', () => {
    run('astcenc', '-cl', png, file('a.astc'), '4x4', '-medium', '-silent');
    const bytes = bytesOf('a.astc');
    const image = readTextureFile(bytes);
    expect(image).toMatchObject({ format: 'astc', width: SIZE, height: SIZE });
    expect(image.levels[0].data).toEqual(bytes.subarray(16));
    const viaKTX2 = readKTX2(writeKTX2(image));
    expect(viaKTX2.levels[0].data).toEqual(image.levels[0].data);
    // astcenc decodes our re-written file exactly as it decodes its own.
    writeFileSync(file('ours.astc'), writeASTCFile(viaKTX2));
    run('astcenc', '-dl', file('a.astc'), file('a.png'), '-silent');
    run('astcenc', '-dl', file('ours.astc'), file('ours.png'), '-silent');
    expect(maxDifference(magick(file('ours.png')), magick(file('a.png')))).toBe(0);
  });

  it('reads our RGBA8 DDS as its input: the same blocks as from the PNG', () => {
    writeFileSync(
      file('ours-rgba8.dds'),
      writeDDS({ format: 'rgba8', width: SIZE, height: SIZE, srgb: false, levels: [{ width: SIZE, height: SIZE, data: source }] }),
    );
    run('astcenc', '-cl', png, file('from-png.astc'), '4x4', '-medium', '-silent');
    run('astcenc', '-cl', file('ours-rgba8.dds'), file('from-dds.astc'), '4x4', '-medium', '-silent');
    expect(bytesOf('from-dds.astc')).toEqual(bytesOf('from-png.astc'));
  });

  it('its decoded DDS (24-bit, its own masks) is read, equal to its PNG decode', () => {
    run('astcenc', '-cl', png, file('b.astc'), '4x4', '-medium', '-silent');
    run('astcenc', '-dl', file('b.astc'), file('b.dds'), '-silent');
    run('astcenc', '-dl', file('b.astc'), file('b.png'), '-silent');
    expect(maxDifference(readDDS(bytesOf('b.dds')).levels[0].data, magick(file('b.png')))).toBe(0);
  });

  it("-normal writes ARM's two-channel layout (x in RGB, y in alpha): read as xy-ra it is the source to within 1° mean", () => {
    run('astcenc', '-cl', png, file('n.astc'), '4x4', '-medium', '-normal', '-silent');
    run('astcenc', '-dl', file('n.astc'), file('n.png'), '-silent');
    const decoded = magick(file('n.png'));
    for (let i = 0; i < decoded.length; i += 4) expect([decoded[i + 1], decoded[i + 2]]).toEqual([decoded[i], decoded[i]]);
    const { stats } = compareNormals(field, unpackNormals(decoded, SIZE, SIZE, 'xy-ra'));
    expect(stats.mean).toBeLessThan(1);
    // Read the ordinary way (z from blue), the same texels are nowhere near.
    expect(compareNormals(field, unpackNormals(decoded, SIZE, SIZE, 'xyz')).stats.mean).toBeGreaterThan(10);
  });
});

/**
 * TextureCache uploads only what a pass reads, each image once, decodes on the CPU a map the GPU
 * cannot sample, and makes the frame wait while a map is on its way.
 */
import { describe, expect, it } from 'vitest';
import { queryCompressionSupport } from '../../../src/gl/texture';
import type { RGBAImage, TextureSource } from '../../../src/scene/renderer';
import type { Pass } from '../../../src/scene/scene';
import { TextureCache } from '../../../src/scene/texture-cache';
import type { DDSImage } from '../../../src/texture/containers/dds';
import type { TextureFormat } from '../../../src/texture/storage';
import type { NormalFormat } from '../../../src/texture/normal-codec';
import { asWebGL2, fakeOf, FakeGL, FakeTexture, type FakeGLOptions } from '../fakes/fake-gl';

/** A DDS image with a full mip chain of 4×4 blocks (8 bytes each), every byte `fill`. */
function dds(side: number, fill: number, format: TextureFormat = 'bc1'): DDSImage {
  const levels = [];
  for (let size = side; size >= 1; size = Math.floor(size / 2)) {
    const blocks = Math.ceil(size / 4) ** 2;
    levels.push({ width: size, height: size, data: new Uint8Array(blocks * 8).fill(fill) });
  }
  return { format, width: side, height: side, levels, srgb: false };
}

function errorRamp(side: number, fill: number): RGBAImage {
  return { width: side, height: side, rgba: new Uint8Array(side * side * 4).fill(fill) };
}

function pass(format: NormalFormat | null, reads: Partial<Pass['reads']>): Pass {
  return {
    from: 0,
    tangents: 'own' as const,
    to: 1,
    format,
    reads: { colour: true, normalMap: false, errorImage: false, ...reads },
    defines: {},
    uniforms: [],
  };
}

const reading = (format: NormalFormat) => pass(format, { normalMap: true });
const showingError = (format: NormalFormat) => pass(format, { colour: false, errorImage: true });

/** A source whose maps the test hands over (or holds back: null) and that counts what is asked. */
class MapsOnTheirWay {
  readonly normalMaps = new Map<NormalFormat, DDSImage | null>();
  readonly errorImages = new Map<NormalFormat, RGBAImage | null>();
  readonly asked: string[] = [];

  /**
   * As the renderer's TextureSource. The one cast here: TextureCache reads only normalMap and
   * errorImage; the colour image (a browser ImageBitmap) and the meshes do not exist in Node.
   */
  asSource(): TextureSource {
    const source: Pick<TextureSource, 'normalMap' | 'errorImage'> = {
      normalMap: (format) => (this.asked.push(`normalMap ${format}`), this.normalMaps.get(format) ?? null),
      errorImage: (format) => (this.asked.push(`errorImage ${format}`), this.errorImages.get(format) ?? null),
    };
    return source as TextureSource;
  }
}

function setUp(options: FakeGLOptions = { extensions: ['WEBGL_compressed_texture_s3tc', 'EXT_texture_compression_rgtc'] }) {
  const gl = new FakeGL(options);
  let uploads = 0;
  const cache = new TextureCache(asWebGL2(gl), queryCompressionSupport(asWebGL2(gl)), () => uploads++);
  const maps = new MapsOnTheirWay();
  return { gl, cache, maps, source: maps.asSource(), uploads: () => uploads };
}

const fake = (texture: { texture: WebGLTexture } | null | undefined): FakeTexture => {
  if (!texture) throw new Error('No texture.');
  return fakeOf(texture.texture, FakeTexture);
};

describe('TextureCache uploads only what a pass reads', () => {
  it('a pass that reads the normal map gets it, and the error image is not even asked for', () => {
    const { gl, cache, maps, source, uploads } = setUp();
    maps.normalMaps.set('bc1', dds(8, 0x11));
    maps.errorImages.set('bc1', errorRamp(8, 0x22));
    const [textures] = cache.forPasses([reading('bc1')], source) ?? [];
    expect(textures?.errorImage).toBeNull();
    expect(maps.asked).toEqual(['normalMap bc1']);
    expect(gl.live().textures).toBe(1);
    expect(uploads()).toBe(1);
    // DXT1 on a GPU that samples it: every level compressed, as the file has them.
    const levels = fake(textures?.normalMap).levels;
    expect(levels.map((l) => [l.level, l.width, l.compressed])).toEqual([
      [0, 8, true],
      [1, 4, true],
      [2, 2, true],
      [3, 1, true],
    ]);
    expect(textures?.normalMap?.path).toBe('compressed');
  });

  it('a pass that shows the error reads only the error image, unfiltered', () => {
    const { gl, cache, maps, source } = setUp();
    maps.normalMaps.set('bc1', dds(8, 0x11));
    maps.errorImages.set('bc1', errorRamp(8, 0x22));
    const [textures] = cache.forPasses([showingError('bc1')], source) ?? [];
    expect(textures?.normalMap).toBeNull();
    expect(maps.asked).toEqual(['errorImage bc1']);
    const texture = fake(textures?.errorImage);
    expect(texture.parameters.get(gl.TEXTURE_MIN_FILTER)).toBe(gl.NEAREST);
    expect(texture.parameters.get(gl.TEXTURE_MAG_FILTER)).toBe(gl.NEAREST);
    expect(gl.live().textures).toBe(1);
  });

  it('a pass that reads the kept length gets it, made from the RGBA8 map (once, as RGBA8 levels), and no other pass asks for it', async () => {
    const { gl, cache, maps, source, uploads } = setUp();
    maps.normalMaps.set('bc1', dds(8, 0x11));
    const [plain] = cache.forPasses([reading('bc1')], source) ?? [];
    expect(plain).not.toHaveProperty('normalLength');
    expect(maps.asked).toEqual(['normalMap bc1']);
    const toksvig = pass('bc1', { normalMap: true, normalLength: true });
    expect(cache.forPasses([toksvig], source)).toBeNull(); // the RGBA8 map is still on its way: the frame waits
    const flat = new Uint8Array(8 * 8 * 4).fill(255).map((v, i) => (i % 4 === 0 || i % 4 === 1 ? 128 : v));
    const rgba8 = { ...dds(8, 0, 'rgba8'), levels: [{ width: 8, height: 8, data: flat }] };
    maps.normalMaps.set('rgba8', rgba8);
    await cache.loadDecoders(); // RGBA8 goes up through them, as the reference map does
    const [textures] = cache.forPasses([toksvig], source) ?? [];
    const lengths = fake(textures?.normalLength);
    expect(lengths.levels.map((l) => [l.level, l.width, l.compressed])).toEqual([[0, 8, false]]);
    expect(uploads()).toBe(2);
    cache.forPasses([toksvig], source);
    expect(uploads()).toBe(2);
    expect(gl.live().textures).toBe(2);
    cache.clear();
    expect(gl.live().textures).toBe(0);
  });

  it('a pass without a normal map reads nothing', () => {
    const { gl, cache, source, maps } = setUp();
    expect(cache.forPasses([pass(null, {})], source)).toEqual([{ normalMap: null, errorImage: null }]);
    expect(maps.asked).toEqual([]);
    expect(gl.count('createTexture')).toBe(0);
  });

  it('two strips with two formats get two textures; the same format twice, one', () => {
    const { gl, cache, maps, source } = setUp();
    maps.normalMaps.set('bc1', dds(8, 1));
    maps.normalMaps.set('bc1-xy', dds(8, 2));
    const split = cache.forPasses([reading('bc1'), reading('bc1-xy')], source);
    expect(split?.[0].normalMap?.texture).not.toBe(split?.[1].normalMap?.texture);
    expect(gl.live().textures).toBe(2);
    const same = cache.forPasses([reading('bc1'), reading('bc1')], source);
    expect(same?.[0].normalMap?.texture).toBe(same?.[1].normalMap?.texture);
    expect(same?.[0].normalMap?.texture).toBe(split?.[0].normalMap?.texture);
    expect(gl.count('createTexture')).toBe(2);
  });

  it('where the GPU cannot sample DXT1, the map is decoded on the CPU and uploaded as RGBA8, once the decoders have loaded', async () => {
    const { gl, cache, maps, source } = setUp({ extensions: [] });
    maps.normalMaps.set('bc1', dds(8, 0x33));
    // The CPU decoders are not part of the first load: the first frame waits for them, as for a map.
    expect(cache.forPasses([reading('bc1')], source)).toBeNull();
    expect(gl.count('texImage2D')).toBe(0);
    await cache.loadDecoders();
    const texture = cache.forPasses([reading('bc1')], source)?.[0].normalMap;
    expect(texture?.path).toBe('cpu-decoded');
    expect(fake(texture).levels.map((l) => [l.internalFormat, l.byteLength])).toEqual([
      [gl.RGBA8, 8 * 8 * 4],
      [gl.RGBA8, 4 * 4 * 4],
      [gl.RGBA8, 2 * 2 * 4],
      [gl.RGBA8, 1 * 1 * 4],
    ]);
    expect(gl.count('compressedTexImage2D')).toBe(0);
  });
});

describe('an image is uploaded once; a new one for a format replaces the old', () => {
  it('the same image every frame: no GL work after the first', () => {
    const { gl, cache, maps, source, uploads } = setUp();
    maps.normalMaps.set('bc1', dds(8, 1));
    const first = cache.forPasses([reading('bc1')], source);
    const callsAfterUpload = gl.calls.length;
    for (let frame = 0; frame < 5; frame++) expect(cache.forPasses([reading('bc1')], source)).toEqual(first);
    expect(gl.calls.length).toBe(callsAfterUpload);
    expect(uploads()).toBe(1);
  });

  it('a new CPU image (a map measured at another effort) deletes the old texture and uploads the new', () => {
    const { gl, cache, maps, source, uploads } = setUp();
    maps.normalMaps.set('bc1', dds(8, 1));
    const old = fake(cache.forPasses([reading('bc1')], source)?.[0].normalMap);
    maps.normalMaps.set('bc1', dds(8, 2));
    const replaced = fake(cache.forPasses([reading('bc1')], source)?.[0].normalMap);
    expect(replaced).not.toBe(old);
    expect(old.deleted).toBe(true);
    expect(replaced.deleted).toBe(false);
    expect(gl.live().textures).toBe(1);
    expect(uploads()).toBe(2);
  });

  it('replacing one format’s map leaves the other format’s texture alone', () => {
    const { cache, maps, source } = setUp();
    maps.normalMaps.set('bc1', dds(8, 1));
    maps.normalMaps.set('bc5', dds(8, 2));
    const before = cache.forPasses([reading('bc1'), reading('bc5')], source);
    maps.normalMaps.set('bc1', dds(8, 3));
    const after = cache.forPasses([reading('bc1'), reading('bc5')], source);
    expect(after?.[1].normalMap?.texture).toBe(before?.[1].normalMap?.texture);
    expect(fake(before?.[1].normalMap).deleted).toBe(false);
  });

  it('an error image is the same image while its pixels are the same array (the source wraps it anew each time)', () => {
    const { cache, maps, source, uploads } = setUp();
    const pixels = errorRamp(8, 5).rgba;
    maps.errorImages.set('bc1', { width: 8, height: 8, rgba: pixels });
    const first = cache.forPasses([showingError('bc1')], source);
    maps.errorImages.set('bc1', { width: 8, height: 8, rgba: pixels });
    expect(cache.forPasses([showingError('bc1')], source)).toEqual(first);
    expect(uploads()).toBe(1);
    maps.errorImages.set('bc1', errorRamp(8, 6));
    const replaced = cache.forPasses([showingError('bc1')], source);
    expect(fake(first?.[0].errorImage).deleted).toBe(true);
    expect(fake(replaced?.[0].errorImage).deleted).toBe(false);
  });
});

describe('while an image is on its way', () => {
  it('is null, uploads nothing, and uploads when the image arrives', () => {
    const { gl, cache, maps, source } = setUp();
    expect(cache.forPasses([reading('bc1')], source)).toBeNull();
    expect(gl.count('createTexture')).toBe(0);
    maps.normalMaps.set('bc1', dds(8, 1));
    expect(cache.forPasses([reading('bc1')], source)?.[0].normalMap?.path).toBe('compressed');
  });

  it('one strip’s map missing makes the whole frame wait', () => {
    const { cache, maps, source } = setUp();
    maps.normalMaps.set('bc1', dds(8, 1));
    expect(cache.forPasses([reading('bc1'), reading('bc1-xy')], source)).toBeNull();
    maps.errorImages.set('bc1', null);
    expect(cache.forPasses([showingError('bc1')], source)).toBeNull();
  });
});

describe('clear', () => {
  it('deletes every texture, normal maps and error images, and is safe to call twice', () => {
    const { gl, cache, maps, source } = setUp();
    maps.normalMaps.set('bc1', dds(8, 1));
    maps.normalMaps.set('bc5', dds(8, 2));
    maps.errorImages.set('bc1', errorRamp(8, 3));
    cache.forPasses([reading('bc1'), reading('bc5')], source);
    cache.forPasses([showingError('bc1')], source);
    expect(gl.live().textures).toBe(3);
    cache.clear();
    expect(gl.live().textures).toBe(0);
    cache.clear();
    expect(gl.repeatedDeletes).toEqual([]);
    expect(gl.errors).toEqual([]);
  });

  it('after it, the same images are uploaded again (never a deleted texture handed out)', () => {
    const { cache, maps, source, uploads } = setUp();
    maps.normalMaps.set('bc1', dds(8, 1));
    const before = fake(cache.forPasses([reading('bc1')], source)?.[0].normalMap);
    cache.clear();
    const after = fake(cache.forPasses([reading('bc1')], source)?.[0].normalMap);
    expect(after).not.toBe(before);
    expect(after.deleted).toBe(false);
    expect(uploads()).toBe(2);
  });
});

describe('a map this GPU cannot sample and the lesson cannot decode', () => {
  /** 8×8 of BC7 blocks that are not mode 6 (first byte 0x02: mode 1), which only a GPU decodes here. */
  const bc7 = (): DDSImage => {
    const image = dds(8, 2, 'bc7');
    return { ...image, levels: image.levels.map((level) => ({ ...level, data: new Uint8Array(level.data.byteLength * 2).fill(2) })) };
  };

  it('is a flat normal (1×1 RGBA8) that says which extension is missing, and the other side keeps its map', async () => {
    const { gl, cache, maps, source } = setUp();
    maps.normalMaps.set('bc1', dds(8, 1));
    maps.normalMaps.set('bc7', bc7());
    await cache.loadDecoders();
    const [left, right] = cache.forPasses([reading('bc1'), reading('bc7')], source) ?? [];
    expect(left.normalMap?.path).toBe('compressed');
    expect(right.normalMap).toMatchObject({ path: 'unavailable', missingExtension: 'EXT_texture_compression_bptc', gpuBytes: 4 });
    expect(fake(right.normalMap).levels.map((l) => [l.internalFormat, l.byteLength])).toEqual([[gl.RGBA8, 4]]);
    expect(gl.errors).toEqual([]);
  });

  it('with the extension, BC7 of any mode goes up compressed as the file holds it, its rows top first, and says so', () => {
    const { gl, cache, maps, source } = setUp({ extensions: ['EXT_texture_compression_bptc'] });
    maps.normalMaps.set('bc7', bc7());
    const texture = cache.forPasses([reading('bc7')], source)?.[0].normalMap;
    expect(texture).toMatchObject({ path: 'compressed', rowsTopDown: true, internalFormat: 'COMPRESSED_RGBA_BPTC_UNORM_EXT' });
    expect(gl.count('compressedTexImage2D')).toBe(4);
  });
});

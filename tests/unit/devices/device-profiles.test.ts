/**
 * Each device profile samples the formats that device does (desktop BC, phones ETC2/EAC and ASTC,
 * WebGL2 core RGBA8 alone), and a masked context answers as that device would.
 */
import { describe, expect, it } from 'vitest';
import { maskExtensions } from '../../../src/gl/context';
import { ktx2LoaderTarget } from '../../../src/devices/basis-targets';
import { extensionOf, normalFormatsOn, profileExtensions, samples } from '../../../src/devices/device-profiles';

describe('device profiles', () => {
  it('desktop samples the BC formats and BC7, phones ETC2/EAC and ASTC, WebGL2 core only RGBA8', () => {
    expect(normalFormatsOn('desktop')).toEqual(['rgba8', 'bc1', 'bc1-xy', 'bc3n', 'bc5', 'bc7']);
    expect(normalFormatsOn('android')).toEqual(['rgba8', 'etc2', 'etc2-xy', 'eac-rg', 'astc']);
    expect(normalFormatsOn('iphone')).toEqual(['rgba8', 'etc2', 'etc2-xy', 'eac-rg', 'astc']);
    expect(normalFormatsOn('core')).toEqual(['rgba8']);
    expect(samples('android', 'astc')).toBe(true);
    expect(samples('desktop', 'astc')).toBe(false);
    expect(samples('desktop', 'bc7')).toBe(true);
    expect(extensionOf('rgba8')).toBeNull();
  });

  it("picks KTX2Loader's transcode target as three.js r187 ranks them", () => {
    // UASTC: ASTC first where there is ASTC, else BC7; ETC1S: ETC1 (through the ETC extension) before BC7.
    expect(ktx2LoaderTarget('android', 'uastc')).toBe('astc-4x4');
    expect(ktx2LoaderTarget('iphone', 'uastc')).toBe('astc-4x4');
    expect(ktx2LoaderTarget('desktop', 'uastc')).toBe('bc7');
    expect(ktx2LoaderTarget('core', 'uastc')).toBe('rgba32');
    expect(ktx2LoaderTarget('android', 'etc1s')).toBe('etc1');
    expect(ktx2LoaderTarget('android', 'etc1s', { hasAlpha: true })).toBe('etc2');
    expect(ktx2LoaderTarget('desktop', 'etc1s')).toBe('bc7');
    expect(ktx2LoaderTarget('core', 'etc1s')).toBe('rgba32');
  });

  it('a masked context answers as the device would', () => {
    const enabled: string[] = [];
    const all = ['WEBGL_compressed_texture_s3tc', 'WEBGL_compressed_texture_etc', 'EXT_color_buffer_float'];
    const gl = {
      getExtension: (name: string) => (all.includes(name) ? (enabled.push(name), { name }) : null),
      getSupportedExtensions: () => [...all],
    } as unknown as WebGL2RenderingContext;
    let hidden = new Set<string>();
    maskExtensions(gl, () => hidden);
    expect(gl.getExtension('WEBGL_compressed_texture_s3tc')).not.toBeNull();
    hidden = new Set(['WEBGL_compressed_texture_s3tc']); // a phone: no S3TC
    expect(gl.getExtension('WEBGL_compressed_texture_s3tc')).toBeNull();
    expect(gl.getExtension('WEBGL_compressed_texture_etc')).not.toBeNull();
    expect(gl.getExtension('EXT_color_buffer_float')).not.toBeNull(); // not a compression extension: never hidden
    expect(gl.getSupportedExtensions()).toEqual(['WEBGL_compressed_texture_etc', 'EXT_color_buffer_float']);
    expect(profileExtensions('core')).toEqual([]);
  });
});

/**
 * The profile table: which formats the numbers favour (★ smallest, ◆ best), each format's GPU size
 * with mips, and one row per device with the formats it samples and KTX2Loader's picks.
 */
import { describe, expect, it } from 'vitest';
import { normalFormatsOn } from '../../../src/devices/device-profiles';
import { NORMAL_FORMAT_NAMES, NORMAL_FORMATS, type NormalFormat } from '../../../src/texture/normal-codec';
import { favoured, gpuBytesOf, profileRows, sameGpuFormat, type ProfileFormat } from '../../../src/workbench/profiles';

const entry = (format: NormalFormat, mean: number | null): ProfileFormat => ({
  format,
  gpuBytes: 0,
  bitsPerTexel: NORMAL_FORMATS[format].bitsPerTexel,
  figures: mean === null ? null : { mean, max: mean * 4 },
});

describe('what the numbers favour', () => {
  it('★ the lowest mean among the compressed formats of the fewest bits; ◆ the lowest mean among all compressed; RGBA8 never', () => {
    const formats = [entry('rgba8', 0.05), entry('bc1', 1.2), entry('bc1-xy', 0.9), entry('bc3n', 0.5), entry('bc5', 0.3)];
    expect(favoured(formats)).toEqual({ smallest: 'bc1-xy', best: 'bc5' });
  });

  it('a bigger format better than every small one does not become ★; a small one better than every big one is both', () => {
    expect(favoured([entry('bc1', 0.4), entry('bc5', 0.6)])).toEqual({ smallest: 'bc1', best: 'bc1' });
  });

  it('while no format of the smallest class is measured, ★ is withheld rather than given to a bigger class', () => {
    expect(favoured([entry('bc1', null), entry('bc1-xy', null), entry('bc5', 0.3)])).toEqual({ smallest: null, best: 'bc5' });
  });

  it('nothing measured, or RGBA8 alone (WebGL2 core): nothing favoured', () => {
    expect(favoured([entry('bc1', null), entry('bc5', null)])).toEqual({ smallest: null, best: null });
    expect(favoured([entry('rgba8', 0.05)])).toEqual({ smallest: null, best: null });
  });

  it('a tie goes to the first format in the list', () => {
    expect(favoured([entry('etc2', 1), entry('etc2-xy', 1)])).toEqual({ smallest: 'etc2', best: 'etc2' });
  });
});

describe('GPU size with mips', () => {
  it('DXT1 of 512²: 8 bytes per 4×4 block, down to 1×1 (the last three levels one block each)', () => {
    let expected = 0;
    for (let side = 512; side >= 1; side >>= 1) expected += Math.ceil(side / 4) ** 2 * 8;
    expect(gpuBytesOf('bc1', 512, 512)).toBe(expected);
    expect(expected).toBe(174776); // 170.7 KiB, as the workbench's side label says for the built-in maps
    expect(gpuBytesOf('bc5', 512, 512)).toBe(2 * expected);
    expect(gpuBytesOf('rgba8', 4, 2)).toBe(4 * 2 * 4 + 2 * 1 * 4 + 1 * 1 * 4);
  });
});

describe('the profile rows', () => {
  const figures = (format: NormalFormat) => ({ mean: 1 + NORMAL_FORMAT_NAMES.indexOf(format) / 10, max: 5 });
  const rows = profileRows({ width: 512, height: 512, figuresOf: figures });
  const byProfile = Object.fromEntries(rows.map((row) => [row.profile, row]));

  it('one row per profile, each with the formats that device samples natively, from the data', () => {
    expect(rows.map((row) => row.profile)).toEqual(['desktop', 'android', 'iphone', 'core']);
    for (const row of rows) expect(row.formats.map((f) => f.format)).toEqual(normalFormatsOn(row.profile));
    const android = byProfile.android.formats.map((f) => f.format);
    expect(android).not.toContain('bc1');
    expect(android).not.toContain('bc5');
    expect(android).toEqual(expect.arrayContaining(['rgba8', 'etc2', 'etc2-xy', 'eac-rg']));
    const desktop = byProfile.desktop.formats.map((f) => f.format);
    expect(desktop).not.toContain('etc2');
    expect(desktop).not.toContain('eac-rg');
    expect(desktop).toEqual(expect.arrayContaining(['rgba8', 'bc1', 'bc1-xy', 'bc3n', 'bc5']));
    expect(byProfile.core.formats.map((f) => f.format)).toEqual(['rgba8']);
  });

  it('KTX2Loader’s picks per profile for a Basis normal map (y in alpha), set against the numbers’ choice', () => {
    // UASTC: ASTC where there is ASTC, else BC7 (desktop); ETC1S with alpha: ETC2 RGBA on the phones, BC7 on desktop; RGBA32 on core.
    expect(rows.map((row) => [row.basis.uastc.target, row.basis.etc1s.target])).toEqual([
      ['bc7', 'bc7'],
      ['astc-4x4', 'etc2'],
      ['astc-4x4', 'etc2'],
      ['rgba32', 'rgba32'],
    ]);
    // ETC2 RGBA is not a format the lesson makes: it cannot agree with Android's ★ (plain ETC2 RGB); UASTC's ASTC is not ◆ (EAC RG11).
    expect(byProfile.android.smallest).toBe('etc2');
    expect(byProfile.android.basis.etc1s).toEqual({ target: 'etc2', figures: null, against: 'etc2', agrees: false });
    expect(byProfile.android.basis.uastc.agrees).toBe(false);
    expect(byProfile.desktop.basis.uastc).toMatchObject({ target: 'bc7', agrees: false });
    expect(byProfile.core.basis.uastc).toEqual({ target: 'rgba32', figures: null, against: null, agrees: false });
  });

  it('a built-in map’s Basis figures sit on the pick they were measured for, and nowhere else', () => {
    const withBasis = profileRows({
      width: 512,
      height: 512,
      figuresOf: figures,
      basisFiguresOf: (codec, target) =>
        codec === 'uastc' && target === 'astc-4x4' ? { mean: 0.36, max: 1.8, fileBitsPerTexel: 6.3 } : null,
    });
    const android = withBasis.find((row) => row.profile === 'android')!;
    expect(android.basis.uastc.figures).toEqual({ mean: 0.36, max: 1.8, fileBitsPerTexel: 6.3 });
    expect(android.basis.etc1s.figures).toBeNull();
    expect(withBasis.find((row) => row.profile === 'desktop')!.basis.uastc.figures).toBeNull();
  });

  it('same GPU format: ETC1 is ETC2 RGB, RGBA32 is RGBA8, BC1 is both DXT1 variants; ETC2 RGBA the lesson has not', () => {
    expect(sameGpuFormat('etc1', 'etc2-xy')).toBe(true);
    expect(sameGpuFormat('rgba32', 'rgba8')).toBe(true);
    expect(sameGpuFormat('bc1', 'bc1-xy')).toBe(true);
    expect(sameGpuFormat('bc3', 'bc3n')).toBe(true);
    expect(sameGpuFormat('bc7', 'bc5')).toBe(false);
    expect(NORMAL_FORMAT_NAMES.some((format) => sameGpuFormat('etc2', format))).toBe(false);
    expect(sameGpuFormat('bc1', null)).toBe(false);
  });
});

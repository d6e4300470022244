/**
 * `npm run encode` writes the container, mips and bytes its options ask for, and says which way
 * green points, flipping a DirectX-style map on --flip-green.
 */
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { testMap } from '../../../src/assets/test-maps';
import { readDDS } from '../../../src/texture/containers/dds';
import { readKTX2 } from '../../../src/texture/containers/ktx2';
import { flipGreen } from '../../../src/texture/normals/green-convention';
import { encodeNormalsRGBA8 } from '../../../src/texture/normals/normal-map';

const run = promisify(execFile);
const dir = mkdtempSync(join(tmpdir(), 'nml-cli-'));
const input = join(dir, 'bumps.png');
const png = new PNG({ width: 64, height: 32 });
png.data = Buffer.from(encodeNormalsRGBA8(testMap('bumps', 64)).subarray(0, 64 * 32 * 4));
writeFileSync(input, PNG.sync.write(png));

/** The command `npm run encode` runs (tsx scripts/encode.ts), as node with tsx's loader: the same program, without npx's start (about 0.5 s a run). */
async function encode(...args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  try {
    const { stdout, stderr } = await run(process.execPath, ['--import', 'tsx', 'scripts/encode.ts', ...args]);
    return { code: 0, stdout, stderr };
  } catch (error) {
    const e = error as { code: number; stdout: string; stderr: string };
    return { code: e.code, stdout: e.stdout, stderr: e.stderr };
  }
}

describe('npm run encode', () => {
  it.each([
    ['bc1', 'bc1', 'DXT1'],
    ['bc1-xy', 'bc1', 'DXT1'],
    ['bc3n', 'bc3', 'DXT5'],
    ['bc5', 'bc5', 'ATI2'],
  ])(
    '--format %s writes a DDS that readDDS reads back as %s (FourCC %s)',
    async (format, texture, fourCC) => {
      const output = join(dir, `out-${format}.dds`);
      const result = await encode(input, '--format', format, '--quality', 'fast', '-o', output);
      expect(result.code).toBe(0);
      expect(result.stdout).toMatch(/mean \d+\.\d+ {2}rms/);
      expect(result.stdout).toMatch(/MPix\/s/);
      const bytes = new Uint8Array(readFileSync(output));
      expect(String.fromCharCode(...bytes.subarray(84, 88))).toBe(fourCC);
      const image = readDDS(bytes);
      expect(image).toMatchObject({ format: texture, width: 64, height: 32 });
      expect(image.levels).toHaveLength(7);
    },
    30_000,
  );

  it.each([
    ['eac-rg', 'eac-rg', 155],
    ['etc2', 'etc2', 147],
    ['etc2-xy', 'etc2', 147],
  ])(
    '--format %s -o x.ktx2 writes a KTX2 file that readKTX2 reads back as %s (vkFormat %i)',
    async (format, texture, vkFormat) => {
      const output = join(dir, `out-${format}.ktx2`);
      const result = await encode(input, '--format', format, '--quality', 'fast', '-o', output);
      expect(result.code).toBe(0);
      expect(result.stdout).toMatch(/KTX2/);
      const bytes = new Uint8Array(readFileSync(output));
      expect(new DataView(bytes.buffer, bytes.byteOffset).getUint32(12, true)).toBe(vkFormat);
      const image = readKTX2(bytes);
      expect(image).toMatchObject({ format: texture, width: 64, height: 32 });
      expect(image.levels).toHaveLength(7);
    },
    60_000,
  );

  it('--container ktx2 overrides the extension; BC5 in KTX2 reads back as BC5', async () => {
    const output = join(dir, 'bc5-as-ktx2.dds');
    expect((await encode(input, '--format', 'bc5', '--container', 'ktx2', '--quality', 'fast', '-o', output)).code).toBe(0);
    expect(readKTX2(new Uint8Array(readFileSync(output))).format).toBe('bc5');
  }, 30_000);

  it('says which way green points, as a guess, and --flip-green flips a DirectX-style map', async () => {
    const flippedInput = join(dir, 'bumps-directx.png');
    const flipped = new PNG({ width: 64, height: 32 });
    flipped.data = Buffer.from(encodeNormalsRGBA8(flipGreen(testMap('bumps', 64))).subarray(0, 64 * 32 * 4));
    writeFileSync(flippedInput, PNG.sync.write(flipped));
    const asIs = await encode(input, '--format', 'rgba8', '--no-mips', '-o', join(dir, 'gl.dds'));
    expect(asIs.stdout).toMatch(/green: Probably OpenGL-style/);
    const directx = await encode(flippedInput, '--format', 'rgba8', '--no-mips', '-o', join(dir, 'dx.dds'));
    expect(directx.stdout).toMatch(/green: Probably DirectX-style.*Add --flip-green/);
    const fixed = await encode(flippedInput, '--format', 'rgba8', '--no-mips', '--flip-green', '-o', join(dir, 'fixed.dds'));
    expect(fixed.code).toBe(0);
    // Flipped back, the file holds the OpenGL-style map the test started from (to 1 level of rounding).
    const original = readDDS(new Uint8Array(readFileSync(join(dir, 'gl.dds')))).levels[0].data;
    const back = readDDS(new Uint8Array(readFileSync(join(dir, 'fixed.dds')))).levels[0].data;
    let max = 0;
    for (let i = 0; i < back.length; i++) max = Math.max(max, Math.abs(back[i] - original[i]));
    expect(max).toBeLessThanOrEqual(1);
  }, 120_000);

  it('--no-mips writes level 0 only', async () => {
    const output = join(dir, 'single.dds');
    expect((await encode(input, '--format', 'bc1', '--no-mips', '--quality', 'fast', '-o', output)).code).toBe(0);
    expect(readDDS(new Uint8Array(readFileSync(output))).levels).toHaveLength(1);
  }, 30_000);

  it('--threads 2 writes the bytes of --threads 1; --metric worst is a different file', async () => {
    const files = [
      ['1', 'mean'],
      ['2', 'mean'],
      ['1', 'worst'],
    ].map(([threads, metric]) => join(dir, `t${threads}-${metric}.dds`));
    const results = await Promise.all(
      [
        ['1', 'mean'],
        ['2', 'mean'],
        ['1', 'worst'],
      ].map(([threads, metric], i) =>
        encode(input, '--format', 'bc1', '--quality', 'high', '--threads', threads, '--metric', metric, '-o', files[i]),
      ),
    );
    expect(results.map((r) => r.code)).toEqual([0, 0, 0]);
    expect(results[1].stdout).toMatch(/2 threads/);
    const [one, two, worst] = files.map((f) => readFileSync(f));
    expect(two.equals(one)).toBe(true);
    expect(worst.equals(one)).toBe(false);
  }, 120_000);

  it.each([
    ['a bad metric', [input, '--format', 'bc1', '--metric', 'best', '-o', join(dir, 'x.dds')], /--metric must be mean or worst/],
    ['a bad thread count', [input, '--format', 'bc1', '--threads', '0', '-o', join(dir, 'x.dds')], /--threads must be a whole number/],
    ['a file that is not an image', [join(dir, 'out-bc1.dds'), '--format', 'bc1', '-o', join(dir, 'x.dds')], /neither a PNG nor a JPEG/],
    ['a missing file', [join(dir, 'nope.png'), '--format', 'bc1', '-o', join(dir, 'x.dds')], /Cannot read/],
    ['an unknown format', [input, '--format', 'bc9', '-o', join(dir, 'x.dds')], /--format must be one of/],
    [
      'ASTC, which astcenc makes',
      [input, '--format', 'astc', '-o', join(dir, 'x.ktx2')],
      /no ASTC encoder: .*astcenc -cl map\.png map\.astc 4x4 -medium -normal/,
    ],
    ['no output', [input, '--format', 'bc1'], /Name the output/],
    ['a bad quality', [input, '--format', 'bc1', '--quality', 'best', '-o', join(dir, 'x.dds')], /--quality must be fast or high/],
    ['EAC asked for in a DDS', [input, '--format', 'eac-rg', '-o', join(dir, 'x.dds')], /EAC RG11 has no DDS code.*x\.ktx2/],
    ['a bad container', [input, '--format', 'bc1', '--container', 'zip', '-o', join(dir, 'x.dds')], /--container must be dds or ktx2/],
  ])(
    '%s: exit code 1 and a clear message',
    async (_, args, message) => {
      const result = await encode(...args);
      expect(result.code).toBe(1);
      expect(result.stderr).toMatch(message);
    },
    30_000,
  );
});

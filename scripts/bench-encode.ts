/**
 * `npm run bench:encode`: error and speed of every encoder, on the lesson's wavy map and three
 * harder ones, side by side with libsquish (npm dxt-js: range fit and cluster fit, uniform
 * metric) and, where installed, ImageMagick's DDS writer — so the ratios hold on any machine.
 *
 * Error: angular error in degrees of level 0 against the float source normals (the shader's
 * decode: ×2−1 and normalise, or z rebuilt). Speed: MPix/s of one encode of level 0 in this
 * process, median of RUNS (default 5) after one warm-up, with min–max. ImageMagick's time is a
 * whole process (start-up included), one thread (MAGICK_THREAD_LIMIT=1).
 *   RUNS=3 SIZE=128 npm run bench:encode
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { testMap, type TestMapName } from '../src/assets/test-maps';
import { readDDS } from '../src/texture/dds';
import { compareNormals, type ErrorStats } from '../src/texture/normal-error';
import { decodeNormalLevel, encodeNormalLevel, NORMAL_FORMATS, type NormalFormat } from '../src/texture/normal-formats';
import { encodeNormalsRGBA8, type NormalField } from '../src/texture/normal-map';

const RUNS = Number(process.env.RUNS ?? 5);
const SIZE = Number(process.env.SIZE ?? 256);
const MAPS: TestMapName[] = ['wavy', 'bumps', 'noise', 'grazing'];

interface Row {
  map: string;
  encoder: string;
  format: NormalFormat;
  stats: ErrorStats;
  mpix: number[];
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

function time(encode: () => Uint8Array, texels: number): { data: Uint8Array; mpix: number[] } {
  let data = encode(); // warm-up, and the result we measure
  const mpix: number[] = [];
  for (let i = 0; i < RUNS; i++) {
    const started = performance.now();
    data = encode();
    mpix.push(texels / ((performance.now() - started) * 1000));
  }
  return { data, mpix };
}

const require = createRequire(import.meta.url);
const dxt = require('dxt-js') as {
  compress(data: Uint8Array, w: number, h: number, flags: number): Uint8Array;
  flags: Record<string, number>;
};

function libsquish(rgba: Uint8Array, size: number, fit: 'range' | 'cluster'): Uint8Array {
  const f = dxt.flags;
  const flags = f.DXT1 | f.ColourMetricUniform | (fit === 'range' ? f.ColourRangeFit : f.ColourClusterFit);
  // dxt-js returns a view into memory it has already freed: copy at once.
  return new Uint8Array(dxt.compress(rgba, size, size, flags));
}

function hasImageMagick(): boolean {
  return spawnSync('convert', ['-version'], { encoding: 'utf8' }).stdout?.includes('ImageMagick') ?? false;
}

function imageMagick(rgba: Uint8Array, size: number, dir: string): { data: Uint8Array; mpix: number[] } {
  const png = new PNG({ width: size, height: size });
  png.data = Buffer.from(rgba);
  const input = join(dir, 'in.png');
  const output = join(dir, 'out.dds');
  writeFileSync(input, PNG.sync.write(png));
  const run = () => {
    execFileSync('convert', [input, '-define', 'dds:compression=dxt1', '-define', 'dds:cluster-fit=true', '-define', 'dds:mipmaps=0', output], {
      env: { ...process.env, MAGICK_THREAD_LIMIT: '1' },
    });
    return readDDS(new Uint8Array(readFileSync(output))).levels[0].data;
  };
  return time(run, size * size);
}

const rows: Row[] = [];
const magick = hasImageMagick();
const dir = mkdtempSync(join(tmpdir(), 'nml-bench-'));
for (const name of MAPS) {
  const source: NormalField = testMap(name, SIZE);
  const texels = SIZE * SIZE;
  const measure = (encoder: string, format: NormalFormat, result: { data: Uint8Array; mpix: number[] }) => {
    rows.push({ map: name, encoder, format, mpix: result.mpix, stats: compareNormals(source, decodeNormalLevel(result.data, SIZE, SIZE, format)).stats });
  };
  for (const format of ['bc1', 'bc1-xy', 'bc3n', 'bc5', 'rgba8'] as const) {
    for (const quality of format === 'rgba8' ? (['high'] as const) : (['fast', 'high'] as const)) {
      measure(`ours ${quality}`, format, time(() => encodeNormalLevel(source, format, quality), texels));
    }
  }
  for (const format of ['bc1', 'bc1-xy'] as const) {
    const rgba = encodeNormalsRGBA8(source, { zeroBlue: format === 'bc1-xy' });
    for (const fit of ['range', 'cluster'] as const) measure(`libsquish ${fit} fit`, format, time(() => libsquish(rgba, SIZE, fit), texels));
    if (magick) measure('ImageMagick cluster fit', format, imageMagick(rgba, SIZE, dir));
  }
}

const fmt = (x: number, digits = 3) => x.toFixed(digits);
console.log(`\nEncoders on ${MAPS.length} maps of ${SIZE}×${SIZE}, level 0, ${RUNS} timed runs each (${process.version}, ${process.arch})\n`);
console.log('| map | format | encoder | mean ° | rms ° | p99 ° | max ° | MPix/s median (min–max) |');
console.log('|---|---|---|---:|---:|---:|---:|---:|');
for (const r of rows) {
  const spread = `${fmt(median(r.mpix), 2)} (${fmt(Math.min(...r.mpix), 2)}–${fmt(Math.max(...r.mpix), 2)})`;
  console.log(`| ${r.map} | ${NORMAL_FORMATS[r.format].label} | ${r.encoder} | ${fmt(r.stats.mean)} | ${fmt(r.stats.rms)} | ${fmt(r.stats.p99)} | ${fmt(r.stats.max)} | ${spread} |`);
}

// The summary the issue asks for: mean over the maps, per format and encoder.
const groups = new Map<string, Row[]>();
for (const r of rows) groups.set(`${r.format}\u0000${r.encoder}`, [...(groups.get(`${r.format}\u0000${r.encoder}`) ?? []), r]);
console.log(`\nMean over the ${MAPS.length} maps\n`);
console.log('| format | encoder | mean ° | worst max ° | MPix/s (median of medians) |');
console.log('|---|---|---:|---:|---:|');
for (const [key, group] of groups) {
  const [format, encoder] = key.split('\u0000');
  const mean = group.reduce((s, r) => s + r.stats.mean, 0) / group.length;
  const max = Math.max(...group.map((r) => r.stats.max));
  console.log(`| ${NORMAL_FORMATS[format as NormalFormat].label} | ${encoder} | ${fmt(mean)} | ${fmt(max)} | ${fmt(median(group.map((r) => median(r.mpix))), 2)} |`);
}
if (!magick) console.log('\n(ImageMagick not installed: apt-get install imagemagick adds its rows.)');

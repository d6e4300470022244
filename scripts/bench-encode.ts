/**
 * `npm run bench:encode`: error and speed of every encoder, on the lesson's wavy map, three
 * harder synthetic ones and real normal maps from a Debian game-data package
 * (scripts/encode-real-maps.ts; fetched and cached on first use, and said so when they cannot
 * be had), side by side with libsquish (npm dxt-js, the 2017 asm.js build: range fit and cluster
 * fit, uniform metric) and, where installed, ImageMagick's DDS writer (cluster fit).
 *
 * Error: angular error in degrees of level 0 against the float source normals (the shader's
 * decode: ×2−1 and normalise, or z rebuilt). Speed: MPix per CPU-second of one encode of level
 * 0 (process.cpuUsage; for ImageMagick its process's user + system time, start-up included),
 * so that other load on the machine does not count; median of RUNS (default 3) after one
 * warm-up, with min–max. Every target of the encoder issue is checked per map. Also: the
 * encode over worker_threads against one thread (wall time, bytes compared), and the memory
 * of a 4096² encode streamed in bands against one made from whole-level float normals.
 * Writes bench/encode-results.json; `npx tsx scripts/encode-readme.ts` puts its tables in the
 * README.
 *   RUNS=3 SIZE=256 npm run bench:encode        SKIP_MEMORY=1 SKIP_THREADS=1 to leave those out
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { availableParallelism, cpus, loadavg, tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { testMap, type TestMapName } from '../src/assets/test-maps';
import { readDDS } from '../src/texture/dds';
import { encodeBands, type NormalRows } from '../src/texture/encode-rows';
import { compareNormals, type ErrorStats } from '../src/texture/normal-error';
import { decodeNormalLevel, encodeNormalLevel, encodeNormalMap, NORMAL_FORMATS, type NormalFormat } from '../src/texture/normal-formats';
import { decodeNormalsRGBA8, encodeNormalsRGBA8, type NormalField } from '../src/texture/normal-map';
import { EncodePool, encodeOnThreads } from './encode-pool';
import { loadRealMaps, REAL_MAP_PACKAGE, REAL_MAPS } from './encode-real-maps';
import '../src/i18n/sections'; // every text, for the messages this tool prints

const RUNS = Number(process.env.RUNS ?? 3);
const SIZE = Number(process.env.SIZE ?? 256);
const SYNTHETIC: TestMapName[] = ['wavy', 'bumps', 'noise', 'grazing'];
const OUT = join(dirname(fileURLToPath(import.meta.url)), '..', 'bench', 'encode-results.json');

export interface EncodeRow {
  map: string;
  kind: 'synthetic' | 'real';
  format: NormalFormat;
  encoder: string;
  stats: ErrorStats;
  /** MPix per CPU-second, each timed run. */
  mpix: number[];
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** CPU seconds of this process and of its waited-for children (ImageMagick). */
function cpuSeconds(): { self: number; children: number } {
  const usage = process.cpuUsage();
  const fields = readFileSync('/proc/self/stat', 'utf8').split(') ')[1].split(' ');
  // Fields 16 and 17 of /proc/PID/stat (cutime, cstime), in clock ticks of 1/100 s.
  return { self: (usage.user + usage.system) / 1e6, children: (Number(fields[13]) + Number(fields[14])) / 100 };
}

function time(encode: () => Uint8Array, texels: number, runs = RUNS, child = false): { data: Uint8Array; mpix: number[] } {
  let data = encode(); // warm-up, and the result we measure
  const mpix: number[] = [];
  for (let i = 0; i < runs; i++) {
    const before = cpuSeconds();
    data = encode();
    const after = cpuSeconds();
    const seconds = child ? after.children - before.children : after.self - before.self;
    // A child's time comes in clock ticks of 1/100 s: never less than one.
    mpix.push(texels / ((child ? Math.max(seconds, 0.01) : seconds) * 1e6));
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
      env: { ...process.env, MAGICK_THREAD_LIMIT: '1', OMP_NUM_THREADS: '1' },
    });
    return readDDS(new Uint8Array(readFileSync(output))).levels[0].data;
  };
  return time(run, size * size, RUNS, true);
}

const log = (line: string) => console.log(line);
const rows: EncodeRow[] = [];
const magick = hasImageMagick();
const dir = mkdtempSync(join(tmpdir(), 'nml-bench-'));

const real = loadRealMaps(true, log);
const maps: Array<{ name: string; kind: 'synthetic' | 'real'; field: NormalField; file?: string }> = SYNTHETIC.map((name) => ({ name, kind: 'synthetic' as const, field: testMap(name, SIZE) }));
if ('missing' in real) {
  log(`\nReal normal maps missing: ${real.missing}. Measuring the synthetic maps only.\n`);
} else {
  for (const m of real) maps.push({ name: m.name, kind: 'real', field: decodeNormalsRGBA8(m.rgba, m.size, m.size, 'rgb'), file: m.file });
}

for (const { name, kind, field } of maps) {
  const size = field.width;
  const texels = size * size;
  log(`measuring ${name} (${size}×${size}) …`);
  const measure = (encoder: string, format: NormalFormat, result: { data: Uint8Array; mpix: number[] }) => {
    rows.push({ map: name, kind, encoder, format, mpix: result.mpix, stats: compareNormals(field, decodeNormalLevel(result.data, size, size, format)).stats });
  };
  const formats: NormalFormat[] = kind === 'real' ? ['bc1', 'bc1-xy'] : ['bc1', 'bc1-xy', 'bc3n', 'bc5', 'rgba8'];
  for (const format of formats) {
    for (const quality of format === 'rgba8' ? (['high'] as const) : (['fast', 'high'] as const)) {
      measure(`ours ${quality}`, format, time(() => encodeNormalLevel(field, format, quality), texels));
    }
    if (format === 'bc1' || format === 'bc1-xy') {
      // The worst-texel trade, timed once: its speed is `high`'s.
      measure('ours high --metric worst', format, time(() => encodeNormalLevel(field, format, 'high', undefined, 'worst'), texels, 1));
    }
  }
  for (const format of ['bc1', 'bc1-xy'] as const) {
    const rgba = encodeNormalsRGBA8(field, { zeroBlue: format === 'bc1-xy' });
    for (const fit of ['range', 'cluster'] as const) measure(`libsquish ${fit} fit`, format, time(() => libsquish(rgba, size, fit), texels));
    if (magick) measure('ImageMagick cluster fit', format, imageMagick(rgba, size, dir));
  }
}

/** The issue's targets, per map and BC1 format. */
interface TargetCheck {
  map: string;
  format: NormalFormat;
  highMean: number;
  checks: Array<{ target: string; value: string; met: boolean }>;
}
const targets: TargetCheck[] = [];
const find = (map: string, format: NormalFormat, encoder: string) => rows.find((r) => r.map === map && r.format === format && r.encoder === encoder);
for (const { name } of maps) {
  for (const format of ['bc1', 'bc1-xy'] as const) {
    const fast = find(name, format, 'ours fast')!, high = find(name, format, 'ours high')!;
    const range = find(name, format, 'libsquish range fit')!, cluster = find(name, format, 'libsquish cluster fit')!;
    const im = find(name, format, 'ImageMagick cluster fit');
    const pct = (a: number, b: number) => `${((a / b - 1) * 100).toFixed(1)} %`;
    const checks = [
      { target: 'high mean ≤ fast mean', value: pct(high.stats.mean, fast.stats.mean), met: high.stats.mean <= fast.stats.mean },
      { target: 'high mean ≤ libsquish cluster fit', value: pct(high.stats.mean, cluster.stats.mean), met: high.stats.mean <= cluster.stats.mean },
      ...(im ? [{ target: 'high mean ≤ ImageMagick', value: pct(high.stats.mean, im.stats.mean), met: high.stats.mean <= im.stats.mean }] : []),
      { target: 'high max ≤ libsquish cluster fit max', value: `${high.stats.max.toFixed(1)}° / ${cluster.stats.max.toFixed(1)}°`, met: high.stats.max <= cluster.stats.max },
      { target: 'fast mean < libsquish range fit', value: pct(fast.stats.mean, range.stats.mean), met: fast.stats.mean < range.stats.mean },
      { target: 'fast ≥ 1.5 × range fit speed', value: `${(median(fast.mpix) / median(range.mpix)).toFixed(2)}×`, met: median(fast.mpix) >= 1.5 * median(range.mpix) },
      { target: 'high ≥ 1 × cluster fit speed', value: `${(median(high.mpix) / median(cluster.mpix)).toFixed(2)}×`, met: median(high.mpix) >= median(cluster.mpix) },
    ];
    targets.push({ map: name, format, highMean: high.stats.mean, checks });
  }
}

/** A real map (else the noise map) tiled to side × side, as RGBA8. */
function tiled(side: number): { rgba: Uint8Array; name: string } {
  const tile = maps.find((m) => m.kind === 'real') ?? maps.find((m) => m.name === 'noise')!;
  const t = tile.field.width;
  const tileRGBA = encodeNormalsRGBA8(tile.field);
  const rgba = new Uint8Array(side * side * 4);
  for (let y = 0; y < side; y++) {
    for (let x = 0; x < side; x += t) rgba.set(tileRGBA.subarray(4 * (y % t) * t, 4 * ((y % t) * t + Math.min(t, side - x))), 4 * (y * side + x));
  }
  return { rgba, name: tile.name };
}

/** worker_threads against one thread, wall time (thread start-up included), bytes compared. */
let threads: Record<string, unknown> | null = null;
if (!process.env.SKIP_THREADS) {
  const side = 1024;
  const { rgba, name } = tiled(side);
  const field = decodeNormalsRGBA8(rgba, side, side, 'rgb');
  const count = Math.min(16, availableParallelism());
  log(`threads: ${name} tiled to ${side}², DXT1 high with mips, 1 thread against ${count} …`);
  let started = performance.now();
  const one = encodeNormalMap(field, { format: 'bc1', quality: 'high' });
  const oneSeconds = (performance.now() - started) / 1000;
  started = performance.now();
  const many = await encodeOnThreads(field, { format: 'bc1', quality: 'high', threads: count });
  const manySeconds = (performance.now() - started) / 1000;
  // Again on threads already started, as a second encode in one process would run.
  const pool = new EncodePool(count);
  await encodeOnThreads(decodeNormalsRGBA8(rgba.subarray(0, 4 * side * 64), side, 64, 'rgb'), { format: 'bc1', quality: 'fast', pool });
  started = performance.now();
  const warm = await encodeOnThreads(field, { format: 'bc1', quality: 'high', pool });
  const warmSeconds = (performance.now() - started) / 1000;
  await pool.close();
  const identical = [many, warm].every((image) => one.levels.every((l, k) => Buffer.from(l.data).equals(Buffer.from(image.levels[k].data))));
  threads = { map: `${name}, tiled`, size: side, format: 'bc1', quality: 'high', threads: count, oneThreadSeconds: oneSeconds, poolSeconds: manySeconds, speedUp: oneSeconds / manySeconds, warmPoolSeconds: warmSeconds, warmSpeedUp: oneSeconds / warmSeconds, identical, loadAverage: loadavg()[0] };
}

/** A 4096² map (a real map tiled 8 × 8, or the noise map): peak memory of the two ways. */
let memory: Record<string, unknown> | null = null;
if (!process.env.SKIP_MEMORY) {
  const side = 4096;
  const { rgba } = tiled(side);
  const rows: NormalRows = { width: side, height: side, read: (first, end) => decodeNormalsRGBA8(rgba.subarray(4 * side * first, 4 * side * end), side, end - first, 'rgb').normals };
  const sample = () => { const m = process.memoryUsage(); return m.arrayBuffers + m.heapUsed; };
  const peakOf = (run: (probe: () => void) => unknown) => {
    (globalThis as { gc?: () => void }).gc?.();
    const base = sample();
    let peak = base;
    const probe = () => { peak = Math.max(peak, sample()); };
    run(probe);
    probe();
    return (peak - base) / 2 ** 20;
  };
  log('memory: a 4096² map, DXT1 fast with mips, streamed in bands and from whole-level floats …');
  let bytesOut = 0;
  const streamed = peakOf((probe) => { bytesOut = encodeBands(rows, { format: 'bc1', quality: 'fast', onProgress: probe }).levels.reduce((s, l) => s + l.data.length, 0); });
  const whole = peakOf((probe) => encodeNormalMap(decodeNormalsRGBA8(rgba, side, side, 'rgb'), { format: 'bc1', quality: 'fast', onProgress: probe }));
  memory = { side, inputMB: rgba.byteLength / 2 ** 20, outputMB: bytesOut / 2 ** 20, streamedPeakMB: streamed, wholeLevelPeakMB: whole, note: 'growth of ArrayBuffers + JS heap over the input already held, sampled at every progress report (about every 8 block rows)' };
}

const result = {
  generated: new Date().toISOString(),
  machine: { node: process.version, arch: process.arch, cpu: cpus()[0]?.model ?? 'unknown', cores: availableParallelism(), loadAverage: loadavg() },
  runs: RUNS,
  syntheticSize: SIZE,
  speed: 'MPix per CPU-second, one thread (ImageMagick: its process, start-up included)',
  realMaps: 'missing' in real ? { missing: real.missing } : { ...REAL_MAP_PACKAGE, files: REAL_MAPS },
  rows,
  targets,
  threads,
  memory,
};
mkdirSync(dirname(OUT), { recursive: true });
writeFileSync(OUT, `${JSON.stringify(result, null, 1)}\n`);

const fmt = (x: number, digits = 3) => x.toFixed(digits);
log(`\nEncoders, level 0, ${RUNS} timed runs each (${process.version}, ${process.arch}, load ${loadavg()[0].toFixed(1)})\n`);
log('| map | format | encoder | mean ° | rms ° | p99 ° | max ° | MPix/CPU-s median (min–max) |');
log('|---|---|---|---:|---:|---:|---:|---:|');
for (const r of rows) {
  const spread = `${fmt(median(r.mpix), 2)} (${fmt(Math.min(...r.mpix), 2)}–${fmt(Math.max(...r.mpix), 2)})`;
  log(`| ${r.map} | ${NORMAL_FORMATS[r.format].label} | ${r.encoder} | ${fmt(r.stats.mean)} | ${fmt(r.stats.rms)} | ${fmt(r.stats.p99)} | ${fmt(r.stats.max)} | ${spread} |`);
}
log('\nTargets per map\n');
for (const t of targets) log(`${t.map}, ${NORMAL_FORMATS[t.format].label}: ${t.checks.map((c) => `${c.met ? '✓' : '✗'} ${c.target} (${c.value})`).join('; ')}`);
if (threads) log(`\nthreads: ${JSON.stringify(threads)}`);
if (memory) log(`memory: ${JSON.stringify(memory)}`);
if (!magick) log('\n(ImageMagick not installed: apt-get install imagemagick adds its rows.)');
log(`\nwrote ${OUT}`);

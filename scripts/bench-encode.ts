/**
 * `npm run bench:encode`: error and speed of every encoder, on the lesson's wavy map, three
 * harder synthetic ones and real normal maps from a Debian game-data package
 * (scripts/bench/encode-real-maps.ts; fetched and cached on first use, and said so when they cannot
 * be had), side by side with libsquish (npm dxt-js, the 2017 asm.js build: range fit and cluster
 * fit, uniform metric) and, where installed, ImageMagick's DDS writer (cluster fit).
 *
 * Error: angular error in degrees of level 0 against the float source normals (the shader's
 * decode: ×2−1 and normalise, or z rebuilt). Speed: MPix per CPU-second of one encode of level
 * 0 (process.cpuUsage; for ImageMagick its process's user + system time, start-up included),
 * so that other load on the machine counts less; RUNS (default 3) after one warm-up. For DXT1,
 * ours and libsquish run in rounds, one run of each per round, and a speed ratio is the median
 * of the rounds' ratios. Every target of the encoder issue is checked per map. Also: the CLI's
 * encode over worker_threads against one thread (wall time, bytes compared, and a control of
 * plain arithmetic that shows how much of the other cores the machine's load left), and the
 * page's encode of a 4096² map with its own Worker code (scripts/bench/encode-memory.ts): each
 * Worker's peak memory, against the page's way before the pool, and its helpers' speed-up.
 * Writes bench/results/encode-results.json; `npx tsx scripts/bench/encode-tables.ts` puts its tables in
 * docs/benchmarks/encoders.md.
 * Also what more cores would give the pools, replayed on every band's measured cost
 * (scripts/bench/pool-scaling.ts, its own key poolScaling).
 *   RUNS=3 SIZE=256 npm run bench:encode        SKIP_MEMORY=1 SKIP_THREADS=1 SKIP_SCALING=1 to leave those out
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { availableParallelism, cpus, loadavg, tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { testMap, type TestMapName } from '../src/assets/test-maps';
import { readDDS } from '../src/texture/containers/dds';
import { compareNormals, type ErrorStats } from '../src/texture/normals/normal-error';
import { decodeNormalLevel, encodeNormalLevel, encodeNormalMap, NORMAL_FORMATS, type NormalFormat } from '../src/texture/normal-codec';
import { decodeNormalsRGBA8, encodeNormalsRGBA8, type NormalField } from '../src/texture/normals/normal-map';
import { EncodePool, encodeOnThreads } from './lib/encode-pool';
import { measurePageMemory, parallelControl, type PageMemoryResult } from './bench/encode-memory';
import { measurePoolScaling, type PoolScalingResult } from './bench/pool-scaling';
import { scalingTables } from './bench/pool-scaling-report';
import { loadRealMaps, REAL_MAP_PACKAGE, REAL_MAPS } from './bench/encode-real-maps';
import { wasmRows, wasmTable } from './bench/encode-wasm';
import '../src/i18n/sections'; // every text, for the messages this tool prints

const RUNS = Number(process.env.RUNS ?? 3);
const SIZE = Number(process.env.SIZE ?? 256);
const SYNTHETIC: TestMapName[] = ['wavy', 'bumps', 'noise', 'grazing'];
const OUT = join(dirname(fileURLToPath(import.meta.url)), '..', 'bench', 'results', 'encode-results.json');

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

/**
 * Times the encoders in RUNS rounds after one warm-up each (whose result is measured), one run
 * of every encoder per round, in order: run r of each is comparable with run r of the others.
 */
function rounds(encoders: Array<[string, () => Uint8Array]>, texels: number): Array<[string, { data: Uint8Array; mpix: number[] }]> {
  const results = encoders.map(
    ([name, encode]) => [name, { data: encode(), mpix: [] as number[] }] as [string, { data: Uint8Array; mpix: number[] }],
  );
  for (let r = 0; r < RUNS; r++) {
    encoders.forEach(([, encode], e) => {
      const before = cpuSeconds().self;
      encode();
      results[e][1].mpix.push(texels / ((cpuSeconds().self - before) * 1e6));
    });
  }
  return results;
}

/** The median over rounds of one encoder's speed over another's (run r against run r). */
const ratio = (ours: number[], theirs: number[]) => median(ours.map((x, r) => x / theirs[r]));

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
    execFileSync(
      'convert',
      [input, '-define', 'dds:compression=dxt1', '-define', 'dds:cluster-fit=true', '-define', 'dds:mipmaps=0', output],
      {
        env: { ...process.env, MAGICK_THREAD_LIMIT: '1', OMP_NUM_THREADS: '1' },
      },
    );
    return readDDS(new Uint8Array(readFileSync(output))).levels[0].data;
  };
  return time(run, size * size, RUNS, true);
}

const log = (line: string) => console.log(line);
const rows: EncodeRow[] = [];
const magick = hasImageMagick();
const dir = mkdtempSync(join(tmpdir(), 'nml-bench-'));

const real = loadRealMaps(true, log);
const maps: Array<{ name: string; kind: 'synthetic' | 'real'; field: NormalField; file?: string }> = SYNTHETIC.map((name) => ({
  name,
  kind: 'synthetic' as const,
  field: testMap(name, SIZE),
}));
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
    rows.push({
      map: name,
      kind,
      encoder,
      format,
      mpix: result.mpix,
      stats: compareNormals(field, decodeNormalLevel(result.data, size, size, format)).stats,
    });
  };
  // DXT1, plain and Z-stripped: ours and libsquish timed in rounds, one run of each per round,
  // so that the ratios the targets ask for compare runs made under the same load.
  for (const format of ['bc1', 'bc1-xy'] as const) {
    const rgba = encodeNormalsRGBA8(field, { zeroBlue: format === 'bc1-xy' });
    const encoders: Array<[string, () => Uint8Array]> = [
      ['ours fast', () => encodeNormalLevel(field, format, 'fast')],
      ['ours high', () => encodeNormalLevel(field, format, 'high')],
      ['libsquish range fit', () => libsquish(rgba, size, 'range')],
      ['libsquish cluster fit', () => libsquish(rgba, size, 'cluster')],
    ];
    for (const [encoder, result] of rounds(encoders, texels)) measure(encoder, format, result);
    // The worst-texel trade, timed once: its speed is `high`'s.
    measure(
      'ours high --metric worst',
      format,
      time(() => encodeNormalLevel(field, format, 'high', undefined, 'worst'), texels, 1),
    );
    if (magick) measure('ImageMagick cluster fit', format, imageMagick(rgba, size, dir));
  }
  if (kind === 'synthetic') {
    for (const format of ['bc3n', 'bc5', 'rgba8'] as const) {
      for (const quality of format === 'rgba8' ? (['high'] as const) : (['fast', 'high'] as const)) {
        measure(
          `ours ${quality}`,
          format,
          time(() => encodeNormalLevel(field, format, quality), texels),
        );
      }
    }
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
const find = (map: string, format: NormalFormat, encoder: string) =>
  rows.find((r) => r.map === map && r.format === format && r.encoder === encoder);
for (const { name } of maps) {
  for (const format of ['bc1', 'bc1-xy'] as const) {
    const fast = find(name, format, 'ours fast')!,
      high = find(name, format, 'ours high')!;
    const range = find(name, format, 'libsquish range fit')!,
      cluster = find(name, format, 'libsquish cluster fit')!;
    const im = find(name, format, 'ImageMagick cluster fit');
    const pct = (a: number, b: number) => `${((a / b - 1) * 100).toFixed(1)} %`;
    const checks = [
      { target: 'high mean ≤ fast mean', value: pct(high.stats.mean, fast.stats.mean), met: high.stats.mean <= fast.stats.mean },
      {
        target: 'high mean ≤ libsquish cluster fit',
        value: pct(high.stats.mean, cluster.stats.mean),
        met: high.stats.mean <= cluster.stats.mean,
      },
      ...(im
        ? [{ target: 'high mean ≤ ImageMagick', value: pct(high.stats.mean, im.stats.mean), met: high.stats.mean <= im.stats.mean }]
        : []),
      {
        target: 'high max ≤ libsquish cluster fit max',
        value: `${high.stats.max.toFixed(1)}° / ${cluster.stats.max.toFixed(1)}°`,
        met: high.stats.max <= cluster.stats.max,
      },
      { target: 'fast mean < libsquish range fit', value: pct(fast.stats.mean, range.stats.mean), met: fast.stats.mean < range.stats.mean },
      {
        target: 'fast ≥ 1.5 × range fit speed',
        value: `${ratio(fast.mpix, range.mpix).toFixed(2)}×`,
        met: ratio(fast.mpix, range.mpix) >= 1.5,
      },
      {
        target: 'high ≥ 1 × cluster fit speed',
        value: `${ratio(high.mpix, cluster.mpix).toFixed(2)}×`,
        met: ratio(high.mpix, cluster.mpix) >= 1,
      },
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
    for (let x = 0; x < side; x += t)
      rgba.set(tileRGBA.subarray(4 * (y % t) * t, 4 * ((y % t) * t + Math.min(t, side - x))), 4 * (y * side + x));
  }
  return { rgba, name: tile.name };
}

/**
 * worker_threads against one thread, wall time, bytes compared: the CLI's pool (encode-pool.ts),
 * cold (thread start-up included) once, then started threads against one thread in RUNS
 * alternations; and, as a control, the same split of plain arithmetic, which shows how much of
 * a second core the machine's other work left free while measured.
 */
let threads: Record<string, unknown> | null = null;
if (!process.env.SKIP_THREADS) {
  const side = 1024;
  const { rgba, name } = tiled(side);
  const field = decodeNormalsRGBA8(rgba, side, side, 'rgb');
  const count = Math.min(16, availableParallelism());
  log(`threads: ${name} tiled to ${side}², DXT1 high with mips, 1 thread against ${count} …`);
  let started = performance.now();
  const many = await encodeOnThreads(field, { format: 'bc1', quality: 'high', threads: count });
  const coldSeconds = (performance.now() - started) / 1000;
  const pool = new EncodePool(count);
  await encodeOnThreads(decodeNormalsRGBA8(rgba.subarray(0, 4 * side * 64), side, 64, 'rgb'), { format: 'bc1', quality: 'fast', pool });
  const one: number[] = [],
    warm: number[] = [];
  const oneImage = encodeNormalMap(field, { format: 'bc1', quality: 'high' });
  const images = [many];
  for (let r = 0; r < Math.max(1, RUNS); r++) {
    started = performance.now();
    encodeNormalMap(field, { format: 'bc1', quality: 'high' });
    one.push((performance.now() - started) / 1000);
    started = performance.now();
    images.push(await encodeOnThreads(field, { format: 'bc1', quality: 'high', pool }));
    warm.push((performance.now() - started) / 1000);
  }
  await pool.close();
  const identical = images.every((image) => oneImage.levels.every((l, k) => Buffer.from(l.data).equals(Buffer.from(image.levels[k].data))));
  const control = median(await parallelControl(count, Math.max(1, RUNS)));
  threads = {
    map: `${name}, tiled`,
    size: side,
    format: 'bc1',
    quality: 'high',
    threads: count,
    oneThreadSeconds: one,
    coldPoolSeconds: coldSeconds,
    warmPoolSeconds: warm,
    warmSpeedUp: median(one) / median(warm),
    controlSpeedUp: control,
    identical,
    loadAverage: loadavg()[0],
  };
}

/**
 * What more cores would give the pools (scripts/bench/pool-scaling.ts): every band's cost on one
 * thread, the pools replayed on them for 1…16 threads, and the pool of 2 against one thread here.
 * `npx tsx scripts/bench/pool-scaling.ts --from-results` puts its tables in docs/benchmarks/multi-core.md.
 */
let poolScaling: PoolScalingResult | null = null;
if (!process.env.SKIP_SCALING) poolScaling = await measurePoolScaling({ runs: Math.max(1, RUNS), log });

/** The WebAssembly encoders beside the TypeScript ones (scripts/bench/encode-wasm.ts): speed and digests. */
log('WebAssembly: BC1, BC1 Z-stripped and BC5 (two BC4 channels), TypeScript against WebAssembly …');
const wasm = wasmRows(maps, Math.max(1, RUNS));
log(['', ...wasmTable(wasm), ''].join('\n'));

/**
 * The page's encode of a 4096² map (scripts/bench/encode-memory.ts: its own Worker code on
 * worker_threads): each Worker's peak memory against the page's way before the pool, and the
 * wall time with one helper per core against none.
 */
let memory: PageMemoryResult | null = null;
if (!process.env.SKIP_MEMORY) {
  memory = await measurePageMemory({ side: 4096, quality: 'fast', runs: RUNS, log });
}

const result = {
  generated: new Date().toISOString(),
  machine: {
    node: process.version,
    arch: process.arch,
    cpu: cpus()[0]?.model ?? 'unknown',
    cores: availableParallelism(),
    loadAverage: loadavg(),
  },
  runs: RUNS,
  syntheticSize: SIZE,
  speed: 'MPix per CPU-second, one thread (ImageMagick: its process, start-up included)',
  realMaps: 'missing' in real ? { missing: real.missing } : { ...REAL_MAP_PACKAGE, files: REAL_MAPS },
  rows,
  targets,
  threads,
  poolScaling,
  wasm,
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
  log(
    `| ${r.map} | ${NORMAL_FORMATS[r.format].label} | ${r.encoder} | ${fmt(r.stats.mean)} | ${fmt(r.stats.rms)} | ${fmt(r.stats.p99)} | ${fmt(r.stats.max)} | ${spread} |`,
  );
}
log('\nTargets per map\n');
for (const t of targets)
  log(`${t.map}, ${NORMAL_FORMATS[t.format].label}: ${t.checks.map((c) => `${c.met ? '✓' : '✗'} ${c.target} (${c.value})`).join('; ')}`);
if (threads) log(`\nthreads: ${JSON.stringify(threads)}`);
if (poolScaling) log(scalingTables(poolScaling, 'npm run bench:encode').join('\n'));
if (memory) log(`memory: ${JSON.stringify(memory)}`);
if (!magick) log('\n(ImageMagick not installed: apt-get install imagemagick adds its rows.)');
log(`\nwrote ${OUT}`);

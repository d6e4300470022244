/**
 * `npx tsx scripts/bench/encode-profile.ts`: the BC1 encoder's one-thread speed against libsquish
 * (dxt-js), level 0 of every map bench:encode measures, runs interleaved so that load on the
 * machine falls on both alike; and a digest of every output, to check that a speed-up leaves
 * the bytes as they were.
 *   RUNS=5 MAPS=real ONLY=rock FORMATS=bc1,bc1-xy npx tsx scripts/bench/encode-profile.ts [--digest FILE]
 */
import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { loadavg } from 'node:os';
import { testMap, type TestMapName } from '../../src/assets/test-maps';
import { encodeNormalLevel, type NormalFormat } from '../../src/texture/normal-codec';
import { decodeNormalsRGBA8, encodeNormalsRGBA8, type NormalField } from '../../src/texture/normals/normal-map';
import { loadRealMaps } from './encode-real-maps';

const RUNS = Number(process.env.RUNS ?? 3);
const which = process.env.MAPS ?? 'all';
const formats = (process.env.FORMATS ?? 'bc1,bc1-xy').split(',') as NormalFormat[];
const digestFile = process.argv.includes('--digest') ? process.argv[process.argv.indexOf('--digest') + 1] : null;

const require = createRequire(import.meta.url);
const dxt = require('dxt-js') as {
  compress(data: Uint8Array, w: number, h: number, flags: number): Uint8Array;
  flags: Record<string, number>;
};
const squish = (rgba: Uint8Array, size: number, fit: 'range' | 'cluster') => {
  const f = dxt.flags;
  return new Uint8Array(
    dxt.compress(rgba, size, size, f.DXT1 | f.ColourMetricUniform | (fit === 'range' ? f.ColourRangeFit : f.ColourClusterFit)),
  );
};

const maps: Array<{ name: string; field: NormalField }> = [];
if (which !== 'real')
  for (const name of ['wavy', 'bumps', 'noise', 'grazing'] as TestMapName[]) maps.push({ name, field: testMap(name, 256) });
if (which !== 'synthetic') {
  const real = loadRealMaps(false);
  if (!('missing' in real)) for (const m of real) maps.push({ name: m.name, field: decodeNormalsRGBA8(m.rgba, m.size, m.size, 'rgb') });
}

const cpu = () => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1e6;
};
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const digests: Record<string, string> = {};
const ratios: Array<{ fast: number; high: number }> = [];
console.log(
  `load ${loadavg()
    .map((l) => l.toFixed(1))
    .join(' ')}, ${RUNS} runs`,
);
const only = process.env.ONLY;
for (const { name, field } of maps.filter((m) => !only || m.name.startsWith(only))) {
  const size = field.width,
    mpix = (size * size) / 1e6;
  for (const format of formats) {
    const rgba = encodeNormalsRGBA8(field, { zeroBlue: format === 'bc1-xy' });
    const jobs: Record<string, () => Uint8Array> = {
      fast: () => encodeNormalLevel(field, format, 'fast'),
      high: () => encodeNormalLevel(field, format, 'high'),
      range: () => squish(rgba, size, 'range'),
      cluster: () => squish(rgba, size, 'cluster'),
    };
    const seconds: Record<string, number[]> = { fast: [], high: [], range: [], cluster: [] };
    for (const [job, run] of Object.entries(jobs)) {
      const data = run();
      if (job === 'fast' || job === 'high')
        digests[`${name}/${format}/${job}`] = createHash('sha256').update(data).digest('hex').slice(0, 16);
    }
    for (let r = 0; r < RUNS; r++) {
      for (const [job, run] of Object.entries(jobs)) {
        const t = cpu();
        run();
        seconds[job].push(cpu() - t);
      }
    }
    const m = (job: string) => mpix / median(seconds[job]);
    // The ratio of each run's pair (timed one right after the other), then their median.
    const ratio = (ours: string, theirs: string) => median(seconds[ours].map((s, r) => seconds[theirs][r] / s));
    const fast = ratio('fast', 'range'),
      high = ratio('high', 'cluster');
    ratios.push({ fast, high });
    const best = (ours: string, theirs: string) => Math.min(...seconds[theirs]) / Math.min(...seconds[ours]);
    console.log(
      `${name.padEnd(24)} ${format.padEnd(7)} (fastest runs: ${best('fast', 'range').toFixed(2)}×, ${best('high', 'cluster').toFixed(2)}×) fast ${m('fast').toFixed(2)} / range ${m('range').toFixed(2)} = ${fast.toFixed(2)}×   high ${m('high').toFixed(3)} / cluster ${m('cluster').toFixed(3)} = ${high.toFixed(2)}×`,
    );
  }
}
const geo = (xs: number[]) => Math.exp(xs.reduce((s, x) => s + Math.log(x), 0) / xs.length);
console.log(
  `geometric mean: fast ${geo(ratios.map((r) => r.fast)).toFixed(2)}×, high ${geo(ratios.map((r) => r.high)).toFixed(2)}×; load ${loadavg()[0].toFixed(1)}`,
);
if (digestFile) {
  let before: Record<string, string> | null = null;
  try {
    before = JSON.parse(readFileSync(digestFile, 'utf8')) as Record<string, string>;
  } catch {
    /* first run */
  }
  if (before) {
    const changed = Object.keys(digests).filter((k) => before[k] !== digests[k]);
    console.log(changed.length === 0 ? `bytes: identical to ${digestFile}` : `bytes CHANGED: ${changed.join(', ')}`);
  } else {
    writeFileSync(digestFile, JSON.stringify(digests, null, 1));
    console.log(`wrote ${digestFile}`);
  }
}

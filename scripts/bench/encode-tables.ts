/**
 * `npx tsx scripts/bench/encode-tables.ts`: the tables of "What the encoders cost"
 * (docs/benchmarks/encoders.md), made from bench/results/encode-results.json (written by
 * `npm run bench:encode`), between the markers <!-- bench:encode:start --> and <!-- bench:encode:end -->.
 */
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { NORMAL_FORMATS, type NormalFormat } from '../../src/texture/normal-codec';
import type { EncodeRow } from '../bench-encode';
import type { PageMemoryResult } from './encode-memory';
import { wasmTable, type WasmRow } from './encode-wasm';
import { GENERATED_DOCS, writeSections } from '../lib/doc-section';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const results = JSON.parse(readFileSync(join(root, 'bench', 'results', 'encode-results.json'), 'utf8')) as {
  generated: string;
  machine: { node: string; cpu: string; cores: number; loadAverage: number[] };
  runs: number;
  syntheticSize: number;
  realMaps: { name?: string; version?: string; licence?: string; files?: Array<{ name: string; file: string }>; missing?: string };
  rows: EncodeRow[];
  targets: Array<{ map: string; format: NormalFormat; checks: Array<{ target: string; value: string; met: boolean }> }>;
  threads: {
    threads: number;
    size: number;
    map: string;
    oneThreadSeconds: number[];
    coldPoolSeconds: number;
    warmPoolSeconds: number[];
    warmSpeedUp: number;
    controlSpeedUp: number;
    identical: boolean;
    loadAverage: number;
  } | null;
  memory: PageMemoryResult | null;
  wasm?: WasmRow[];
};

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
/** As bench-encode.ts: the median over rounds of run r's ratio. */
const ratio = (ours: number[], theirs: number[]) => median(ours.map((x, r) => x / theirs[r]));
const f3 = (x: number) => x.toFixed(3);
const f2 = (x: number) => x.toFixed(2);
const rows = results.rows;
const get = (map: string, format: string, encoder: string) =>
  rows.find((r) => r.map === map && r.format === format && r.encoder === encoder);
const maps = [...new Set(rows.map((r) => r.map))];
const lines: string[] = [];

lines.push(
  `From the run of ${results.generated.slice(0, 10)} (${results.machine.cpu}, ${results.machine.cores} cores, Node ${results.machine.node}, ${results.runs} timed runs, load average ${results.machine.loadAverage[0].toFixed(1)} at the end). Synthetic maps ${results.syntheticSize}², real maps 512²; speed in MPix per CPU-second of one thread; the speed ratios are medians over rounds in which each encoder ran once.`,
  '',
);
lines.push('DXT1 mean angular error (°) per map, plain and Z-stripped, and the speed ratios the issue asks for:', '');
lines.push(
  '| map | format | ours fast | ours high | high, `--metric worst` | libsquish range fit | libsquish cluster fit | ImageMagick | max °: high / libsquish cluster | fast ÷ range fit speed | high ÷ cluster fit speed |',
);
lines.push('|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|');
for (const map of maps) {
  for (const format of ['bc1', 'bc1-xy']) {
    const e = (encoder: string) => get(map, format, encoder);
    const m = (encoder: string) => {
      const r = e(encoder);
      return r ? f3(r.stats.mean) : '—';
    };
    const fast = e('ours fast')!,
      high = e('ours high')!,
      range = e('libsquish range fit')!,
      cluster = e('libsquish cluster fit')!;
    lines.push(
      `| ${map} | ${NORMAL_FORMATS[format as NormalFormat].label} | ${m('ours fast')} | **${m('ours high')}** | ${m('ours high --metric worst')} | ${m('libsquish range fit')} | ${m('libsquish cluster fit')} | ${m('ImageMagick cluster fit')} | ${high.stats.max.toFixed(1)} / ${cluster.stats.max.toFixed(1)} | ${f2(ratio(fast.mpix, range.mpix))} | ${f2(ratio(high.mpix, cluster.mpix))} |`,
    );
  }
}

lines.push(
  '',
  'Every encoder and format, mean over the maps of each kind, and its speed (median over the maps of each map’s median, with the range of those medians):',
  '',
);
lines.push('| format | encoder | mean ° synthetic | mean ° real | worst max ° | MPix/CPU-s median (min–max) |');
lines.push('|---|---|---:|---:|---:|---:|');
const groups = new Map<string, EncodeRow[]>();
for (const r of rows) groups.set(`${r.format}\u0000${r.encoder}`, [...(groups.get(`${r.format}\u0000${r.encoder}`) ?? []), r]);
for (const [key, group] of groups) {
  const [format, encoder] = key.split('\u0000');
  const avg = (kind: string) => {
    const g = group.filter((r) => r.kind === kind);
    return g.length ? f3(g.reduce((s, r) => s + r.stats.mean, 0) / g.length) : '—';
  };
  const speeds = group.map((r) => median(r.mpix));
  lines.push(
    `| ${NORMAL_FORMATS[format as NormalFormat].label} | ${encoder} | ${avg('synthetic')} | ${avg('real')} | ${Math.max(...group.map((r) => r.stats.max)).toFixed(1)} | ${f2(median(speeds))} (${f2(Math.min(...speeds))}–${f2(Math.max(...speeds))}) |`,
  );
}

lines.push('', 'The targets, checked per map and DXT1 format (plain and Z-stripped) by the benchmark:', '');
lines.push('| target | met on | not met on |');
lines.push('|---|---:|---|');
const names = [...new Set(results.targets.flatMap((t) => t.checks.map((c) => c.target)))];
for (const name of names) {
  const all = results.targets.map((t) => ({ t, c: t.checks.find((c) => c.target === name)! })).filter((x) => x.c);
  const failed = all.filter((x) => !x.c.met).map((x) => `${x.t.map} ${x.t.format === 'bc1' ? 'plain' : 'Z-stripped'} (${x.c.value})`);
  lines.push(`| ${name} | ${all.length - failed.length} of ${all.length} | ${failed.join('; ') || '—'} |`);
}
if (results.threads) {
  const t = results.threads;
  lines.push(
    '',
    `Every core, the command line: ${t.map} at ${t.size}², DXT1 \`high\` with mips, ${f2(median(t.oneThreadSeconds))} s on one thread and ${f2(median(t.warmPoolSeconds))} s on ${t.threads} worker_threads already started (${f2(t.warmSpeedUp)}×; ${f2(t.coldPoolSeconds)} s once counting their start-up), medians of ${t.oneThreadSeconds.length} alternations; the same split of plain arithmetic ran ${f2(t.controlSpeedUp)}× faster, which is what the other work on this ${results.machine.cores}-core machine (load average ${t.loadAverage.toFixed(1)}) left of its other cores. The bytes ${t.identical ? 'are identical' : 'DIFFER'}.`,
  );
}
if (results.memory) {
  const m = results.memory;
  const range = (xs: number[]) => `${Math.min(...xs).toFixed(0)}–${Math.max(...xs).toFixed(0)}`;
  const runs = m.speedUps.map((x, r) => `${f2(x)}× (${f2(m.controls[r])}×)`).join(', ');
  lines.push(
    '',
    `The page: ${m.map} at ${m.side}², DXT1 \`${m.quality}\` with mips, made and measured by the page's own Worker code (\`scripts/bench/encode-memory.ts\`, on worker_threads): ${f2(median(m.seconds.pool))} s with ${m.helpers} helpers against ${f2(median(m.seconds.oneWorker))} s with the map's Worker alone (the way before the pool: ${f2(median(m.seconds.wholeLevel))} s), medians of ${m.seconds.pool.length} alternations. The speed-up of each alternation, with the control measured right after it in brackets: ${runs}; load average ${m.loadAverage.map((l) => l.toFixed(1)).join(', ')} along the way.`,
  );
  lines.push(
    '',
    `Memory of that encode, each Worker's peak (JS heap in use and ArrayBuffers, after a full collection at every sample; as allocated, garbage not yet collected included, in brackets). Input ${m.inputMB.toFixed(0)} MB of RGBA8; output ${m.outputMB.dds.toFixed(1)} MB of DXT1 and a ${m.outputMB.errorPicture.toFixed(0)} MB error picture.`,
    '',
  );
  lines.push('| Worker | peak MB |');
  lines.push('|---|---:|');
  lines.push(`| the map's Worker, map loaded | ${m.liveMB.mapWorker.loaded.toFixed(0)} (${m.allocatedMB.mapWorker.loaded.toFixed(0)}) |`);
  lines.push(
    `| the map's Worker, encoding and joining | ${m.liveMB.mapWorker.peak.toFixed(0)} (${m.allocatedMB.mapWorker.peak.toFixed(0)}) |`,
  );
  lines.push(`| each helper, above idle | ${range(m.liveMB.helpers)} (${range(m.allocatedMB.helpers)}) |`);
  lines.push(
    `| before the pool: one Worker, the whole level as floats, above the input it was given | ${m.liveMB.wholeLevel.toFixed(0)} (${m.allocatedMB.wholeLevel.toFixed(0)}) |`,
  );
}
if (results.wasm?.length) {
  const runs = results.wasm[0].typescript.length;
  lines.push(
    '',
    `The WebAssembly encoders (SIMD) beside the TypeScript encoders they must match, level 0 of every map above, one thread, ${runs} alternating rounds (\`scripts/bench/encode-wasm.ts\`); × is the median over rounds of each round's ratio, and the digests are of each engine's bytes:`,
    '',
    ...wasmTable(results.wasm),
  );
}
if (results.realMaps.missing) lines.push('', `Real maps were missing in this run: ${results.realMaps.missing}.`);

writeSections(root, GENERATED_DOCS.encoders, { 'bench:encode': lines });
console.log(`${GENERATED_DOCS.encoders}: ${lines.length} lines between the markers`);

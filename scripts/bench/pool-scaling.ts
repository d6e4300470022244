/**
 * `npx tsx scripts/bench/pool-scaling.ts`: what more cores would give the encode pools, from what
 * one thread costs. For each built-in map (512², the page's own normals) and encode, the CPU time
 * of every band the pools hand out (the same bands: scripts/lib/encode-pool.ts poolBandRows for
 * the command line, worker-core.ts planFor for the page), one thread, through the functions the
 * pools run (encodeBand, measureBand, finishBands, BandJoin), so that a faster encoder behind
 * encodeNormalLevel shows here at the next run; the fixed costs (a thread's start, a message out
 * and back, the copy into shared memory, the stitch); then the pools replayed on those costs
 * (scripts/lib/pool-schedule.ts) for 1…16 threads, each run's costs replayed on their own; and a
 * check on this machine: the command line's pool of 2 against one thread, with the control of
 * plain arithmetic beside each alternation (scripts/bench/encode-memory.ts parallelControl).
 * Writes docs/benchmarks/multi-core.md (between <!-- pool-scaling:start --> and its end) and
 * bench/results/pool-scaling.json; `npm run bench:encode` runs it too, into its own results.
 *   RUNS=3 npx tsx scripts/bench/pool-scaling.ts          --quick: one map, BC1 fast, one run (a dry run)
 *   npx tsx scripts/bench/pool-scaling.ts --from-results  the doc from bench/results/encode-results.json
 *   npx tsx scripts/bench/pool-scaling.ts --from-last     the doc from bench/results/pool-scaling.json (the last run alone)
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { availableParallelism, cpus, loadavg } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import { builtInNormals } from '../../src/assets/built-in';
import type { BuiltInMapId } from '../../src/assets/manifest';
import { encodeBand, finishBands, planBands, type BandResult } from '../../src/texture/encode-rows';
import { encodeNormalMap, type EncodeQuality, type NormalFormat } from '../../src/texture/normal-codec';
import type { NormalField } from '../../src/texture/normals/normal-map';
import { BandJoin, measureBand, type BandMeasure } from '../../src/workbench/bands';
import { helperCount } from '../../src/workbench/encoder-client';
import { planFor } from '../../src/workbench/worker-core';
import { EncodePool, encodeOnThreads, poolBandRows } from '../lib/encode-pool';
import { GENERATED_DOCS, writeSections } from '../lib/doc-section';
import { parallelControl } from './encode-memory';
import { scalingTables } from './pool-scaling-report';
import '../../src/i18n/sections'; // every text, for the messages the encoders may throw

export interface ScalingJob {
  format: NormalFormat;
  quality: EncodeQuality;
}
/** The encodes measured by default (ETC2 and EAC take 3–6 s a map: FORMATS=etc2:high,eac-rg:high adds them). */
export const SCALING_JOBS: ScalingJob[] = [
  { format: 'bc1', quality: 'fast' },
  { format: 'bc1', quality: 'high' },
  { format: 'bc5', quality: 'fast' },
  { format: 'bc5', quality: 'high' },
  { format: 'bc7', quality: 'high' },
];
export const THREAD_COUNTS = [1, 2, 4, 8, 12, 16];
const MAPS: BuiltInMapId[] = ['wavy', 'tiles', 'rock'];
const SIDE = 512;

/** One band split of one map and encode: per run (outer), per band (inner), CPU milliseconds. */
export interface PlanCosts {
  bandRows: number;
  bands: number;
  /** encodeBand: a command-line thread's whole work on the band. */
  encode: number[][];
  /** measureBand: what a page helper does beside it (analyseBand = both). */
  measure: number[][];
  /** The map's Worker's per band: its rows copied out to send, and BandJoin.add once back. */
  send: number[][];
  join: number[][];
  /** Per run: the command line's stitch (finishBands), and the page's (BandJoin.finish: the stitch, the file, the statistics). */
  stitch: number[];
  finish: number[];
}

export interface MapJobCosts extends ScalingJob {
  map: string;
  width: number;
  height: number;
  /** encodeNormalMap on one thread, each run: CPU and wall milliseconds. */
  oneThread: { cpu: number[]; wall: number[] };
  plans: PlanCosts[];
}

export interface FixedCosts {
  /** Wall ms from new EncodePool(n) to its first (tiny) bands back: n = 1, and n = 2 at once. */
  threadStart: number[];
  twoThreadsStart: number[];
  /** Wall ms of a band's message out and a band's result back (transferred), each of 200. */
  roundTripMedian: number;
  roundTripP90: number;
  /** CPU ms of the command line's copy of a 512² map's normals into shared memory (fresh pages), every map every run. */
  sharedCopy: number[];
}

export interface TwoThreadCheck extends ScalingJob {
  map: string;
  /** Wall ms, alternating: encodeNormalMap, then the pool of 2 (started), then the control. */
  oneThread: number[];
  pool: number[];
  control: number[];
  loadAverage: number[];
}

export interface PoolScalingResult {
  generated: string;
  machine: { node: string; cpu: string; cores: number; loadAverage: number[] };
  runs: number;
  threadCounts: number[];
  costs: MapJobCosts[];
  fixed: FixedCosts;
  check: TwoThreadCheck[];
}

const cpuMs = () => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
};
const median = (xs: readonly number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** The band splits either pool uses for a map of `height` rows, over every thread count measured. */
function bandSplits(height: number): number[] {
  const rows = new Set<number>([8]); // and 8 rows, the finer split the report compares with
  for (const n of THREAD_COUNTS) {
    rows.add(poolBandRows(height, n));
    rows.add(planFor(SIDE, height, Math.max(1, helperCount(n))).bandRows);
  }
  return [...rows].sort((a, b) => b - a);
}

/** Every band of one split, timed as each pool runs it, then both stitches; into `into` (none: a warm-up). */
function timePlan(field: NormalField, job: ScalingJob, bandRows: number, into: PlanCosts | null): void {
  const plan = planBands(field.width, field.height, { bandRows });
  const encode: number[] = [],
    measure: number[] = [],
    send: number[] = [],
    join: number[] = [];
  const results: BandResult[] = [],
    measures: BandMeasure[] = [];
  for (let b = 0; b < plan.bands.length; b++) {
    const [y0, y1] = plan.bands[b];
    let t = cpuMs();
    const rows = field.normals.slice(3 * field.width * y0, 3 * field.width * y1); // worker-core.ts rowsOf
    send.push(cpuMs() - t);
    t = cpuMs();
    const result = encodeBand(plan, b, rows, job);
    encode.push(cpuMs() - t);
    t = cpuMs();
    measures.push(measureBand(plan, result, rows, job.format));
    measure.push(cpuMs() - t);
    results.push(result);
  }
  let t = cpuMs();
  finishBands(plan, results, job);
  const stitch = cpuMs() - t;
  const joined = new BandJoin(plan, job);
  results.forEach((result, b) => {
    t = cpuMs();
    joined.add(result, measures[b]);
    join.push(cpuMs() - t);
  });
  t = cpuMs();
  joined.finish(null);
  const finish = cpuMs() - t;
  if (!into) return;
  into.encode.push(encode);
  into.measure.push(measure);
  into.send.push(send);
  into.join.push(join);
  into.stitch.push(stitch);
  into.finish.push(finish);
}

function measureCosts(map: string, field: NormalField, job: ScalingJob, runs: number): MapJobCosts {
  const splits = bandSplits(field.height);
  const plans: PlanCosts[] = splits.map((bandRows) => ({
    bandRows,
    bands: planBands(field.width, field.height, { bandRows }).bands.length,
    encode: [],
    measure: [],
    send: [],
    join: [],
    stitch: [],
    finish: [],
  }));
  encodeNormalMap(field, job); // warm-up, both ways
  timePlan(field, job, splits[0], null);
  const oneThread = { cpu: [] as number[], wall: [] as number[] };
  for (let r = 0; r < runs; r++) {
    const [c, w] = [cpuMs(), performance.now()];
    encodeNormalMap(field, job);
    oneThread.cpu.push(cpuMs() - c);
    oneThread.wall.push(performance.now() - w);
    plans.forEach((p) => timePlan(field, job, p.bandRows, p));
  }
  return { map, ...job, width: field.width, height: field.height, oneThread, plans };
}

/** A thread that answers each band-sized message with a band-sized result, transferred. */
const ECHO = `const { parentPort } = require('node:worker_threads'); parentPort.on('message', (task) => { const out = new Uint8Array(task.resultBytes); parentPort.postMessage({ type: 'done', result: { band: task.band, levels: [out] } }, [out.buffer]); });`;

async function measureFixed(fields: NormalField[], runs: number): Promise<FixedCosts> {
  const tiny: NormalField = { width: 16, height: 16, normals: new Float32Array(16 * 16 * 3).map((_, i) => (i % 3 === 2 ? 1 : 0)) };
  const start = async (threads: number) => {
    const t = performance.now();
    const pool = new EncodePool(threads);
    await encodeOnThreads(tiny, { format: 'rgba8', pool, bandRows: 8 });
    const ms = performance.now() - t;
    await pool.close();
    return ms;
  };
  const threadStart: number[] = [],
    twoThreadsStart: number[] = [];
  for (let r = 0; r < runs; r++) {
    threadStart.push(await start(1));
    twoThreadsStart.push(await start(2));
  }
  const echo = new Worker(ECHO, { eval: true });
  const shared = new Float32Array(new SharedArrayBuffer(SIDE * SIDE * 12));
  const trips: number[] = [];
  for (let i = 0; i < 220; i++) {
    const t = performance.now();
    await new Promise((resolve) => {
      echo.once('message', resolve);
      // A 64-row band of BC1: 512 × 64 / 2 bytes of blocks.
      echo.postMessage({
        width: SIDE,
        height: SIDE,
        mips: true,
        bandRows: 64,
        band: i,
        format: 'bc1',
        normals: shared,
        resultBytes: 16384,
      });
    });
    if (i >= 20) trips.push(performance.now() - t);
  }
  await echo.terminate();
  trips.sort((a, b) => a - b);
  const sharedCopy = Array.from({ length: runs }, () => fields).flatMap((all) =>
    all.map((field) => {
      const t = cpuMs();
      new Float32Array(new SharedArrayBuffer(field.normals.byteLength)).set(field.normals);
      return cpuMs() - t;
    }),
  );
  return { threadStart, twoThreadsStart, roundTripMedian: median(trips), roundTripP90: trips[Math.floor(0.9 * trips.length)], sharedCopy };
}

async function checkTwoThreads(fields: Array<[string, NormalField]>, jobs: ScalingJob[], runs: number): Promise<TwoThreadCheck[]> {
  const pool = new EncodePool(2);
  const checks: TwoThreadCheck[] = [];
  try {
    await encodeOnThreads(fields[0][1], { ...jobs[0], pool }); // the threads' modules loaded and warm
    for (const [map, field] of fields) {
      for (const job of jobs) {
        const check: TwoThreadCheck = { map, ...job, oneThread: [], pool: [], control: [], loadAverage: [] };
        for (let r = 0; r < runs; r++) {
          let t = performance.now();
          encodeNormalMap(field, job);
          check.oneThread.push(performance.now() - t);
          t = performance.now();
          await encodeOnThreads(field, { ...job, pool });
          check.pool.push(performance.now() - t);
          check.control.push(...(await parallelControl(2)));
          check.loadAverage.push(loadavg()[0]);
        }
        checks.push(check);
      }
    }
  } finally {
    await pool.close();
  }
  return checks;
}

/** Measures everything the doc's tables are made of. */
export async function measurePoolScaling(
  options: { runs?: number; maps?: BuiltInMapId[]; jobs?: ScalingJob[]; checkJobs?: ScalingJob[]; log?: (line: string) => void } = {},
): Promise<PoolScalingResult> {
  const runs = Math.max(1, options.runs ?? 3);
  const jobs = options.jobs ?? SCALING_JOBS;
  const log = options.log ?? (() => {});
  const fields = (options.maps ?? MAPS).map((id) => [id, builtInNormals(id, SIDE)] as [string, NormalField]);
  const loads = [loadavg()[0]];
  const costs: MapJobCosts[] = [];
  for (const [map, field] of fields) {
    for (const job of jobs) {
      log(
        `pool scaling: ${map} ${SIDE}², ${job.format} ${job.quality}, every band of ${bandSplits(field.height).join(', ')} rows, ${runs} runs …`,
      );
      costs.push(measureCosts(map, field, job, runs));
    }
  }
  log('pool scaling: a thread’s start, a message’s way, the copy into shared memory …');
  const fixed = await measureFixed(
    fields.map(([, f]) => f),
    runs,
  );
  const checkJobs = options.checkJobs ?? jobs.filter((j) => j.format === 'bc1');
  log(`pool scaling: the pool of 2 against one thread, ${checkJobs.map((j) => `${j.format} ${j.quality}`).join(', ')}, with the control …`);
  const check = await checkTwoThreads(fields, checkJobs, runs);
  loads.push(loadavg()[0]);
  return {
    generated: new Date().toISOString(),
    machine: { node: process.version, cpu: cpus()[0]?.model ?? 'unknown', cores: availableParallelism(), loadAverage: loads },
    runs,
    threadCounts: THREAD_COUNTS,
    costs,
    fixed,
    check,
  };
}

/** `format:quality,…` from FORMATS, else the defaults. */
function jobsFromEnv(value: string | undefined): ScalingJob[] | undefined {
  if (!value) return undefined;
  return value.split(',').map((pair) => {
    const [format, quality = 'high'] = pair.split(':');
    return { format: format as NormalFormat, quality: quality as EncodeQuality };
  });
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
  let result: PoolScalingResult;
  let command = 'npx tsx scripts/bench/pool-scaling.ts';
  const out = join(root, 'bench', 'results', 'pool-scaling.json');
  if (process.argv.includes('--from-results')) {
    const all = JSON.parse(readFileSync(join(root, 'bench', 'results', 'encode-results.json'), 'utf8')) as {
      poolScaling?: PoolScalingResult;
    };
    if (!all.poolScaling) throw new Error('bench/results/encode-results.json has no poolScaling: run npm run bench:encode.');
    result = all.poolScaling;
    command = 'npm run bench:encode';
  } else if (process.argv.includes('--from-last')) {
    result = JSON.parse(readFileSync(out, 'utf8')) as PoolScalingResult;
    command = `RUNS=${result.runs} ${command}`;
  } else {
    const quick = process.argv.includes('--quick');
    result = await measurePoolScaling({
      runs: quick ? 1 : Number(process.env.RUNS ?? 3),
      maps: quick ? ['wavy'] : undefined,
      jobs: quick ? [{ format: 'bc1', quality: 'fast' }] : jobsFromEnv(process.env.FORMATS),
      log: console.log,
    });
    if (process.env.RUNS) command = `RUNS=${process.env.RUNS} ${command}`;
    if (process.env.FORMATS) command = `FORMATS=${process.env.FORMATS} ${command}`;
    if (quick) command += ' --quick';
    else {
      mkdirSync(dirname(out), { recursive: true });
      writeFileSync(out, `${JSON.stringify(result, null, 1)}\n`);
      console.log(`wrote ${out}`);
    }
  }
  const lines = scalingTables(result, command);
  console.log(lines.join('\n'));
  if (!process.argv.includes('--quick')) {
    writeSections(root, GENERATED_DOCS.multiCore, { 'pool-scaling': lines });
    console.log(`wrote ${GENERATED_DOCS.multiCore}`);
  }
}

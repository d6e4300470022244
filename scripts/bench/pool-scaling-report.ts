/**
 * The tables of docs/benchmarks/multi-core.md from what scripts/bench/pool-scaling.ts measured:
 * the bands' costs, the fixed costs, both pools replayed on them for 1…16 threads
 * (scripts/lib/pool-schedule.ts), and the replay against the pool of 2 measured on this machine.
 */
import { NORMAL_FORMATS } from '../../src/texture/normal-codec';
import { helperCount } from '../../src/workbench/encoder-client';
import { planFor } from '../../src/workbench/worker-core';
import { poolBandRows } from '../lib/encode-pool';
import { scheduleInOrder, schedulePage } from '../lib/pool-schedule';
import type { MapJobCosts, PlanCosts, PoolScalingResult } from './pool-scaling';

const median = (xs: readonly number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const sum = (xs: readonly number[]) => xs.reduce((s, x) => s + x, 0);
const f = (x: number, digits = 2) => x.toFixed(digits);
/** Median (min–max). */
const spread = (xs: readonly number[], digits = 2) =>
  xs.length === 1 ? f(xs[0], digits) : `${f(median(xs), digits)} (${f(Math.min(...xs), digits)}–${f(Math.max(...xs), digits)})`;
const label = (c: { map: string; format: keyof typeof NORMAL_FORMATS; quality: string }) =>
  `${c.map} | ${NORMAL_FORMATS[c.format].label} ${c.quality}`;

function planOf(costs: MapJobCosts, bandRows: number): PlanCosts {
  const plan = costs.plans.find((p) => p.bandRows === bandRows);
  if (!plan) throw new Error(`pool-scaling: no ${bandRows}-row bands measured for ${costs.map}.`);
  return plan;
}

/** The command line's pool with `threads` threads, each run: wall ms (threads started) and the bound no schedule beats. */
export function commandLineReplay(
  costs: MapJobCosts,
  result: PoolScalingResult,
  threads: number,
  bandRows = poolBandRows(costs.height, threads),
) {
  const plan = planOf(costs, bandRows);
  const message = result.fixed.roundTripMedian / 2,
    before = Math.min(...result.fixed.sharedCopy); // the copy's own cost: the rest is fresh pages or others' work
  const walls = plan.encode.map((bands, r) => scheduleInOrder({ bands, message, before, after: plan.stitch[r] }, threads).wall);
  const bounds = plan.encode.map((bands, r) => before + Math.max(sum(bands) / threads, Math.max(...bands)) + plan.stitch[r]);
  return { plan, walls, bounds, speedUps: walls.map((w, r) => costs.oneThread.cpu[r] / w) };
}

/** The page's pool on `cores` cores (helperCount helpers), each run: wall ms, and the speed-up over its map's Worker alone. */
export function pageReplay(costs: MapJobCosts, result: PoolScalingResult, cores: number) {
  const helpers = helperCount(cores);
  const message = result.fixed.roundTripMedian / 2;
  const run = (lanes: number, h: number, r: number) => {
    const plan = planOf(costs, planFor(costs.width, costs.height, lanes).bandRows);
    const bands = plan.encode[r].map((e, b) => e + plan.measure[r][b]);
    return schedulePage({ bands, message, before: 0, after: plan.finish[r], send: plan.send[r], join: plan.join[r] }, h).wall;
  };
  const walls = costs.oneThread.cpu.map((_, r) => run(Math.max(1, helpers), helpers, r));
  const alone = costs.oneThread.cpu.map((_, r) => run(1, 0, r));
  return { helpers, walls, speedUps: walls.map((w, r) => alone[r] / w) };
}

export function scalingTables(result: PoolScalingResult, command: string): string[] {
  const { fixed, threadCounts: counts } = result;
  const lines: string[] = [];
  const loads = result.machine.loadAverage.map((l) => f(l, 1)).join(' → ');
  lines.push(
    '',
    `Measured ${result.generated.slice(0, 10)} by \`${command}\`: ${result.machine.cpu}, ${result.machine.cores} cores, Node ${result.machine.node}, load average ${loads}; ${result.runs} run${result.runs === 1 ? '' : 's'} of every band. CPU times are process.cpuUsage() on one thread with no other thread of ours running.`,
    '',
    '**The command line’s pool, replayed:** speed-up over one thread (encodeNormalMap, CPU time of the same run), threads already started; median (min–max) over the runs, each run’s band costs replayed on their own.',
    '',
    `| map | encode | one thread ms | ${counts.map((n) => `${n}`).join(' | ')} |`,
    `|---|---|---:|${counts.map(() => '---:').join('|')}|`,
  );
  for (const c of result.costs) {
    const cells = counts.map((n) => spread(commandLineReplay(c, result, n).speedUps));
    lines.push(`| ${label(c)} | ${f(median(c.oneThread.cpu), 0)} | ${cells.join(' | ')} |`);
  }
  lines.push(
    '',
    `**What limits it, at ${counts[counts.length - 1]} threads** (medians over runs): the band split the pool picks, the slowest band against the mean, the stitch (one thread, after the last band) as a share of one thread’s time, and the best any schedule could do with these bands (the larger of the total over the threads and the slowest band, plus the stitch) as a speed-up; and the replay with 8-row bands, four a thread, which the pool does not pick (more, smaller bands, and a larger stitch: bands of 8 rows make levels 0 and 1 only).`,
    '',
    '| map | encode | rows × bands | band ms median (min–max) | slowest / mean | stitch ms (share) | replayed | bound | replayed, 8-row bands |',
    '|---|---|---|---:|---:|---:|---:|---:|---:|',
  );
  const most = counts[counts.length - 1];
  for (const c of result.costs) {
    const { plan, speedUps, bounds } = commandLineReplay(c, result, most);
    const all = plan.encode.flat();
    const slowest = median(plan.encode.map((bands) => Math.max(...bands) / (sum(bands) / bands.length)));
    const stitch = median(plan.stitch);
    const bound = median(bounds.map((b, r) => c.oneThread.cpu[r] / b));
    const finer = c.plans.some((p) => p.bandRows === 8) ? f(median(commandLineReplay(c, result, most, 8).speedUps)) : '—';
    lines.push(
      `| ${label(c)} | ${plan.bandRows} × ${plan.bands} | ${spread(all)} | ${f(slowest)} | ${f(stitch, 1)} (${f((100 * stitch) / median(c.oneThread.cpu), 1)} %) | ${f(median(speedUps))} | ${f(bound)} | ${finer} |`,
    );
  }
  lines.push(
    '',
    '**The band splits, all measured:** every band, one thread, CPU ms: median (min–max) over bands and runs, slowest / mean per run (median), the stitch.',
    '',
    '| map | encode | rows × bands | band ms | slowest / mean | stitch ms |',
    '|---|---|---|---:|---:|---:|',
  );
  for (const c of result.costs) {
    for (const plan of c.plans) {
      const slowest = median(plan.encode.map((bands) => Math.max(...bands) / (sum(bands) / bands.length)));
      lines.push(
        `| ${label(c)} | ${plan.bandRows} × ${plan.bands} | ${spread(plan.encode.flat())} | ${f(slowest)} | ${spread(plan.stitch, 1)} |`,
      );
    }
  }
  const pageCounts = counts.map((n) => `${n} (${helperCount(n)})`);
  lines.push(
    '',
    '**The page’s pool, replayed:** `helperCount(navigator.hardwareConcurrency)` helpers (none on one core, at most 8), bands from `planFor`, each band made and measured (analyseBand) by a helper, its rows copied out and its result folded in (BandJoin.add) by the map’s Worker, one at a time, and BandJoin.finish at the end; speed-up over the map’s Worker alone, median (min–max). Columns: cores (helpers).',
    '',
    `| map | encode | ${pageCounts.join(' | ')} |`,
    `|---|---|${counts.map(() => '---:').join('|')}|`,
  );
  for (const c of result.costs) lines.push(`| ${label(c)} | ${counts.map((n) => spread(pageReplay(c, result, n).speedUps)).join(' | ')} |`);
  lines.push(
    '',
    `**Fixed costs:** a thread’s start (new EncodePool to its first band back, tsx compiling the worker’s modules) ${spread(fixed.threadStart, 0)} ms for one, ${spread(fixed.twoThreadsStart, 0)} ms for two at once; a band’s message out and its result back ${f(fixed.roundTripMedian, 3)} ms (median of 200; 90th percentile ${f(fixed.roundTripP90, 3)} ms); the copy of a 512² map’s normals into fresh shared memory ${spread(fixed.sharedCopy)} ms of CPU. The replays above count the messages and the least of the copies (${f(Math.min(...fixed.sharedCopy))} ms), not the start: a cold pool adds one start to every wall time.`,
  );
  if (result.check.length > 0) {
    lines.push(
      '',
      '**The replay against this machine:** the command line’s pool of 2 (started) against one thread, wall time, alternating, each alternation followed by the control (plain arithmetic on one thread, then split over 2; 2.00× on an idle 2-core machine). Predicted: the replay at 2 threads, and the replay scaled by the control’s share of a second core (1 + (replay − 1) × (control − 1)); measured / predicted is per alternation.',
      '',
      '| map | encode | one thread ms | pool of 2 ms | measured | control | replay at 2 | predicted with control | measured / predicted |',
      '|---|---|---:|---:|---:|---:|---:|---:|---:|',
    );
    for (const k of result.check) {
      const c = result.costs.find((x) => x.map === k.map && x.format === k.format && x.quality === k.quality);
      if (!c) continue;
      const replay = median(commandLineReplay(c, result, 2).speedUps);
      const measured = k.oneThread.map((o, r) => o / k.pool[r]);
      const predicted = k.control.map((ctl) => 1 + (replay - 1) * Math.min(1, Math.max(0, ctl - 1)));
      lines.push(
        `| ${label(k)} | ${spread(k.oneThread, 0)} | ${spread(k.pool, 0)} | ${spread(measured)} | ${spread(k.control)} | ${f(replay)} | ${spread(predicted)} | ${spread(measured.map((m, r) => m / predicted[r]))} |`,
      );
    }
  }
  lines.push('');
  return lines;
}

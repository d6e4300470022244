/**
 * `npx tsx scripts/bench/measure-formats.ts [size] [formats] [repeats]`
 *
 * Angular error (degrees: mean, RMS, 99th percentile, max) of level 0 of the built-in wavy map
 * at size × size, and encode speed, for each normal format and effort, side by side in one run.
 * Speed is CPU time of this process (process.cpuUsage), so other load on the machine distorts it
 * less than wall time would; it is printed as MPix/s, median (slowest–fastest) over the repeats.
 * Compare speeds as ratios within one run.
 */
import { wavyNormals } from '../../src/assets/wavy';
import { compareNormals } from '../../src/texture/normals/normal-error';
import { decodeNormalLevel, encodeNormalLevel, NORMAL_FORMAT_NAMES, type NormalFormat } from '../../src/texture/normal-codec';

const size = Number(process.argv[2] ?? 256);
const formats = (process.argv[3] ?? 'bc1,bc1-xy,bc5,etc2,etc2-xy,eac-rg').split(',') as NormalFormat[];
const repeats = Number(process.argv[4] ?? 3);
for (const format of formats) {
  if (!NORMAL_FORMAT_NAMES.includes(format)) throw new Error(`Unknown format ${format}; one of ${NORMAL_FORMAT_NAMES.join(', ')}.`);
}
const field = wavyNormals(size, size);
console.log(`wavy map ${size}×${size}, level 0, ${repeats} repeats`);
console.log('| format | effort | mean ° | rms ° | p99 ° | max ° | MPix/s (CPU), median (slowest–fastest) |');
console.log('|---|---|---:|---:|---:|---:|---:|');
for (const format of formats) {
  for (const quality of ['fast', 'high'] as const) {
    const times: number[] = [];
    let data: Uint8Array = new Uint8Array(0);
    for (let r = 0; r < repeats; r++) {
      const started = process.cpuUsage();
      data = encodeNormalLevel(field, format, quality);
      const used = process.cpuUsage(started);
      times.push((used.user + used.system) / 1000);
    }
    times.sort((a, b) => a - b);
    const s = compareNormals(field, decodeNormalLevel(data, size, size, format)).stats;
    const rate = (ms: number) => ((size * size) / ms / 1000).toFixed(2);
    console.log(
      `| ${format} | ${quality} | ${s.mean.toFixed(3)} | ${s.rms.toFixed(3)} | ${s.p99.toFixed(3)} | ${s.max.toFixed(3)} | ${rate(times[times.length >> 1])} (${rate(times[times.length - 1])}–${rate(times[0])}) |`,
    );
  }
}

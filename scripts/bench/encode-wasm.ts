/**
 * `npm run bench:encode`'s WebAssembly rows: the BC4 channel encoder (BC5's two halves) by the
 * WebAssembly encoder (src/texture/codecs/bc4/bc4-wasm.ts, SIMD) beside the TypeScript one, on
 * each map's level 0, one thread, in alternating rounds (run r of each against run r of the
 * other), MPix per CPU-second, and the bytes' SHA-256 digests, which must be equal.
 */
import { createHash } from 'node:crypto';
import { encodeBC4ChannelScalar } from '../../src/texture/codecs/bc4/bc4-encoder';
import { encodeBC4ChannelWasm } from '../../src/texture/codecs/bc4/bc4-wasm';
import { encodeNormalsRGBA8, type NormalField } from '../../src/texture/normals/normal-map';

export interface WasmRow {
  map: string;
  format: 'bc5';
  quality: 'fast' | 'high';
  /** MPix per CPU-second, per round. */
  typescript: number[];
  wasm: number[];
  /** Median over rounds of wasm / typescript. */
  speedUp: number;
  digest: { typescript: string; wasm: string };
  identical: boolean;
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const cpu = () => {
  const usage = process.cpuUsage();
  return (usage.user + usage.system) / 1e6;
};
const digest = (bytes: Uint8Array) => createHash('sha256').update(bytes).digest('hex');

export function wasmRows(maps: ReadonlyArray<{ name: string; field: NormalField }>, runs: number): WasmRow[] {
  const rows: WasmRow[] = [];
  for (const { name, field } of maps) {
    const { width, height } = field;
    const rgba = encodeNormalsRGBA8(field, { zeroBlue: true });
    for (const quality of ['fast', 'high'] as const) {
      const bc5 = (engine: 'typescript' | 'wasm') => {
        const channel = (c: number) =>
          engine === 'wasm'
            ? encodeBC4ChannelWasm(rgba, width, height, c, quality === 'high')!
            : encodeBC4ChannelScalar(rgba, width, height, c, quality);
        const x = channel(0);
        const y = channel(1);
        const out = new Uint8Array(x.length + y.length);
        out.set(x);
        out.set(y, x.length);
        return out;
      };
      const first = { typescript: bc5('typescript'), wasm: bc5('wasm') }; // warm-up, and the bytes compared
      const speeds = { typescript: [] as number[], wasm: [] as number[] };
      for (let r = 0; r < runs; r++)
        for (const engine of ['typescript', 'wasm'] as const) {
          const before = cpu();
          bc5(engine);
          speeds[engine].push((width * height) / ((cpu() - before) * 1e6));
        }
      const digests = { typescript: digest(first.typescript), wasm: digest(first.wasm) };
      rows.push({
        map: name,
        format: 'bc5',
        quality,
        ...speeds,
        speedUp: median(speeds.wasm.map((w, r) => w / speeds.typescript[r])),
        digest: digests,
        identical: digests.typescript === digests.wasm,
      });
    }
  }
  return rows;
}

/** The rows as a Markdown table, for the log and docs/benchmarks/encoders.md. */
export function wasmTable(rows: readonly WasmRow[]): string[] {
  return [
    '| map | format | effort | TypeScript MPix/s | WebAssembly MPix/s | × | SHA-256 (first 12) | equal |',
    '|---|---|---|---:|---:|---:|---|:-:|',
    ...rows.map(
      (r) =>
        `| ${r.map} | BC5 | ${r.quality} | ${median(r.typescript).toFixed(2)} | ${median(r.wasm).toFixed(2)} | ${r.speedUp.toFixed(2)} | ${r.digest.wasm.slice(0, 12)} | ${r.identical ? 'yes' : '**no**'} |`,
    ),
  ];
}

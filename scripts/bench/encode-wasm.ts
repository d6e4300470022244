/**
 * `npm run bench:encode`'s WebAssembly rows: each WebAssembly encoder (SIMD) beside the
 * TypeScript one it must match — BC1 for normals, full and Z-stripped
 * (src/texture/codecs/bc1/bc1-wasm.ts), and the BC4 channel encoder, BC5's two halves
 * (bc4/bc4-wasm.ts) — on each map's level 0, one thread, in alternating rounds (run r of each
 * against run r of the other), MPix per CPU-second, and the bytes' SHA-256 digests, which must be equal.
 */
import { createHash } from 'node:crypto';
import { encodeBC1NormalsScalar } from '../../src/texture/codecs/bc1/bc1-encoder';
import { encodeBC1NormalsWasm } from '../../src/texture/codecs/bc1/bc1-wasm';
import { encodeBC4ChannelScalar } from '../../src/texture/codecs/bc4/bc4-encoder';
import { encodeBC4ChannelWasm } from '../../src/texture/codecs/bc4/bc4-wasm';
import { encodeNormalsRGBA8, type NormalField } from '../../src/texture/normals/normal-map';

/** The formats with a WebAssembly encoder. */
export const WASM_FORMATS = ['bc1', 'bc1-xy', 'bc5'] as const;
export type WasmFormat = (typeof WASM_FORMATS)[number];

export interface WasmRow {
  map: string;
  format: WasmFormat;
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

type Engine = 'typescript' | 'wasm';

/** One encode of the map in the format by one engine. */
function encoder(format: WasmFormat, field: NormalField, quality: 'fast' | 'high'): (engine: Engine) => Uint8Array {
  const { width, height } = field;
  if (format !== 'bc5') {
    const options = { quality, metric: format === 'bc1' ? 'normal' : 'normal-xy' } as const;
    return (engine) => (engine === 'wasm' ? encodeBC1NormalsWasm(field, options)! : encodeBC1NormalsScalar(field, options));
  }
  const rgba = encodeNormalsRGBA8(field, { zeroBlue: true });
  return (engine) => {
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
}

export function wasmRows(maps: ReadonlyArray<{ name: string; field: NormalField }>, runs: number): WasmRow[] {
  const rows: WasmRow[] = [];
  for (const { name, field } of maps) {
    const { width, height } = field;
    for (const format of WASM_FORMATS)
      for (const quality of ['fast', 'high'] as const) {
        const encode = encoder(format, field, quality);
        const first = { typescript: encode('typescript'), wasm: encode('wasm') }; // warm-up, and the bytes compared
        const speeds = { typescript: [] as number[], wasm: [] as number[] };
        for (let r = 0; r < runs; r++)
          for (const engine of ['typescript', 'wasm'] as const) {
            const before = cpu();
            encode(engine);
            speeds[engine].push((width * height) / ((cpu() - before) * 1e6));
          }
        const digests = { typescript: digest(first.typescript), wasm: digest(first.wasm) };
        rows.push({
          map: name,
          format,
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

const FORMAT_NAMES: Record<WasmFormat, string> = { bc1: 'BC1', 'bc1-xy': 'BC1, Z-stripped', bc5: 'BC5' };

/** The rows as a Markdown table, for the log and docs/benchmarks/encoders.md. */
export function wasmTable(rows: readonly WasmRow[]): string[] {
  return [
    '| map | format | effort | TypeScript MPix/s | WebAssembly MPix/s | × | SHA-256 (first 12) | equal |',
    '|---|---|---|---:|---:|---:|---|:-:|',
    ...rows.map(
      (r) =>
        `| ${r.map} | ${FORMAT_NAMES[r.format]} | ${r.quality} | ${median(r.typescript).toFixed(2)} | ${median(r.wasm).toFixed(2)} | ${r.speedUp.toFixed(2)} | ${r.digest.wasm.slice(0, 12)} | ${r.identical ? 'yes' : '**no**'} |`,
    ),
  ];
}

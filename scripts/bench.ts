/**
 * `npm run bench`: what accuracy costs in time, measured headless (Playwright + Chromium on
 * SwiftShader) and in Node, written to bench/results.json, bench/results.md and bench/plot.svg.
 *
 * - Shader and texture choices: error against the double-precision reference and GPU time per
 *   frame (src/measure/run.ts), medians of REPEATS with min–max.
 * - Tangents on the CPU: the lesson's per-face formula, generateTangents, and MikkTSpace
 *   (three.js's port) on meshes from 12 to 1 000 000 triangles (to 10 000 with --small).
 * Timings from software rendering: compare them as ratios within one run.
 *   npm run bench                 full run
 *   npm run bench -- --small      a quick run (fewer repeats, smaller meshes)
 *   npm run bench -- --out DIR    write somewhere else
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { chromium } from '@playwright/test';
import { PlaneGeometry } from 'three';
import * as MikkTSpace from 'three/examples/jsm/libs/mikktspace.module.js';
import { computeMikkTSpaceTangents } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { computeFaceFrames } from '../src/mesh/face-tangents';
import { generateTangents } from '../src/mesh/tangents';
import { costPlotSVG, paretoFront } from '../src/measure/plot';
import type { CostResult } from '../src/measure/run';
import type { ThreeComparison } from '../src/measure/three-compare';
import { CHROMIUM_HELP, findChromium } from './chromium.mjs';
import { CHROMIUM_ARGS, startPreview } from './preview-server.mjs';

const { values } = parseArgs({ options: { small: { type: 'boolean', default: false }, out: { type: 'string', default: 'bench' } } });
const small = values.small;
const out = values.out;
const REPEATS = small ? 3 : 7;
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

interface CpuRow { method: string; triangles: number; medianMs: number; minMs: number; maxMs: number; repeats: number }

/** A grid of columns × rows quads (2 triangles each), shared vertices, as three builds it. */
function plane(columns: number, rows: number) {
  const geometry = new PlaneGeometry(2, 2, columns, rows);
  return {
    geometry,
    mesh: {
      positions: new Float32Array(geometry.attributes.position.array),
      normals: new Float32Array(geometry.attributes.normal.array),
      uvs: new Float32Array(geometry.attributes.uv.array),
      indices: Uint32Array.from(geometry.index!.array),
    },
  };
}

/** The same grid as the lesson's vertex type wants it: 4 vertices per quad, nothing shared. */
function quads(columns: number, rows: number) {
  const count = columns * rows;
  const positions = new Float32Array(count * 12);
  const uvs = new Float32Array(count * 8);
  for (let q = 0; q < count; q++) {
    const x = (q % columns) / columns, y = Math.floor(q / columns) / rows, sx = 1 / columns, sy = 1 / rows;
    positions.set([x, y, 0, x + sx, y, 0, x + sx, y + sy, 0, x, y + sy, 0], q * 12);
    uvs.set([x, y, x + sx, y, x + sx, y + sy, x, y + sy], q * 8);
  }
  return { positions, uvs };
}

function time(run: () => void, repeats: number): number[] {
  run(); // warm-up
  return Array.from({ length: repeats }, () => {
    const started = performance.now();
    run();
    return performance.now() - started;
  });
}

async function cpuTangents(): Promise<CpuRow[]> {
  await MikkTSpace.ready;
  const sizes = small ? [12, 1_000, 10_000] : [12, 1_000, 10_000, 100_000, 1_000_000];
  const rows: CpuRow[] = [];
  for (const triangles of sizes) {
    const columns = Math.max(1, Math.ceil(Math.sqrt(triangles / 2)));
    const gridRows = Math.max(1, Math.round(triangles / (2 * columns)));
    const actual = 2 * columns * gridRows;
    const repeats = actual >= 1e5 ? 3 : REPEATS;
    const grid = plane(columns, gridRows);
    const lesson = quads(columns, gridRows);
    const methods: Array<[string, () => void]> = [
      ['per-face (the lesson)', () => void computeFaceFrames(lesson)],
      ['generateTangents (per vertex)', () => void generateTangents(grid.mesh)],
      ['MikkTSpace (three.js port)', () => void computeMikkTSpaceTangents(grid.geometry.clone(), MikkTSpace, false)],
    ];
    for (const [method, run] of methods) {
      const ms = time(run, repeats);
      rows.push({ method, triangles: actual, medianMs: median(ms), minMs: Math.min(...ms), maxMs: Math.max(...ms), repeats });
    }
  }
  return rows;
}

async function gpuCosts(): Promise<{ shader: CostResult[]; three: ThreeComparison }> {
  const executablePath = await findChromium();
  if (!executablePath) throw new Error(CHROMIUM_HELP);
  const server = await startPreview();
  try {
    const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
    const page = await browser.newPage({ viewport: { width: 1100, height: 800 }, deviceScaleFactor: 1 });
    await page.goto(server.url);
    await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
    const shader = await page.evaluate((repeats) => window.normalMapLab!.measure({ repeats, drawsPerSample: 20 }), REPEATS);
    const three = await page.evaluate(() => window.normalMapLab!.compareWithThree());
    await browser.close();
    return { shader, three };
  } finally {
    server.stop();
  }
}

const f = (x: number, digits = 3) => x.toFixed(digits);
const { shader, three } = await gpuCosts();
const cpu = await cpuTangents();
const reference = shader.find((r) => r.id === 'reference');
mkdirSync(out, { recursive: true });
const meta = { date: new Date().toISOString(), node: process.version, small, repeats: REPEATS, renderer: shader[0]?.renderer, browser: shader[0]?.browser };
writeFileSync(join(out, 'results.json'), JSON.stringify({ meta, shader, three, cpu }, null, 2));

/** The headline comparisons, as ratios within this run. */
function ratios(): string[] {
  const get = (id: string) => shader.find((r) => r.id === id);
  const line = (text: string, a: string, b: string) => {
    const x = get(a), y = get(b);
    if (!x || !y) return [];
    const error = y.accuracy.meanAngle > 1e-3 ? ` (× ${f(x.accuracy.meanAngle / y.accuracy.meanAngle, 2)})` : '';
    return [`- ${text}: mean error ${f(x.accuracy.meanAngle, 4)}° against ${f(y.accuracy.meanAngle, 4)}°${error}, GPU time × ${f(x.gpu.medianMs / y.gpu.medianMs, 2)}.`];
  };
  return [
    '**Ratios** (first choice against the second, this run):',
    '',
    ...line('Z-stripped DXT1 against DXT1 (high encoder)', 'bc1-xy-high', 'bc1-high'),
    ...line('DXT1 fast encoder against high', 'bc1-fast', 'bc1-high'),
    ...line('BC5 against DXT1 (high encoder)', 'bc5-high', 'bc1-high'),
    ...line('sphere, T as interpolated against re-orthogonalised', 'sphere-no-reorthogonalize', 'sphere'),
    ...line('non-uniform scale, the lesson’s mat3(model) against the normal matrix', 'scaled-model-matrix', 'scaled-normal-matrix'),
  ];
}

const front = paretoFront(shader.map((r) => ({ id: r.id, label: r.label, ms: r.gpu.medianMs, error: r.accuracy.meanAngle })));
const lines = [
  `# What accuracy costs in time`,
  '',
  `${meta.date} · ${meta.renderer} · ${REPEATS} repeats${small ? ' (small run)' : ''}. Software rendering: read times as ratios.`,
  '',
  '| choice | kind | mean error ° | max error ° | mean N·L error | GPU ms / frame, median (min–max) | × reference time | timing | map error mean / max ° | encode ms (MPix/s) | Pareto |',
  '|---|---|---:|---:|---:|---:|---:|---|---:|---:|:-:|',
  ...shader.map((r) => `| ${r.label} | ${r.kind} | ${f(r.accuracy.meanAngle, 4)} | ${f(r.accuracy.maxAngle)} | ${f(r.accuracy.meanDiffuseError, 5)} | ${f(r.gpu.medianMs)} (${f(r.gpu.minMs)}–${f(r.gpu.maxMs)}) | ${reference ? f(r.gpu.medianMs / reference.gpu.medianMs, 2) : '—'} | ${r.gpu.method} | ${r.texture ? `${f(r.texture.meanAngle)} / ${f(r.texture.maxAngle, 2)}` : '—'} | ${r.texture?.encodeMs ? `${f(r.texture.encodeMs, 0)} (${f(r.texture.megapixelsPerSecond ?? 0, 2)})` : '—'} | ${front.has(r.id) ? '★' : ''} |`),
  '',
  ...ratios(),
  '',
  '## Against three.js',
  '',
  `The same scene in three.js (the lesson's cube, MikkTSpace tangents, the same textures, MeshLambertMaterial, the same lights and camera), ${three.width}×${three.height}:`,
  `mean difference ${f(three.meanLevelDifference, 3)} of 255 levels per channel; ${f(100 * three.differingPixels, 2)} % of pixels differ by more than 8 levels;`,
  `frame time (${three.method}, ${three.frames} frames) ours ${f(three.oursMs)} ms, three.js ${f(three.threeMs)} ms: three.js / ours = ${f(three.frameTimeRatio, 2)}.`,
  '',
  '## Tangents on the CPU',
  '',
  '| method | triangles | ms, median (min–max) | repeats |',
  '|---|---:|---:|---:|',
  ...cpu.map((r) => `| ${r.method} | ${r.triangles} | ${f(r.medianMs, 2)} (${f(r.minMs, 2)}–${f(r.maxMs, 2)}) | ${r.repeats} |`),
  '',
];
writeFileSync(join(out, 'results.md'), lines.join('\n'));
writeFileSync(join(out, 'plot.svg'), costPlotSVG(shader.map((r) => ({ id: r.id, label: r.label, ms: r.gpu.medianMs, error: r.accuracy.meanAngle })), {
  title: 'Error against GPU time per frame (★ the Pareto front, dashed)',
  xLabel: `GPU ms per frame (${shader[0]?.gpu.method ?? ''}, median)`,
  yLabel: 'mean angular error, degrees',
}));
console.log(lines.join('\n'));
console.log(`wrote ${join(out, 'results.json')}, ${join(out, 'results.md')}, ${join(out, 'plot.svg')}`);

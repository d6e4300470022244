/**
 * `npm run bench`: what accuracy costs in time, measured headless (Playwright + Chromium on
 * SwiftShader) and in Node, written to bench/results/results.json, bench/results/highlight-results.json,
 * bench/results/results.md and bench/results/plot.svg.
 *
 * - Shader and texture choices: error against the double-precision reference, and time per
 *   fragment from the timing harness (src/measure/timing.ts: a large off-screen target, the fixed
 *   costs measured and subtracted, every choice interleaved with the reference in random order,
 *   ratios with 95 % bootstrap intervals, the synthetic loop that proves a difference shows).
 * - A distant highlight (scripts/bench/highlight.ts): each specular anti-aliasing effect against a
 *   supersampled truth, and its time from the same harness.
 * - Tangents on the CPU: the lesson's per-face formula, generateTangents, and MikkTSpace
 *   (three.js's port) on meshes from 12 to 1 000 000 triangles (to 10 000 with --small).
 * Every result is labelled with the renderer it ran on; compare times as ratios within one run.
 *   npm run bench                 full run (the `full` timing preset)
 *   npm run bench -- --small      a quick run (the `quick` preset, smaller meshes)
 *   npm run bench -- --out DIR    write somewhere else
 *   npm run bench -- --docs       also put the tables into docs/benchmarks/cost-of-accuracy.md (between its bench:* markers)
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
import { costText, harnessLines, plotText, pointOf } from '../src/measure/cost-text';
import { costPlotSVG, paretoFront, type CostPoint } from '../src/measure/plot';
import type { CostResult } from '../src/measure/run';
import type { ThreeComparison } from '../src/measure/three-compare';
import type { TimingPreset, TimingRun } from '../src/measure/timing';
import { highlightBench, highlightTable, type HighlightResults } from './bench/highlight';
import { CHROMIUM_HELP, findChromium } from './lib/chromium';
import { GENERATED_DOCS, writeSections } from './lib/doc-section';
import { CHROMIUM_ARGS, startPreview } from './lib/preview-server';
import '../src/i18n/sections'; // every text, for the tables this script writes

const { values } = parseArgs({
  options: {
    small: { type: 'boolean', default: false },
    out: { type: 'string', default: 'bench/results' },
    docs: { type: 'boolean', default: false },
  },
});
const small = values.small;
const out = values.out;
const PRESET: TimingPreset = small ? 'quick' : 'full';
const REPEATS = small ? 3 : 7;
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

interface CpuRow {
  method: string;
  triangles: number;
  medianMs: number;
  minMs: number;
  maxMs: number;
  repeats: number;
}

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
    const x = (q % columns) / columns,
      y = Math.floor(q / columns) / rows,
      sx = 1 / columns,
      sy = 1 / rows;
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

async function gpuCosts(): Promise<{ shader: CostResult[]; three: ThreeComparison; highlight: HighlightResults }> {
  const executablePath = await findChromium();
  if (!executablePath) throw new Error(CHROMIUM_HELP);
  const server = await startPreview();
  try {
    const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
    const page = await browser.newPage({ viewport: { width: 1100, height: 800 }, deviceScaleFactor: 1 });
    await page.goto(`${server.url}?step=workbench`);
    await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
    const shader = await page.evaluate((timing) => window.normalMapLab!.measure({ timing }), PRESET);
    const three = await page.evaluate(() => window.normalMapLab!.compareWithThree());
    const highlight = await highlightBench(page, server.url, PRESET);
    await browser.close();
    return { shader, three, highlight };
  } finally {
    server.stop();
  }
}

const f = (x: number, digits = 3) => x.toFixed(digits);
const { shader, three, highlight } = await gpuCosts();
const cpu = await cpuTangents();
const timing: TimingRun = shader[0].timing!;
mkdirSync(out, { recursive: true });
const meta = {
  date: new Date().toISOString(),
  node: process.version,
  small,
  preset: PRESET,
  renderer: shader[0]?.renderer,
  browser: shader[0]?.browser,
};
// The timing run once at the top; each row keeps only its own figures.
const rows = shader.map(({ timing: _, ...row }) => row);
writeFileSync(join(out, 'results.json'), JSON.stringify({ meta, timing, shader: rows, three, cpu }, null, 2));
writeFileSync(join(out, 'highlight-results.json'), JSON.stringify({ meta, ...highlight }, null, 2));
const highlightLines = highlightTable(highlight);

const text = costText('en');
const points = shader.map((r) => pointOf(r, 'en')).filter((p): p is CostPoint => p !== null);
const front = paretoFront(points);
const probe = (id: string) => timing.probes.find((p) => p.id === id)!;

/** Which choices cost measurably more or less than the reference here, and which do not. */
function measurable(): string[] {
  const said = new Set<string>();
  const lines: string[] = [];
  for (const r of shader) {
    for (const [sampling, time] of [
      ['magnified', r.time?.magnified],
      ['minified', r.time?.minified],
    ] as const) {
      if (!time || time.verdict === 'reference' || said.has(`${time.probe}`)) continue;
      said.add(time.probe);
      const what = r.kind === 'texture' ? `${r.label.replace(/, \w+ encoder$/, '')} (${sampling})` : r.label;
      lines.push(`- ${what}: ${time.verdict === 'same' ? 'no measurable difference' : `${time.verdict}, ${text.interval(time.ratio)}`}.`);
    }
  }
  return lines;
}

const cell = (value: string) => value.replace(/\|/g, '\\|');
const costTable = [
  `${meta.date} · ${meta.renderer} · \`${PRESET}\` timing preset${small ? ' (small run)' : ''}.`,
  '',
  '| choice | kind | mean error ° | max error ° | mean N·L error | shading ns / fragment (95 % CI) | × reference, magnified (95 % CI) | × reference, minified (95 % CI) | map error mean / max ° | encode ms (MPix/s) | Pareto |',
  '|---|---|---:|---:|---:|---:|---:|---:|---:|---:|:-:|',
  ...shader.map(
    (r) =>
      `| ${cell(r.label)} | ${r.kind} | ${f(r.accuracy.meanAngle, 4)} | ${f(r.accuracy.maxAngle)} | ${f(r.accuracy.meanDiffuseError, 5)} | ${text.ns(r.time?.magnified.nsPerFragment ?? null)} | ${text.ratio(r.time?.magnified ?? null, r.id === 'reference')} | ${r.time?.minified ? text.ratio(r.time.minified, r.id === 'reference') : '—'} | ${r.texture ? `${f(r.texture.meanAngle)} / ${f(r.texture.maxAngle, 2)}` : '—'} | ${r.texture?.encodeMs ? `${f(r.texture.encodeMs, 0)} (${f(r.texture.megapixelsPerSecond ?? 0, 2)})` : '—'} | ${front.has(r.id) ? '★' : ''} |`,
  ),
  '',
  "**How it was timed**, and the harness's own checks:",
  '',
  ...harnessLines(timing, meta.renderer ?? '', 'en').map((line) => `- ${line}`),
  '',
  '| harness probe | ns / fragment, nothing subtracted | shading ns / fragment (95 % CI) | × reference (95 % CI) |',
  '|---|---:|---:|---:|',
  ...['empty', 'constant', 'reference', 'reference-again', ...timing.probes.filter((p) => p.kind === 'synthetic').map((p) => p.id)].map(
    (id) => {
      const p = probe(id);
      return `| ${id} | ${Number.isFinite(p.grossNsPerFragment) ? f(p.grossNsPerFragment, 1) : '— (no fragments)'} | ${text.ns(p.nsPerFragment)} | ${p.reference ? text.interval(p.ratio) : '—'} |`;
    },
  ),
  '',
  '**Measurable on this renderer** (each probe once, against the reference sampled the same way):',
  '',
  ...measurable(),
];

const threeLines = [
  `The same scene in three.js (the lesson's cube, MikkTSpace tangents, the same textures, MeshLambertMaterial, the same lights and camera), ${three.width}×${three.height}:`,
  `mean difference ${f(three.meanLevelDifference, 3)} of 255 levels per channel; ${f(100 * three.differingPixels, 2)} % of pixels differ by more than 8 levels;`,
  `frame time (${three.method}, ${three.frames} frames) ours ${f(three.oursMs)} ms, three.js ${f(three.threeMs)} ms: three.js / ours = ${f(three.frameTimeRatio, 2)}.`,
];
const tangentTable = [
  '| method | triangles | ms, median (min–max) | repeats |',
  '|---|---:|---:|---:|',
  ...cpu.map((r) => `| ${r.method} | ${r.triangles} | ${f(r.medianMs, 2)} (${f(r.minMs, 2)}–${f(r.maxMs, 2)}) | ${r.repeats} |`),
];

const lines = [
  `# What accuracy costs in time`,
  '',
  ...costTable,
  '',
  '## Against three.js',
  '',
  ...threeLines,
  '',
  '## A distant highlight: specular anti-aliasing',
  '',
  ...highlightLines,
  '',
  '## Tangents on the CPU',
  '',
  ...tangentTable,
  '',
];
writeFileSync(join(out, 'results.md'), lines.join('\n'));
writeFileSync(join(out, 'plot.svg'), costPlotSVG(points, { text: plotText('en') }));
if (values.docs) {
  writeSections('.', GENERATED_DOCS.cost, {
    'bench:cost': costTable,
    'bench:three': [`**Against three.js**, as an independent production engine: ${threeLines.join('\n')}`],
    'bench:tangents': tangentTable,
    'bench:highlight': highlightLines,
  });
}
console.log(lines.join('\n'));
console.log(
  `wrote ${join(out, 'results.json')}, ${join(out, 'highlight-results.json')}, ${join(out, 'results.md')}, ${join(out, 'plot.svg')}${values.docs ? `, ${GENERATED_DOCS.cost}` : ''}`,
);

/**
 * `npm run bench`'s distant-highlight part: each specular anti-aliasing effect against the
 * supersampled truth of a distant cube (src/measure/highlight-aliasing.ts, DISTANT_HIGHLIGHT),
 * and its time from the cost panel's harness (the `highlight` set of src/measure/variants.ts),
 * in the same page. Written to highlight-results.json beside the other results, whose figures
 * the page's teaching text quotes (src/i18n/strings/distance.ts, checked by a unit test).
 */
import type { Page } from '@playwright/test';
import { costText } from '../../src/measure/cost-text';
import { distantSetup, DISTANT_HIGHLIGHT, HIGHLIGHT_CASES, type AliasingFigures } from '../../src/measure/highlight-aliasing';
import type { CostResult } from '../../src/measure/run';
import type { TimingPreset } from '../../src/measure/timing';
import { variantLabel } from '../../src/measure/variants';

export interface HighlightResults {
  setup: typeof DISTANT_HIGHLIGHT;
  /** Per case of HIGHLIGHT_CASES: error and flicker against the truth (linear light, 1 = white). */
  figures: Record<string, AliasingFigures>;
  truthMs: number;
  /** The harness's rows: the highlight alone and with each effect, each against the lab's reference (no highlight). */
  time: Array<Pick<CostResult, 'id' | 'label' | 'time'>>;
}

export async function highlightBench(page: Page, baseURL: string, preset: TimingPreset): Promise<HighlightResults> {
  await page.goto(`${baseURL}?step=workbench&lang=en&${DISTANT_HIGHLIGHT.query}`);
  await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
  const view = await page.evaluate(() => window.normalMapLab!.scene().view);
  const measured = await page.evaluate(({ setup, cases }) => window.normalMapLab!.measureHighlight(setup, cases), {
    setup: distantSetup(view),
    cases: HIGHLIGHT_CASES,
  });
  const rows = await page.evaluate((timing) => window.normalMapLab!.measure({ set: 'highlight', timing }), preset);
  // Labelled here, from the whole table of texts: the page's label depends on which texts it had loaded.
  return {
    setup: DISTANT_HIGHLIGHT,
    ...measured,
    time: rows.map((row) => ({ id: row.id, label: variantLabel(row, 'en'), time: row.time })),
  };
}

const pct = (share: number) => `${(100 * share).toFixed(1)} %`;

/** The table for results.md and docs/benchmarks/cost-of-accuracy.md. */
export function highlightTable(results: HighlightResults): string[] {
  const text = costText('en');
  const { setup, figures } = results;
  const first = Object.values(figures)[0];
  // The harness times an effect on the uncompressed map: one time per effect, whatever the format.
  const timeIds: Record<string, string> = { off: 'specular', toksvig: 'toksvig', geometric: 'geometric-aa' };
  const timeOf = (effect: string) => {
    const row = results.time.find((r) => r.id === timeIds[effect]);
    return row?.time ? text.ratio(row.time.magnified, false) : 'not timed';
  };
  return [
    `The wavy map at shininess ${setup.query.match(/shin=(\d+)/)?.[1]}, a cube about 26 px wide in a ${setup.size}² frame (camera ${setup.distance} half-sizes away), yaw ${setup.yaws[0]}° to ${setup.yaws.at(-1)}°; truth ${setup.factor}² samples per pixel of level 0 of the uncompressed map (${results.truthMs.toFixed(0)} ms). Errors in linear light, as a share of the truth's mean light (${first.truthMean.toFixed(3)}) over ${first.pixels.toFixed(0)} wholly covered pixels; time per fragment against the reference without a highlight, on the uncompressed map:`,
    '',
    '| map | specular anti-aliasing | mean error | flicker | × reference time, magnified (95 % CI) |',
    '|---|---|---:|---:|---:|',
    ...Object.entries(figures).map(([name, f]) => {
      const [format, effect] = name.split('/');
      return `| ${format} | ${effect} | ${pct(f.meanError / f.truthMean)} | ${pct(f.flicker / f.truthMean)} | ${timeOf(effect)} |`;
    }),
  ];
}

/**
 * The "cost of accuracy" panel: measures only on request, and only while it is open; says what
 * it is doing while it runs; shows the table, how the times were taken, and the error-against-
 * time plot (src/ui/cost-results.ts, loaded with the first results, as the measurement itself
 * is). Every text comes from the table of texts and follows the page's language; the panel's
 * own section of it is loaded when the panel is first opened (i18n/table.ts).
 */
import { onLanguage, t, type Vars } from '../i18n/i18n';
import { loadTexts } from '../i18n/table';
import type { CostResult, MeasureOptions, MeasureProgress } from '../measure/run';
import { byId } from './dom';
import { translateDom } from './translate-dom';
import './cost-panel.css';

/** Shows a measured choice on the cube: its map on the whole canvas, drawn with its defines. */
export type ShowVariant = (result: CostResult | null) => void;

const STAGE_KEYS: Record<MeasureProgress['stage'], string> = {
  maps: 'cost.status.maps',
  accuracy: 'cost.status.accuracy',
  timing: 'cost.status.timing',
};

/** The text and plot of a measurement (src/measure/report.ts), handed over by the page with the first results. */
export type CostReport = typeof import('../measure/report');

export interface CostPanelOptions {
  measure: (options?: MeasureOptions) => Promise<CostResult[]>;
  show: ShowVariant;
  /** Whether a measurement failed because it was stopped on request. */
  isStopped: (error: unknown) => boolean;
  report: () => Promise<CostReport>;
}

export function attachCostPanel({ measure, show, isStopped, report }: CostPanelOptions): void {
  const panel = byId('cost-panel', HTMLDetailsElement);
  const button = byId('cost-measure', HTMLButtonElement);
  const stop = byId('cost-stop', HTMLButtonElement);
  const status = byId('cost-status', HTMLSpanElement);
  const precision = byId('cost-precision', HTMLSelectElement);
  const views = {
    body: byId('cost-table', HTMLTableElement).tBodies[0],
    plot: byId('cost-plot', HTMLElement),
    harness: byId('cost-harness', HTMLElement),
  };
  let running: AbortController | null = null;
  let results: CostResult[] | null = null;
  let said: { key: string; vars?: Vars } | null = null;
  const say = (key: string, vars?: Vars) => {
    said = { key, vars };
    status.textContent = t(key, vars);
  };
  const render = async () => {
    if (!results) return;
    const shown = results;
    const [{ renderResults }, texts] = await Promise.all([import('./cost-results'), report()]);
    if (shown === results) renderResults(shown, views, show, texts);
  };
  stop.addEventListener('click', () => running?.abort());
  // The panel's texts come when it is first opened (its summary's is in the first load).
  panel.addEventListener('toggle', () => {
    if (panel.open) void loadTexts('cost');
  });
  onLanguage(() => {
    translateDom(panel);
    if (said) status.textContent = t(said.key, said.vars);
    void render();
  });

  const run = async () => {
    if (!panel.open) return;
    await loadTexts('cost');
    button.disabled = true;
    running = new AbortController();
    stop.hidden = false;
    say('cost.status.measuring');
    try {
      results = await measure({
        timing: precision.value === 'full' ? 'full' : 'quick',
        signal: running.signal,
        // The item under way, counted from 1.
        onProgress: ({ stage, done, total }) => say(STAGE_KEYS[stage], { done: Math.min(done + 1, total), total }),
      });
      await render();
      say('cost.status.done', { count: results.length, renderer: results[0]?.renderer ?? '—' });
    } catch (error) {
      if (isStopped(error)) say('cost.status.stopped');
      else say('cost.status.failed', { message: error instanceof Error ? error.message : String(error) });
    } finally {
      running = null;
      stop.hidden = true;
      button.disabled = false;
    }
  };
  button.addEventListener('click', () => void run());
}

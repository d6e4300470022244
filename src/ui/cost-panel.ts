/**
 * The "cost of accuracy" panel: measures only on request, and only while it is open; shows the
 * table and the error-against-time plot (an <img> of the SVG: a picture, never markup).
 */
import { costPlotSVG, paretoFront } from '../measure/plot';
import type { CostResult, MeasureOptions } from '../measure/run';
import { byId } from './dom';

/** Shows a measured choice on the cube: its map on the whole canvas, drawn with its defines. */
export type ShowVariant = (result: CostResult | null) => void;

export function attachCostPanel(measure: (options?: MeasureOptions) => Promise<CostResult[]>, show: ShowVariant): void {
  const panel = byId('cost-panel', HTMLDetailsElement);
  const button = byId('cost-measure', HTMLButtonElement);
  const status = byId('cost-status', HTMLSpanElement);
  const body = byId('cost-table', HTMLTableElement).tBodies[0];
  const plot = byId('cost-plot', HTMLImageElement);
  button.addEventListener('click', async () => {
    if (!panel.open) return;
    button.disabled = true;
    status.textContent = 'Measuring…';
    try {
      const results = await measure({ repeats: 5, drawsPerSample: 20 });
      const points = results.map((r) => ({ id: r.id, label: r.label, ms: r.gpu.medianMs, error: r.accuracy.meanAngle }));
      const front = paretoFront(points);
      body.replaceChildren(...results.map((r) => {
        const row = document.createElement('tr');
        const cells = [
          r.label,
          `${r.accuracy.meanAngle.toFixed(4)}°`,
          `${r.accuracy.maxAngle.toFixed(3)}°`,
          `${(100 * r.accuracy.meanDiffuseError).toFixed(3)} %`,
          `${r.gpu.medianMs.toFixed(3)} (${r.gpu.minMs.toFixed(3)}–${r.gpu.maxMs.toFixed(3)})`,
          r.gpu.method,
          front.has(r.id) ? '★' : '',
        ];
        cells.forEach((text, i) => {
          const cell = document.createElement(i ? 'td' : 'th');
          cell.textContent = text;
          row.append(cell);
        });
        const button = document.createElement('button');
        button.type = 'button';
        button.textContent = 'Show';
        button.setAttribute('aria-label', `Show ${r.label} on the cube`);
        button.addEventListener('click', () => show(r));
        const cell = document.createElement('td');
        cell.append(button);
        row.append(cell);
        row.dataset.variant = r.id;
        return row;
      }));
      plot.src = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(costPlotSVG(points, { title: 'Error against GPU time', xLabel: 'GPU ms per frame', yLabel: 'mean angular error, degrees' }))}`;
      plot.hidden = false;
      status.textContent = `Measured on ${results[0]?.renderer ?? 'this GPU'}.`;
    } catch (error) {
      status.textContent = `The measurement failed: ${error instanceof Error ? error.message : String(error)}`;
    } finally {
      button.disabled = false;
    }
  });
}

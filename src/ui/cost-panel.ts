/**
 * The "cost of accuracy" panel: measures only on request, and only while it is open; shows the
 * table and the error-against-time plot. The plot is SVG built element by element from the data
 * tree of src/measure/plot.ts (text only as text nodes); each point is a button that shows its
 * choice on the cube, as the table's Show buttons do.
 */
import { costPlot, paretoFront, type SvgNode } from '../measure/plot';
import type { CostResult, MeasureOptions } from '../measure/run';
import { isStopped } from '../measure/stopped';
import { byId } from './dom';

/** Shows a measured choice on the cube: its map on the whole canvas, drawn with its defines. */
export type ShowVariant = (result: CostResult | null) => void;

const SVG = 'http://www.w3.org/2000/svg';

/** The plot's tree as SVG elements; `onPoint` is called with the element of each point. */
function svgElement(tree: SvgNode, onPoint: (element: SVGElement, id: string) => void): SVGElement {
  const element = document.createElementNS(SVG, tree.tag);
  for (const [name, value] of Object.entries(tree.attributes)) element.setAttribute(name, value);
  if (tree.text !== undefined) element.textContent = tree.text;
  for (const child of tree.children ?? []) element.append(svgElement(child, onPoint));
  if (tree.point) onPoint(element, tree.point.id);
  return element;
}

const digits = (value: number | null, places: number) => (value === null ? '—' : value.toFixed(places));

function tableRow(r: CostResult, onFront: boolean, show: ShowVariant): HTMLTableRowElement {
  const row = document.createElement('tr');
  const cells = [
    r.label,
    `${r.accuracy.meanAngle.toFixed(4)}°`,
    `${r.accuracy.maxAngle.toFixed(3)}°`,
    `${(100 * r.accuracy.meanDiffuseError).toFixed(3)} %`,
    `${r.gpu.medianMs.toFixed(3)} (${r.gpu.minMs.toFixed(3)}–${r.gpu.maxMs.toFixed(3)})`,
    r.gpu.method,
    r.texture ? `${r.texture.meanAngle.toFixed(3)}° / ${r.texture.maxAngle.toFixed(2)}°` : '—',
    r.texture ? `${digits(r.texture.encodeMs, 0)} (${digits(r.texture.megapixelsPerSecond, 2)})` : '—',
    onFront ? '★' : '',
  ];
  cells.forEach((text, i) => {
    const cell = document.createElement(i ? 'td' : 'th');
    if (!i) cell.scope = 'row';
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
}

export function attachCostPanel(measure: (options?: MeasureOptions) => Promise<CostResult[]>, show: ShowVariant): void {
  const panel = byId('cost-panel', HTMLDetailsElement);
  const button = byId('cost-measure', HTMLButtonElement);
  const stop = byId('cost-stop', HTMLButtonElement);
  const status = byId('cost-status', HTMLSpanElement);
  let running: AbortController | null = null;
  stop.addEventListener('click', () => running?.abort());
  const body = byId('cost-table', HTMLTableElement).tBodies[0];
  const plot = byId('cost-plot', HTMLElement);
  const run = async () => {
    if (!panel.open) return;
    button.disabled = true;
    running = new AbortController();
    stop.hidden = false;
    status.textContent = 'Measuring…';
    try {
      const results = await measure({ repeats: 5, drawsPerSample: 20, signal: running.signal });
      const byIdMap = new Map(results.map((r) => [r.id, r]));
      const points = results.map((r) => ({ id: r.id, label: r.label, ms: r.gpu.medianMs, error: r.accuracy.meanAngle }));
      const front = paretoFront(points);
      body.replaceChildren(...results.map((r) => tableRow(r, front.has(r.id), show)));
      const tree = costPlot(points, { title: 'Error against GPU time (choose a point to show it)', xLabel: 'GPU ms per frame', yLabel: 'mean angular error, degrees' });
      const svg = svgElement(tree, (element, id) => {
        const result = byIdMap.get(id)!;
        element.setAttribute('tabindex', '0');
        element.setAttribute('role', 'button');
        // The name starts with the point's visible text (its id), as speech input expects.
        element.setAttribute('aria-label', `${id}: show ${result.label} on the cube; ${result.accuracy.meanAngle.toFixed(4)}° mean error, ${result.gpu.medianMs.toFixed(3)} ms per frame`);
        element.addEventListener('click', () => show(result));
        element.addEventListener('keydown', (event) => {
          if (event.key !== 'Enter' && event.key !== ' ') return;
          event.preventDefault();
          show(result);
        });
      });
      svg.setAttribute('role', 'group');
      svg.setAttribute('aria-label', 'Error against GPU time for each choice; the Pareto front dashed');
      plot.replaceChildren(svg);
      plot.hidden = false;
      status.textContent = `Measured ${results.length} choices on ${results[0]?.renderer ?? 'this GPU'}.`;
    } catch (error) {
      status.textContent = isStopped(error)
        ? 'Measurement stopped; the table shows the last complete measurement, if any.'
        : `The measurement failed: ${error instanceof Error ? error.message : String(error)}`;
    } finally {
      running = null;
      stop.hidden = true;
      button.disabled = false;
    }
  };
  button.addEventListener('click', () => void run());
}

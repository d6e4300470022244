/**
 * A measurement's results on the page: the table (one row per choice, with the time's 95 %
 * interval, or "no measurable difference"), how the times were taken (the harness's own checks),
 * and the plot, SVG built element by element from the data tree the page's report gives (text
 * only as text nodes). Each point is a button: focus or hover marks its row of the table and
 * writes that row under the plot (the table lies above, often out of view: the page is not
 * scrolled away from the plot under a keyboard user's focus); Enter or a click shows the choice
 * on the cube; its accessible name and tooltip carry the row's figures. Loaded with the first results.
 */
import { num, t } from '../i18n/i18n';
import type { CostPoint, SvgNode } from '../measure/plot';
import type { CostResult } from '../measure/run';
import type { CostReport, ShowVariant } from './cost-panel';

export interface ResultViews {
  body: HTMLTableSectionElement;
  plot: HTMLElement;
  harness: HTMLElement;
}

const SVG = 'http://www.w3.org/2000/svg';
const CURRENT = 'cost-current';

function tableRow(r: CostResult, onFront: boolean, show: ShowVariant, report: CostReport): HTMLTableRowElement {
  const row = document.createElement('tr');
  const text = report.costText();
  const label = report.variantLabel(r);
  const isReference = r.id === 'reference';
  const cells = [
    label,
    text.degrees(r.accuracy.meanAngle, 4),
    text.degrees(r.accuracy.maxAngle, 3),
    text.percent(r.accuracy.meanDiffuseError, 3),
    text.ns(r.time?.magnified.nsPerFragment ?? null),
    text.ratio(r.time?.magnified ?? null, isReference),
    r.time?.minified ? text.ratio(r.time.minified, isReference) : '—',
    r.texture ? `${text.degrees(r.texture.meanAngle, 3)} / ${text.degrees(r.texture.maxAngle, 2)}` : '—',
    r.texture?.encodeMs ? t('cost.encode', { ms: num(r.texture.encodeMs, 0), rate: num(r.texture.megapixelsPerSecond ?? 0, 2) }) : '—',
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
  button.textContent = t('cost.show');
  button.setAttribute('aria-label', t('cost.show.label', { choice: label }));
  button.addEventListener('click', () => show(r));
  const cell = document.createElement('td');
  cell.append(button);
  row.append(cell);
  row.dataset.variant = r.id;
  return row;
}

/** Text widths in the plot's own font, as this browser draws it. */
function textWidth(font: string): (text: string, size: number) => number {
  const context = document.createElement('canvas').getContext('2d');
  if (!context) return (text, size) => text.length * size * 0.62;
  return (text, size) => {
    context.font = `${size}px ${font}`;
    return context.measureText(text).width;
  };
}

/** The plot's tree as SVG elements; `onPoint` is called with the element of each point. */
function svgElement(tree: SvgNode, onPoint: (element: SVGElement, point: CostPoint) => void): SVGElement {
  const element = document.createElementNS(SVG, tree.tag);
  for (const [name, value] of Object.entries(tree.attributes)) element.setAttribute(name, value);
  if (tree.text !== undefined) element.textContent = tree.text;
  for (const child of tree.children ?? []) element.append(svgElement(child, onPoint));
  if (tree.point) onPoint(element, tree.point);
  return element;
}

export function renderResults(results: readonly CostResult[], views: ResultViews, show: ShowVariant, report: CostReport): void {
  const points = results.map((r) => report.pointOf(r)).filter((p): p is CostPoint => p !== null);
  const front = report.paretoFront(points);
  const rows = new Map<string, HTMLTableRowElement>();
  views.body.replaceChildren(
    ...results.map((r) => {
      const row = tableRow(r, front.has(r.id), show, report);
      rows.set(r.id, row);
      return row;
    }),
  );

  const run = results.find((r) => r.timing)?.timing ?? null;
  if (run) {
    const heading = document.createElement('h3');
    heading.textContent = t('cost.harness.heading');
    const list = document.createElement('ul');
    list.append(
      ...report.harnessLines(run, results[0].renderer).map((line) => {
        const item = document.createElement('li');
        item.textContent = line;
        return item;
      }),
    );
    views.harness.replaceChildren(heading, list);
  }
  views.harness.hidden = !run;

  if (!points.length) {
    views.plot.replaceChildren();
    views.plot.hidden = true;
    return;
  }
  const byId = new Map(results.map((r) => [r.id, r]));
  const pointElements = new Map<string, SVGElement>();
  // The marked row, written out under the plot: each figure after its column's heading.
  const headings = [...(views.body.parentElement as HTMLTableElement).tHead!.rows[0].cells].map((cell) => cell.textContent?.trim() ?? '');
  const rowText = document.createElement('p');
  rowText.className = 'cost-point-row';
  const mark = (id: string, on: boolean) => {
    const row = rows.get(id);
    row?.classList.toggle(CURRENT, on);
    pointElements.get(id)?.classList.toggle(CURRENT, on);
    if (!on || !row) return;
    const cells = [...row.cells].slice(0, -1).map((cell) => cell.textContent ?? '');
    rowText.textContent = [
      cells[0],
      ...cells
        .slice(1)
        .map((text, i) => `${headings[i + 1]}: ${text}`)
        .filter((line) => !line.endsWith(': —') && !line.endsWith(': ')),
    ].join(' · ');
  };
  const { tree } = report.costPlot(points, { text: report.plotText(), textWidth: textWidth(report.FONT) });
  const svg = svgElement(tree, (element, point) => {
    const result = byId.get(point.id)!;
    pointElements.set(point.id, element);
    element.setAttribute('tabindex', '0');
    element.setAttribute('role', 'button');
    element.setAttribute('aria-label', point.title);
    element.addEventListener('click', () => show(result));
    element.addEventListener('keydown', (event) => {
      if (event.key !== 'Enter' && event.key !== ' ') return;
      event.preventDefault();
      show(result);
    });
    element.addEventListener('focus', () => mark(point.id, true));
    element.addEventListener('blur', () => mark(point.id, false));
    element.addEventListener('mouseenter', () => mark(point.id, true));
    element.addEventListener('mouseleave', () => mark(point.id, false));
  });
  // A row marks its point as well.
  for (const [id, row] of rows) {
    row.addEventListener('mouseenter', () => mark(id, true));
    row.addEventListener('mouseleave', () => mark(id, false));
    row.addEventListener('focusin', () => mark(id, true));
    row.addEventListener('focusout', () => mark(id, false));
  }
  svg.setAttribute('role', 'group');
  svg.setAttribute('aria-label', t('cost.plot.group'));
  views.plot.replaceChildren(svg, rowText);
  views.plot.hidden = false;
}

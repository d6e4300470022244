/**
 * Error against time, as an SVG scatter plot with the Pareto front marked: the choices no
 * other choice beats on both. The plot is built as a tree of plain data (no DOM), which
 * `npm run bench` writes out as an .svg file and the page turns into elements (text only ever
 * as text nodes), so both draw the same picture.
 */
export interface CostPoint {
  id: string;
  label: string;
  /** x: time, ms. */
  ms: number;
  /** y: error, degrees. */
  error: number;
}

/** One SVG element: its attributes, its text (as text, never markup), its children. */
export interface SvgNode {
  tag: string;
  attributes: Readonly<Record<string, string>>;
  text?: string;
  children?: SvgNode[];
  /** Set on a point's group: the choice it stands for. */
  point?: CostPoint;
}

/** The points not dominated by any other (another no slower and no less accurate, better in one). */
export function paretoFront(points: readonly CostPoint[]): Set<string> {
  const front = new Set<string>();
  for (const p of points) {
    const dominated = points.some((q) => q !== p && q.ms <= p.ms && q.error <= p.error && (q.ms < p.ms || q.error < p.error));
    if (!dominated) front.add(p.id);
  }
  return front;
}

const node = (tag: string, attributes: Record<string, string | number>, text?: string, children?: SvgNode[]): SvgNode =>
  ({ tag, attributes: Object.fromEntries(Object.entries(attributes).map(([k, v]) => [k, typeof v === 'number' ? v.toFixed(1) : v])), text, children });

export interface PlotOptions {
  title: string;
  xLabel: string;
  yLabel: string;
}

export function costPlot(points: readonly CostPoint[], options: PlotOptions): SvgNode {
  const width = 720, height = 420, left = 70, right = 20, top = 40, bottom = 60;
  const maxX = Math.max(...points.map((p) => p.ms), 1e-9) * 1.1;
  const maxY = Math.max(...points.map((p) => p.error), 1e-9) * 1.1;
  const x = (ms: number) => left + (ms / maxX) * (width - left - right);
  const y = (error: number) => height - bottom - (error / maxY) * (height - top - bottom);
  const front = paretoFront(points);
  const frontPath = points.filter((p) => front.has(p.id)).sort((a, b) => a.ms - b.ms).map((p, i) => `${i ? 'L' : 'M'}${x(p.ms).toFixed(1)},${y(p.error).toFixed(1)}`).join(' ');
  const ticks = (max: number, axis: 'x' | 'y') => Array.from({ length: 5 }, (_, i) => (max / 1.1) * (i / 4)).map((v) => axis === 'x'
    ? node('text', { x: x(v), y: height - bottom + 18, 'text-anchor': 'middle' }, v.toPrecision(2))
    : node('text', { x: left - 8, y: y(v) + 4, 'text-anchor': 'end' }, v.toPrecision(2)));
  const dots = points.map((p): SvgNode => ({
    ...node('g', { 'data-id': p.id, class: 'point' }, undefined, [
      node('circle', { cx: x(p.ms), cy: y(p.error), r: front.has(p.id) ? 6 : 4, fill: front.has(p.id) ? '#ffcf70' : '#7fb2ff' }, undefined, [node('title', {}, p.label)]),
      node('text', { x: x(p.ms) + 8, y: y(p.error) - 6 }, p.id),
    ]),
    point: p,
  }));
  const middle = (top + height - bottom) / 2;
  return node('svg', { xmlns: 'http://www.w3.org/2000/svg', viewBox: `0 0 ${width} ${height}`, width: String(width), height: String(height), 'font-family': 'sans-serif', 'font-size': '12', fill: '#e8e6e3' }, undefined, [
    node('rect', { width: String(width), height: String(height), fill: '#111317' }),
    node('text', { x: left, y: 24, 'font-size': '15' }, options.title),
    node('line', { x1: left, y1: height - bottom, x2: width - right, y2: height - bottom, stroke: '#a9adb5' }),
    node('line', { x1: left, y1: top, x2: left, y2: height - bottom, stroke: '#a9adb5' }),
    ...ticks(maxX, 'x'),
    ...ticks(maxY, 'y'),
    node('text', { x: (left + width - right) / 2, y: height - 16, 'text-anchor': 'middle' }, options.xLabel),
    node('text', { x: 16, y: middle, 'text-anchor': 'middle', transform: `rotate(-90 16 ${middle.toFixed(1)})` }, options.yLabel),
    ...(frontPath ? [node('path', { d: frontPath, fill: 'none', stroke: '#ffcf70', 'stroke-dasharray': '5 4' })] : []),
    ...dots,
  ]);
}

const escapeXml = (text: string) => text.replace(/[<>&"']/g, (c) => `&#${c.charCodeAt(0)};`);

/** The tree as the text of an .svg file, every attribute and text escaped. */
export function svgText(tree: SvgNode): string {
  const attributes = Object.entries(tree.attributes).map(([k, v]) => ` ${k}="${escapeXml(v)}"`).join('');
  const inside = (tree.text !== undefined ? escapeXml(tree.text) : '') + (tree.children ?? []).map(svgText).join('');
  return `<${tree.tag}${attributes}>${inside}</${tree.tag}>`;
}

export function costPlotSVG(points: readonly CostPoint[], options: PlotOptions): string {
  return svgText(costPlot(points, options));
}

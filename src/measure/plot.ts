/**
 * Error against time, as an SVG scatter plot: every choice a point, the Pareto front dashed
 * (the choices no other beats on both). Built as a tree of plain data (no DOM), which
 * `npm run bench` writes out as an .svg file and the page turns into elements (text only ever
 * as text nodes), so both draw the same picture.
 *
 * - y, the mean angular error, on a log scale, one decade per gridline: the choices span six
 *   decades (the reference's float rounding at 10⁻⁵°, DXT1 near 1°, mat3(model) at 36°), which a
 *   linear axis squeezes onto one line. An error of exactly 0 has no logarithm: it is drawn in a
 *   band of its own under a break in the axis, marked "0".
 * - x, the time per fragment against the reference (1 = the same), with each 95 % interval as
 *   an error bar; a point whose interval contains 1 (no measurable difference) is hollow.
 * - Shape and colour tell the kind: circles for shader choices, squares for texture formats.
 * - Labels are placed by label-placement.ts: none overlaps another, a marker or a bar.
 */
import { placeLabels, type Box, type PlacedLabel } from './label-placement';

export type PointKind = 'shader' | 'texture';

export interface CostPoint {
  id: string;
  /** The short text beside the point. */
  label: string;
  /** Its tooltip: the row's figures, as text. */
  title: string;
  kind: PointKind;
  /** x: time per fragment against the reference's. */
  time: number;
  /** The 95 % interval of `time`; null where there is none (the reference's own program). */
  interval: { low: number; high: number } | null;
  /** Drawn hollow: no measurable difference from the reference (its interval contains 1, or it is the reference's own program). */
  hollow: boolean;
  /** y: mean angular error, degrees. */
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

/** The plot's words, in the page's language. */
export interface PlotText {
  title: string;
  xLabel: string;
  yLabel: string;
  shader: string;
  texture: string;
  same: string;
  front: string;
  zero: string;
  reference: string;
  errorTick(degrees: number): string;
  timeTick(ratio: number): string;
}

export interface PlotOptions {
  text: PlotText;
  /** Width of a text at a font size, px: the page measures its own font; without it, an estimate. */
  textWidth?: (text: string, fontSize: number) => number;
}

export interface Plot {
  tree: SvgNode;
  width: number;
  height: number;
  labels: PlacedLabel[];
}

/** The points not dominated by any other (another no slower and no less accurate, better in one). */
export function paretoFront(points: ReadonlyArray<Pick<CostPoint, 'id' | 'time' | 'error'>>): Set<string> {
  const front = new Set<string>();
  for (const p of points) {
    const dominated = points.some((q) => q !== p && q.time <= p.time && q.error <= p.error && (q.time < p.time || q.error < p.error));
    if (!dominated) front.add(p.id);
  }
  return front;
}

const node = (tag: string, attributes: Record<string, string | number>, text?: string, children?: SvgNode[]): SvgNode => ({
  tag,
  attributes: Object.fromEntries(
    Object.entries(attributes).map(([k, v]) => [k, typeof v === 'number' ? String(Math.round(v * 10) / 10) : v]),
  ),
  text,
  children,
});

/** Ticks at 1, 2 or 5 × 10ᵏ covering [lo, hi], about five of them. */
export function niceTicks(lo: number, hi: number): number[] {
  const raw = (hi - lo) / 5;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw) ?? raw;
  const decimals = Math.max(0, -Math.floor(Math.log10(step)));
  const ticks: number[] = [];
  for (let k = Math.ceil(lo / step); k * step <= hi + step * 1e-9; k++) ticks.push(Number((k * step).toFixed(decimals)));
  return ticks;
}

export const FONT = 'DejaVu Sans, Verdana, Arial, sans-serif';
const LABEL_SIZE = 11;
const COLOURS: Record<PointKind, string> = { shader: '#7fb2ff', texture: '#ffb870' };
const BACKGROUND = '#111317';
const INK = '#e8e6e3';
const MUTED = '#a9adb5';
const FRONT = '#ffcf70';
const MARKER = 5;

/** Wide enough for DejaVu Sans, the widest common fallback (0.62 em a character on average). */
const estimateWidth = (text: string, size: number) => text.length * size * 0.62;

function marker(kind: PointKind, x: number, y: number, filled: boolean): SvgNode {
  const paint = { fill: filled ? COLOURS[kind] : BACKGROUND, stroke: COLOURS[kind], 'stroke-width': 2 };
  return kind === 'shader'
    ? node('circle', { cx: x, cy: y, r: MARKER, ...paint })
    : node('rect', { x: x - MARKER, y: y - MARKER, width: 2 * MARKER, height: 2 * MARKER, ...paint });
}

export function costPlot(points: readonly CostPoint[], options: PlotOptions): Plot {
  const { text } = options;
  const measure = options.textWidth ?? estimateWidth;
  const width = 760,
    left = 78,
    right = 24,
    top = 66,
    bottom = 58;
  const plotted = points.filter((p) => Number.isFinite(p.error) && p.error >= 0 && Number.isFinite(p.time));
  const positive = plotted.filter((p) => p.error > 0).map((p) => p.error);
  const hasZero = plotted.some((p) => p.error === 0);
  const lo = Math.floor(Math.log10(positive.length ? Math.min(...positive) : 1e-3));
  const hi = Math.max(lo + 1, Math.ceil(Math.log10(positive.length ? Math.max(...positive) : 1)));
  const decades = hi - lo;
  const zeroBand = hasZero ? 30 : 0;
  const plotHeight = Math.max(260, 48 * decades);
  const plotTop = top,
    logBottom = top + plotHeight,
    plotBottom = logBottom + zeroBand;
  const times = plotted.flatMap((p) => [p.time, ...(p.interval ? [p.interval.low, p.interval.high] : [])]);
  const xLo0 = Math.min(1, ...times),
    xHi0 = Math.max(1, ...times);
  const pad = Math.max(0.05, 0.08 * (xHi0 - xLo0));
  const xLo = xLo0 - pad,
    xHi = xHi0 + pad;
  const x = (ratio: number) => left + ((ratio - xLo) / (xHi - xLo)) * (width - left - right);
  const y = (error: number) => (error > 0 ? plotTop + ((hi - Math.log10(error)) / decades) * plotHeight : logBottom + zeroBand / 2 + 4);

  const grid: SvgNode[] = [];
  for (let k = lo; k <= hi; k++) {
    const at = plotTop + ((hi - k) / decades) * plotHeight;
    grid.push(node('line', { x1: left, y1: at, x2: width - right, y2: at, stroke: '#2a2e35' }));
    grid.push(node('text', { x: left - 8, y: at + 4, 'text-anchor': 'end' }, text.errorTick(10 ** k)));
  }
  if (hasZero) {
    const at = y(0);
    grid.push(node('text', { x: left - 8, y: at + 4, 'text-anchor': 'end' }, text.zero));
    // The axis break: two short slashes where the log scale ends.
    const b = logBottom + zeroBand / 4;
    grid.push(
      node('path', {
        d: `M${left - 5},${b + 3} L${left + 5},${b - 3} M${left - 5},${b + 7} L${left + 5},${b + 1}`,
        stroke: MUTED,
        fill: 'none',
      }),
    );
  }
  for (const tick of niceTicks(xLo, xHi)) {
    grid.push(node('line', { x1: x(tick), y1: plotBottom, x2: x(tick), y2: plotBottom + 5, stroke: MUTED }));
    grid.push(node('text', { x: x(tick), y: plotBottom + 18, 'text-anchor': 'middle' }, text.timeTick(tick)));
  }
  const referenceLine = node('line', { x1: x(1), y1: plotTop, x2: x(1), y2: plotBottom, stroke: MUTED, 'stroke-dasharray': '2 3' });
  const referenceText = node('text', { x: x(1) + 4, y: plotTop - 6, fill: MUTED, 'font-size': '10' }, text.reference);

  // What no label may cover: every marker and every error bar, and the reference line's text.
  const obstacles: Box[] = [];
  for (const p of plotted) {
    obstacles.push({ x: x(p.time) - MARKER - 1, y: y(p.error) - MARKER - 1, width: 2 * MARKER + 2, height: 2 * MARKER + 2 });
    if (p.interval) obstacles.push({ x: x(p.interval.low), y: y(p.error) - 4, width: x(p.interval.high) - x(p.interval.low), height: 8 });
  }
  obstacles.push({ x: x(1) + 2, y: plotTop - 16, width: measure(text.reference, 10) + 4, height: 12 });
  const labelHeight = Math.ceil(LABEL_SIZE * 1.3);
  const labels = placeLabels(
    plotted.map((p) => ({
      id: p.id,
      anchor: { x: x(p.time), y: y(p.error) },
      width: Math.ceil(measure(p.label, LABEL_SIZE)) + 2,
      height: labelHeight,
    })),
    // The first ring just clears the point's own mark (its half-size, a pixel, the gap).
    {
      bounds: { x: left + 2, y: plotTop - 2, width: width - left - right - 2, height: plotBottom - plotTop + 2 },
      obstacles,
      near: MARKER + 4,
      overflow: { x: left, y: plotBottom + 62, width: width - left - right },
    },
  );
  const labelOf = new Map(labels.map((l) => [l.id, l]));
  const overflowBottom = Math.max(0, ...labels.filter((l) => l.overflow).map((l) => l.box.y + l.box.height));
  const height = Math.max(plotBottom + bottom, overflowBottom + 12);

  const front = paretoFront(plotted);
  const frontPath = plotted
    .filter((p) => front.has(p.id))
    .sort((a, b) => a.time - b.time || b.error - a.error)
    .map((p, i) => `${i ? 'L' : 'M'}${x(p.time).toFixed(1)},${y(p.error).toFixed(1)}`)
    .join(' ');

  const dots = plotted.map((p): SvgNode => {
    const px = x(p.time),
      py = y(p.error);
    const label = labelOf.get(p.id)!;
    const children: SvgNode[] = [node('title', {}, p.title)];
    if (p.interval) {
      const x0 = x(p.interval.low),
        x1 = x(p.interval.high);
      children.push(
        node('path', {
          d: `M${x0.toFixed(1)},${py.toFixed(1)} H${x1.toFixed(1)} M${x0.toFixed(1)},${(py - 4).toFixed(1)} V${(py + 4).toFixed(1)} M${x1.toFixed(1)},${(py - 4).toFixed(1)} V${(py + 4).toFixed(1)}`,
          stroke: COLOURS[p.kind],
          'stroke-width': 1.5,
          fill: 'none',
          class: 'interval',
        }),
      );
    }
    children.push(marker(p.kind, px, py, !p.hollow));
    if (label.leader) {
      const bx = Math.min(Math.max(px, label.box.x), label.box.x + label.box.width);
      const by = Math.min(Math.max(py, label.box.y), label.box.y + label.box.height);
      children.push(node('line', { x1: px, y1: py, x2: bx, y2: by, stroke: MUTED, 'stroke-width': 0.75, class: 'leader' }));
    }
    children.push(
      node('text', { x: label.box.x + 1, y: label.box.y + LABEL_SIZE, 'font-size': String(LABEL_SIZE), class: 'label' }, p.label),
    );
    return { ...node('g', { 'data-id': p.id, class: 'point' }, undefined, children), point: p };
  });

  // The legend: one sample of each mark with its meaning, in a row under the title.
  const legend: SvgNode[] = [];
  let lx = left;
  const item = (mark: SvgNode, words: string) => {
    legend.push(mark, node('text', { x: lx + 16, y: 48 }, words));
    lx += 16 + measure(words, 12) + 18;
  };
  item(marker('shader', lx + 5, 44, true), text.shader);
  item(marker('texture', lx + 5, 44, true), text.texture);
  item(marker('shader', lx + 5, 44, false), text.same);
  item(node('line', { x1: lx, y1: 44, x2: lx + 12, y2: 44, stroke: FRONT, 'stroke-dasharray': '4 3', 'stroke-width': 2 }), text.front);

  const middle = (plotTop + plotBottom) / 2;
  return {
    width,
    height,
    labels,
    tree: node(
      'svg',
      {
        xmlns: 'http://www.w3.org/2000/svg',
        viewBox: `0 0 ${width} ${height}`,
        width: String(width),
        height: String(height),
        'font-family': FONT,
        'font-size': '12',
        fill: INK,
      },
      undefined,
      [
        node('rect', { width: String(width), height: String(height), fill: BACKGROUND }),
        node('text', { x: left, y: 22, 'font-size': '15' }, text.title),
        ...legend,
        ...grid,
        node('line', { x1: left, y1: plotBottom, x2: width - right, y2: plotBottom, stroke: MUTED }),
        node('line', { x1: left, y1: plotTop, x2: left, y2: plotBottom, stroke: MUTED }),
        node('text', { x: (left + width - right) / 2, y: plotBottom + 42, 'text-anchor': 'middle' }, text.xLabel),
        node('text', { x: 18, y: middle, 'text-anchor': 'middle', transform: `rotate(-90 18 ${middle.toFixed(1)})` }, text.yLabel),
        referenceLine,
        referenceText,
        ...(frontPath ? [node('path', { d: frontPath, fill: 'none', stroke: FRONT, 'stroke-dasharray': '5 4', class: 'front' })] : []),
        ...dots,
      ],
    ),
  };
}

const escapeXml = (value: string) => value.replace(/[<>&"']/g, (c) => `&#${c.charCodeAt(0)};`);

/** The tree as the text of an .svg file, every attribute and text escaped. */
export function svgText(tree: SvgNode): string {
  const attributes = Object.entries(tree.attributes)
    .map(([k, v]) => ` ${k}="${escapeXml(v)}"`)
    .join('');
  const inside = (tree.text !== undefined ? escapeXml(tree.text) : '') + (tree.children ?? []).map(svgText).join('');
  return `<${tree.tag}${attributes}>${inside}</${tree.tag}>`;
}

export function costPlotSVG(points: readonly CostPoint[], options: PlotOptions): string {
  return svgText(costPlot(points, options).tree);
}

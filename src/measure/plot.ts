/**
 * Error against time, as an SVG scatter plot with the Pareto front marked: the choices no
 * other choice beats on both. Pure string building (no DOM), so the page and `npm run bench`
 * draw the same picture.
 */
export interface CostPoint {
  id: string;
  label: string;
  /** x: time, ms. */
  ms: number;
  /** y: error, degrees. */
  error: number;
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

const escapeXml = (text: string) => text.replace(/[<>&"']/g, (c) => `&#${c.charCodeAt(0)};`);

export function costPlotSVG(points: readonly CostPoint[], options: { title: string; xLabel: string; yLabel: string }): string {
  const width = 720, height = 420, left = 70, right = 20, top = 40, bottom = 60;
  const maxX = Math.max(...points.map((p) => p.ms), 1e-9) * 1.1;
  const maxY = Math.max(...points.map((p) => p.error), 1e-9) * 1.1;
  const x = (ms: number) => left + (ms / maxX) * (width - left - right);
  const y = (error: number) => height - bottom - (error / maxY) * (height - top - bottom);
  const front = paretoFront(points);
  const frontPath = points.filter((p) => front.has(p.id)).sort((a, b) => a.ms - b.ms).map((p, i) => `${i ? 'L' : 'M'}${x(p.ms).toFixed(1)},${y(p.error).toFixed(1)}`).join(' ');
  const ticks = (max: number, to: (v: number) => number, axis: 'x' | 'y') =>
    Array.from({ length: 5 }, (_, i) => (max / 1.1) * (i / 4)).map((v) => axis === 'x'
      ? `<text x="${to(v).toFixed(1)}" y="${height - bottom + 18}" text-anchor="middle">${v.toPrecision(2)}</text>`
      : `<text x="${left - 8}" y="${(to(v) + 4).toFixed(1)}" text-anchor="end">${v.toPrecision(2)}</text>`).join('');
  const dots = points.map((p) => `<g data-id="${escapeXml(p.id)}"><circle cx="${x(p.ms).toFixed(1)}" cy="${y(p.error).toFixed(1)}" r="${front.has(p.id) ? 6 : 4}" fill="${front.has(p.id) ? '#ffcf70' : '#7fb2ff'}"><title>${escapeXml(p.label)}</title></circle>` +
    `<text x="${(x(p.ms) + 8).toFixed(1)}" y="${(y(p.error) - 6).toFixed(1)}">${escapeXml(p.id)}</text></g>`).join('');
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${width} ${height}" width="${width}" height="${height}" font-family="sans-serif" font-size="12" fill="#e8e6e3">` +
    `<rect width="${width}" height="${height}" fill="#111317"/>` +
    `<text x="${left}" y="24" font-size="15">${escapeXml(options.title)}</text>` +
    `<line x1="${left}" y1="${height - bottom}" x2="${width - right}" y2="${height - bottom}" stroke="#a9adb5"/>` +
    `<line x1="${left}" y1="${top}" x2="${left}" y2="${height - bottom}" stroke="#a9adb5"/>` +
    ticks(maxX, x, 'x') + ticks(maxY, y, 'y') +
    `<text x="${(left + width - right) / 2}" y="${height - 16}" text-anchor="middle">${escapeXml(options.xLabel)}</text>` +
    `<text x="16" y="${(top + height - bottom) / 2}" text-anchor="middle" transform="rotate(-90 16 ${(top + height - bottom) / 2})">${escapeXml(options.yLabel)}</text>` +
    (frontPath ? `<path d="${frontPath}" fill="none" stroke="#ffcf70" stroke-dasharray="5 4"/>` : '') + dots + '</svg>';
}

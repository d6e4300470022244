/**
 * Places the labels of a scatter plot so that no two overlap, and none covers a marker, an
 * error bar or leaves the plot (pure: boxes in, boxes out).
 *
 * Greedy, most crowded point first (Imhof's rule of thumb for map labels: the hardest to place
 * go first, while there is room). Each label tries positions around its point nearest first:
 * right, left, above, below and the diagonals at growing distances, then every free spot of the
 * plot by distance; a label that found none goes to the overflow strip under the plot, one row
 * after another, so the rule holds however crowded the plot. A label away from its point gets a
 * leader line.
 */
export interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
}

export interface LabelRequest {
  id: string;
  /** The point the label belongs to. */
  anchor: { x: number; y: number };
  width: number;
  height: number;
}

export interface PlacedLabel {
  id: string;
  box: Box;
  /** True when the label sits away from its point (draw a leader line). */
  leader: boolean;
  /** True when it went to the overflow strip under `bounds`. */
  overflow: boolean;
}

export interface PlacementOptions {
  /** Where labels may go. */
  bounds: Box;
  /** What no label may cover: markers, error bars, the legend. */
  obstacles: readonly Box[];
  /** Space kept between a label and anything else, px. */
  gap?: number;
  /** Distance from the point to the nearest label side at the first try, px. */
  near?: number;
  /** Where the overflow strip starts (its top left) and how wide it is; under `bounds` if not given. */
  overflow?: { x: number; y: number; width: number };
}

export function overlaps(a: Box, b: Box, gap = 0): boolean {
  return a.x < b.x + b.width + gap && b.x < a.x + a.width + gap && a.y < b.y + b.height + gap && b.y < a.y + a.height + gap;
}

const inside = (box: Box, bounds: Box) =>
  box.x >= bounds.x && box.y >= bounds.y && box.x + box.width <= bounds.x + bounds.width && box.y + box.height <= bounds.y + bounds.height;

/** Positions around the anchor at distance d: right, left, above, below, then the diagonals. */
function ring(request: LabelRequest, d: number): Box[] {
  const {
    anchor: { x, y },
    width: w,
    height: h,
  } = request;
  return [
    { x: x + d, y: y - h / 2, width: w, height: h },
    { x: x - d - w, y: y - h / 2, width: w, height: h },
    { x: x - w / 2, y: y - d - h, width: w, height: h },
    { x: x - w / 2, y: y + d, width: w, height: h },
    { x: x + d * 0.7, y: y - d * 0.7 - h, width: w, height: h },
    { x: x - d * 0.7 - w, y: y - d * 0.7 - h, width: w, height: h },
    { x: x + d * 0.7, y: y + d * 0.7, width: w, height: h },
    { x: x - d * 0.7 - w, y: y + d * 0.7, width: w, height: h },
  ];
}

/** The distance from the anchor to the nearest point of the box. */
function distance(anchor: { x: number; y: number }, box: Box): number {
  const dx = Math.max(box.x - anchor.x, 0, anchor.x - (box.x + box.width));
  const dy = Math.max(box.y - anchor.y, 0, anchor.y - (box.y + box.height));
  return Math.hypot(dx, dy);
}

export function placeLabels(requests: readonly LabelRequest[], options: PlacementOptions): PlacedLabel[] {
  const gap = options.gap ?? 2;
  const near = options.near ?? 7;
  const { bounds } = options;
  const taken: Box[] = [...options.obstacles];
  const free = (box: Box) => inside(box, bounds) && !taken.some((other) => overlaps(box, other, gap));
  // Most crowded first: the number of other points within a label's reach.
  const crowding = (r: LabelRequest) =>
    requests.filter((o) => o !== r && Math.abs(o.anchor.x - r.anchor.x) < r.width + 20 && Math.abs(o.anchor.y - r.anchor.y) < 3 * r.height)
      .length;
  const order = requests.map((r, i) => ({ r, i, c: crowding(r) })).sort((a, b) => b.c - a.c || a.i - b.i);
  const placed = new Map<string, PlacedLabel>();
  const strip = options.overflow ?? { x: bounds.x, y: bounds.y + bounds.height + gap, width: bounds.width };
  let overflowX = strip.x,
    overflowY = strip.y,
    rowHeight = 0;
  for (const { r } of order) {
    let box: Box | undefined;
    for (let d = near; d <= near + 60 && !box; d += 6) box = ring(r, d).find(free);
    if (!box) {
      // Every free spot of the plot, nearest first (4 px grid).
      const spots: Box[] = [];
      for (let y = bounds.y; y + r.height <= bounds.y + bounds.height; y += 4) {
        for (let x = bounds.x; x + r.width <= bounds.x + bounds.width; x += 4) spots.push({ x, y, width: r.width, height: r.height });
      }
      box = spots.filter(free).sort((a, b) => distance(r.anchor, a) - distance(r.anchor, b))[0];
    }
    let overflow = false;
    if (!box) {
      overflow = true;
      if (overflowX + r.width > strip.x + strip.width && overflowX > strip.x) {
        overflowX = strip.x;
        overflowY += rowHeight + gap;
        rowHeight = 0;
      }
      box = { x: overflowX, y: overflowY, width: r.width, height: r.height };
      overflowX += r.width + 3 * gap;
      rowHeight = Math.max(rowHeight, r.height);
    }
    taken.push(box);
    placed.set(r.id, { id: r.id, box, leader: overflow || distance(r.anchor, box) > near + 1, overflow });
  }
  return requests.map((r) => placed.get(r.id)!);
}

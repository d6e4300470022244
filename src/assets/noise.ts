/**
 * Noise that tiles, for the generated maps: every lattice wraps after a whole number of cells, so
 * a map whose side is one period repeats without a seam. Seeded (src/assets/stone.ts's mulberry32)
 * and free of trigonometry and Math.pow, so every JavaScript engine gives the same bits.
 */

/** A seeded generator of numbers in [0, 1). */
export type Random = () => number;

/** x reduced to [0, period). */
const reduce = (x: number, period: number) => {
  const r = x % period;
  return r < 0 ? r + period : r;
};
/** A lattice index at most one period out of range, brought back into 0 … n − 1. */
const wrap = (i: number, n: number) => (i < 0 ? i + n : i >= n ? i - n : i);

/**
 * Value noise, in [0, 1]: random values on a lattice of `cells` × `cells` that repeats every
 * `period` texels, blended with the quintic 6t⁵ − 15t⁴ + 10t³ (Perlin 2002, "Improving Noise"),
 * whose first and second derivatives vanish at the lattice, so the relief has no creases there.
 */
export function periodicValueNoise(random: Random, cells: number, period: number): (x: number, y: number) => number {
  const lattice = Float64Array.from({ length: cells * cells }, random);
  const scale = cells / period;
  const fade = (t: number) => t * t * t * (t * (t * 6 - 15) + 10);
  return (x, y) => {
    const fx = reduce(x, period) * scale,
      fy = reduce(y, period) * scale;
    // min(): a coordinate a hair below the period can round up to `cells` after scaling.
    const x0 = Math.min(cells - 1, Math.floor(fx)),
      y0 = Math.min(cells - 1, Math.floor(fy));
    const tx = fade(fx - x0),
      ty = fade(fy - y0);
    const c0 = x0,
      c1 = wrap(x0 + 1, cells);
    const r0 = y0 * cells,
      r1 = wrap(y0 + 1, cells) * cells;
    const top = lattice[r0 + c0] + (lattice[r0 + c1] - lattice[r0 + c0]) * tx;
    const bottom = lattice[r1 + c0] + (lattice[r1 + c1] - lattice[r1 + c0]) * tx;
    return top + (bottom - top) * ty;
  };
}

/** Where a point falls among the cells of a Voronoi diagram. */
export interface CellHit {
  /** Index of the nearest feature point's cell, 0 … cells² − 1. */
  id: number;
  /** The neighbouring cell across the nearest edge. */
  neighbour: number;
  /** Distance to the nearest feature point, texels. */
  nearest: number;
  /** Distance to the nearest cell edge (the bisector with `neighbour`), texels. */
  edge: number;
  /** The point minus the nearest feature point, and minus the neighbour's, texels. */
  fromNearestX: number;
  fromNearestY: number;
  fromNeighbourX: number;
  fromNeighbourY: number;
}

/**
 * A Voronoi diagram of one jittered feature point per lattice cell, repeating every `period`
 * texels. `edge` is the true distance to the bisector, not F2 − F1, so a crack drawn along the
 * edges keeps one width (Quílez, "Voronoi edges", 2012: the second pass measures
 * (p − (a + b)/2)·(b − a)/|b − a| against the 3 × 3 cells around the nearest point; Quílez searches 5 × 5, which changes
 * the edge only where cells are very uneven, at nearly three times the cost).
 */
export function periodicCells(random: Random, cells: number, period: number, jitter = 0.8): (x: number, y: number, out: CellHit) => void {
  const size = period / cells;
  const points = new Float64Array(cells * cells * 2);
  for (let i = 0; i < cells * cells; i++) {
    points[2 * i] = (0.5 + jitter * (random() - 0.5)) * size;
    points[2 * i + 1] = (0.5 + jitter * (random() - 0.5)) * size;
  }
  return (xIn, yIn, out) => {
    const x = reduce(xIn, period),
      y = reduce(yIn, period);
    const cx = Math.floor(x / size),
      cy = Math.floor(y / size);
    let best = Infinity,
      bestX = 0,
      bestY = 0,
      bestCell = 0,
      bestI = 0,
      bestJ = 0;
    for (let dj = -1; dj <= 1; dj++) {
      for (let di = -1; di <= 1; di++) {
        const i = cx + di,
          j = cy + dj;
        const cell = wrap(j, cells) * cells + wrap(i, cells);
        const px = i * size + points[2 * cell],
          py = j * size + points[2 * cell + 1];
        const d2 = (px - x) ** 2 + (py - y) ** 2;
        if (d2 < best) {
          best = d2;
          bestX = px;
          bestY = py;
          bestCell = cell;
          bestI = i;
          bestJ = j;
        }
      }
    }
    let edge = Infinity,
      neighbour = bestCell,
      neighbourX = bestX,
      neighbourY = bestY;
    for (let dj = -1; dj <= 1; dj++) {
      for (let di = -1; di <= 1; di++) {
        if (di === 0 && dj === 0) continue;
        const i = bestI + di,
          j = bestJ + dj;
        const cell = wrap(j, cells) * cells + wrap(i, cells);
        const px = i * size + points[2 * cell],
          py = j * size + points[2 * cell + 1];
        const ex = px - bestX,
          ey = py - bestY;
        const length = Math.sqrt(ex * ex + ey * ey);
        const d = ((x - (px + bestX) / 2) * ex + (y - (py + bestY) / 2) * ey) / length;
        // d is negative on the nearest point's side; its magnitude is the distance to the bisector.
        if (-d < edge) {
          edge = -d;
          neighbour = cell;
          neighbourX = px;
          neighbourY = py;
        }
      }
    }
    out.id = bestCell;
    out.neighbour = neighbour;
    out.nearest = Math.sqrt(best);
    out.edge = edge;
    out.fromNearestX = x - bestX;
    out.fromNearestY = y - bestY;
    out.fromNeighbourX = x - neighbourX;
    out.fromNeighbourY = y - neighbourY;
  };
}

/** Hermite smoothstep, 0 below `from`, 1 above `to`. */
export function smoothstep(from: number, to: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - from) / (to - from)));
  return t * t * (3 - 2 * t);
}

/**
 * The "tiles" map: painted metal panels with sharp edges, the kind of map where block compression
 * visibly fails. Every feature is a crease: a seam groove between panels with 40°-ish bevels, a
 * block of small bevelled tiles, dome-headed rivets (a spherical cap: 46° at its rim, 0° beside it),
 * a round hatch cut into the big plate, and a faint hammered ripple on the flat tops so that no
 * block is perfectly flat.
 *
 * Layout, in four 256-texel quarters of a 512 map (each quarter's panels end on a seam, so the map
 * tiles): top left one big plate with rivets all round and a round hatch; top right 4 × 4 small
 * tiles; bottom left two long plates riveted along their long sides; bottom right 2 × 2 plates with
 * a rivet in each corner. The sizes scale with the map.
 */
import { bakeSurface, sRGBByteToLinear, type BakedMap, type SurfaceSample } from './bake';
import { periodicValueNoise, smoothstep } from './noise';
import { seededRandom } from './stone';

interface Panel {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
  /** Half the seam's width: the groove floor next to this panel's edge. */
  seam: number;
  /** Width of the bevel that climbs from the floor to the top. */
  bevel: number;
  /** Height of the top above the floor. */
  rise: number;
  /** Rivet centres on this panel. */
  rivets: Array<readonly [number, number]>;
  /** Linear paint colour. */
  paint: readonly [number, number, number];
  /** A round hatch: centre, radius of its groove. */
  hatch?: { x: number; y: number; radius: number; bolts: Array<readonly [number, number]> };
}

/** Rivets every `spacing` texels along the sides named, `inset` from the edge. */
function rivetRow(
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  inset: number,
  spacing: number,
  sides: string,
): Array<readonly [number, number]> {
  const out: Array<readonly [number, number]> = [];
  const along = (from: number, to: number) => {
    const count = Math.max(1, Math.round((to - from) / spacing));
    return Array.from({ length: count + 1 }, (_, k) => from + ((to - from) * k) / count);
  };
  const left = x0 + inset,
    right = x1 - inset,
    top = y0 + inset,
    bottom = y1 - inset;
  if (sides.includes('t')) for (const x of along(left, right)) out.push([x, top]);
  if (sides.includes('b')) for (const x of along(left, right)) out.push([x, bottom]);
  if (sides.includes('l')) for (const y of along(top, bottom).slice(1, -1)) out.push([left, y]);
  if (sides.includes('r')) for (const y of along(top, bottom).slice(1, -1)) out.push([right, y]);
  return out;
}

const PAINTS: ReadonlyArray<readonly [number, number, number]> = [
  [92, 104, 112],
  [86, 98, 104],
  [98, 108, 114],
  [80, 92, 100],
  [104, 110, 112],
].map((c) => c.map(sRGBByteToLinear) as [number, number, number]);
const TILE_PAINT = [62, 68, 74].map(sRGBByteToLinear) as [number, number, number];
const STEEL = [170, 172, 170].map(sRGBByteToLinear) as [number, number, number];

function layout(size: number, random: () => number): Panel[] {
  const s = size / 512; // every length below is for a 512 map
  const q = size / 2;
  const paint = () => PAINTS[Math.floor(random() * PAINTS.length)];
  const plate = (x0: number, y0: number, x1: number, y1: number): Panel => ({
    x0,
    y0,
    x1,
    y1,
    seam: 2 * s,
    bevel: 4 * s,
    rise: 3.5 * s,
    rivets: [],
    paint: paint(),
  });
  const panels: Panel[] = [];

  // Top left: one big plate, rivets all round, a round hatch with eight bolts.
  const big = plate(0, 0, q, q);
  big.rivets = rivetRow(0, 0, q, q, 14 * s, 26 * s, 'tblr');
  const r = 60 * s,
    c = q / 2,
    b = 44 * s,
    d = b * Math.SQRT1_2;
  big.hatch = {
    x: c,
    y: c,
    radius: r,
    bolts: [
      [c + b, c],
      [c - b, c],
      [c, c + b],
      [c, c - b],
      [c + d, c + d],
      [c - d, c + d],
      [c + d, c - d],
      [c - d, c - d],
    ],
  };
  panels.push(big);

  // Top right: 4 × 4 small tiles, wider grout, steeper bevels, no rivets.
  const tile = q / 4;
  for (let j = 0; j < 4; j++) {
    for (let i = 0; i < 4; i++) {
      panels.push({
        x0: q + i * tile,
        y0: j * tile,
        x1: q + (i + 1) * tile,
        y1: (j + 1) * tile,
        seam: 3 * s,
        bevel: 3 * s,
        rise: 3 * s,
        rivets: [],
        paint: TILE_PAINT,
      });
    }
  }

  // Bottom left: two long plates riveted along their long sides.
  for (let j = 0; j < 2; j++) {
    const p = plate(0, q + (j * q) / 2, q, q + ((j + 1) * q) / 2);
    p.rivets = rivetRow(p.x0, p.y0, p.x1, p.y1, 12 * s, 21 * s, 'tb');
    panels.push(p);
  }

  // Bottom right: 2 × 2 plates, a rivet in each corner.
  for (let j = 0; j < 2; j++) {
    for (let i = 0; i < 2; i++) {
      const p = plate(q + (i * q) / 2, q + (j * q) / 2, q + ((i + 1) * q) / 2, q + ((j + 1) * q) / 2);
      const inset = 14 * s;
      p.rivets = [
        [p.x0 + inset, p.y0 + inset],
        [p.x1 - inset, p.y0 + inset],
        [p.x0 + inset, p.y1 - inset],
        [p.x1 - inset, p.y1 - inset],
      ];
      panels.push(p);
    }
  }
  return panels;
}

/** A dome-headed rivet or bolt: centre, head radius, radius of the sphere it is cut from, how bare its metal is. */
interface Head {
  x: number;
  y: number;
  radius: number;
  sphere: number;
  base: number;
  metal: number;
}

/**
 * The tiles surface, a function of (x, y) in texels that repeats every `size`, for bakeSurface.
 * Also the panel layout, for tests. Lookups go through a grid of 16 × 16 cells (every panel edge
 * falls on a cell edge), each listing the heads that reach into it, so a sample tests one panel
 * and a head or two, not all of them.
 */
export function tilesSurface(
  size = 512,
  options: { seed?: number; colour?: boolean } = {},
): { surface: (x: number, y: number, out: SurfaceSample) => void; panels: Panel[] } {
  const random = seededRandom(options.seed ?? 23);
  const withColour = options.colour !== false;
  const panels = layout(size, random);
  const s = size / 512;
  const dents = periodicValueNoise(random, 8, size);
  const ripple = periodicValueNoise(random, 64, size);
  const grime = periodicValueNoise(random, 16, size);
  const speckle = periodicValueNoise(random, 128, size);
  const wear = periodicValueNoise(random, 32, size);
  // Heads: a cap of a sphere of radius R cut at the head's radius r, rim slope asin(r/R) ≈ 46°.
  const head = (x: number, y: number, radius: number, sphere: number, metal: number): Head => ({
    x,
    y,
    radius,
    sphere,
    base: Math.sqrt(sphere * sphere - radius * radius),
    metal,
  });
  const halfGroove = 4 * s,
    grooveDepth = 2.5 * s,
    ring = 1.5 * s;

  const cells = 16,
    cell = size / cells;
  const panelOf = new Int32Array(cells * cells);
  const headsOf: Head[][] = Array.from({ length: cells * cells }, () => []);
  panels.forEach((p, index) => {
    const heads = [
      ...p.rivets.map(([x, y]) => head(x, y, 5 * s, 7 * s, 0.6)),
      ...(p.hatch?.bolts ?? []).map(([x, y]) => head(x, y, 4 * s, 5.6 * s, 0.8)),
    ];
    for (let j = 0; j < cells; j++) {
      for (let i = 0; i < cells; i++) {
        const cx = (i + 0.5) * cell,
          cy = (j + 0.5) * cell;
        if (cx < p.x0 || cx >= p.x1 || cy < p.y0 || cy >= p.y1) continue;
        panelOf[j * cells + i] = index;
        const reach = cell / 2 + 5 * s + ring;
        for (const h of heads) if (Math.abs(h.x - cx) < reach && Math.abs(h.y - cy) < reach) headsOf[j * cells + i].push(h);
      }
    }
  });

  const surface = (xIn: number, yIn: number, out: SurfaceSample) => {
    const x = ((xIn % size) + size) % size,
      y = ((yIn % size) + size) % size;
    const c = Math.min(cells - 1, Math.floor(y / cell)) * cells + Math.min(cells - 1, Math.floor(x / cell));
    const panel = panels[panelOf[c]];
    // Chebyshev distance to the panel's edge: square panels, mitred bevel corners.
    const edge = Math.min(x - panel.x0, panel.x1 - x, y - panel.y0, panel.y1 - y);
    const climb = Math.min(1, Math.max(0, (edge - panel.seam) / panel.bevel));
    let height = climb * panel.rise;
    // A faint hammered surface: broad dents and a fine ripple, mostly on the tops.
    if (climb > 0) height += climb * (1.2 * s * dents(x, y) + 0.12 * s * ripple(x, y));
    let shade = 1,
      metal = 0;
    if (panel.hatch) {
      const dx = x - panel.hatch.x,
        dy = y - panel.hatch.y;
      const fromRing = Math.abs(Math.sqrt(dx * dx + dy * dy) - panel.hatch.radius);
      // A groove with a flat floor and 45° walls around the hatch.
      const cut = Math.min(grooveDepth, Math.max(0, halfGroove - fromRing));
      height -= cut;
      shade *= 1 - 0.55 * (cut / grooveDepth);
    }
    for (const h of headsOf[c]) {
      const d2 = (x - h.x) * (x - h.x) + (y - h.y) * (y - h.y);
      if (d2 < h.radius * h.radius) {
        height += Math.sqrt(h.sphere * h.sphere - d2) - h.base;
        metal = Math.max(metal, h.metal);
      } else if (d2 < (h.radius + ring) * (h.radius + ring)) {
        shade *= 0.7; // a dark ring of grime where the head meets the plate
      }
    }
    out.height = height;
    if (!withColour) return;
    if (climb < 1) shade *= 0.35 + 0.65 * climb; // grime settles in the seams
    // Paint worn off the lip of the bevel: bare steel where the wear noise is high.
    const lip = climb > 0 ? Math.max(0, 1 - Math.abs(edge - panel.seam - panel.bevel) / (3 * s)) : 0;
    metal = Math.max(metal, lip * smoothstep(0.55, 0.7, wear(x, y)));
    shade *= 0.8 + 0.3 * grime(x, y) + 0.08 * (speckle(x, y) - 0.5);
    out.red = (panel.paint[0] + (STEEL[0] - panel.paint[0]) * metal) * shade;
    out.green = (panel.paint[1] + (STEEL[1] - panel.paint[1]) * metal) * shade;
    out.blue = (panel.paint[2] + (STEEL[2] - panel.paint[2]) * metal) * shade;
  };
  return { surface, panels };
}

/** The tiles map: normals, colour and heights, size × size (512 for the lesson; a multiple of 16). */
export function tilesMap(size = 512, options: { colour?: boolean } = {}): BakedMap {
  return bakeSurface({ size, supersample: 4, surface: tilesSurface(size, options).surface, colour: options.colour });
}

/**
 * The "rock" map: fine, high-frequency stone relief, where every 4 × 4 block holds many
 * directions. The height is
 * - a rock face broken into slabs (a Voronoi diagram, its edges bent by a slow domain warp so they
 *   wander like real joints), each slab at its own height and leaning its own way;
 * - cracks along the slab joints: V grooves with sharp lips, their floors shared by both sides, so
 *   the height stays continuous; finer cracks along a second, smaller diagram, only where a noise
 *   lets them through;
 * - six octaves of value noise, periods 128 down to 4 texels, each about 0.6 of the height of
 *   the one before it, so the finer octaves lean the surface most: the grain of the stone.
 * The colour follows the same features: a tint per slab, mottling, dark cracks and hollows,
 * lighter high points.
 */
import { bakeSurface, sRGBByteToLinear, type BakedMap, type SurfaceSample } from './bake';
import { periodicCells, periodicValueNoise, smoothstep, type CellHit } from './noise';
import { seededRandom } from './stone';

/** Slab tints, sRGB: one grey-brown stone, a little warmer or cooler from slab to slab. */
const STONE: ReadonlyArray<readonly [number, number, number]> = [
  [136, 127, 116],
  [142, 132, 120],
  [130, 124, 116],
  [138, 128, 114],
  [132, 126, 120],
].map((c) => c.map(sRGBByteToLinear) as [number, number, number]);

const emptyHit = (): CellHit => ({
  id: 0,
  neighbour: 0,
  nearest: 0,
  edge: 0,
  fromNearestX: 0,
  fromNearestY: 0,
  fromNeighbourX: 0,
  fromNeighbourY: 0,
});

/** The rock surface, a function of (x, y) in texels that repeats every `size`, for bakeSurface. */
export function rockSurface(
  size = 512,
  options: { seed?: number; colour?: boolean } = {},
): (x: number, y: number, out: SurfaceSample) => void {
  const random = seededRandom(options.seed ?? 41);
  const withColour = options.colour !== false;
  const s = size / 512;
  const warpX = periodicValueNoise(random, 4, size),
    warpY = periodicValueNoise(random, 4, size);
  const wobbleX = periodicValueNoise(random, 16, size),
    wobbleY = periodicValueNoise(random, 16, size);
  const slabs = periodicCells(random, 5, size, 0.9);
  const chips = periodicCells(random, 11, size, 0.9);
  const chipMask = periodicValueNoise(random, 6, size);
  const octaves = [4, 8, 16, 32, 64, 128].map((cells) => periodicValueNoise(random, cells, size));
  const mottle = periodicValueNoise(random, 24, size),
    patches = periodicValueNoise(random, 6, size);
  const grains = periodicValueNoise(random, 170, size);
  const slabCount = 25;
  const slabHeight = Float64Array.from({ length: slabCount }, () => 3.5 * s * random());
  const slabLeanX = Float64Array.from({ length: slabCount }, () => 0.1 * (random() - 0.5));
  const slabLeanY = Float64Array.from({ length: slabCount }, () => 0.1 * (random() - 0.5));
  const slabTint = Array.from({ length: slabCount }, () => STONE[Math.floor(random() * STONE.length)]);
  const big = emptyHit(),
    small = emptyHit();
  const crackWidth = 3.2 * s,
    crackDepth = 3 * s,
    chipWidth = 1.6 * s,
    chipDepth = 1.4 * s;
  const warp = 44 * s,
    wobble = 8 * s;
  /**
   * Octave heights, about 0.6 of the one before while the frequency doubles, so the finer the
   * octave the more it leans the surface: the grain of the rock is in the last three. (A seventh, 2-texel octave
   * would sit at the map's Nyquist limit and only alias.)
   */
  const amplitudes = [6, 3.6, 2.2, 1.4, 0.95, 0.7].map((a) => a * s);
  /** The middle octaves ridged (1 − |2n − 1|): sharp creases, as weathered rock has. */
  const ridged = [false, false, true, true, false, false];

  return (x, y, out) => {
    const wx = x + warp * (warpX(x, y) - 0.5) + wobble * (wobbleX(x, y) - 0.5);
    const wy = y + warp * (warpY(x, y) - 0.5) + wobble * (wobbleY(x, y) - 0.5);
    slabs(wx, wy, big);
    // Each slab is a plane through its feature point, at its own height and lean.
    const own = slabHeight[big.id] + slabLeanX[big.id] * big.fromNearestX + slabLeanY[big.id] * big.fromNearestY;
    const other = slabHeight[big.neighbour] + slabLeanX[big.neighbour] * big.fromNeighbourX + slabLeanY[big.neighbour] * big.fromNeighbourY;
    // The joint's floor lies below both slabs, the same seen from either side: no step in height.
    const floor = Math.min(own, other) - crackDepth;
    const intoCrack = Math.max(0, 1 - big.edge / crackWidth);
    let height = own + (floor - own) * intoCrack;

    chips(wx + 3.1, wy + 7.3, small);
    const chipOpen = smoothstep(0.5, 0.62, chipMask(x, y));
    const chip = chipOpen * chipDepth * Math.max(0, 1 - small.edge / chipWidth);
    height -= chip;

    let relief = 0,
      broad = 0;
    for (let k = 0; k < octaves.length; k++) {
      const n = octaves[k](x, y);
      relief += amplitudes[k] * (ridged[k] ? 0.5 - Math.abs(2 * n - 1) : n - 0.5);
      if (k === 1) broad = relief;
    }
    height += relief;
    out.height = height;
    if (!withColour) return;

    const tint = slabTint[big.id];
    // Hollows darker, high points lighter (what an artist paints as cavity), cracks darkest.
    const fine = relief - broad;
    let shade = 0.9 + 0.3 * (patches(x, y) - 0.5) + 0.22 * (mottle(x, y) - 0.5) + 0.2 * Math.max(-1, Math.min(1, fine / (2 * s)));
    shade *= 1 - 0.6 * intoCrack * intoCrack - 0.45 * (chip / chipDepth);
    const grain = smoothstep(0.72, 0.8, grains(x, y));
    shade *= 1 - 0.25 * grain;
    out.red = tint[0] * shade;
    out.green = tint[1] * shade;
    out.blue = tint[2] * shade;
  };
}

/** The rock map: normals, colour and heights, size × size (512 for the lesson). */
export function rockMap(size = 512, options: { colour?: boolean } = {}): BakedMap {
  return bakeSurface({ size, supersample: 2, surface: rockSurface(size, options), colour: options.colour });
}

/**
 * The colour texture: stone tiles in a running bond, muted so the lighting stays readable.
 * Deterministic (a seeded generator), so `npm run assets` reproduces it byte for byte.
 * The values are sRGB-encoded colours, as an artist's texture would be.
 */

/** mulberry32: a small, fast, seeded 32-bit generator; plenty for texture noise. */
export function seededRandom(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Smooth value noise on a lattice of `cells` per side that wraps, so the texture tiles. */
function valueNoise(random: () => number, cells: number): (u: number, v: number) => number {
  const lattice = Float64Array.from({ length: cells * cells }, random);
  const at = (x: number, y: number) => lattice[(((y % cells) + cells) % cells) * cells + (((x % cells) + cells) % cells)];
  const fade = (t: number) => t * t * (3 - 2 * t);
  return (u, v) => {
    const x = u * cells,
      y = v * cells;
    const x0 = Math.floor(x),
      y0 = Math.floor(y);
    const fx = fade(x - x0),
      fy = fade(y - y0);
    const top = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * fx;
    const bottom = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * fx;
    return top + (bottom - top) * fy;
  };
}

const STONES: ReadonlyArray<readonly [number, number, number]> = [
  [168, 150, 128],
  [150, 140, 126],
  [178, 160, 134],
  [140, 128, 116],
  [160, 146, 120],
  [132, 124, 112],
];
const MORTAR: readonly [number, number, number] = [96, 88, 80];

export function stoneTiles(size = 512, tilesPerSide = 4, seed = 7): Uint8Array {
  const random = seededRandom(seed);
  const coarse = valueNoise(random, 8);
  const fine = valueNoise(random, 64);
  const tileColours = Array.from({ length: tilesPerSide * tilesPerSide }, () => STONES[Math.floor(random() * STONES.length)]);
  const rgba = new Uint8Array(size * size * 4);
  const tile = size / tilesPerSide;
  const mortar = Math.max(2, Math.round(tile / 24));
  for (let y = 0; y < size; y++) {
    const row = Math.floor(y / tile);
    const shift = row % 2 === 1 ? tile / 2 : 0; // running bond: every other row offset by half a tile
    for (let x = 0; x < size; x++) {
      const xs = (x + shift) % size;
      const column = Math.floor(xs / tile);
      const inMortar = xs % tile < mortar || y % tile < mortar;
      const base = inMortar ? MORTAR : tileColours[row * tilesPerSide + column];
      const shade = 0.82 + 0.22 * coarse(x / size, y / size) + 0.12 * (fine(x / size, y / size) - 0.5);
      const i = 4 * (y * size + x);
      for (let c = 0; c < 3; c++) rgba[i + c] = Math.min(255, Math.max(0, Math.round(base[c] * shade)));
      rgba[i + 3] = 255;
    }
  }
  return rgba;
}

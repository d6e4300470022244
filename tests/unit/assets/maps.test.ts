/**
 * The built-in maps' generators: baked normals equal the height's analytic slopes, the noise and
 * the maps tile seamlessly, their normals lean the way the height climbs, and each has the detail
 * it is for.
 */
import { describe, expect, it } from 'vitest';
import { bakeSurface, linearToSRGBByte, sRGBByteToLinear, type BakedMap } from '../../../src/assets/bake';
import { periodicCells, periodicValueNoise, type CellHit } from '../../../src/assets/noise';
import { rockMap } from '../../../src/assets/rock';
import { seededRandom } from '../../../src/assets/stone';
import { tilesMap, tilesSurface } from '../../../src/assets/tiles';
import { wavyNormals } from '../../../src/assets/wavy';
import { angleBetween } from '../../../src/texture/normals/normal-error';
import type { NormalField } from '../../../src/texture/normals/normal-map';

const DEG = 180 / Math.PI;

describe('bakeSurface', () => {
  it('gives the analytic normal of a tiling sine surface, OpenGL-style: red +x, green up the picture', () => {
    const size = 64,
      amplitude = 3,
      k = (2 * Math.PI) / size;
    // Height rises along x in one map and along y (down the picture) in the other.
    for (const along of ['x', 'y'] as const) {
      const map = bakeSurface({
        size,
        supersample: 4,
        colour: false,
        surface: (x, y, out) => {
          out.height = amplitude * Math.sin(k * (along === 'x' ? x : y));
        },
      });
      let worst = 0;
      for (let row = 0; row < size; row++) {
        for (let column = 0; column < size; column++) {
          const t = along === 'x' ? column + 0.5 : row + 0.5;
          const slope = amplitude * k * Math.cos(k * t);
          // z = h(x, y): n ∝ (−∂h/∂x, −∂h/∂y, 1) with y up; rows go down, so green = +∂h/∂row.
          const [nx, ny] = along === 'x' ? [-slope, 0] : [0, slope];
          const length = Math.hypot(nx, ny, 1);
          const i = 3 * (row * size + column);
          const n = map.normals.normals;
          worst = Math.max(worst, angleBetween(n[i], n[i + 1], n[i + 2], nx / length, ny / length, 1 / length));
        }
      }
      // Central differences over a quarter texel and a 4×4 box: well under a tenth of a degree here.
      expect(worst).toBeLessThan(0.1);
    }
  });

  it('averages colour in linear light and encodes it as sRGB', () => {
    // Half the samples black, half white: the mean is linear 0.5, sRGB code 188.
    const map = bakeSurface({
      size: 2,
      supersample: 2,
      surface: (x, _y, out) => {
        out.height = 0;
        out.red = out.green = out.blue = x % 1 < 0.5 ? 0 : 1;
      },
    });
    expect([...map.colour.subarray(0, 4)]).toEqual([188, 188, 188, 255]);
  });

  it('sRGB codes survive the round trip through linear', () => {
    for (let code = 0; code < 256; code++) expect(linearToSRGBByte(sRGBByteToLinear(code))).toBe(code);
  });

  it('rejects sizes that are not whole positive numbers', () => {
    expect(() => bakeSurface({ size: 0, supersample: 2, surface: () => {} })).toThrow(RangeError);
    expect(() => bakeSurface({ size: 8, supersample: 1.5, surface: () => {} })).toThrow(RangeError);
  });
});

describe('tiling noise', () => {
  it('value noise repeats after one period and stays in [0, 1]', () => {
    const noise = periodicValueNoise(seededRandom(3), 8, 64);
    for (let i = 0; i < 200; i++) {
      const x = i * 0.731,
        y = i * 1.37;
      expect(noise(x + 64, y)).toBeCloseTo(noise(x, y), 9);
      expect(noise(x, y - 64)).toBeCloseTo(noise(x, y), 9);
      expect(noise(x, y)).toBeGreaterThanOrEqual(0);
      expect(noise(x, y)).toBeLessThanOrEqual(1);
    }
  });

  it('the cells repeat after one period, and the edge distance is 0 where the cell changes', () => {
    const cells = periodicCells(seededRandom(9), 5, 100);
    const a: CellHit = { id: 0, neighbour: 0, nearest: 0, edge: 0, fromNearestX: 0, fromNearestY: 0, fromNeighbourX: 0, fromNeighbourY: 0 };
    const b = { ...a };
    let changes = 0;
    for (let i = 0; i < 1000; i++) {
      const x = i * 0.1,
        y = 37.3;
      cells(x, y, a);
      cells(x + 100, y - 200, b);
      expect(b.id).toBe(a.id);
      expect(b.edge).toBeCloseTo(a.edge, 9);
      expect(a.edge).toBeGreaterThanOrEqual(-1e-9);
      cells(x + 0.1, y, b);
      if (b.id !== a.id) {
        changes++;
        expect(a.edge).toBeLessThan(0.1 + 1e-9); // the boundary lies within the 0.1 step
        expect(a.neighbour).toBe(b.id);
      }
    }
    expect(changes).toBeGreaterThan(3);
  });
});

/** Largest angle between a texel and its right / lower neighbour, inside the map and across its wrap. */
function neighbourAngles(field: NormalField): { inside: number[]; wrap: number[] } {
  const { width, height, normals: n } = field;
  const inside: number[] = [],
    wrap: number[] = [];
  const angle = (a: number, b: number) => angleBetween(n[3 * a], n[3 * a + 1], n[3 * a + 2], n[3 * b], n[3 * b + 1], n[3 * b + 2]);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = y * width + x;
      (x === width - 1 ? wrap : inside).push(angle(i, y * width + ((x + 1) % width)));
      (y === height - 1 ? wrap : inside).push(angle(i, ((y + 1) % height) * width + x));
    }
  }
  return { inside, wrap };
}

const largest = (values: number[]) => values.reduce((a, b) => Math.max(a, b), -Infinity);
const percentile = (values: number[], p: number) => [...values].sort((a, b) => a - b)[Math.floor(p * (values.length - 1))];

describe.each([
  ['tiles', () => tilesMap(256)],
  ['rock', () => rockMap(256)],
] as Array<[string, () => BakedMap]>)('the %s map (made at 256 for speed)', (name, make) => {
  const map = make();
  const { normals } = map.normals;
  const size = map.normals.width;

  it('is deterministic', () => {
    const again = make();
    expect(Buffer.compare(Buffer.from(again.normals.normals.buffer), Buffer.from(normals.buffer))).toBe(0);
    expect(Buffer.compare(Buffer.from(again.colour), Buffer.from(map.colour))).toBe(0);
  });

  it('is made of unit normals facing out of the surface', () => {
    let worstLength = 0,
      lowestZ = 1;
    for (let i = 0; i < size * size; i++) {
      worstLength = Math.max(worstLength, Math.abs(Math.hypot(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]) - 1));
      lowestZ = Math.min(lowestZ, normals[3 * i + 2]);
    }
    expect(worstLength).toBeLessThan(1e-6);
    expect(lowestZ).toBeGreaterThan(0);
  });

  it('tiles seamlessly: across the wrap, neighbours differ no more than neighbours inside do, and heights join', () => {
    // (The tiles map's edge runs along panel seams, so its wrap is all bevel: only the maximum compares.)
    const { inside, wrap } = neighbourAngles(map.normals);
    expect(largest(wrap)).toBeLessThanOrEqual(largest(inside));
    // The height is continuous, so a step across the wrap would be a seam.
    let insideStep = 0,
      wrapStep = 0;
    const h = map.height;
    for (let y = 0; y < size; y++) {
      for (let x = 0; x < size; x++) {
        const right = Math.abs(h[y * size + ((x + 1) % size)] - h[y * size + x]);
        const down = Math.abs(h[((y + 1) % size) * size + x] - h[y * size + x]);
        if (x === size - 1) wrapStep = Math.max(wrapStep, right);
        else insideStep = Math.max(insideStep, right);
        if (y === size - 1) wrapStep = Math.max(wrapStep, down);
        else insideStep = Math.max(insideStep, down);
      }
    }
    expect(wrapStep).toBeLessThanOrEqual(insideStep);
  });

  it('its normals lean the way its height climbs: red against ∂h/∂x, green with ∂h/∂row (up is +v)', () => {
    // Correlate each normal with central differences of the texels' heights.
    let sxx = 0,
      sx = 0,
      syy = 0,
      sy = 0;
    const h = map.height;
    for (let y = 0; y < size; y++) {
      for (let x = 0; x < size; x++) {
        const dx = (h[y * size + ((x + 1) % size)] - h[y * size + ((x + size - 1) % size)]) / 2;
        const drow = (h[((y + 1) % size) * size + x] - h[((y + size - 1) % size) * size + x]) / 2;
        const i = 3 * (y * size + x);
        sx += -dx * normals[i];
        sxx += Math.abs(dx * normals[i]);
        sy += drow * normals[i + 1];
        syy += Math.abs(drow * normals[i + 1]);
      }
    }
    expect(sx / sxx).toBeGreaterThan(0.9);
    expect(sy / syy).toBeGreaterThan(0.9);
  });

  it('has a colour texture: opaque sRGB with visible variation', () => {
    let sum = 0,
      squares = 0;
    for (let i = 0; i < size * size; i++) {
      if (map.colour[4 * i + 3] !== 255) throw new Error(`texel ${i} is not opaque`);
      sum += map.colour[4 * i + 1];
      squares += map.colour[4 * i + 1] ** 2;
    }
    const mean = sum / (size * size);
    expect(Math.sqrt(squares / (size * size) - mean * mean)).toBeGreaterThan(5);
  });

  it(`has the detail it is for: ${name === 'tiles' ? 'sharp creases beside flat areas' : 'fine relief everywhere'}`, () => {
    // Against the wavy map at the same size, whose normals turn smoothly (a few degrees at most
    // from texel to texel).
    const { inside } = neighbourAngles(map.normals);
    const wavy = neighbourAngles(wavyNormals(size, size)).inside;
    if (name === 'tiles') {
      expect(percentile(inside, 0.999)).toBeGreaterThan(Math.max(20, 4 * percentile(wavy, 0.999))); // bevels and rivet rims
      expect(percentile(inside, 0.5)).toBeLessThan(percentile(wavy, 0.5) / 2); // flat panel tops
    } else {
      expect(percentile(inside, 0.5)).toBeGreaterThan(3 * percentile(wavy, 0.5)); // grain everywhere
      let tilt = 0;
      for (let i = 0; i < size * size; i++) tilt += Math.acos(normals[3 * i + 2]) * DEG;
      expect(tilt / (size * size)).toBeGreaterThan(8);
    }
  });
});

describe('the tiles layout', () => {
  it('covers the map with panels exactly once and puts rivet heads on them', () => {
    const { panels } = tilesSurface(512);
    const area = panels.reduce((sum, p) => sum + (p.x1 - p.x0) * (p.y1 - p.y0), 0);
    expect(area).toBe(512 * 512);
    expect(panels.reduce((sum, p) => sum + p.rivets.length, 0)).toBeGreaterThan(40);
  });

  it('a rivet head bulges: green up above its centre, red right of it', () => {
    const size = 512;
    const map = tilesMap(size, { colour: false });
    const { panels } = tilesSurface(size);
    const [cx, cy] = panels[0].rivets[0];
    const at = (x: number, y: number) => 3 * (Math.floor(y) * size + Math.floor(x));
    const n = map.normals.normals;
    expect(n[at(cx, cy - 3) + 1]).toBeGreaterThan(0.2); // above the centre: leans up the picture
    expect(n[at(cx, cy + 3) + 1]).toBeLessThan(-0.2);
    expect(n[at(cx + 3, cy)]).toBeGreaterThan(0.2); // right of it: leans right
    expect(n[at(cx - 3, cy)]).toBeLessThan(-0.2);
  });
});

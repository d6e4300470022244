/**
 * Harder normal maps than the wavy one, for the encoder benchmark and tests: each stresses a
 * different weakness of block compression.
 * - `bumps`: hemispherical bumps with sharp rims: steep normals next to flat ones in one block;
 * - `noise`: high-frequency value noise: every block holds many directions;
 * - `grazing`: a steep wave whose normals lean 60–85° from the surface normal, where rebuilding
 *   z from x and y magnifies every error.
 */
import type { NormalField } from '../texture/normals/normal-map';
import { seededRandom } from './stone';
import { wavyNormals } from './wavy';

export type TestMapName = 'wavy' | 'bumps' | 'noise' | 'grazing';

function fieldFromHeight(size: number, height: (x: number, y: number) => number, strength: number): NormalField {
  const normals = new Float32Array(size * size * 3);
  const h = (x: number, y: number) => height(((x % size) + size) % size, ((y % size) + size) % size);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      // Central differences; rows go down the picture, so +v (up) is −y.
      const dx = (h(x + 1, y) - h(x - 1, y)) / 2;
      const dv = (h(x, y - 1) - h(x, y + 1)) / 2;
      const nx = -strength * dx,
        ny = -strength * dv;
      const length = Math.hypot(nx, ny, 1);
      const i = 3 * (y * size + x);
      normals[i] = nx / length;
      normals[i + 1] = ny / length;
      normals[i + 2] = 1 / length;
    }
  }
  return { width: size, height: size, normals };
}

function bumps(size: number): NormalField {
  const random = seededRandom(11);
  const centres = Array.from({ length: 24 }, () => [random() * size, random() * size, (0.04 + random() * 0.08) * size]);
  return fieldFromHeight(
    size,
    (x, y) => {
      let top = 0;
      for (const [cx, cy, r] of centres) {
        const d2 = (x - cx) ** 2 + (y - cy) ** 2;
        if (d2 < r * r) top = Math.max(top, Math.sqrt(r * r - d2));
      }
      return top;
    },
    0.9,
  );
}

function noise(size: number): NormalField {
  const random = seededRandom(5);
  const heights = Float64Array.from({ length: size * size }, random);
  return fieldFromHeight(size, (x, y) => heights[y * size + x], 0.35);
}

function grazing(size: number): NormalField {
  const normals = new Float32Array(size * size * 3);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      // Tilt between 60° and 85°, its direction turning slowly across the map.
      const tilt = ((60 + 25 * (0.5 + 0.5 * Math.sin((2 * Math.PI * 3 * x) / size))) * Math.PI) / 180;
      const turn = (2 * Math.PI * (x + 2 * y)) / size;
      const i = 3 * (y * size + x);
      normals[i] = Math.sin(tilt) * Math.cos(turn);
      normals[i + 1] = Math.sin(tilt) * Math.sin(turn);
      normals[i + 2] = Math.cos(tilt);
    }
  }
  return { width: size, height: size, normals };
}

export function testMap(name: TestMapName, size = 256): NormalField {
  switch (name) {
    case 'wavy':
      return wavyNormals(size, size);
    case 'bumps':
      return bumps(size);
    case 'noise':
      return noise(size);
    case 'grazing':
      return grazing(size);
  }
}

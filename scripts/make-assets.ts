/**
 * `npm run assets`: makes every file the lesson loads, into public/assets/.
 * Deterministic: running it again gives the same bytes (tests/unit/assets.test.ts checks).
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { ASSETS } from '../src/assets/manifest';
import { stoneTiles } from '../src/assets/stone';
import { wavyNormals } from '../src/assets/wavy';
import { writeDDS } from '../src/texture/dds';
import { encodeNormalMap } from '../src/texture/normal-formats';
import { encodeNormalsRGBA8 } from '../src/texture/normal-map';

export const ASSET_DIR = join(dirname(fileURLToPath(import.meta.url)), '..', 'public', 'assets');

function png(rgba: Uint8Array, width: number, height: number): Uint8Array {
  const image = new PNG({ width, height, colorType: 6 });
  image.data = Buffer.from(rgba);
  return PNG.sync.write(image, { colorType: 6, deflateLevel: 9 });
}

/** Every asset file, by name, as bytes. */
export function buildAssetFiles(): Map<string, Uint8Array> {
  const normals = wavyNormals(512, 512);
  return new Map([
    [ASSETS.normalSource, png(encodeNormalsRGBA8(normals), 512, 512)],
    [ASSETS.colour, png(stoneTiles(512), 512, 512)],
    [ASSETS.normalBC1, writeDDS(encodeNormalMap(normals, { format: 'bc1', quality: 'high' }))],
    [ASSETS.normalBC1XY, writeDDS(encodeNormalMap(normals, { format: 'bc1-xy', quality: 'high' }))],
  ]);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  mkdirSync(ASSET_DIR, { recursive: true });
  const started = performance.now();
  for (const [name, bytes] of buildAssetFiles()) {
    writeFileSync(join(ASSET_DIR, name), bytes);
    console.log(`${name.padEnd(20)} ${String(bytes.byteLength).padStart(8)} bytes`);
  }
  console.log(`done in ${((performance.now() - started) / 1000).toFixed(1)} s`);
}

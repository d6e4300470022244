/**
 * The shipped figures equal a fresh measurement: the workbench's own analyseVariant, given each
 * committed texture file (for RGBA8, which ships none, encoding it: milliseconds) and the map's
 * source normals; each error picture's pixels equal the fresh errorImage exactly.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { ASSET_DIR } from '../../../scripts/make-assets';
import { builtInNormals } from '../../../src/assets/built-in';
import { figuresToJSON, readFigures } from '../../../src/assets/figures';
import { BUILT_IN_MAPS, SHIPPED_QUALITY } from '../../../src/assets/manifest';
import { ERROR_RAMP_TOP_DEGREES } from '../../../src/texture/normals/error-ramp';
import type { ErrorStats, TiltBand } from '../../../src/texture/normals/normal-error';
import { NORMAL_FORMAT_NAMES } from '../../../src/texture/normal-codec';
import { readTextureFile } from '../../../src/texture/containers/texture-file';
import { analyseVariant } from '../../../src/workbench/analyse';
import { astcencPath, decodeASTCLevel0 } from '../../../scripts/lib/astcenc';

const committed = (name: string) => new Uint8Array(readFileSync(join(ASSET_DIR, name)));
const TOLERANCE = 1e-9;

function expectStatsClose(actual: ErrorStats, expected: ErrorStats): void {
  expect(actual.texels).toBe(expected.texels);
  for (const key of ['mean', 'rms', 'p99', 'max'] as const) expect(Math.abs(actual[key] - expected[key])).toBeLessThanOrEqual(TOLERANCE);
}

function expectBandsClose(actual: TiltBand[], expected: TiltBand[]): void {
  expect(actual.map(({ from, to, texels }) => [from, to, texels])).toEqual(expected.map(({ from, to, texels }) => [from, to, texels]));
  actual.forEach((band, i) => {
    if (band.texels === 0) expect(Number.isNaN(band.mean) && Number.isNaN(expected[i].mean)).toBe(true);
    else expect(Math.abs(band.mean - expected[i].mean)).toBeLessThanOrEqual(TOLERANCE);
  });
}

describe.each(BUILT_IN_MAPS.map((map) => [map.id, map] as const))('the %s map’s shipped figures', (_, map) => {
  const text = new TextDecoder().decode(committed(map.figures));
  const figures = readFigures(JSON.parse(text), { map: map.id });
  const source = builtInNormals(map.id, map.width);

  it('are a valid figures file of this map, at the shipped effort, in canonical form', () => {
    expect(figures).toMatchObject({
      map: map.id,
      width: map.width,
      height: map.height,
      quality: SHIPPED_QUALITY,
      errorRampTopDegrees: ERROR_RAMP_TOP_DEGREES,
    });
    expect(Object.keys(figures.variants).sort()).toEqual([...NORMAL_FORMAT_NAMES].sort());
    expect(figuresToJSON(figures)).toBe(text);
  });

  it.each(NORMAL_FORMAT_NAMES)('%s: the statistics, the tilt table and the error picture equal a fresh measurement', (format) => {
    // ASTC is measured on astcenc's own decode (the lesson has no CPU decoder for it): that needs astcenc here.
    if (format === 'astc' && !astcencPath())
      return void console.warn('astcenc is not installed: the ASTC figures are not measured again (apt-get install astcenc).');
    const variant = figures.variants[format]!;
    expect(variant).toMatchObject({ format, quality: SHIPPED_QUALITY, encodeMs: null, errorImage: map.errorImage[format] });
    const name = map.textures[format];
    const given = name ? committed(name) : undefined;
    const decoded = format === 'astc' ? decodeASTCLevel0(readTextureFile(given!)) : undefined;
    const fresh = analyseVariant(source, format, { quality: SHIPPED_QUALITY, given, decoded });
    expectStatsClose(variant.stats, fresh.stats);
    expectBandsClose(variant.byTilt, fresh.byTilt);
    const picture = PNG.sync.read(Buffer.from(committed(variant.errorImage)));
    expect([picture.width, picture.height]).toEqual([map.width, map.height]);
    expect(Buffer.compare(picture.data, Buffer.from(fresh.errorImage))).toBe(0);
  });
});

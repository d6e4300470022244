/**
 * A figures file reads back what was written, and anything else (another map, an unknown format, a
 * mutated file) is refused with FiguresError saying where.
 */
import { describe, expect, it } from 'vitest';
import { seededRandom } from '../../../src/assets/stone';
import { figuresToJSON, FiguresError, readFigures, type MapFigures } from '../../../src/assets/figures';
import { TILT_BANDS } from '../../../src/texture/normals/normal-error';

/** A small valid file: a 4×4 map, two formats, one tilt band empty. */
function valid(): MapFigures {
  const byTilt = TILT_BANDS.map(([from, to], i) => ({
    from,
    to: Math.min(90, to),
    texels: i === 4 ? 0 : 4,
    mean: i === 4 ? NaN : 0.5 + i / 10,
  }));
  const stats = { mean: 0.62, rms: 0.7, p99: 1.2, max: 1.25, texels: 16 };
  return {
    map: 'tiles',
    width: 4,
    height: 4,
    quality: 'high',
    errorRampTopDegrees: 3,
    variants: {
      bc1: { format: 'bc1', quality: 'high', stats, byTilt, errorImage: 'tiles-bc1-error.png', encodeMs: null },
      bc5: {
        format: 'bc5',
        quality: 'high',
        stats: { ...stats, mean: 0.1, rms: 0.12 },
        byTilt,
        errorImage: 'tiles-bc5-error.png',
        encodeMs: null,
      },
    },
  };
}

type Json = null | boolean | number | string | Json[] | { [key: string]: Json };
type JsonObject = { [key: string]: Json };

const parsed = () => JSON.parse(figuresToJSON(valid())) as JsonObject;

/** The object at a dotted path in the file ("formats.bc1.stats"); list items by index. */
function at(file: JsonObject, path: string): JsonObject {
  let node: Json = file;
  for (const key of path.split('.')) node = (node as JsonObject)[key];
  return node as JsonObject;
}

function rejects(change: (file: JsonObject) => Json | void, message: RegExp): void {
  const file = parsed();
  const replaced = change(file);
  const input = replaced === undefined ? file : replaced;
  expect(() => readFigures(input)).toThrow(FiguresError);
  expect(() => readFigures(input)).toThrow(message);
}

describe('readFigures', () => {
  it('reads back what figuresToJSON wrote, an empty band’s mean as NaN', () => {
    const figures = readFigures(parsed(), { map: 'tiles' });
    expect(figures).toEqual(valid());
    expect(Number.isNaN(figures.variants.bc1!.byTilt[4].mean)).toBe(true);
    expect(at(parsed(), 'formats.bc1.byTilt.4').mean).toBeNull();
    expect(figuresToJSON(figures)).toBe(figuresToJSON(valid()));
  });

  it('rejects what is not a figures file, saying where', () => {
    for (const value of [null, 3, 'text', [], undefined]) expect(() => readFigures(value)).toThrow(FiguresError);
    rejects((f) => {
      f.kind = 'something/else';
    }, /kind/);
    rejects((f) => {
      f.version = 2;
    }, /version/);
    rejects((f) => {
      f.map = 'marble';
    }, /map should be one of wavy, tiles, rock/);
    rejects((f) => {
      f.width = 4.5;
    }, /width/);
    rejects((f) => {
      f.width = 0;
    }, /width/);
    rejects((f) => {
      f.quality = 'best';
    }, /quality/);
    rejects((f) => {
      f.errorRampTopDegrees = 0;
    }, /errorRampTopDegrees/);
    rejects((f) => {
      f.formats = [];
    }, /formats should be an object/);
  });

  it('rejects a file of another map than the one asked for', () => {
    expect(() => readFigures(parsed(), { map: 'rock' })).toThrow(/map should be "rock", not "tiles"/);
  });

  it('rejects unknown formats and malformed entries', () => {
    rejects((f) => {
      at(f, 'formats').bc9 = at(f, 'formats.bc1');
    }, /formats\.bc9: the format/);
    rejects((f) => JSON.parse(JSON.stringify(f).replace('"bc1":', '"__proto__":')) as Json, /__proto__/);
    rejects((f) => {
      at(f, 'formats.bc1.stats').mean = -1;
    }, /formats\.bc1\.stats\.mean/);
    rejects((f) => {
      at(f, 'formats.bc1.stats').rms = '0.7';
    }, /formats\.bc1\.stats\.rms/);
    rejects((f) => {
      delete at(f, 'formats.bc1.stats').p99;
    }, /formats\.bc1\.stats\.p99/);
    rejects((f) => {
      at(f, 'formats.bc1.stats').texels = 15;
    }, /texels should be width × height = 16/);
    rejects((f) => {
      at(f, 'formats.bc1.stats').max = 0.1;
    }, /mean ≤ rms ≤ max/);
    rejects((f) => {
      (at(f, 'formats.bc1').byTilt as Json[]).pop();
    }, /byTilt should be a list of 5/);
    rejects((f) => {
      at(f, 'formats.bc1.byTilt.1').from = 10;
    }, /byTilt\[1\] should be the band from 15° to 30°/);
    rejects((f) => {
      at(f, 'formats.bc1.byTilt.0').mean = null;
    }, /byTilt\[0\]\.mean/);
    rejects((f) => {
      at(f, 'formats.bc1.byTilt.4').mean = 0;
    }, /should be null for a band with no texels/);
    rejects((f) => {
      at(f, 'formats.bc1.byTilt.0').texels = 17;
    }, /byTilt\[0\]\.texels/);
    rejects((f) => {
      at(f, 'formats.bc1.byTilt.0').texels = 10;
    }, /at most the map's 16 texels, not 22/);
    rejects((f) => {
      at(f, 'formats.bc1').encodeMs = 12.5;
    }, /encodeMs should be null/);
    rejects((f) => {
      at(f, 'formats.bc1').quality = 'fast';
    }, /should be the file's quality, high/);
    for (const name of ['../secret.png', 'a/b.png', 'x.svg', 'https://example.com/x.png', '', 'UPPER.png']) {
      rejects((f) => {
        at(f, 'formats.bc1').errorImage = name;
      }, /errorImage should be a plain \.png file name/);
    }
  });

  it('gives only FiguresError for 3000 seeded mutations of a valid file', () => {
    const random = seededRandom(2026);
    const values: Json[] = [null, -1, 0, 1e308, 'x', true, [], {}, 0.5, 16, 'high', 'bc1'];
    const pick = <T>(list: readonly T[]) => list[Math.floor(random() * list.length)];
    let accepted = 0;
    for (let n = 0; n < 3000; n++) {
      const file = parsed();
      // Walk to a random object inside the file and replace or delete one of its fields.
      let node: JsonObject = file;
      for (let depth = 0; depth < 4; depth++) {
        const next: Json = node[pick(Object.keys(node))];
        if (typeof next !== 'object' || next === null || random() < 0.25) break;
        node = next as JsonObject;
      }
      const key = pick(Object.keys(node));
      if (random() < 0.2) delete node[key];
      else node[key] = pick(values);
      try {
        readFigures(file);
        accepted++;
      } catch (error) {
        expect(error).toBeInstanceOf(FiguresError);
      }
    }
    // Some mutations are harmless (a mean changed to another valid mean); most are not.
    expect(accepted).toBeLessThan(1500);
  });
});

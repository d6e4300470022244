/**
 * The built-in maps' generators, by id: the exact normals `npm run assets` encodes and measures
 * against, so a Worker asked for another effort (or the page, for RGBA8) can make the same input
 * again. Pure and deterministic; 512 × 512 normals take about 0.04 s (wavy), 0.85 s (tiles) and
 * 1 s (rock) of CPU time in Node on the project's (busy) 2-core machine.
 */
import type { NormalField } from '../texture/normals/normal-map';
import type { BuiltInMapId } from './manifest';
import { rockMap } from './rock';
import { stoneTiles } from './stone';
import { tilesMap } from './tiles';
import { wavyNormals } from './wavy';

/** The source normals of a built-in map, size × size (the shipped files are 512). */
export function builtInNormals(id: BuiltInMapId, size = 512): NormalField {
  switch (id) {
    case 'wavy':
      return wavyNormals(size, size);
    case 'tiles':
      return tilesMap(size, { colour: false }).normals;
    case 'rock':
      return rockMap(size, { colour: false }).normals;
  }
}

/** A built-in map's normals and its colour texture (sRGB RGBA8, rows top first), made together. */
export function builtInMapImages(id: BuiltInMapId, size = 512): { normals: NormalField; colour: Uint8Array } {
  switch (id) {
    case 'wavy':
      return { normals: wavyNormals(size, size), colour: stoneTiles(size) };
    case 'tiles':
      return tilesMap(size);
    case 'rock':
      return rockMap(size);
  }
}

/**
 * What the service worker installs with the page (src/offline/first-view.ts) is exactly what
 * step 1, the lesson address's opening view, needs: its code, its texts and its map's colour and
 * figures, and no other map, format, error picture or lazy chunk.
 */
import { describe, expect, it } from 'vitest';
import { builtInMapById } from '../../../src/assets/manifest';
import { FIRST_STEP } from '../../../src/exercise/resume';
import { openingOf, stepById } from '../../../src/lesson/steps';
import { FIRST_VIEW_MAP, isFirstView, OPENING_ASSETS } from '../../../src/offline/first-view';
import { fileKey, stillToFetch } from '../../../src/offline/lesson-files';
import { planDifference, planPasses } from '../../../src/scene/scene';

describe('what the service worker installs with the page', () => {
  it('is what step 1, the address’s opening view, fetches: its map’s colour and figures, no normal map, no error picture', () => {
    const opening = openingOf(stepById(FIRST_STEP)!);
    expect(opening.map).toBe(FIRST_VIEW_MAP);
    const map = builtInMapById(opening.map);
    const passes = planPasses({ effects: opening.effects, maps: opening.maps });
    const fetched = [map.colour, map.figures];
    for (const pass of passes) {
      if (pass.format && pass.reads.normalMap && map.textures[pass.format]) fetched.push(map.textures[pass.format]!);
      if (pass.format && pass.reads.errorImage) fetched.push(map.errorImage[pass.format]);
    }
    expect(planDifference({ effects: opening.effects, maps: opening.maps })).toBeNull();
    expect([...OPENING_ASSETS].sort()).toEqual(fetched.sort());
  });

  it('holds the code and texts of the first view, and no other map, format, error picture, three.js or cost panel', () => {
    for (const path of [
      'index.html',
      'assets/index-Cli1GQUG.js',
      'assets/index-By_fbaKm.css',
      'assets/en-DrpRaDMJ.js',
      'assets/es-exiUkKWH.js',
      'assets/editor-xuij-xni.js',
      'assets/stone-color.png',
      'assets/wavy-figures.json',
    ]) {
      expect(isFirstView(path), path).toBe(true);
    }
    for (const path of [
      'assets/wavy-bc1.dds',
      'assets/wavy-bc1-error.png',
      'assets/tiles-color.png',
      'assets/rock-figures.json',
      'assets/three.core-D8HyZo6y.js',
      'assets/run-CP0Vl70e.js',
      'assets/cost-DJ43J1kv.js',
      'assets/encode-worker-S0bikdpd.js',
      'assets/index-Cli1GQUG.js.map',
    ]) {
      expect(isFirstView(path), path).toBe(false);
    }
  });

  it('keeps each file under its revision, and counts what is still to fetch', () => {
    const base = 'https://example.org/lab/sw.js';
    expect(fileKey({ url: 'assets/wavy-bc1.dds', revision: 'abc' }, base)).toBe(
      'https://example.org/lab/assets/wavy-bc1.dds?__revision=abc',
    );
    expect(fileKey({ url: 'assets/index-Cli1GQUG.js', revision: null }, base)).toBe('https://example.org/lab/assets/index-Cli1GQUG.js');
    const files = [
      { url: 'a', key: 'a', bytes: 10, cached: true },
      { url: 'b', key: 'b', bytes: 32, cached: false },
      { url: 'c', key: 'c', bytes: 5, cached: false },
    ];
    expect(stillToFetch(files)).toEqual({ files: [files[1], files[2]], bytes: 37 });
  });
});

/**
 * Step 6's text quotes the shipped figures (public/assets/<map>-figures.json, made by `npm run
 * assets`): every figure it gives equals the file's to the decimals it shows, every band it says
 * Z-stripping wins in is one where the file's Z-stripped mean is lower (and higher where it says
 * it loses), and both languages print every figure. Remaking the assets with other numbers fails
 * this test until the text is made true again.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ASSET_DIR } from '../../../scripts/make-assets';
import { readFigures } from '../../../src/assets/figures';
import { builtInMapById } from '../../../src/assets/manifest';
import { num } from '../../../src/i18n/i18n';
import { stepById, Z_STRIPPING_FIGURES } from '../../../src/lesson/steps';

const figures = Z_STRIPPING_FIGURES;
const file = readFigures(JSON.parse(readFileSync(join(ASSET_DIR, builtInMapById(figures.map).figures), 'utf8')), { map: figures.map });
const bc1 = file.variants.bc1!;
const stripped = file.variants['bc1-xy']!;

/** A figure shown to `digits` decimals is the shipped one rounded there: within half a unit of its last decimal. */
function expectShown(claimed: number, shipped: number, digits: number): void {
  expect(Math.abs(claimed - shipped)).toBeLessThanOrEqual(0.5 * 10 ** -digits + 1e-12);
}

function band(from: number, to: number) {
  const i = bc1.byTilt.findIndex((b) => b.from === from && b.to === to);
  expect(i, `a tilt band from ${from}° to ${to}°`).toBeGreaterThanOrEqual(0);
  return { bc1: bc1.byTilt[i].mean, stripped: stripped.byTilt[i].mean, texels: bc1.byTilt[i].texels };
}

describe('step 6 quotes the shipped figures', () => {
  it('each band’s means, to 2 decimals, and which way each band goes', () => {
    for (const claim of figures.wins) {
      const shipped = band(claim.from, claim.to);
      expectShown(claim.bc1, shipped.bc1, 2);
      expectShown(claim.stripped, shipped.stripped, 2);
      expect(shipped.stripped, `Z-stripping wins from ${claim.from}° to ${claim.to}°`).toBeLessThan(shipped.bc1);
    }
    for (const claim of figures.loses) {
      const shipped = band(claim.from, claim.to);
      expectShown(claim.bc1, shipped.bc1, 2);
      expectShown(claim.stripped, shipped.stripped, 2);
      expect(shipped.stripped, `Z-stripping loses from ${claim.from}° to ${claim.to}°`).toBeGreaterThan(shipped.bc1);
    }
  });

  it('leaves out no band that holds texels', () => {
    const quoted = new Set([...figures.wins, ...figures.loses].map((b) => `${b.from}-${b.to}`));
    const held = bc1.byTilt.filter((b) => b.texels > 0).map((b) => `${b.from}-${b.to}`);
    expect([...quoted].sort()).toEqual(held.sort());
  });

  it('the whole map’s mean to 2 decimals and its worst texel to 1', () => {
    expectShown(figures.mean.bc1, bc1.stats.mean, 2);
    expectShown(figures.mean.stripped, stripped.stats.mean, 2);
    expectShown(figures.max.bc1, bc1.stats.max, 1);
    expectShown(figures.max.stripped, stripped.stats.max, 1);
  });

  it('prints every figure in both languages, as each writes its decimals', () => {
    const step = stepById('z-stripped')!;
    expect(step.map).toBe(figures.map);
    for (const lang of ['es', 'en'] as const) {
      const body = step.text[lang].body;
      for (const b of [...figures.wins, ...figures.loses]) {
        expect(body).toContain(`${num(b.bc1, 2, lang)}° → ${num(b.stripped, 2, lang)}°`);
      }
      expect(body).toContain(`${num(figures.mean.bc1, 2, lang)}° → ${num(figures.mean.stripped, 2, lang)}°`);
      expect(body).toContain(`${num(figures.max.bc1, 1, lang)}° → ${num(figures.max.stripped, 1, lang)}°`);
      expect(body).toContain(builtInMapById(figures.map).label[lang]);
    }
    expect(step.text.es.body).toContain('0,84°'); // a decimal comma in Spanish
  });
});

/**
 * A distant highlight, measured against its supersampled truth (src/measure/highlight-aliasing.ts,
 * DISTANT_HIGHLIGHT, which `npm run bench` measures too): the wavy map at shininess 256 on a cube
 * about 26 pixels wide (a 64 × 64 frame, the camera 7.5 half-sizes away), the camera turning from
 * −6° to +6° in steps of 2° with the light just above it, lighting only (grey albedo: only the
 * normals vary), over the uncompressed map, DXT1 and BC5. The truth: the same poses 16 × 16 times
 * as fine, level 0 of the uncompressed map only, averaged in linear light (at 32 × 32 the figures
 * move by less than 0.05 points).
 *
 * The bound, as a fraction of the truth's mean light over the measured pixels: flicker (how much
 * more a pixel jumps between poses than the truth does) above 25 % with no anti-aliasing and
 * below it with Toksvig, for the uncompressed map and BC5 (SwiftShader: 34 % → 18 % and 36 % →
 * 19 %). DXT1's own block error flickers too (58 % → 35 %): there, and everywhere, Toksvig at
 * least takes 30 % of the flicker away (measured 39–49 %) and the geometric method 25 % (33–43 %).
 * Toksvig's mean error: at most 70 % of the unfiltered one's on the uncompressed map and BC5
 * (measured 60 %, 63 %), 85 % on DXT1 (77 %); the geometric method, which sees only how N changes
 * between pixels, is not claimed to lower it (measured 103 % and 105 %, 86 % on DXT1). The bounds were
 * set after a first measurement, each with a margin of at least 9 % of itself.
 *
 * And the page: the two effects are offered only with the highlight on and only where the page's
 * shader has their code (a lesson step drops them, and a forced level, with a note), and the
 * turntable turns the cube until it is pressed again.
 */
import { expect, test } from '@playwright/test';
import { distantSetup, DISTANT_HIGHLIGHT, HIGHLIGHT_CASES, HIGHLIGHT_FORMATS } from '../../src/measure/highlight-aliasing';
import { AFAR_DISTANCE } from '../../src/lesson/distance';
import { frames, glError, nextFrame, openLesson } from './helpers';

const FLICKER_BOUND = 0.25;

test('Toksvig and the geometric method stop a distant highlight flickering; the page offers them with the highlight, and turns the cube', async ({
  page,
}) => {
  await openLesson(page, `?step=workbench&lang=en&${DISTANT_HIGHLIGHT.query}`);
  const view = await page.evaluate(() => window.normalMapLab!.scene().view);
  const { figures } = await page.evaluate(({ setup, cases }) => window.normalMapLab!.measureHighlight(setup, cases), {
    setup: distantSetup(view),
    cases: HIGHLIGHT_CASES.filter((c) => !c.name.endsWith('/both')),
  });
  const share = (format: string, effect: string, figure: 'flicker' | 'meanError') =>
    figures[`${format}/${effect}`][figure] / figures[`${format}/off`].truthMean;
  for (const format of HIGHLIGHT_FORMATS) {
    // The cube is small: a few hundred pixels wholly covered, the same ones in every case.
    expect(figures[`${format}/off`].pixels).toBeGreaterThan(300);
    expect(figures[`${format}/off`].pixels).toBeLessThan(1500);
    expect(figures[`${format}/toksvig`].pixels).toBe(figures[`${format}/off`].pixels);
    expect(share(format, 'toksvig', 'flicker'), `${format}: Toksvig's flicker`).toBeLessThan(0.7 * share(format, 'off', 'flicker'));
    expect(share(format, 'geometric', 'flicker'), `${format}: the geometric flicker`).toBeLessThan(0.75 * share(format, 'off', 'flicker'));
    const errorBound = format === 'bc1' ? 0.85 : 0.7;
    expect(share(format, 'toksvig', 'meanError'), `${format}: Toksvig's error`).toBeLessThan(
      errorBound * share(format, 'off', 'meanError'),
    );
  }
  for (const format of ['rgba8', 'bc5']) {
    expect(share(format, 'off', 'flicker'), `${format}: the flicker without anti-aliasing`).toBeGreaterThan(FLICKER_BOUND);
    expect(share(format, 'toksvig', 'flicker'), `${format}: the flicker with Toksvig`).toBeLessThan(FLICKER_BOUND);
  }

  // The page: both need the highlight; the turntable moves the yaw and stops when pressed again.
  const toksvigBox = page.locator('#fx-toksvig');
  await expect(toksvigBox).toBeEnabled();
  await page.locator('#fx-specular').uncheck();
  await expect(toksvigBox).toBeDisabled();
  await expect(page.locator('#fx-geometricAA')).toBeDisabled();
  const yaw = () => page.evaluate(() => window.normalMapLab!.scene().view.yaw);
  const before = await yaw();
  const turntable = page.locator('#turntable');
  await turntable.click();
  await expect(turntable).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(yaw).not.toBe(before);
  await turntable.click();
  await expect(turntable).toHaveAttribute('aria-pressed', 'false');
  const stopped = await yaw();
  const drawn = await frames(page);
  await page.locator('#fx-specular').check();
  await nextFrame(page, drawn);
  expect(await yaw()).toBe(stopped);

  // Toksvig on the canvas, DXT1 beside BC5: a frame comes (its kept length made from the RGBA8 map, asked for by the page).
  const lit = await frames(page);
  await toksvigBox.check();
  await nextFrame(page, lit);
  await expect.poll(() => page.evaluate(() => window.normalMapLab!.renderer.isWaiting)).toBe(false);
  expect(await glError(page)).toBe(0);
  // The kept length was made in its Worker (a 4096² map's would be seconds of the page's thread), never on the page.
  expect(await page.evaluate(() => window.normalMapLab!.keptLengths)).toEqual({ worker: 1, page: 0 });

  // The section: its text comes when it opens; "Show me from afar" puts the distant view on and turns it.
  await page.locator('#distance summary').click();
  await expect(page.locator('#distance-text p')).toHaveCount(4);
  await expect(page.locator('#distance-text')).toContainText('Toksvig');
  await page.locator('#distance-show').click();
  await expect(turntable).toHaveAttribute('aria-pressed', 'true');
  const afar = await page.evaluate(() => window.normalMapLab!.scene());
  expect(afar.view.distance).toBe(AFAR_DISTANCE);
  expect(afar).toMatchObject({ shininess: 256, effects: { specular: true, toksvig: false } });
  await turntable.click();

  // A lesson step's shader has no code for them: a link's Toksvig and forced level are dropped, the controls say why.
  await openLesson(page, '?step=z-stripped&lang=en&fx=diffuse,normalMap,specular,toksvig&lv=L3,auto');
  await expect(page.locator('#lab-only-effects')).toBeVisible();
  await expect(page.locator('#fx-toksvig')).toBeDisabled();
  await expect(page.locator('#level-left')).toBeDisabled();
  await expect.poll(() => page.evaluate(() => window.normalMapLab!.scene().effects.toksvig)).toBe(false);
  expect(await page.evaluate(() => window.normalMapLab!.scene().level)).toBeUndefined();
  await expect(page.locator('#editor-messages')).not.toContainText('tex_normalLength');
  await expect(page.locator('#editor-messages')).not.toContainText('u_level');
});

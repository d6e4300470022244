/**
 * Each side's mip level, one page: a forced level draws that level of the map (the texel debug
 * channel against the CPU's decode of that level of the shipped DDS), a bias moves the level
 * the GPU samples, the link keeps both sides' choices, and the camera goes far enough back for
 * the cube to cover only a few dozen pixels; anisotropic filtering is offered where the context has
 * EXT_texture_filter_anisotropic (SwiftShader does, up to 16×) and changes a face seen at a grazing angle.
 *
 * Where the expected values come from: wavy-bc1.dds (512², 10 levels, rows top first, turned
 * over on upload) decoded by the lab's BC1 decoder (src/texture/codecs/bc1); the texel channel shows normalize(rgb × 2 − 1)
 * × 0.5 + 0.5 (shaders/cube.frag). The front face, seen front on (yaw 0, pitch 0), has u along +X
 * and v along +Y across x, y ∈ [−1, 1] (src/mesh/cube.ts); pixels are found by projecting world
 * points with the scene's own camera, as tests/e2e/debug-channels.spec.ts does.
 *
 * Tolerance: 3 of 255 levels, against the CPU's bilinear sample of level k at the pixel centre's exact
 * (u, v) (the pixel's ray met with the face): BC1's interpolated palette entries are rounded
 * differently by different decoders (a level or so a channel), and the GPU's filter weights have
 * few fractional bits; SwiftShader lands within 0.5. Only pixels where levels k − 1 and k + 1
 * differ from level k by more than twice that are used, so the comparison tells levels apart.
 * A bias of +4 is compared with the level the GPU's own choice plus 4 rounds to, over the face:
 * within 3 levels on average, and 4 times closer to it than to the GPU's own choice.
 */
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { mat4, vec4 } from 'gl-matrix';
import { viewProjection } from '../../src/scene/camera';
import type { View } from '../../src/scene/scene';
import { readDDS } from '../../src/texture/containers/dds';
import { decodeBC1 } from '../../src/texture/codecs/bc1/bc1';
import { frames, nextFrame, openLesson } from './helpers';

const TOLERANCE = 3;
const LEVEL = 3;

const dds = readDDS(new Uint8Array(readFileSync('public/assets/wavy-bc1.dds')));
const decoded = dds.levels.map((level) => ({ size: level.width, rgba: decodeBC1(level.data, level.width, level.height) }));

/** A level's RGB at (u, v), v up, filtered as the GPU does (bilinear between texel centres, edges clamped). */
function sampled(level: number, u: number, v: number): number[] {
  const { size, rgba } = decoded[level];
  const x = u * size - 0.5;
  const y = (1 - v) * size - 0.5; // rows top first, as the file stores them
  const i0 = Math.floor(x);
  const r0 = Math.floor(y);
  const fx = x - i0;
  const fy = y - r0;
  const texel = (i: number, r: number, c: number) =>
    rgba[4 * (Math.min(size - 1, Math.max(0, r)) * size + Math.min(size - 1, Math.max(0, i))) + c];
  return [0, 1, 2].map(
    (c) =>
      (1 - fy) * ((1 - fx) * texel(i0, r0, c) + fx * texel(i0 + 1, r0, c)) +
      fy * ((1 - fx) * texel(i0, r0 + 1, c) + fx * texel(i0 + 1, r0 + 1, c)),
  );
}

/** What the texel channel shows for a filtered RGB: normalize(rgb × 2 − 1) × 0.5 + 0.5, in levels. */
function shown(rgb: number[]): number[] {
  const n = rgb.map((x) => (x / 255) * 2 - 1);
  const length = Math.hypot(...n);
  return n.map((x) => ((x / length) * 0.5 + 0.5) * 255);
}

const apart = (a: number[], b: number[]) => Math.max(...a.map((x, i) => Math.abs(x - b[i])));
const meanApart = (a: number[], b: number[]) => a.reduce((sum, x, i) => sum + Math.abs(x - b[i]), 0) / a.length;

/** The front face's (u, v) under a drawing-buffer pixel's centre: the pixel's ray met with the plane z = 1. */
function uvUnder(pixel: { x: number; y: number }, view: View, width: number, height: number): { u: number; v: number } {
  const inverse = mat4.invert(mat4.create(), viewProjection(mat4.create(), view, width / height))!;
  const ndc = [((pixel.x + 0.5) / width) * 2 - 1, ((pixel.y + 0.5) / height) * 2 - 1];
  const [near, far] = [-1, 1].map((z) => {
    const p = vec4.transformMat4(vec4.create(), [ndc[0], ndc[1], z, 1], inverse);
    return [p[0] / p[3], p[1] / p[3], p[2] / p[3]];
  });
  const t = (1 - near[2]) / (far[2] - near[2]);
  return { u: (near[0] + t * (far[0] - near[0]) + 1) / 2, v: (near[1] + t * (far[1] - near[1]) + 1) / 2 };
}

function pixelOf(world: [number, number, number], view: View, width: number, height: number): { x: number; y: number } {
  const clip = vec4.transformMat4(vec4.create(), [...world, 1], viewProjection(mat4.create(), view, width / height));
  return { x: Math.floor(((clip[0] / clip[3]) * 0.5 + 0.5) * width), y: Math.floor(((clip[1] / clip[3]) * 0.5 + 0.5) * height) };
}

/** The canvas's drawing-buffer pixels (RGBA8, rows bottom first), drawn off screen as the canvas draws them (its debug channel too). */
function region(page: Page, rect: { x: number; y: number; width: number; height: number }): Promise<number[]> {
  return page.evaluate(
    (rect) => Array.from(window.normalMapLab!.renderer.offscreen.readRegion(rect, { debug: window.normalMapLab!.scene().debug })),
    rect,
  );
}

async function choose(page: Page, id: string, value: string): Promise<void> {
  const before = await frames(page);
  await page.locator(id).selectOption(value);
  await nextFrame(page, before);
}

test('a forced level draws that level, a bias moves the level sampled, the link keeps them, anisotropic filtering where offered, and the cube can shrink to a few dozen pixels', async ({
  page,
}) => {
  await openLesson(page, '?step=workbench&lang=en&left=bc1&right=none&yaw=0&pitch=0&fx=normalMap,lightingOnly&debug=texel');
  const { view, size } = await page.evaluate(() => {
    const canvas = document.getElementById('view') as HTMLCanvasElement;
    return { view: window.normalMapLab!.scene().view, size: { width: canvas.width, height: canvas.height } };
  });
  const at = (u: number, v: number) => pixelOf([u * 2 - 1, v * 2 - 1, 1], view, size.width, size.height);
  const faceWidth = at(1, 0.5).x - at(0, 0.5).x;

  // The built-in 512² map has levels 0…9: the menu greys level 10, which it does not have.
  await expect(page.locator('#level-left option[value="L10"]')).toBeDisabled();
  await expect(page.locator('#level-left option[value="L9"]')).toBeEnabled();
  // Level 4 forced on both sides (one pass: the same choice does not split the view).
  await choose(page, '#level-left', `L${LEVEL}`);
  await choose(page, '#level-right', `L${LEVEL}`);
  await expect(page.locator('#divider')).toBeHidden();
  await expect.poll(() => page.evaluate(() => location.search)).toContain(`lv=L${LEVEL},L${LEVEL}`);
  // Pixels over the face where level k tells itself from levels k − 1 and k + 1 by more than twice the tolerance.
  const points: Array<{ pixel: { x: number; y: number }; expected: number[] }> = [];
  const step = Math.max(1, Math.floor(faceWidth / 40));
  for (let y = at(0.5, 0.05).y; y < at(0.5, 0.95).y && points.length < 8; y += step) {
    for (let x = at(0.05, 0.5).x; x < at(0.95, 0.5).x && points.length < 8; x += step) {
      const { u, v } = uvUnder({ x, y }, view, size.width, size.height);
      const expected = shown(sampled(LEVEL, u, v));
      const others = [LEVEL - 1, LEVEL + 1].map((level) => apart(shown(sampled(level, u, v)), expected));
      if (Math.min(...others) > 2 * TOLERANCE) points.push({ pixel: { x, y }, expected });
    }
  }
  expect(points.length, `pixels that tell level ${LEVEL} from levels beside it`).toBeGreaterThanOrEqual(4);
  for (const { pixel, expected } of points) {
    const drawn = (await region(page, { ...pixel, width: 1, height: 1 })).slice(0, 3);
    expect(
      apart(drawn, expected),
      `level ${LEVEL} at (${pixel.x}, ${pixel.y}): ${drawn.join(', ')} against ${expected.map(Math.round).join(', ')}`,
    ).toBeLessThanOrEqual(TOLERANCE);
  }

  // A bias: the face's pixels, as drawn with the GPU's level, +4 levels and forced levels, compared as a whole.
  const face = { x: at(0.1, 0.1).x, y: at(0.1, 0.1).y, width: Math.round(faceWidth * 0.8), height: Math.round(faceWidth * 0.8) };
  const shotOf = async (code: string) => {
    await choose(page, '#level-left', code);
    await choose(page, '#level-right', code);
    return region(page, face);
  };
  const auto = await shotOf('auto');
  const biased = await shotOf('B4');
  // The GPU's own level here is log2(512 / face width) ≈ 1.3: +4 samples around level 5.3.
  const auto0 = Math.log2(512 / faceWidth);
  const near = `L${Math.round(auto0 + 4)}`;
  const forcedNear = await shotOf(near);
  expect(meanApart(biased, auto), 'the bias changes the picture').toBeGreaterThan(4 * meanApart(biased, forcedNear));
  expect(meanApart(biased, forcedNear), `the +4 bias draws about ${near}`).toBeLessThan(3);

  // Two different choices split the view into two passes; the link says both; a broken lv is ignored with a note.
  await choose(page, '#level-left', 'L0');
  await choose(page, '#level-right', 'B-1');
  await expect.poll(() => page.evaluate(() => location.search)).toContain('lv=L0,B-1');
  await expect(page.locator('#divider')).toBeVisible();

  // Anisotropic filtering, seen at a grazing angle (the top face from 15° up): offered where the context has the
  // extension, and it sharpens what the GPU's trilinear filtering blurs there. A broken lv is ignored with a note.
  await openLesson(page, '?step=workbench&lang=en&right=none&yaw=0&pitch=15&dist=3&fx=normalMap,lightingOnly&debug=texel&lv=L99');
  expect(await page.evaluate(() => window.normalMapLab!.scene().level ?? null)).toBeNull();
  await expect(page.locator('body')).toContainText('Ignored lv');
  const extension = await page.evaluate(() => {
    const gl = (document.getElementById('view') as HTMLCanvasElement).getContext('webgl2')!;
    const ext = gl.getExtension('EXT_texture_filter_anisotropic');
    return ext ? (gl.getParameter(ext.MAX_TEXTURE_MAX_ANISOTROPY_EXT) as number) : 0;
  });
  const anisotropy = page.locator('#anisotropy');
  if (extension === 0) {
    await expect(anisotropy).toBeDisabled();
    await expect(page.locator('#anisotropy-note')).toContainText('EXT_texture_filter_anisotropic');
  } else {
    await expect(anisotropy).toBeEnabled();
    const whole = { x: 0, y: 0, ...size };
    const off = await region(page, whole);
    await choose(page, '#anisotropy', '16');
    await expect.poll(() => page.evaluate(() => location.search)).toContain('af=16');
    const on = await region(page, whole);
    const changed = (a: number[], b: number[]) => a.filter((x, i) => i % 4 < 3 && x !== b[i]).length;
    // SwiftShader's 16× moves the texel channel by 1 or 2 levels where the top face runs away from the camera
    // (the wavy map's levels differ little): bound, 1 % of the canvas's colour values; and off again draws the same as before.
    expect(changed(on, off) / ((off.length * 3) / 4), `16× against off (the context allows ${extension}×)`).toBeGreaterThan(0.01);
    await choose(page, '#anisotropy', '1');
    expect(changed(await region(page, whole), off), 'off again').toBe(0);
  }

  // Far away, by the mouse wheel (each notch 10 % further): the cube's drawn pixels span under 64 columns.
  await page.locator('#view').hover();
  // From 3, four turns of 1000 (ten notches each, e^1 further) pass 80: the limit holds it there.
  for (let i = 0; i < 4; i += 1) {
    const before = await frames(page);
    await page.mouse.wheel(0, 1000);
    await nextFrame(page, before);
  }
  expect(await page.evaluate(() => window.normalMapLab!.scene().view.distance)).toBe(80);
  const whole = await region(page, { x: 0, y: 0, ...size });
  const columns = new Set<number>();
  for (let i = 0; i < whole.length; i += 4) {
    const background =
      whole[i + 3] === 0 || (Math.abs(whole[i] - 18) <= 2 && Math.abs(whole[i + 1] - 20) <= 2 && Math.abs(whole[i + 2] - 26) <= 2);
    if (!background) columns.add((i / 4) % size.width);
  }
  expect(columns.size, 'the cube is drawn').toBeGreaterThan(4);
  expect(columns.size, 'the cube covers under 64 columns').toBeLessThan(64);
});

/**
 * Tangent frames on screen: the hard cases render finite values, a mirrored face shades like its
 * twin (w = −1), the normal matrix undoes a non-uniform scale, and the overlay draws T, B and N.
 */
import { expect, test, type Page } from '@playwright/test';
import { mat3, mat4, vec3, vec4 } from 'gl-matrix';
import { PNG } from 'pngjs';
import { viewProjection } from '../../src/scene/camera';
import { HARD_CASE_POSITIONS } from '../../src/mesh/general-meshes';
import { scaledCubeModel } from '../../src/mesh/scene-meshes';
import { canvasShot, frames, nextFrame, openLesson, settle } from './helpers';

const HARD_CASES = '?mesh=hard-cases&yaw=0&pitch=0&dist=11';
const DEG = 180 / Math.PI;

interface FloatFrame {
  width: number;
  height: number;
  data: number[];
}

async function floatFrame(page: Page): Promise<FloatFrame> {
  return page.evaluate(() => {
    const frame = window.normalMapLab!.renderer.offscreen.readFloatFrame();
    return { width: frame.width, height: frame.height, data: Array.from(frame.data) };
  });
}

/** Where a world point lands, in pixels (x from the left, y from the bottom, as GL reads), unrounded. */
function projectExact(
  frame: FloatFrame,
  world: [number, number, number],
  view = { yaw: 0, pitch: 0, distance: 11, lightAzimuth: -50, lightElevation: 35 },
): [number, number] {
  const vp = viewProjection(mat4.create(), view, frame.width / frame.height);
  const clip = vec4.transformMat4(vec4.create(), [...world, 1], vp);
  return [((clip[0] / clip[3]) * 0.5 + 0.5) * frame.width, ((clip[1] / clip[3]) * 0.5 + 0.5) * frame.height];
}

/** The pixel whose centre is nearest to where a world point lands. */
function project(frame: FloatFrame, world: [number, number, number]): [number, number] {
  const [x, y] = projectExact(frame, world);
  return [Math.floor(x), Math.floor(y)];
}

function normalAt(frame: FloatFrame, [x, y]: [number, number]): [number, number, number] {
  const i = 4 * (y * frame.width + x);
  return [frame.data[i], frame.data[i + 1], frame.data[i + 2]];
}

const angle = (a: number[], b: number[]) =>
  Math.acos(Math.min(1, Math.max(-1, (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (Math.hypot(...a) * Math.hypot(...b))))) * DEG;

test.describe('tangent frames and the hard cases', () => {
  test('the hard-cases scene renders into a float target with every value finite', async ({ page }) => {
    await openLesson(page, `${HARD_CASES}&fx=diffuse,normalMap,normalMatrix`);
    const frame = await floatFrame(page);
    const bad = frame.data.filter((v) => !Number.isFinite(v)).length;
    expect(bad).toBe(0);
    // And it is not empty: the objects cover a good share of the pixels with unit normals.
    let covered = 0;
    for (let i = 0; i < frame.data.length; i += 4)
      if (Math.abs(Math.hypot(frame.data[i], frame.data[i + 1], frame.data[i + 2]) - 1) < 1e-3) covered++;
    expect(covered / (frame.width * frame.height)).toBeGreaterThan(0.05);
  });

  test('the mirrored face shades like its unmirrored twin (w = −1 makes B point the right way)', async ({ page }) => {
    await openLesson(page, `${HARD_CASES}&fx=normalMap,normalMatrix&right=none`);
    const frame = await floatFrame(page);
    // The mirror axis, exactly: pixel x + 0.5 is a pixel's centre.
    const [axis, cy] = projectExact(frame, HARD_CASE_POSITIONS['mirrored UVs']);
    const [edge] = projectExact(frame, [HARD_CASE_POSITIONS['mirrored UVs'][0] + 1.1, 0, 0]);
    const half = edge - axis;
    const right: number[] = [];
    const wrong: number[] = [];
    for (let dy = -half / 2; dy <= half / 2; dy += 2) {
      for (let x = Math.ceil(axis + 2); x < axis + half; x += 2) {
        const y = Math.round(cy + dy);
        const mirrorX = Math.round(2 * axis - (x + 0.5) - 0.5); // the pixel whose centre mirrors x's
        const l = normalAt(frame, [mirrorX, y]);
        const r = normalAt(frame, [x, y]);
        // With w = −1 the twin's normal is the left one mirrored in x; with w = +1, B would point down.
        right.push(angle([-l[0], l[1], l[2]], r));
        wrong.push(angle([-l[0], -l[1], l[2]], r));
      }
    }
    const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
    expect(right.length).toBeGreaterThan(100);
    // Mirrored sample points are up to half a pixel apart, and a pixel spans several texels here,
    // so the right handedness leaves a few degrees; the wrong one leaves tens.
    // Measured at 1100×800: 2.9° against 28° for the wrong handedness.
    expect(median(right)).toBeLessThan(4);
    expect(median(wrong)).toBeGreaterThan(5 * median(right));
  });

  test('non-uniform scale: the rendered normal equals the analytic one; mat3(model) does not', async ({ page }) => {
    const model = scaledCubeModel(mat4.create(), HARD_CASE_POSITIONS['non-uniform scale']);
    const faceCentre = vec3.transformMat4(vec3.create(), [0, 0, 1], model) as unknown as [number, number, number];
    const analytic = vec3.normalize(vec3.create(), vec3.transformMat3(vec3.create(), [0, 0, 1], mat3.normalFromMat4(mat3.create(), model)));
    const naive = vec3.normalize(vec3.create(), vec3.transformMat3(vec3.create(), [0, 0, 1], mat3.fromMat4(mat3.create(), model)));
    expect(angle(Array.from(analytic), Array.from(naive))).toBeGreaterThan(5); // the case is a real test

    await openLesson(page, `${HARD_CASES}&fx=normalMatrix&right=none`);
    const right = await floatFrame(page);
    expect(angle(normalAt(right, project(right, faceCentre)), Array.from(analytic))).toBeLessThan(0.5);

    await openLesson(page, `${HARD_CASES}&fx=&right=none`);
    const lesson = await floatFrame(page);
    const measured = normalAt(lesson, project(lesson, faceCentre));
    expect(angle(measured, Array.from(analytic))).toBeGreaterThan(5);
    expect(angle(measured, Array.from(naive))).toBeLessThan(0.5);
  });

  test('the overlay draws red, green and blue segments, and nothing when off', async ({ page }) => {
    const saturated = (shot: PNG) => {
      const counts = { red: 0, green: 0, blue: 0 };
      for (let i = 0; i < shot.data.length; i += 4) {
        const [r, g, b] = [shot.data[i], shot.data[i + 1], shot.data[i + 2]];
        if (r > 200 && g < 90 && b < 90) counts.red++;
        if (g > 200 && r < 90 && b < 90) counts.green++;
        if (b > 200 && r < 120 && g < 160) counts.blue++;
      }
      return counts;
    };
    await openLesson(page, '?step=workbench&mesh=sphere&fx=diffuse,normalMap&right=none');
    const off = saturated(await canvasShot(page));
    expect(off).toEqual({ red: 0, green: 0, blue: 0 });
    const frame = await frames(page);
    await page.getByLabel(/Draw the tangent frames/).check();
    await page.getByLabel(/Draw on top/).check();
    await nextFrame(page, frame);
    const on = saturated(await canvasShot(page));
    expect(on.red).toBeGreaterThan(100);
    expect(on.green).toBeGreaterThan(100);
    expect(on.blue).toBeGreaterThan(100);
    await settle(page);
  });

  test('the sphere and the torus knot draw with their generated tangents, no GL error', async ({ page }) => {
    for (const mesh of ['sphere', 'torus-knot']) {
      await openLesson(page, `?mesh=${mesh}&right=none`);
      expect(await page.evaluate(() => window.normalMapLab!.renderer.gl.getError())).toBe(0);
      const frame = await floatFrame(page);
      expect(frame.data.length, 'a frame of texels').toBe(frame.width * frame.height * 4);
      expect(frame.width * frame.height).toBeGreaterThan(0);
      expect(frame.data.every(Number.isFinite)).toBe(true);
    }
  });
});

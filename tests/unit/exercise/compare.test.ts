/**
 * The check's arithmetic on renders made here, in Node: the tolerance at its edges, what the
 * screen can and cannot show, NaN, one view that differs among many, the normal read back from
 * six axis lights, and the heat map's pixels.
 */
import { describe, expect, it } from 'vitest';
import {
  agrees,
  compareRenders,
  distance,
  heatColour,
  heatMap,
  heatPosition,
  recoveredNormal,
  srgbToLinear,
  TOLERANCE,
} from '../../../src/exercise/compare';
import { AXIS_LIGHTS, planPoses, type PosePlan } from '../../../src/exercise/poses';
import { directionFromAngles } from '../../../src/scene/camera';

const AMBIENT = 0.12;

/** The shader's sRGB encoding (shaders/chunks/srgb.glsl), in double precision. */
function linearToSrgb(c: number): number {
  const v = Math.min(1, Math.max(0, c));
  return v < 0.0031308 ? v * 12.92 : 1.055 * v ** (1 / 2.4) - 0.055;
}

/** A tiny plan: `views` views of `size`², each with one colour pose (no normal poses). */
function plainPlan(views: number, size = 4): PosePlan {
  return {
    width: size,
    height: size,
    views: Array.from({ length: views }, () => ({
      mesh: 'cube' as const,
      camera: { yaw: 0, pitch: 0, distance: 5 },
      map: 0,
      probe: false,
    })),
    poses: Array.from({ length: views }, (_, view) => ({
      view,
      light: { lightAzimuth: 0, lightElevation: 0 },
      albedo: 'texture' as const,
      axis: null,
    })),
  };
}

/** A render of `size`² pixels, every one drawn with `rgb`. */
function filled(size: number, rgb: [number, number, number]): Float32Array {
  const out = new Float32Array(size * size * 4);
  for (let i = 0; i < out.length; i += 4) out.set([...rgb, 1], i);
  return out;
}

describe('comparing renders', () => {
  it('counts a pixel only when a channel differs by more than one 8-bit step', () => {
    const plan = plainPlan(1);
    const a = filled(4, [0.5, 0.5, 0.5]);
    const within = filled(4, [0.5 + 0.999 / 255, 0.5, 0.5 - 0.999 / 255]);
    const beyond = filled(4, [0.5, 0.5 + 1.001 / 255, 0.5]);
    expect(compareRenders(plan, [a], [within], AMBIENT).differing).toBe(0);
    const c = compareRenders(plan, [a], [beyond], AMBIENT);
    expect(c.differing).toBe(16);
    expect(c.share).toBe(1);
    expect(c.maxDifference).toBeCloseTo(1.001 / 255, 6); // stored as float32
    expect(agrees(c)).toBe(false);
  });

  it('compares what the screen shows: above 1 and below 0 are clamped', () => {
    const plan = plainPlan(1);
    const c = compareRenders(plan, [filled(4, [1, 0, 0.3])], [filled(4, [1.7, -0.4, 0.3])], AMBIENT);
    expect(c.differing).toBe(0);
  });

  it('leaves out what neither side draws, and counts what only one side draws', () => {
    const plan = plainPlan(1);
    const a = filled(4, [0.2, 0.2, 0.2]);
    const b = filled(4, [0.2, 0.2, 0.2]);
    a.fill(0, 0, 8); // two pixels of background in both
    b.fill(0, 0, 8);
    b.fill(0, 8, 12); // the third drawn only by the reference (a discard in the candidate)
    const c = compareRenders(plan, [a], [b], AMBIENT);
    expect(c.pixels).toBe(14);
    expect(c.differing).toBe(1);
  });

  it('fails a NaN the reference does not have, and not one both have', () => {
    const plan = plainPlan(1);
    const a = filled(4, [0.5, 0.5, 0.5]);
    const b = filled(4, [0.5, 0.5, 0.5]);
    b[4] = NaN;
    const c = compareRenders(plan, [a], [b], AMBIENT);
    expect(c.nonFinite).toBe(1);
    expect(c.differing).toBe(1);
    expect(agrees(c)).toBe(false); // one pixel of sixteen is over the share, but a NaN fails anyway
    const bigger = plainPlan(1, 40);
    const x = filled(40, [0.5, 0.5, 0.5]);
    const y = filled(40, [0.5, 0.5, 0.5]);
    y[0] = Infinity;
    const d = compareRenders(bigger, [x], [y], AMBIENT);
    expect(d.share).toBeLessThan(TOLERANCE.share);
    expect(agrees(d)).toBe(false);
    x[0] = NaN;
    expect(compareRenders(bigger, [x], [y], AMBIENT).nonFinite).toBe(0);
  });

  it('judges each view on its own: a slip one view shows fails though the share over all is small', () => {
    const plan = plainPlan(5, 10);
    const same = () => filled(10, [0.4, 0.4, 0.4]);
    const reference = [same(), same(), same(), same(), same()];
    const candidate = [same(), same(), same(), same(), same()];
    for (let i = 0; i < 3 * 4; i += 4) candidate[4][i] = 0.9; // 3 of 100 pixels of the last view
    const c = compareRenders(plan, reference, candidate, AMBIENT);
    expect(c.share).toBeCloseTo(3 / 500, 12);
    expect(c.worstShare).toBeCloseTo(0.03, 12);
    expect(agrees(c)).toBe(false);
    expect(agrees(c, { ...TOLERANCE, share: 0.05 })).toBe(true);
    expect(distance(c)).toBeCloseTo(3 / 500, 12);
  });
});

/** Six axis renders of one pixel lit with normal `n` over white, as the lesson's shader writes them. */
function axisRenders(n: [number, number, number]): Float32Array[] {
  return AXIS_LIGHTS.map((light) => {
    const l = directionFromAngles([0, 0, 0], light.lightAzimuth, light.lightElevation);
    const diffuse = Math.max(0, n[0] * l[0] + n[1] * l[1] + n[2] * l[2]);
    const v = linearToSrgb(AMBIENT + (1 - AMBIENT) * diffuse);
    return new Float32Array([v, v, v, 1]);
  });
}

describe('the normal read back from six axis lights', () => {
  it('is the normal the shader lit with, whatever its direction', () => {
    for (const n of [
      [0, 0, 1],
      [0.6, -0.48, 0.64],
      [-1, 0, 0],
      [0.2, 0.9, -0.3873],
    ] as Array<[number, number, number]>) {
      const length = Math.hypot(...n);
      const unit = n.map((c) => c / length) as [number, number, number];
      const back = recoveredNormal(axisRenders(unit), 0, AMBIENT)!;
      for (let c = 0; c < 3; c++) expect(back[c]).toBeCloseTo(unit[c], 5); // float32 storage
    }
  });

  it('keeps a short normal short (the missing normalize())', () => {
    const back = recoveredNormal(axisRenders([0, 0.3, 0.8]), 0, AMBIENT)!;
    expect(Math.hypot(...back)).toBeCloseTo(Math.hypot(0.3, 0.8), 5);
  });

  it('is unknown where a render has no number or the pixel is not drawn', () => {
    const renders = axisRenders([0, 0, 1]);
    renders[3][1] = NaN;
    expect(recoveredNormal(renders, 0, AMBIENT)).toBeNull();
    const undrawn = axisRenders([0, 0, 1]);
    undrawn[0][3] = 0;
    expect(recoveredNormal(undrawn, 0, AMBIENT)).toBeNull();
  });

  it('tells normals 2° apart and not 0.5° apart (the tolerance 0.02)', () => {
    const plan = planPoses('lit', { size: 1 });
    const oneView: PosePlan = { ...plan, views: [plan.views[0]], poses: plan.poses.filter((p) => p.view === 0) };
    const rendersFor = (n: [number, number, number]) => {
      const axes = axisRenders(n);
      return oneView.poses.map((pose) => (pose.axis === null ? new Float32Array([0.5, 0.5, 0.5, 1]) : axes[pose.axis]));
    };
    const tilted = (degrees: number): [number, number, number] => [
      Math.sin((degrees * Math.PI) / 180),
      0,
      Math.cos((degrees * Math.PI) / 180),
    ];
    const far = compareRenders(oneView, rendersFor([0, 0, 1]), rendersFor(tilted(2)), AMBIENT);
    expect(far.normal!.differing).toBe(1);
    expect(far.normal!.maxDegrees).toBeCloseTo(2, 2);
    const near = compareRenders(oneView, rendersFor([0, 0, 1]), rendersFor(tilted(0.5)), AMBIENT);
    expect(near.normal!.differing).toBe(0);
  });

  it('inverts the sRGB curve the shader writes', () => {
    // The standard's two thresholds (0.0031308 and 0.04045) meet only to about 1e-9.
    for (const v of [0, 0.001, 0.0031308, 0.2, 0.5, 1]) expect(srgbToLinear(linearToSrgb(v))).toBeCloseTo(v, 8);
  });
});

describe('the heat map', () => {
  it('is one tile per view, rows top first, the backdrop grey where they agree and hot where they differ', () => {
    const plan = plainPlan(2, 3);
    const a = [filled(3, [1, 1, 1]), filled(3, [1, 1, 1])];
    const b = [filled(3, [1, 1, 1]), filled(3, [1, 1, 1])];
    b[1].set([1 - 2 / 255, 1, 1], 0); // view 1, GL row 0 (the bottom), column 0
    b[1][4 * 8 + 3] = 0;
    a[1][4 * 8 + 3] = 0; // view 1, top-right pixel: drawn by neither
    const heat = heatMap(compareRenders(plan, a, b, AMBIENT), plan);
    expect([heat.width, heat.height, heat.columns, heat.rows]).toEqual([3 + 4 + 3, 3, 2, 1]);
    const at = (x: number, y: number) => [...heat.rgba.subarray(4 * (y * heat.width + x), 4 * (y * heat.width + x) + 3)];
    const grey = Math.round(255 * 0.35);
    expect(at(0, 0)).toEqual([grey + 20, grey + 20, grey + 24]);
    expect(at(7, 2)).toEqual(heatColour(heatPosition(2 / 255, TOLERANCE.colour))); // bottom row of the image
    expect(at(9, 0)).toEqual([12, 13, 16]);
    expect(at(4, 1)).toEqual([27, 30, 36]); // the gap between tiles
  });

  it('marks a NaN on one side in magenta', () => {
    const plan = plainPlan(1, 2);
    const a = [filled(2, [0.5, 0.5, 0.5])];
    const b = [filled(2, [0.5, 0.5, 0.5])];
    b[0][0] = NaN;
    const heat = heatMap(compareRenders(plan, a, b, AMBIENT), plan);
    expect([...heat.rgba.subarray(4 * 2, 4 * 2 + 3)]).toEqual([224, 64, 251]); // GL row 0 is the image's last row
  });

  it('ramps from yellow at the tolerance to dark red at 64 times it', () => {
    expect(heatPosition(TOLERANCE.colour, TOLERANCE.colour)).toBe(0);
    expect(heatPosition(64 * TOLERANCE.colour, TOLERANCE.colour)).toBeCloseTo(1, 12);
    expect(heatColour(0)).toEqual([255, 235, 59]);
    expect(heatColour(1)).toEqual([183, 28, 28]);
    expect(heatColour(5)).toEqual([183, 28, 28]);
  });
});

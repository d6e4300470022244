/**
 * The check's arithmetic: two sets of renders of the same poses (RGBA32F, rows bottom first as
 * GL reads them) compared pixel by pixel, the normals read back from the axis-light poses, the
 * verdict under the stated tolerance, and the heat map of where they differ. Pure.
 *
 * Values are compared as the screen would show them: clamped to [0, 1] (an 8-bit canvas cannot
 * show 1.5 or −0.2). A value that is not a number (NaN, ±∞) is a difference whatever the other
 * side holds, unless both sides have one there.
 */
import type { PosePlan } from './poses';

export interface Tolerance {
  /** Largest difference of a colour channel that is no difference, in display units (0–1). */
  colour: number;
  /** Largest distance between the two normals (|N₁ − N₂|, unit vectors: about the angle in radians) that is no difference. */
  normal: number;
  /** Largest share of a view's covered pixels (over its poses) that may differ. */
  share: number;
}

/**
 * The tolerance, and why (measured: see docs/exercise-mode.md):
 * - colour 1/255: one step of an 8-bit canvas; nothing smaller can be seen. Rewriting the same
 *   maths in other words (another order, inversesqrt for normalize, the sRGB curve by hand)
 *   moves values by about 1e-6.
 * - normal 0.02 (about 1.1°, or a 2 % change of length): what one step of the canvas is worth
 *   in the light of the axis poses; the normal is read back from those colours.
 * - share 0.2 %: the pixels where equal maths may still differ by more than a step, because
 *   they are ill-conditioned: a texel so near mid-grey that it unpacks to almost nothing, whose
 *   direction then depends on rounding.
 */
export const TOLERANCE: Readonly<Tolerance> = { colour: 1 / 255, normal: 0.02, share: 0.002 };

export interface NormalComparison {
  pixels: number;
  differing: number;
  share: number;
  /** The largest share of one view's pixels whose normals differ. */
  worstShare: number;
  /** Largest angle between the two normals, degrees (where both have a direction). */
  maxDegrees: number;
}

export interface ViewDifference {
  /** Per pixel of the view, the largest colour difference over its poses (0–1, 1 also for a NaN on one side); −1 where nothing is drawn. */
  colour: Float32Array;
  /** Per pixel, the distance between the normals; −1 where none is known; null for unlit steps. */
  normal: Float32Array | null;
  /** Per pixel, 1 where one side is not a number in some pose and the other is. */
  notANumber: Uint8Array;
  /** The reference's first pose, as shown (for the heat map's backdrop). */
  backdrop: Float32Array;
  /** Covered pixels of the view over its poses, and how many of them differ in colour. */
  pixels: number;
  differing: number;
}

export interface Comparison {
  /** Covered pixels, summed over every pose. */
  pixels: number;
  /** Of those, the ones whose colour differs by more than the tolerance. */
  differing: number;
  share: number;
  /** The largest share of one view's pixels (over its poses) whose colour differs: what the verdict reads. */
  worstShare: number;
  /** Largest colour difference anywhere, display units. */
  maxDifference: number;
  /** Pixels that are not a number in the candidate where the reference has one. */
  nonFinite: number;
  normal: NormalComparison | null;
  views: ViewDifference[];
}

const shown = (v: number) => (v < 0 ? 0 : v > 1 ? 1 : v);

/** The sRGB transfer function's inverse (IEC 61966-2-1), for values as shown. */
export function srgbToLinear(v: number): number {
  return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
}

/** The colour difference of the pixel at `i` (its red's index): the largest channel's, as shown; 1 when one side is not a number. */
export function pixelDifference(a: Float32Array, b: Float32Array, i: number): number {
  let worst = 0;
  for (let c = 0; c < 3; c++) {
    const x = a[i + c],
      y = b[i + c];
    const fx = Number.isFinite(x),
      fy = Number.isFinite(y);
    if (!fx || !fy) {
      if (fx !== fy) return 1;
      continue;
    }
    const d = Math.abs(shown(x) - shown(y));
    if (d > worst) worst = d;
  }
  return worst;
}

function finitePixel(a: Float32Array, i: number): boolean {
  return Number.isFinite(a[i]) && Number.isFinite(a[i + 1]) && Number.isFinite(a[i + 2]);
}

/**
 * The normal a shader lit a pixel with, from its six axis-light renders over white:
 * N.x = (light(+X) − light(−X)) / (1 − ambient), and so for y and z. Null where a render has no
 * number or the pixel is not drawn in all six.
 */
export function recoveredNormal(axisRenders: readonly Float32Array[], i: number, ambient: number): [number, number, number] | null {
  const light = (render: Float32Array) => {
    if (!(render[i + 3] > 0) || !finitePixel(render, i)) return null;
    return (srgbToLinear(shown(render[i])) + srgbToLinear(shown(render[i + 1])) + srgbToLinear(shown(render[i + 2]))) / 3;
  };
  const out: number[] = [];
  for (let axis = 0; axis < 3; axis++) {
    const plus = light(axisRenders[2 * axis]);
    const minus = light(axisRenders[2 * axis + 1]);
    if (plus === null || minus === null) return null;
    out.push((plus - minus) / (1 - ambient));
  }
  return out as [number, number, number];
}

/**
 * Compares `candidate` with `reference`, pose by pose (both in the plan's order). `ambient` is
 * the ambient term the renders were lit with (the normals are read back through it).
 */
export function compareRenders(
  plan: PosePlan,
  reference: readonly Float32Array[],
  candidate: readonly Float32Array[],
  ambient: number,
  tolerance: Tolerance = TOLERANCE,
): Comparison {
  const size = plan.width * plan.height;
  if (reference.length !== plan.poses.length || candidate.length !== plan.poses.length)
    throw new Error('Each pose needs one render on each side.');
  let pixels = 0,
    differing = 0,
    maxDifference = 0,
    nonFinite = 0;
  const views: ViewDifference[] = plan.views.map(() => ({
    colour: new Float32Array(size).fill(-1),
    normal: null,
    notANumber: new Uint8Array(size),
    backdrop: new Float32Array(size * 4),
    pixels: 0,
    differing: 0,
  }));
  const seenBackdrop = new Set<number>();
  plan.poses.forEach((pose, p) => {
    const a = reference[p],
      b = candidate[p];
    const view = views[pose.view];
    if (!seenBackdrop.has(pose.view)) {
      seenBackdrop.add(pose.view);
      view.backdrop.set(a);
    }
    for (let k = 0; k < size; k++) {
      const i = 4 * k;
      if (!(a[i + 3] > 0) && !(b[i + 3] > 0)) continue; // drawn by neither: the background
      pixels++;
      view.pixels++;
      const fa = finitePixel(a, i),
        fb = finitePixel(b, i);
      if (fa && !fb) nonFinite++;
      if (fa !== fb) view.notANumber[k] = 1;
      const d = pixelDifference(a, b, i);
      if (d > tolerance.colour) {
        differing++;
        view.differing++;
      }
      if (d > maxDifference) maxDifference = d;
      if (d > view.colour[k]) view.colour[k] = d;
    }
  });

  let normal: NormalComparison | null = null;
  const hasAxes = plan.poses.some((pose) => pose.axis !== null);
  if (hasAxes) {
    normal = { pixels: 0, differing: 0, share: 0, worstShare: 0, maxDegrees: 0 };
    plan.views.forEach((_, v) => {
      const axes = (side: readonly Float32Array[]) => {
        const out: Float32Array[] = [];
        plan.poses.forEach((pose, p) => {
          if (pose.view === v && pose.axis !== null) out[pose.axis] = side[p];
        });
        return out;
      };
      const ra = axes(reference),
        ca = axes(candidate);
      if (ra.length !== 6) return;
      const map = new Float32Array(size).fill(-1);
      views[v].normal = map;
      let viewPixels = 0,
        viewDiffering = 0;
      for (let k = 0; k < size; k++) {
        const i = 4 * k;
        const drawn = ra.some((render) => render[i + 3] > 0) || ca.some((render) => render[i + 3] > 0);
        if (!drawn) continue;
        const nr = recoveredNormal(ra, i, ambient);
        const nc = recoveredNormal(ca, i, ambient);
        normal!.pixels++;
        viewPixels++;
        let distance: number;
        if (!nr || !nc)
          distance = nr === nc ? 0 : 2; // unknown on one side only: as far as normals can be
        else {
          distance = Math.hypot(nr[0] - nc[0], nr[1] - nc[1], nr[2] - nc[2]);
          const lr = Math.hypot(...nr),
            lc = Math.hypot(...nc);
          if (lr > 1e-3 && lc > 1e-3) {
            const cos = (nr[0] * nc[0] + nr[1] * nc[1] + nr[2] * nc[2]) / (lr * lc);
            normal!.maxDegrees = Math.max(normal!.maxDegrees, (Math.acos(Math.min(1, Math.max(-1, cos))) * 180) / Math.PI);
          }
        }
        if (distance > tolerance.normal) {
          normal!.differing++;
          viewDiffering++;
        }
        map[k] = distance;
      }
      if (viewPixels) normal!.worstShare = Math.max(normal!.worstShare, viewDiffering / viewPixels);
    });
    normal.share = normal.pixels ? normal.differing / normal.pixels : 0;
  }
  const worstShare = Math.max(0, ...views.map((view) => (view.pixels ? view.differing / view.pixels : 0)));
  return { pixels, differing, share: pixels ? differing / pixels : 0, worstShare, maxDifference, nonFinite, normal, views };
}

/**
 * Whether the pictures agree within the tolerance: in every view few differing pixels, in colour
 * and in normal, and no NaN the reference lacks. Per view, so that a slip only one view can show
 * (the mirrored quads, the probe) is not averaged away by the views where it cannot.
 */
export function agrees(comparison: Comparison, tolerance: Tolerance = TOLERANCE): boolean {
  return (
    comparison.worstShare <= tolerance.share &&
    comparison.nonFinite === 0 &&
    (comparison.normal === null || comparison.normal.worstShare <= tolerance.share)
  );
}

/** How far apart two shaders' pictures are, for ranking the known mistakes: the differing shares. */
export function distance(comparison: Comparison): number {
  return comparison.share + (comparison.normal?.share ?? 0) + (comparison.pixels ? comparison.nonFinite / comparison.pixels : 0);
}

export interface HeatImage {
  width: number;
  height: number;
  /** RGBA8, rows top first. */
  rgba: Uint8ClampedArray;
  /** One column per view of a map; per map a row of colour differences, then (lit steps) one of normals. */
  columns: number;
  rows: number;
  tile: number;
  gap: number;
}

const HOT: ReadonlyArray<readonly [number, number, number]> = [
  [255, 235, 59],
  [255, 152, 0],
  [244, 67, 54],
  [183, 28, 28],
];
const NOT_A_NUMBER: readonly [number, number, number] = [224, 64, 251];

/** The heat ramp at t ∈ [0, 1]: yellow just over the tolerance, dark red at 64 × it. */
export function heatColour(t: number): [number, number, number] {
  const x = Math.min(1, Math.max(0, t)) * (HOT.length - 1);
  const i = Math.min(HOT.length - 2, Math.floor(x));
  const f = x - i;
  return [0, 1, 2].map((c) => Math.round(HOT[i][c] + (HOT[i + 1][c] - HOT[i][c]) * f)) as [number, number, number];
}

/** Where a difference sits on the ramp: 0 at the tolerance, 1 at 64 times it. */
export function heatPosition(difference: number, tolerance: number): number {
  return Math.log(difference / tolerance) / Math.log(64);
}

/**
 * The heat map: one tile per view; per map a row of colour differences and (lit steps) a row of
 * normal differences, each over a dim grey copy of the reference's picture. Pixels within the
 * tolerance show only the backdrop; magenta marks a value that is not a number on one side.
 */
export function heatMap(comparison: Comparison, plan: PosePlan, tolerance: Tolerance = TOLERANCE): HeatImage {
  const tile = plan.width;
  const gap = 4;
  const maps = 1 + Math.max(0, ...plan.views.map((view) => view.map));
  const perMap = comparison.normal ? 2 : 1;
  const columnOf = plan.views.map((view, v) => plan.views.slice(0, v).filter((other) => other.map === view.map).length);
  const columns = 1 + Math.max(0, ...columnOf);
  const rows = maps * perMap;
  const width = columns * tile + (columns - 1) * gap;
  const height = rows * plan.height + (rows - 1) * gap;
  const rgba = new Uint8ClampedArray(width * height * 4);
  for (let i = 0; i < rgba.length; i += 4) rgba.set([27, 30, 36, 255], i); // the panel's colour between tiles
  comparison.views.forEach((view, v) => {
    for (let kind = 0; kind < perMap; kind++) {
      const row = plan.views[v].map * perMap + kind;
      const values = kind === 0 ? view.colour : view.normal;
      const limit = kind === 0 ? tolerance.colour : tolerance.normal;
      for (let y = 0; y < plan.height; y++) {
        for (let x = 0; x < tile; x++) {
          const k = y * tile + x; // GL rows: bottom first
          const out = ((row * (plan.height + gap) + (plan.height - 1 - y)) * width + columnOf[v] * (tile + gap) + x) * 4;
          const value = values ? values[k] : -1;
          let colour: readonly [number, number, number];
          if (value < 0 && !(view.backdrop[4 * k + 3] > 0)) colour = [12, 13, 16];
          else if (kind === 0 && view.notANumber[k]) colour = NOT_A_NUMBER;
          else if (value > limit) colour = heatColour(heatPosition(value, limit));
          else {
            const grey = Math.round(255 * 0.35 * luminance(view.backdrop, k));
            colour = [grey + 20, grey + 20, grey + 24];
          }
          rgba.set([colour[0], colour[1], colour[2], 255], out);
        }
      }
    }
  });
  return { width, height, rgba, columns, rows, tile, gap };
}

function luminance(image: Float32Array, k: number): number {
  const i = 4 * k;
  const v = 0.2126 * image[i] + 0.7152 * image[i + 1] + 0.0722 * image[i + 2];
  return Number.isFinite(v) ? shown(v) : 0;
}

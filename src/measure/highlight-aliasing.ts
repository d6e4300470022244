/**
 * A distant highlight against its ground truth. Far away, each pixel of the cube covers many
 * texels of the normal map, and the GPU reads one filtered texel of a mip level instead: the
 * highlight it draws is not the mean of the highlights those texels would give, and as the cube
 * turns it flickers. The ground truth is a supersampled picture: the same view drawn `factor`
 * times as wide and as high, sampling level 0 only (SAMPLE_LEVEL0), with no anti-aliasing
 * effect, each block of factor × factor samples averaged in linear light: what a pixel should
 * show. Light is compared unclamped (LINEAR_OUTPUT, into a float target): a glint many times
 * brighter than white is what a pixel averages, and clamping it first would hide the energy an
 * anti-aliasing method must keep.
 *
 * Two figures over a row of poses (the camera turning about the cube), on the pixels the cube
 * covers wholly (its edges are the mesh's aliasing, not the map's, and only the reference has
 * them smoothed), in linear light (1: the display's white), averaged over R, G and B:
 * - `meanError`: the mean |seen − truth| over pixels and poses.
 * - `flicker`: the mean, over consecutive poses and pixels, of |Δseen − Δtruth|, Δ a pixel's change
 *   from one pose to the next: how much more (or less) the picture jumps than the truth does.
 *
 * The pictures come from the renderer's off-screen frames (src/scene/offscreen-reads.ts); the
 * figures are plain arithmetic on them, checked in Node (tests/unit/measure/highlight-aliasing.test.ts).
 */
import type { Effects, MapChoice, View } from '../scene/scene';
import type { NormalFormat } from '../texture/normal-formats/registry';
import { until } from './until';

/** What the measurement draws: the seen picture's size, the supersampling factor and the poses. */
export interface AliasingSetup {
  width: number;
  height: number;
  /** Samples per pixel along each axis in the reference (factor² per pixel). */
  factor: number;
  views: readonly View[];
}

/** A picture in linear light, RGB per pixel, with how much of each pixel the mesh covers (0…1). */
export interface LinearPicture {
  width: number;
  height: number;
  rgb: Float32Array;
  coverage: Float32Array;
}

export interface AliasingFigures {
  meanError: number;
  flicker: number;
  /** Pixels measured per pose, on average (wholly covered in the seen picture and the truth). */
  pixels: number;
  /** The truth's mean over the same pixels: what the errors are a fraction of. */
  truthMean: number;
}

/**
 * A frame's light (RGBA32F from LINEAR_OUTPUT: linear colour, unclamped, alpha 1 where the mesh
 * is and 0 where it is not) averaged `factor` × `factor`; factor 1 only splits colour from coverage.
 */
export function downsample(rgba: Float32Array, width: number, height: number, factor = 1): LinearPicture {
  const w = Math.floor(width / factor);
  const h = Math.floor(height / factor);
  const rgb = new Float32Array(w * h * 3);
  const coverage = new Float32Array(w * h);
  const weight = 1 / (factor * factor);
  for (let y = 0; y < h * factor; y++) {
    const row = Math.floor(y / factor) * w;
    for (let x = 0; x < w * factor; x++) {
      const i = 4 * (y * width + x);
      const o = row + Math.floor(x / factor);
      rgb[3 * o] += rgba[i] * weight;
      rgb[3 * o + 1] += rgba[i + 1] * weight;
      rgb[3 * o + 2] += rgba[i + 2] * weight;
      coverage[o] += rgba[i + 3] * weight;
    }
  }
  return { width: w, height: h, rgb, coverage };
}

/** Covered wholly: up to the Float32 rounding of factor² weights summed. */
const WHOLE = 0.999;

/** The figures of seen pictures against their truths, pose by pose (same sizes, same poses). */
export function aliasingFigures(seen: readonly LinearPicture[], truth: readonly LinearPicture[]): AliasingFigures {
  if (seen.length !== truth.length || seen.length === 0) throw new Error('One seen picture per truth, at least one.');
  const covered = (k: number, p: number) => seen[k].coverage[p] >= WHOLE && truth[k].coverage[p] >= WHOLE;
  let error = 0;
  let truthSum = 0;
  let count = 0;
  for (let k = 0; k < seen.length; k++) {
    const { rgb } = seen[k];
    for (let p = 0; p < seen[k].coverage.length; p++) {
      if (!covered(k, p)) continue;
      for (let c = 0; c < 3; c++) {
        error += Math.abs(rgb[3 * p + c] - truth[k].rgb[3 * p + c]) / 3;
        truthSum += truth[k].rgb[3 * p + c] / 3;
      }
      count++;
    }
  }
  let jump = 0;
  let pairs = 0;
  for (let k = 1; k < seen.length; k++) {
    for (let p = 0; p < seen[k].coverage.length; p++) {
      if (!covered(k, p) || !covered(k - 1, p)) continue;
      for (let c = 0; c < 3; c++) {
        const i = 3 * p + c;
        jump += Math.abs(seen[k].rgb[i] - seen[k - 1].rgb[i] - (truth[k].rgb[i] - truth[k - 1].rgb[i])) / 3;
      }
      pairs++;
    }
  }
  return {
    meanError: count ? error / count : NaN,
    flicker: pairs ? jump / pairs : NaN,
    pixels: count / seen.length,
    truthMean: count ? truthSum / count : NaN,
  };
}

/** What draws a whole frame off screen into RGBA32F: the renderer's `offscreen.readFloat`, narrowed to what this needs. */
export type DrawFloat = (options: {
  size: { width: number; height: number };
  view: View;
  maps: MapChoice;
  effects: Partial<Effects>;
  defines: Record<string, boolean>;
  transparent: true;
}) => Float32Array;

/** One map over the whole cube. */
const whole = (format: NormalFormat): MapChoice => ({ left: format, right: null, divider: 0.5 });

/** The truth's map: the source itself, uncompressed, whatever map a case shows. */
export const TRUTH_FORMAT: NormalFormat = 'rgba8';

/** The effects the truth is drawn without: it is the reference every effect is judged against. */
export const WITHOUT_ANTI_ALIASING: Readonly<Partial<Effects>> = { toksvig: false, geometricAA: false };

/** The truth of every pose: supersampled, level 0 of the uncompressed map only, no anti-aliasing. */
export function truthPictures(draw: DrawFloat, setup: AliasingSetup): LinearPicture[] {
  const size = { width: setup.width * setup.factor, height: setup.height * setup.factor };
  const maps = whole(TRUTH_FORMAT);
  return setup.views.map((view) => {
    const rgba = draw({
      size,
      view,
      maps,
      effects: WITHOUT_ANTI_ALIASING,
      defines: { LINEAR_OUTPUT: true, SAMPLE_LEVEL0: true },
      transparent: true,
    });
    return downsample(rgba, size.width, size.height, setup.factor);
  });
}

/** What the screen shows at every pose with `format` over the cube and `effects` (the GPU's own level choice), unclamped. */
export function seenPictures(draw: DrawFloat, setup: AliasingSetup, format: NormalFormat, effects: Partial<Effects>): LinearPicture[] {
  const size = { width: setup.width, height: setup.height };
  const maps = whole(format);
  return setup.views.map((view) =>
    downsample(draw({ size, view, maps, effects, defines: { LINEAR_OUTPUT: true }, transparent: true }), size.width, size.height),
  );
}

/** One thing to measure: a name, the map over the cube and the effects it draws with (on top of the scene's). */
export interface HighlightCase {
  name: string;
  format: NormalFormat;
  effects: Partial<Effects>;
}

/** Every case's figures against one truth (drawn once, shared by the cases), and how long the truth took. */
export function measureHighlight(
  draw: DrawFloat,
  setup: AliasingSetup,
  cases: readonly HighlightCase[],
): { figures: Record<string, AliasingFigures>; truthMs: number } {
  const start = performance.now();
  const truth = truthPictures(draw, setup);
  const truthMs = performance.now() - start;
  const figures: Record<string, AliasingFigures> = {};
  for (const { name, format, effects } of cases) figures[name] = aliasingFigures(seenPictures(draw, setup, format, effects), truth);
  return { figures, truthMs };
}

/**
 * The distant highlight the lab measures (the browser test, `npm run bench`): the wavy map at
 * shininess 256 (the link shows DXT1 beside BC5, so both are made), lighting only, the light just above the camera, a cube about 26 pixels wide in
 * a 64 × 64 frame (the camera 7.5 half-sizes away) turning from −6° to +6° in steps of 2°, its
 * truth 16 × 16 times as fine (at 32 × 32 no share moved by as much as 0.05 points, every case of
 * HIGHLIGHT_CASES, measured once on SwiftShader).
 */
export const DISTANT_HIGHLIGHT = {
  query: 'map=wavy&left=bc1&right=bc5&fx=diffuse,normalMap,specular,lightingOnly&shin=256&yaw=0&pitch=0&laz=0&lel=10',
  distance: 7.5,
  yaws: [-6, -4, -2, 0, 2, 4, 6],
  size: 64,
  factor: 16,
} as const;

/** The maps it measures: the uncompressed one, DXT1 (the lesson's) and BC5 (two channels, z rebuilt: no room for a length). */
export const HIGHLIGHT_FORMATS: readonly NormalFormat[] = ['rgba8', 'bc1', 'bc5'];

/** The effects it compares, by name: the highlight alone, each method, and both. */
export const HIGHLIGHT_EFFECTS: Readonly<Record<string, Partial<Effects>>> = {
  off: WITHOUT_ANTI_ALIASING,
  toksvig: { toksvig: true, geometricAA: false },
  geometric: { toksvig: false, geometricAA: true },
  both: { toksvig: true, geometricAA: true },
};

/** Every format with every effect, named `<format>/<effect>`. */
export const HIGHLIGHT_CASES: readonly HighlightCase[] = HIGHLIGHT_FORMATS.flatMap((format) =>
  Object.entries(HIGHLIGHT_EFFECTS).map(([effect, effects]) => ({ name: `${format}/${effect}`, format, effects })),
);

/** The setup of DISTANT_HIGHLIGHT around a view (the scene's light and pitch, its yaw and distance replaced). */
export function distantSetup(view: View): AliasingSetup {
  const { size, factor, distance, yaws } = DISTANT_HIGHLIGHT;
  return { width: size, height: size, factor, views: yaws.map((yaw) => ({ ...view, yaw, distance })) };
}

/** What `mapsMade` needs of the map set (src/workbench/map-set.ts). */
export interface MapsToMake extends EventTarget {
  request(format: NormalFormat): void;
  variant(format: NormalFormat): unknown;
  failure(format: NormalFormat): string | null;
}

/** Asks for every map in `formats` and settles once each is made (rejects with the first one that cannot be, or after two minutes). */
export async function mapsMade(maps: MapsToMake, formats: readonly NormalFormat[]): Promise<void> {
  const wanted = [...new Set(formats)];
  for (const format of wanted) maps.request(format);
  const failed = () => wanted.find((format) => maps.failure(format) !== null);
  await until(() => failed() !== undefined || wanted.every((format) => maps.variant(format)), 'the maps to measure', [maps]);
  const format = failed();
  if (format) throw new Error(`The ${format} map could not be made: ${maps.failure(format)}`);
}

/**
 * The Free lab's section on a distant highlight: its figures, quoted from the shipped results
 * (bench/results/mip-figures.json for the length a level keeps, bench/results/highlight-results.json
 * for the flicker, the error and the time; tests/unit/lesson/distance-figures.test.ts checks each
 * against its file to the decimals shown), the paragraphs in a language, and the view that shows it.
 */
import { builtInMapById, type BuiltInMapId } from '../assets/manifest';
import { num, t, type Language } from '../i18n/i18n';
import type { Scene } from '../scene/scene';

export const DISTANCE_FIGURES = {
  map: 'wavy',
  shininess: 256,
  /** The truth's mean length lost at a level (mip-figures.json, `referenceLengthLost`), in %, 2 decimals. */
  lengthLost: { 4: 0.47, 5: 1.66 },
  /** Per map and case (highlight-results.json's `<format>/<effect>`), as a % of the truth's mean light, 1 decimal. */
  flicker: {
    'rgba8/off': 34.4,
    'rgba8/toksvig': 17.6,
    'rgba8/geometric': 23.2,
    'bc1/off': 57.8,
    'bc1/toksvig': 35.3,
    'bc5/off': 36.2,
    'bc5/toksvig': 18.7,
  },
  meanError: { 'rgba8/off': 30.1, 'rgba8/toksvig': 18.1, 'rgba8/geometric': 31.6 },
  /** × the reference's time per fragment, magnified, with its 95 % interval, 2 decimals. */
  time: {
    specular: { value: 1.16, low: 1.13, high: 1.18 },
    toksvig: { value: 1.34, low: 1.33, high: 1.36 },
    'geometric-aa': { value: 1.2, low: 1.17, high: 1.22 },
  },
  renderer: 'SwiftShader',
} as const satisfies { map: BuiltInMapId } & Record<string, unknown>;

/** Toksvig's exponent for a highlight of exponent `s` over normals whose mean has length `length`. */
export function toksvigExponent(s: number, length: number): number {
  return (s * length) / (length + s * (1 - length));
}

const percent = (value: number, lang: Language, digits = 1) => `${num(value, digits, lang)} %`;

function timeText(ratio: { value: number; low: number; high: number }, lang: Language): string {
  const vars = { value: num(ratio.value, 2, lang), low: num(ratio.low, 2, lang), high: num(ratio.high, 2, lang) };
  return t(ratio.low <= 1 && ratio.high >= 1 ? 'cost.time.same' : 'cost.time.ratio', vars, lang);
}

/** The section's paragraphs in `lang` (the `distance` and `cost` sections of texts loaded). */
export function distanceParagraphs(lang: Language): string[] {
  const f = DISTANCE_FIGURES;
  const exponent = (level: 4 | 5) => num(toksvigExponent(f.shininess, 1 - f.lengthLost[level] / 100), 0, lang);
  const shininess = num(f.shininess, 0, lang);
  return [
    t(
      'distance.why',
      {
        shininess,
        map: builtInMapById(f.map).label[lang],
        lost4: percent(f.lengthLost[4], lang, 2),
        lost5: percent(f.lengthLost[5], lang, 2),
      },
      lang,
    ),
    t('distance.toksvig', { shininess, exponent4: exponent(4), exponent5: exponent(5) }, lang),
    t(
      'distance.figures',
      {
        flickerOff: percent(f.flicker['rgba8/off'], lang),
        flickerToksvig: percent(f.flicker['rgba8/toksvig'], lang),
        flickerGeometric: percent(f.flicker['rgba8/geometric'], lang),
        errorOff: percent(f.meanError['rgba8/off'], lang),
        errorToksvig: percent(f.meanError['rgba8/toksvig'], lang),
        errorGeometric: percent(f.meanError['rgba8/geometric'], lang),
        bc1Off: percent(f.flicker['bc1/off'], lang),
        bc1Toksvig: percent(f.flicker['bc1/toksvig'], lang),
        bc5Off: percent(f.flicker['bc5/off'], lang),
        bc5Toksvig: percent(f.flicker['bc5/toksvig'], lang),
        timeSpecular: timeText(f.time.specular, lang),
        timeToksvig: timeText(f.time.toksvig, lang),
        timeGeometric: timeText(f.time['geometric-aa'], lang),
        renderer: f.renderer,
      },
      lang,
    ),
    t('distance.try', { shininess }, lang),
  ];
}

/** How far "Show me from afar" moves the camera: the cube a few dozen pixels wide (about 55 on an 800-pixel-high canvas). */
export const AFAR_DISTANCE = 40;

/** The scene "Show me from afar" opens: the wavy map at shininess 256, grey, the light just above the camera, far away, no anti-aliasing yet. */
export function afarScene(scene: Scene): Scene {
  return {
    ...scene,
    map: DISTANCE_FIGURES.map,
    shininess: DISTANCE_FIGURES.shininess,
    effects: {
      ...scene.effects,
      diffuse: true,
      normalMap: true,
      specular: true,
      lightingOnly: true,
      errorView: false,
      differenceView: false,
      toksvig: false,
      geometricAA: false,
    },
    view: { ...scene.view, yaw: 0, pitch: 0, lightAzimuth: 0, lightElevation: 10, distance: AFAR_DISTANCE },
    debug: null,
  };
}

/**
 * The lesson's guided path: from the colour texel alone to the extra objective. Each step has
 * its own fragment shader (loaded in the editor), the view it opens on (camera, light, built-in
 * map, effects: what shows its point, unless the link names them), and, where it teaches a
 * mistake, a "show me the mistake" toggle (the SHOW_MISTAKE define). Texts in the course's
 * language (Spanish) and in English.
 */
import step1 from '../../shaders/steps/1-colour.frag?raw';
import step2 from '../../shaders/steps/2-diffuse.frag?raw';
import step3 from '../../shaders/steps/3-no-tbn.frag?raw';
import step4 from '../../shaders/steps/4-tbn.frag?raw';
import step5 from '../../shaders/steps/5-normalize.frag?raw';
import step6 from '../../shaders/steps/6-z-stripped.frag?raw';
import { builtInMapById, type BuiltInMapId } from '../assets/manifest';
import { num, type Language } from '../i18n/i18n';
import { CUBE_FRAGMENT } from '../shader/lesson-shaders';
import { DEFAULT_EFFECTS, DEFAULT_SHININESS, DEFAULT_VIEW, type Effects, type MapChoice, type View } from '../scene/scene';

export { LANGUAGES, type Language } from '../i18n/i18n';

interface StepText {
  title: string;
  body: string;
  /** The toggle's label and what it shows, for steps that teach a mistake. */
  mistake?: string;
}

export interface Step {
  id: string;
  /** File name shown in messages and downloads. */
  file: string;
  /**
   * The step's own shader as a template: its code, with a marker per comment line whose text is
   * in the table of texts (src/shader/shader-comments.ts); `shaderText` gives it in a language.
   */
  shader: string;
  /** The effects the step sets; the overlay and the normal transform stay as the student left them. */
  effects: Omit<Effects, 'mistake' | 'overlay' | 'normalMatrix'>;
  maps: MapChoice;
  /** The camera and the light it opens on. */
  view: View;
  /** The built-in map it opens on. */
  map: BuiltInMapId;
  /** The highlight's exponent it opens on (it matters where the step's effects have the highlight on). */
  shininess: number;
  hasMistake: boolean;
  text: Record<Language, StepText>;
}

const single = (left: MapChoice['left'] = 'bc1'): MapChoice => ({ left, right: null, divider: 0.5 });
const lit = {
  diffuse: true,
  normalMap: true,
  errorView: false,
  courseSamplerName: false,
  specular: false,
  lightingOnly: false,
  differenceView: false,
  ignoreHandedness: false,
  toksvig: false,
  geometricAA: false,
};
/**
 * Light from high above, a little to the left: the three faces in sight get clearly different
 * N·L (0.47 the front, +Z; 0.17 the left, −X; 0.87 the top), and on every face a bump's upper
 * edge is lit and its lower edge dark, so a bump lit from the wrong side is plain to see.
 */
const HIGH_LIGHT = { lightAzimuth: -20, lightElevation: 60 };

/**
 * The shipped figures step 6 quotes (public/assets/tiles-figures.json, made by `npm run assets`):
 * the panels-and-rivets map's mean angular error (degrees) of DXT1 and of Z-stripped DXT1, by how
 * far the source normal leans from the surface's, and over the whole map. Bands are given to 2
 * decimals, the worst texel to 1; tests/unit/lesson/step-figures.test.ts checks every figure and every
 * "wins"/"loses" against the file, so the text cannot drift from the numbers.
 */
export const Z_STRIPPING_FIGURES = {
  map: 'tiles',
  wins: [
    { from: 0, to: 15, bc1: 0.84, stripped: 0.83 },
    { from: 15, to: 30, bc1: 6.6, stripped: 6.32 },
  ],
  loses: [
    { from: 30, to: 45, bc1: 3.72, stripped: 4.0 },
    { from: 45, to: 60, bc1: 1.83, stripped: 2.15 },
  ],
  mean: { bc1: 1.16, stripped: 1.18 },
  max: { bc1: 43.0, stripped: 34.1 },
} as const satisfies { map: BuiltInMapId } & Record<string, unknown>;

type Band = { from: number; to: number; bc1: number; stripped: number };
const degrees = (value: number, lang: Language, digits = 2) => `${num(value, digits, lang)}°`;
const bandText = (band: Band, lang: Language) =>
  `${lang === 'es' ? 'de' : 'from'} ${band.from} ${lang === 'es' ? 'a' : 'to'} ${band.to}°, ${degrees(band.bc1, lang)} → ${degrees(band.stripped, lang)}`;

/** Step 6's reading of the figures, in each language, from Z_STRIPPING_FIGURES. */
function zStrippingFigures(lang: Language): string {
  const f = Z_STRIPPING_FIGURES;
  const wins = f.wins.map((band) => bandText(band, lang)).join('; ');
  const loses = f.loses.map((band) => bandText(band, lang)).join('; ');
  const mean = `${degrees(f.mean.bc1, lang)} → ${degrees(f.mean.stripped, lang)}`;
  const max = `${degrees(f.max.bc1, lang, 1)} → ${degrees(f.max.stripped, lang, 1)}`;
  const name = builtInMapById(f.map).label[lang];
  return lang === 'es'
    ? `Las cifras del mapa «${name}» (error angular medio, DXT1 → sin Z, según cuánto se inclina la normal): quitar z gana donde la normal se inclina poco (${wins}) y pierde donde se inclina más (${loses}), porque al reconstruir z el error de x e y crece como 1 / z. En todo el mapa la media casi no cambia (${mean}), aunque el peor texel mejora (${max}).`
    : `The figures of the “${name}” map (mean angular error, DXT1 → Z-stripped, by how far the normal leans): removing z wins where the normal leans little (${wins}) and loses where it leans more (${loses}), because rebuilding z magnifies the error of x and y by about 1 / z. Over the whole map the mean hardly changes (${mean}), though the worst texel improves (${max}).`;
}

export const STEPS: readonly Step[] = [
  {
    id: 'colour',
    file: '1-colour.frag',
    shader: step1,
    effects: { ...lit, diffuse: false, normalMap: false },
    maps: single(),
    view: { ...DEFAULT_VIEW },
    map: 'wavy',
    shininess: DEFAULT_SHININESS,
    hasMistake: true,
    text: {
      es: {
        title: '1. El texel de color',
        body: 'El shader solo lee la textura de color en la unidad 0. El programa fija una vez, al iniciar, qué unidad lee cada sampler: glUniform1i(tex_diffuse, 0) y glUniform1i(tex_normals, 1).',
        mistake:
          'Muéstrame el error del enunciado: el shader declara tex_image y el programa busca "tex_diffuse". glGetUniformLocation devuelve −1 (un GLint con signo), glUniform1i no hace nada… y la imagen sale bien por suerte, porque un sampler sin fijar lee la unidad 0.',
      },
      en: {
        title: '1. The colour texel',
        body: 'The shader only reads the colour texture on unit 0. The program sets, once at start-up, which unit each sampler reads: glUniform1i(tex_diffuse, 0) and glUniform1i(tex_normals, 1).',
        mistake:
          'Show me the course text’s slip: the shader declares tex_image and the program looks up "tex_diffuse". glGetUniformLocation returns −1 (a signed GLint), glUniform1i does nothing… and the picture is right by luck, because an unset sampler reads unit 0.',
      },
    },
  },
  {
    id: 'diffuse',
    file: '2-diffuse.frag',
    shader: step2,
    effects: { ...lit, normalMap: false },
    maps: single(),
    view: { ...DEFAULT_VIEW, ...HIGH_LIGHT }, // one brightness per face, a different one on each
    map: 'wavy',
    shininess: DEFAULT_SHININESS,
    hasMistake: true,
    text: {
      es: {
        title: '2. Luz difusa con la normal del vértice',
        body: 'Color × (ambiente + max(N·L, 0)) con la normal que trae el vértice, renormalizada tras la interpolación. En un cubo cada cara es plana: una sola intensidad por cara.',
        mistake: 'Muéstrame el error: escribir la luz lineal sin codificarla a sRGB. La pantalla espera sRGB y todo sale demasiado oscuro.',
      },
      en: {
        title: '2. Diffuse light with the vertex normal',
        body: 'Colour × (ambient + max(N·L, 0)) with the vertex normal, renormalised after interpolation. Every face of a cube is flat: one brightness per face.',
        mistake:
          'Show me the mistake: writing linear light without encoding it to sRGB. The screen expects sRGB, and everything comes out too dark.',
      },
    },
  },
  {
    id: 'no-tbn',
    file: '3-no-tbn.frag',
    shader: step3,
    effects: lit,
    maps: single(),
    view: { ...DEFAULT_VIEW, ...HIGH_LIGHT }, // step 2's light: the top face should be the brightest, and is not
    map: 'tiles', // bevels and rivets: which way each one is lit is plain to see
    shininess: DEFAULT_SHININESS,
    hasMistake: false,
    text: {
      es: {
        title: '3. El mapa de normales sin TBN',
        body: 'Leemos la normal del mapa (texel × 2 − 1) y la usamos como si estuviera en espacio de mundo. Solo la cara +Z, cuyo espacio tangente coincide con los ejes del mundo, sale bien: en las demás la luz llega desde donde no está. El mapa guarda direcciones relativas a cada cara.',
      },
      en: {
        title: '3. The normal map without TBN',
        body: 'We read the map’s normal (texel × 2 − 1) and use it as if it were in world space. Only the +Z face, whose tangent space matches the world axes, looks right: on the others the light comes from where it is not. The map stores directions relative to each face.',
      },
    },
  },
  {
    id: 'tbn',
    file: '4-tbn.frag',
    shader: step4,
    effects: lit,
    maps: single(),
    view: { ...DEFAULT_VIEW, ...HIGH_LIGHT, distance: 4.5 }, // closer: the rivets and bevels, each lit from above
    map: 'tiles',
    shininess: DEFAULT_SHININESS,
    hasMistake: true,
    text: {
      es: {
        title: '4. TBN: del espacio tangente al de mundo',
        body: 'T y N llegan del vértice ya en espacio de mundo; B = cross(N, T) completa la base y TBN = mat3(T, B, N) lleva la normal del mapa al mundo. Ahora todas las caras se iluminan bien. (La normal del texel aún no se normaliza: eso es el paso siguiente.)',
        mistake:
          'Muéstrame el error: cross(T, N) en lugar de cross(N, T). B apunta al revés y cada relieve se ilumina desde el lado equivocado.',
      },
      en: {
        title: '4. TBN: from tangent space to world space',
        body: 'T and N arrive from the vertex already in world space; B = cross(N, T) completes the basis, and TBN = mat3(T, B, N) takes the map’s normal to the world. Now every face is lit right. (The texel’s normal is not normalised yet: that is the next step.)',
        mistake:
          'Show me the mistake: cross(T, N) instead of cross(N, T). B points the other way, and every bump is lit from the wrong side.',
      },
    },
  },
  {
    id: 'normalize',
    file: '5-normalize.frag',
    shader: step5,
    effects: lit,
    maps: single(),
    view: { ...DEFAULT_VIEW, ...HIGH_LIGHT, distance: 4 }, // closer: the blotches follow 4×4 blocks
    map: 'tiles',
    shininess: DEFAULT_SHININESS,
    hasMistake: true,
    text: {
      es: {
        title: '5. Desempaquetar y normalizar',
        body: 'texel × 2 − 1 pasa de [0, 1] a [−1, 1], y normalize() devuelve la longitud 1: los formatos de textura (8 bits, y más aún DXT1) no guardan vectores unitarios. Como TBN es ortonormal, N = TBN · n conserva esa longitud.',
        mistake:
          'Muéstrame el error: sin normalize(). Cada normal un poco corta o larga escala la luz difusa: manchas sutiles de brillo que siguen a los bloques de DXT1.',
      },
      en: {
        title: '5. Unpack and normalise',
        body: 'texel × 2 − 1 takes [0, 1] to [−1, 1], and normalize() restores unit length: texture formats (8 bits, DXT1 even more) do not store unit vectors. TBN is orthonormal, so N = TBN · n keeps that length.',
        mistake:
          'Show me the mistake: no normalize(). Each slightly short or long normal scales the diffuse light: faint blotches of brightness that follow DXT1’s blocks.',
      },
    },
  },
  {
    id: 'z-stripped',
    file: '6-z-stripped.frag',
    shader: step6,
    effects: { ...lit, specular: true },
    maps: { left: 'bc1', right: 'bc1-xy', divider: 0.5 },
    // The front face under a low light from the right, its highlight sweeping across the panels:
    // the highlight turns with the normal far faster than N·L, so DXT1's 4×4 blocks show in it
    // (tests/e2e/views.spec.ts measures how many pixels change against the uncompressed map).
    view: { yaw: -25, pitch: 20, distance: 4, lightAzimuth: 20, lightElevation: 8 },
    map: 'tiles',
    shininess: 64,
    hasMistake: true,
    text: {
      es: {
        title: '6. Objetivo extra: DXT1 contra DXT1 sin Z',
        body: `A la izquierda, el mapa en DXT1; a la derecha, el mismo mapa sin el canal azul antes de comprimir, con z reconstruida de x² + y² + z² = 1. El brillo especular delata los bloques de 4×4 que la luz difusa disimula: míralos con la lupa o con la vista de diferencia. ${zStrippingFigures('es')} Lo que elimina los bloques es un formato que guarde x e y por separado: BC5 o DXT5nm.`,
        mistake:
          'Muéstrame el error: sqrt(1 − x² − y²) sin max(0, …). La compresión deja algunos (x, y) fuera del círculo unidad, y la raíz de un negativo es NaN.',
      },
      en: {
        title: '6. Extra objective: DXT1 against Z-stripped DXT1',
        body: `On the left, the map in DXT1; on the right, the same map with its blue channel removed before compression and z rebuilt from x² + y² + z² = 1. The specular highlight gives away the 4×4 blocks that diffuse light hides: look at them with the loupe or the difference view. ${zStrippingFigures('en')} What removes the blocks is a format that stores x and y separately: BC5 or DXT5nm.`,
        mistake:
          'Show me the mistake: sqrt(1 − x² − y²) without max(0, …). Compression leaves some (x, y) outside the unit circle, and the square root of a negative is NaN.',
      },
    },
  },
  {
    id: 'workbench',
    file: CUBE_FRAGMENT.name,
    shader: CUBE_FRAGMENT.source,
    effects: lit,
    maps: { left: 'bc1', right: 'bc1-xy', divider: 0.5 },
    view: { ...DEFAULT_VIEW },
    map: 'wavy',
    shininess: DEFAULT_SHININESS,
    hasMistake: false,
    text: {
      es: {
        title: 'Laboratorio libre',
        body: 'El shader completo de la lección, con todos sus efectos como #defines: elige los mapas de cada lado, activa y desactiva efectos, y edítalo.',
      },
      en: {
        title: 'Free lab',
        body: 'The lesson’s whole shader, every effect a #define: pick each side’s map, switch effects on and off, and edit it.',
      },
    },
  },
];

/** What a step opens on, whole: its camera and light, map, highlight, effects and maps. */
export interface Opening {
  view: View;
  map: BuiltInMapId;
  shininess: number;
  effects: Effects;
  maps: MapChoice;
}

/** A step's opening view; the effects a step leaves alone (overlay, normal transform) at their defaults, no mistake shown. */
export function openingOf(step: Step): Opening {
  return {
    view: { ...step.view },
    map: step.map,
    shininess: step.shininess,
    effects: { ...DEFAULT_EFFECTS, ...step.effects, mistake: false },
    maps: { ...step.maps },
  };
}

export function stepById(id: string | null): Step | null {
  return STEPS.find((step) => step.id === id) ?? null;
}

/** The page's language: the browser's, if it prefers Spanish, else English. */
export function languageFrom(preferred: readonly string[]): Language {
  for (const tag of preferred) {
    const base = tag.toLowerCase().split('-')[0];
    if (base === 'es') return 'es';
    if (base === 'en') return 'en';
  }
  return 'en';
}

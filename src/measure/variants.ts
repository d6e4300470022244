/**
 * The accuracy choices the lesson measures, each as the #defines, the mesh, the effects and the
 * normal map it draws with. Shader variants read the uncompressed map, so only the shader's own
 * error shows; texture variants use the lab's full shader, so only the format's error shows.
 */
import { t, type Language } from '../i18n/i18n';
import type { Effects } from '../scene/scene';
import type { EncodeQuality, NormalFormat } from '../texture/normal-codec';

export interface CostVariant {
  id: string;
  /** In English, as the results files record it; the page shows `variantLabel` in its language. */
  label: string;
  kind: 'shader' | 'texture';
  format: NormalFormat;
  /** The encoder's effort for the map (texture variants); shader variants read RGBA8 at `high`. */
  quality: EncodeQuality;
  /**
   * The lesson's cube; the same cube under a non-uniform scale (where the normal matrix matters);
   * or the sphere, whose per-vertex frames are interpolated (where re-orthogonalising T matters).
   */
  mesh: 'cube' | 'scaled-cube' | 'sphere';
  effects: Readonly<Partial<Effects>>;
  defines: Readonly<Record<string, boolean>>;
}

/** A choice's name in a language, from the table of texts (src/i18n/strings/cost.ts). */
export function variantLabel(variant: Pick<CostVariant, 'id' | 'kind' | 'format' | 'quality'>, lang?: Language): string {
  if (variant.kind === 'shader') return t(`cost.variant.${variant.id}`, undefined, lang);
  return t(
    'cost.variant.texture',
    { format: t(`cost.format.${variant.format}`, undefined, lang), effort: t(`cost.effort.${variant.quality}`, undefined, lang) },
    lang,
  );
}

/** The few words beside a choice's point on the plot. */
export function variantShortLabel(variant: Pick<CostVariant, 'id' | 'kind' | 'format' | 'quality'>, lang?: Language): string {
  if (variant.kind === 'shader') return t(`cost.short.${variant.id}`, undefined, lang);
  return t(
    'cost.short.texture',
    {
      format: t(`cost.format.short.${variant.format}`, undefined, lang),
      effort: t(`cost.effort.short.${variant.quality}`, undefined, lang),
    },
    lang,
  );
}

const shader = (
  id: string,
  defines: Record<string, boolean> = {},
  mesh: CostVariant['mesh'] = 'cube',
  effects: Partial<Effects> = {},
): CostVariant => ({
  id,
  label: t(`cost.variant.${id}`, undefined, 'en'),
  kind: 'shader',
  format: 'rgba8',
  quality: 'high',
  mesh,
  effects,
  defines,
});

const TEXTURE_FORMATS: readonly NormalFormat[] = ['bc1', 'bc1-xy', 'bc3n', 'bc5'];

const texture = (format: NormalFormat, quality: EncodeQuality): CostVariant => {
  const variant = { id: `${format}-${quality}`, kind: 'texture', format, quality, mesh: 'cube', effects: {}, defines: {} } as const;
  return { ...variant, label: variantLabel(variant, 'en') };
};

/** On the scaled cube the normal goes through the inverse transpose (the `normalMatrix` effect). */
const scaled = { normalMatrix: true } as const;

export const COST_VARIANTS: readonly CostVariant[] = [
  shader('reference'),
  shader('no-normalize', { NO_NORMALIZE: true }),
  shader('derivative-tbn', { DERIVATIVE_TBN: true }),
  shader('mediump', { MEDIUMP: true }),
  shader('sphere', {}, 'sphere'),
  shader('sphere-no-reorthogonalize', { NO_REORTHOGONALIZE: true }, 'sphere'),
  shader('sphere-derivative-tbn', { DERIVATIVE_TBN: true }, 'sphere'),
  shader('scaled-normal-matrix', {}, 'scaled-cube', scaled),
  shader('scaled-derivative-tbn', { DERIVATIVE_TBN: true }, 'scaled-cube', scaled),
  shader('scaled-model-matrix', {}, 'scaled-cube', { normalMatrix: false }),
  ...TEXTURE_FORMATS.flatMap((format) => [texture(format, 'fast'), texture(format, 'high')]),
];

/**
 * The distant highlight's choices, timed by the same harness as a set of their own (`measure({
 * set: 'highlight' })`, `npm run bench`): the highlight alone, and with each anti-aliasing effect.
 * Their shading normal is the reference's (they change the exponent, not N), so their error is
 * measured another way: against a supersampled picture of a distant cube (src/measure/highlight-aliasing.ts).
 */
export const HIGHLIGHT_VARIANTS: readonly CostVariant[] = [
  shader('specular', {}, 'cube', { specular: true }),
  shader('toksvig', {}, 'cube', { specular: true, toksvig: true }),
  shader('geometric-aa', {}, 'cube', { specular: true, geometricAA: true }),
];

/** The sets a measurement can take: the cost panel's, and the distant highlight's. */
export const VARIANT_SETS = { cost: COST_VARIANTS, highlight: HIGHLIGHT_VARIANTS } as const;

/**
 * What the timing harness times, as data (pure): the *probes*, one per distinct program and
 * sampling, and which probe stands for each row of the cost table.
 *
 * - Shader choices are timed by the program they compile to, magnified (half a texel per pixel:
 *   level 0, where fetching is cheapest and the shader's own arithmetic shows most). Rows that
 *   compile to the same program (the sphere with the reference's defines, say) share one probe:
 *   per fragment they cost the same, whatever the mesh (the harness draws a screen-filling quad,
 *   so a mesh's vertex work is not in it).
 * - Texture formats are timed per format, magnified and minified (four texels per pixel: mip
 *   level 2), from a 2048² chain (big-texture.ts), against RGBA8 sampled the same way. Each of
 *   these probes samples a texture of its own that nothing else reads, RGBA8 included (a second
 *   copy, not the reference's): each is then read once per repeat and finds the caches in the
 *   same state, where a texture read by every anchor would be warm and flatter its format.
 * - The harness's own probes: *empty* (the reference's draws with every fragment scissored
 *   away: the cost that does not grow with fragments, which must stay under 5 % of what is
 *   timed), *constant* (the same draws with a one-colour shader: the fixed cost of having the
 *   fragments at all, subtracted from every probe), *reference-again* (the reference timed as a
 *   second, separate probe: the noise floor, whose interval should contain 1) and *loop-N* (the
 *   reference plus N iterations of arithmetic: must come out slower, more so as N grows).
 */
import { planPasses, DEFAULT_EFFECTS } from '../scene/scene';
import type { NormalFormat } from '../texture/normal-codec';
import type { CostVariant } from './variants';

export type Sampling = 'magnified' | 'minified';

/** Texels of level 0 per pixel along each axis: under 1 magnifies, over 1 minifies (log2 of it is the mip level). */
export const TEXELS_PER_PIXEL: Readonly<Record<Sampling, number>> = { magnified: 0.5, minified: 4 };

export type ProbeKind = 'empty' | 'constant' | 'lab' | 'synthetic';

export interface Probe {
  id: string;
  kind: ProbeKind;
  /** The normal map it samples (the constant shader samples none, but keeps the reference's draws). */
  format: NormalFormat;
  /** Which copy of that map: probes with the same key sample the same texture object. */
  texture: string;
  sampling: Sampling;
  /** The lab shader's #defines: the pass's for its format and effects, and the variant's own. */
  defines: Readonly<Record<string, boolean>>;
  /** Loop iterations of a synthetic probe. */
  iterations?: number;
  /** The probe its time is compared with (null for the references and the harness's fixed costs). */
  reference: string | null;
}

/** Which probe gives a row its time, magnified and (texture rows) minified. */
export interface RowProbes {
  magnified: string;
  minified: string | null;
}

export interface TimingPlan {
  probes: Probe[];
  rows: Map<string, RowProbes>;
}

export const REFERENCE_PROBE = 'reference';
/** The references of the texture formats: RGBA8 from a copy of its own, magnified and minified. */
export const FORMAT_REFERENCES: Readonly<Record<Sampling, string>> = { magnified: 'rgba8:magnified', minified: 'rgba8:minified' };

/** The defines a variant's program compiles with: its pass's (format and effects) and its own. */
export function programDefines(variant: Pick<CostVariant, 'format' | 'effects' | 'defines'>): Record<string, boolean> {
  const [pass] = planPasses({
    effects: { ...DEFAULT_EFFECTS, ...variant.effects },
    maps: { left: variant.format, right: null, divider: 0.5 },
    variant: variant.defines,
  });
  return pass.defines;
}

const defineKey = (defines: Readonly<Record<string, boolean>>) =>
  Object.keys(defines)
    .filter((k) => defines[k])
    .sort()
    .join('+');

/**
 * The probes the given rows need, the harness's own always included, each once; `synthetic`
 * lists the loop lengths to time.
 */
export function planTiming(variants: readonly CostVariant[], synthetic: readonly number[]): TimingPlan {
  const base = programDefines({ format: 'rgba8', effects: {}, defines: {} });
  const probes = new Map<string, Probe>();
  const add = (probe: Omit<Probe, 'texture'> & { texture?: string }) => {
    if (!probes.has(probe.id)) probes.set(probe.id, { ...probe, texture: probe.texture ?? probe.format });
    return probe.id;
  };
  const harness = { format: 'rgba8', sampling: 'magnified', defines: base } as const;
  add({ id: 'empty', kind: 'empty', ...harness, reference: null });
  add({ id: 'constant', kind: 'constant', ...harness, reference: null });
  add({ id: REFERENCE_PROBE, kind: 'lab', ...harness, reference: null });
  add({ id: 'reference-again', kind: 'lab', ...harness, reference: REFERENCE_PROBE });
  for (const iterations of synthetic)
    add({ id: `loop-${iterations}`, kind: 'synthetic', ...harness, iterations, reference: REFERENCE_PROBE });
  const rows = new Map<string, RowProbes>();
  for (const variant of variants) {
    const defines = programDefines(variant);
    if (variant.kind === 'shader') {
      const key = defineKey(defines);
      const id = key === defineKey(base) && variant.format === 'rgba8' ? REFERENCE_PROBE : `shader:${key}`;
      rows.set(variant.id, {
        magnified: add({ id, kind: 'lab', format: variant.format, sampling: 'magnified', defines, reference: REFERENCE_PROBE }),
        minified: null,
      });
      continue;
    }
    const at = (sampling: Sampling) => {
      // RGBA8 from its own copy: its time against the reference's shows what a texture costs that the caches have not just seen.
      add({
        id: FORMAT_REFERENCES[sampling],
        kind: 'lab',
        format: 'rgba8',
        texture: 'rgba8:own',
        sampling,
        defines: base,
        reference: sampling === 'magnified' ? REFERENCE_PROBE : null,
      });
      return add({
        id: `${variant.format}:${sampling}`,
        kind: 'lab',
        format: variant.format,
        sampling,
        defines,
        reference: FORMAT_REFERENCES[sampling],
      });
    };
    rows.set(variant.id, { magnified: at('magnified'), minified: at('minified') });
  }
  return { probes: [...probes.values()], rows };
}

/**
 * The accuracy choices the lesson measures, each as the #defines, the mesh, the effects and the
 * normal map it draws with. Shader variants read the uncompressed map, so only the shader's own
 * error shows; texture variants use the lab's full shader, so only the format's error shows.
 */
import type { Effects } from '../scene/scene';
import type { EncodeQuality, NormalFormat } from '../texture/normal-formats';

export interface CostVariant {
  id: string;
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

const shader = (id: string, label: string, defines: Record<string, boolean> = {}, mesh: CostVariant['mesh'] = 'cube', effects: Partial<Effects> = {}): CostVariant =>
  ({ id, label, kind: 'shader', format: 'rgba8', quality: 'high', mesh, effects, defines });

const FORMAT_LABELS: ReadonlyArray<[NormalFormat, string]> = [
  ['bc1', 'DXT1 (BC1), z stored'],
  ['bc1-xy', 'Z-stripped DXT1, z rebuilt'],
  ['bc3n', 'DXT5nm (BC3)'],
  ['bc5', 'BC5 (RGTC2)'],
];

const texture = (format: NormalFormat, label: string, quality: EncodeQuality): CostVariant =>
  ({ id: `${format}-${quality}`, label: `${label}, ${quality} encoder`, kind: 'texture', format, quality, mesh: 'cube', effects: {}, defines: {} });

/** On the scaled cube the normal goes through the inverse transpose (the `normalMatrix` effect). */
const scaled = { normalMatrix: true } as const;

export const COST_VARIANTS: readonly CostVariant[] = [
  shader('reference', 'reference: highp, normalise, precomputed tangents, RGBA8'),
  shader('no-normalize', 'no normalise after unpacking', { NO_NORMALIZE: true }),
  shader('derivative-tbn', 'tangent frame from screen-space derivatives (no tangent attribute)', { DERIVATIVE_TBN: true }),
  shader('mediump', 'mediump instead of highp', { MEDIUMP: true }),
  shader('sphere', 'sphere: per-vertex tangents, T re-orthogonalised per fragment', {}, 'sphere'),
  shader('sphere-no-reorthogonalize', 'sphere: per-vertex tangents, T as interpolated', { NO_REORTHOGONALIZE: true }, 'sphere'),
  shader('sphere-derivative-tbn', 'sphere: tangent frame from screen-space derivatives', { DERIVATIVE_TBN: true }, 'sphere'),
  shader('scaled-normal-matrix', 'non-uniform scale: N through the inverse transpose', {}, 'scaled-cube', scaled),
  shader('scaled-derivative-tbn', 'non-uniform scale: tangent frame from screen-space derivatives', { DERIVATIVE_TBN: true }, 'scaled-cube', scaled),
  shader('scaled-model-matrix', 'non-uniform scale: the lesson’s mat3(model) for N', {}, 'scaled-cube', { normalMatrix: false }),
  ...FORMAT_LABELS.flatMap(([format, label]) => [texture(format, label, 'fast'), texture(format, label, 'high')]),
];

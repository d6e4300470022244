/**
 * The accuracy choices the lesson measures, each as the #defines and the normal map it draws
 * with. Shader variants read the uncompressed map, so only the shader's own error shows;
 * texture variants use the lab's full shader, so only the format's error shows.
 */
import type { NormalFormat } from '../texture/normal-formats';

export interface CostVariant {
  id: string;
  label: string;
  kind: 'shader' | 'texture';
  format: NormalFormat;
  defines: Readonly<Record<string, boolean>>;
}

export const COST_VARIANTS: readonly CostVariant[] = [
  { id: 'reference', label: 'reference: highp, normalise, precomputed tangents, RGBA8', kind: 'shader', format: 'rgba8', defines: {} },
  { id: 'no-normalize', label: 'no normalise after unpacking', kind: 'shader', format: 'rgba8', defines: { NO_NORMALIZE: true } },
  { id: 'derivative-tbn', label: 'tangent frame from screen-space derivatives (no tangent attribute)', kind: 'shader', format: 'rgba8', defines: { DERIVATIVE_TBN: true } },
  { id: 'mediump', label: 'mediump instead of highp', kind: 'shader', format: 'rgba8', defines: { MEDIUMP: true } },
  { id: 'bc1', label: 'DXT1 (BC1), z stored', kind: 'texture', format: 'bc1', defines: {} },
  { id: 'bc1-xy', label: 'Z-stripped DXT1, z rebuilt', kind: 'texture', format: 'bc1-xy', defines: {} },
  { id: 'bc3n', label: 'DXT5nm (BC3)', kind: 'texture', format: 'bc3n', defines: {} },
  { id: 'bc5', label: 'BC5 (RGTC2)', kind: 'texture', format: 'bc5', defines: {} },
];

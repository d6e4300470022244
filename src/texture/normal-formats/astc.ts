/**
 * ASTC 4×4 LDR as ARM's astcenc writes normal maps (-normal): x in RGB, y in alpha, z rebuilt.
 * The page has no ASTC encoder: `npm run assets` makes these files with astcenc.
 */
import type { NormalFormatDescriptor } from './descriptor';

export const astc = {
  id: 'astc',
  texture: 'astc',
  bitsPerTexel: 8,
  layout: 'xy-ra',
  define: 'NORMAL_XY_RA',
  labelKey: 'format.astc',
  label: 'ASTC 4×4 (x in RGB, y in alpha)',
  encoder: null,
} as const satisfies NormalFormatDescriptor<'astc'>;

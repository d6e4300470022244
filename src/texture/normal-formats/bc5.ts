/** BC5 (RGTC2 / ATI2): x in red, y in green, each its own BC4 block; z rebuilt. */
import type { NormalFormatDescriptor } from './descriptor';

export const bc5 = {
  id: 'bc5',
  texture: 'bc5',
  bitsPerTexel: 8,
  layout: 'xy-rg',
  define: 'Z_FROM_XY',
  labelKey: 'format.bc5',
  label: 'BC5 (RGTC2)',
  encoder: { codec: 'bc5' },
} as const satisfies NormalFormatDescriptor<'bc5'>;

/** DXT1 (BC1), 4 bits per texel, x y z in RGB: the course's format. */
import type { NormalFormatDescriptor } from './descriptor';

export const bc1 = {
  id: 'bc1',
  texture: 'bc1',
  bitsPerTexel: 4,
  layout: 'xyz',
  define: null,
  labelKey: 'format.bc1',
  label: 'DXT1 (BC1)',
  encoder: { codec: 'bc1', metric: 'normal' },
} as const satisfies NormalFormatDescriptor<'bc1'>;

/** DXT5nm (BC3n): x in BC3's alpha block, y in its 6-bit green, the two best-coded channels; z rebuilt. */
import type { NormalFormatDescriptor } from './descriptor';

export const bc3n = {
  id: 'bc3n',
  texture: 'bc3',
  bitsPerTexel: 8,
  layout: 'xy-ag',
  define: 'NORMAL_XY_AG',
  labelKey: 'format.bc3n',
  label: 'DXT5nm (BC3, x in alpha)',
  encoder: { codec: 'bc3n' },
} as const satisfies NormalFormatDescriptor<'bc3n'>;

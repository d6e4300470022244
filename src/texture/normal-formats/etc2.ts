/** ETC2 RGB, 4 bits per texel, x y z in RGB: the phones' DXT1. */
import type { NormalFormatDescriptor } from './descriptor';

export const etc2 = {
  id: 'etc2',
  texture: 'etc2',
  bitsPerTexel: 4,
  layout: 'xyz',
  define: null,
  labelKey: 'format.etc2',
  label: 'ETC2 RGB',
  encoder: { codec: 'etc2', metric: 'normal' },
} as const satisfies NormalFormatDescriptor<'etc2'>;

/** BC7 (BPTC), 8 bits per texel, x y z in RGB, from our mode-6 encoder (one subset: the lab can turn it over for GL). */
import type { NormalFormatDescriptor } from './descriptor';

export const bc7 = {
  id: 'bc7',
  texture: 'bc7',
  bitsPerTexel: 8,
  layout: 'xyz',
  define: null,
  labelKey: 'format.bc7',
  label: 'BC7 (BPTC)',
  encoder: { codec: 'bc7-mode6' },
} as const satisfies NormalFormatDescriptor<'bc7'>;

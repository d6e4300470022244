/** Z-stripped DXT1: BC1 with blue zeroed, so red and green get the endpoints; z rebuilt from x and y. */
import type { NormalFormatDescriptor } from './descriptor';

export const bc1XY = {
  id: 'bc1-xy',
  texture: 'bc1',
  bitsPerTexel: 4,
  layout: 'xy-rg',
  define: 'Z_FROM_XY',
  labelKey: 'format.bc1-xy',
  label: 'Z-stripped DXT1',
  encoder: { codec: 'bc1', metric: 'normal-xy' },
} as const satisfies NormalFormatDescriptor<'bc1-xy'>;

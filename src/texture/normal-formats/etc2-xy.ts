/** Z-stripped ETC2 RGB: blue left free, z rebuilt from x and y. */
import type { NormalFormatDescriptor } from './descriptor';

export const etc2XY = {
  id: 'etc2-xy',
  texture: 'etc2',
  bitsPerTexel: 4,
  layout: 'xy-rg',
  define: 'Z_FROM_XY',
  labelKey: 'format.etc2-xy',
  label: 'Z-stripped ETC2 RGB',
  encoder: { codec: 'etc2', metric: 'normal-xy' },
} as const satisfies NormalFormatDescriptor<'etc2-xy'>;

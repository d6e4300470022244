/** EAC RG11: x in red, y in green, 11 bits each (two R11 blocks): the phones' BC5; z rebuilt. */
import type { NormalFormatDescriptor } from './descriptor';

export const eacRG = {
  id: 'eac-rg',
  texture: 'eac-rg',
  bitsPerTexel: 8,
  layout: 'xy-rg',
  define: 'Z_FROM_XY',
  labelKey: 'format.eac-rg',
  label: 'EAC RG11',
  encoder: { codec: 'eac-rg' },
} as const satisfies NormalFormatDescriptor<'eac-rg'>;

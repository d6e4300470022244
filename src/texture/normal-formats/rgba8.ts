/** RGBA8, uncompressed, 32 bits per texel: x y z as bytes, the truth the others are measured against. */
import type { NormalFormatDescriptor } from './descriptor';

export const rgba8 = {
  id: 'rgba8',
  texture: 'rgba8',
  bitsPerTexel: 32,
  layout: 'xyz',
  define: null,
  labelKey: 'format.rgba8',
  label: 'RGBA8 (uncompressed)',
  encoder: { codec: 'rgba8' },
} as const satisfies NormalFormatDescriptor<'rgba8'>;

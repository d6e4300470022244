/**
 * The normal-map formats by name, as every panel shows them. The formats' own names (DXT1, BC5,
 * ETC2, EAC) are proper names and stay; what is said about them is translated.
 */
import type { Section } from '../i18n';

export const formats: Section = {
  'format.rgba8': { es: 'RGBA8 (sin comprimir)', en: 'RGBA8 (uncompressed)' },
  'format.bc1': { es: 'DXT1 (BC1)', en: 'DXT1 (BC1)' },
  'format.bc1-xy': { es: 'DXT1 sin Z', en: 'Z-stripped DXT1' },
  'format.bc3n': { es: 'DXT5nm (BC3, x en alfa)', en: 'DXT5nm (BC3, x in alpha)' },
  'format.bc5': { es: 'BC5 (RGTC2)', en: 'BC5 (RGTC2)' },
  'format.etc2': { es: 'ETC2 RGB', en: 'ETC2 RGB' },
  'format.etc2-xy': { es: 'ETC2 RGB sin Z', en: 'Z-stripped ETC2 RGB' },
  'format.eac-rg': { es: 'EAC RG11', en: 'EAC RG11' },
  'format.astc': { es: 'ASTC 4×4 (x en RGB, y en alfa)', en: 'ASTC 4×4 (x in RGB, y in alpha)' },
  'format.bc7': { es: 'BC7 (BPTC)', en: 'BC7 (BPTC)' },
  'format.noEncoder.astc': {
    es: 'La página no tiene codificador ASTC; los mapas ASTC los hace astcenc de ARM (astcenc -cl mapa.png mapa.astc 4x4 -medium -normal): trae el archivo .astc que haga.',
    en: 'The page has no ASTC encoder; ASTC maps are made by ARM’s astcenc (astcenc -cl map.png map.astc 4x4 -medium -normal): bring the .astc file it makes.',
  },
  'effort.fast': { es: 'rápido', en: 'fast' },
  'effort.high': { es: 'alto', en: 'high' },
  'effort.file': { es: 'de su archivo', en: 'from its file' },
};

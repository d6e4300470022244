/**
 * The devices the lab stands in for and what follows for a map (src/ui/profile-table.ts, the
 * device switch's sentences in src/ui/messages.ts and src/app/controls.ts), and the guess of a
 * brought map's green convention (src/app/workbench.ts). Loaded when a device is chosen, the
 * profile table opens or a map is brought (i18n/table.ts). Format and extension names (S3TC,
 * ASTC, BC7, UASTC, ETC1S, KTX2Loader) are proper names.
 */
import type { Section } from '../i18n';

export const profiles: Section = {
  'profiles.device.desktop': { es: 'Un ordenador de escritorio', en: 'A desktop computer' },
  'profiles.device.android': { es: 'Un móvil Android', en: 'An Android phone' },
  'profiles.device.iphone': { es: 'Un iPhone', en: 'An iPhone' },
  'profiles.device.core': { es: 'WebGL2 sin extensiones', en: 'WebGL2 without extensions' },
  'profiles.status.noExtension': {
    es: '{device} no puede muestrear {format}: le falta {extension}. Por eso el mapa se ha decodificado en la CPU y se ha subido como {internal}, como tendría que hacerlo allí una página: los mismos texels, {size} en la GPU.',
    en: '{device} cannot sample {format}: it lacks {extension}. So the map was decoded on the CPU and uploaded as {internal}, as a page would have to do there: the same texels, {size} on the GPU.',
  },
  'profiles.status.compressed': {
    es: '{device} muestrea {format} tal cual: subido comprimido como {internal}, {size} en la GPU.',
    en: '{device} samples {format} as it is: uploaded compressed as {internal}, {size} on the GPU.',
  },
  'profiles.menu.native': { es: '{format} — nativo', en: '{format} — native' },
  'profiles.menu.cpu': { es: '{format} — vía CPU', en: '{format} — via the CPU' },

  'profiles.explain': {
    es: 'Qué formatos muestrea tal cual cada dispositivo, cuánto ocupan y cuánto se desvían en este mapa, y a qué formato transcodificaría el KTX2Loader de three.js un archivo Basis. El selector «Dispositivo», junto al cubo, hace que el laboratorio muestree como ese dispositivo.',
    en: 'Which formats each device samples as they are, what they take and how far they stray on this map, and what three.js’s KTX2Loader would transcode a Basis file to. The Device select beside the cube makes the lab sample as that device does.',
  },
  'profiles.caption': {
    es: 'Por dispositivo, los formatos que muestrea de forma nativa, con su tamaño en la GPU (KiB, con todos los mipmaps) y su error angular medio / máximo en el nivel 0. Lo que prefieren las cifras: ★ el de menor error medio entre los formatos comprimidos de menos bits por texel; ◆ el de menor error medio entre todos los comprimidos. KTX2Loader (three.js r187) transcodifica UASTC y ETC1S al primero de su lista que tenga el dispositivo; ≠ marca dónde no es el formato que prefieren las cifras (UASTC frente a ◆, ETC1S frente a ★).',
    en: 'Per device, the formats it samples natively, with their size on the GPU (KiB, all mip levels) and their mean / max angular error at level 0. What the numbers favour: ★ the lowest mean error among the compressed formats with the fewest bits per texel; ◆ the lowest mean error among all compressed formats. KTX2Loader (three.js r187) transcodes UASTC and ETC1S to the first on its list that the device has; ≠ marks where that is not the format the numbers favour (UASTC against ◆, ETC1S against ★).',
  },
  'profiles.col.device': { es: 'Dispositivo', en: 'Device' },
  'profiles.col.formats': { es: 'Formatos nativos: tamaño, media / máx.', en: 'Native formats: size, mean / max' },
  'profiles.col.favoured': { es: 'Según las cifras', en: 'By the numbers' },
  'profiles.col.uastc': { es: 'KTX2Loader con UASTC', en: 'KTX2Loader with UASTC' },
  'profiles.col.etc1s': { es: 'KTX2Loader con ETC1S', en: 'KTX2Loader with ETC1S' },
  'profiles.entry': { es: '{format}: {size}, {mean} / {max}', en: '{format}: {size}, {mean} / {max}' },
  'profiles.entry.missing': { es: '{format}: {size}, sin medir', en: '{format}: {size}, not measured' },
  'profiles.entry.elsewhere': {
    es: '{format}: {size}, lo hace astcenc, no la página: trae su archivo .astc para medirlo',
    en: '{format}: {size}, made by astcenc, not by the page: bring its .astc file to measure it',
  },
  'profiles.smallest': { es: '★ {format} (el mejor con {bits} bits/texel)', en: '★ {format} (the best at {bits} bits/texel)' },
  'profiles.best': { es: '◆ {format} (el menor error medio)', en: '◆ {format} (the lowest mean error)' },
  'profiles.onlyRgba8': {
    es: 'solo RGBA8: no hay formato comprimido entre el que elegir',
    en: 'RGBA8 only: no compressed format to choose from',
  },
  'profiles.none': { es: 'aún no hay nada medido', en: 'nothing measured yet' },
  'profiles.basis.differs': { es: '{target} ≠ no es lo que prefieren las cifras', en: '{target} ≠ not what the numbers favour' },
  'profiles.basis.figures': {
    es: '{pick}; el archivo de Basis de este mapa: {mean}° de media, {bits} bits por texel',
    en: '{pick}; this map’s Basis file: mean {mean}°, {bits} bits per texel',
  },
  'profiles.basis.same': { es: '{target} = lo que prefieren las cifras', en: '{target} = what the numbers favour' },
  'profiles.target.astc-4x4': { es: 'ASTC 4×4', en: 'ASTC 4×4' },
  'profiles.target.bc7': { es: 'BC7', en: 'BC7' },
  'profiles.target.bc1': { es: 'BC1 (DXT1)', en: 'BC1 (DXT1)' },
  'profiles.target.bc3': { es: 'BC3 (DXT5)', en: 'BC3 (DXT5)' },
  'profiles.target.etc1': { es: 'ETC1', en: 'ETC1' },
  'profiles.target.etc2': { es: 'ETC2 RGBA', en: 'ETC2 RGBA' },
  'profiles.target.pvrtc': { es: 'PVRTC', en: 'PVRTC' },
  'profiles.target.rgba32': { es: 'RGBA32 (sin comprimir)', en: 'RGBA32 (uncompressed)' },
  'profiles.source.shipped': {
    es: 'Cifras de {name} que trae la lección (esfuerzo {effort}).',
    en: 'The figures of {name} that the lesson ships ({effort} effort).',
  },
  'profiles.source.measured': {
    es: 'Cifras de {name} medidas en este navegador (esfuerzo {effort}).',
    en: 'The figures of {name} measured in this browser ({effort} effort).',
  },
  'profiles.measureMissing': { es: 'Medir lo que falta ({count} formatos)', en: 'Measure what is missing ({count} formats)' },

  'profiles.green.opengl': {
    es: 'Parece de la convención OpenGL (verde hacia arriba), con una confianza del {percent} %: es una estimación a partir de las pendientes del mapa.',
    en: 'Looks like OpenGL convention (green up), confidence {percent} %: a guess from the map’s slopes.',
  },
  'profiles.green.directx': {
    es: 'Parece de la convención DirectX (verde hacia abajo), con una confianza del {percent} %: es una estimación a partir de las pendientes del mapa. Si lo es, marca «El verde apunta hacia abajo».',
    en: 'Looks like DirectX convention (green down), confidence {percent} %: a guess from the map’s slopes. If it is, tick “Green points down”.',
  },
  'profiles.green.unsure': {
    es: 'No se puede saber hacia dónde apunta el verde (confianza del {percent} %): las pendientes del mapa no lo deciden.',
    en: 'Cannot tell which way green points (confidence {percent} %): the map’s slopes do not decide it.',
  },
  'profiles.green.flip': {
    es: 'El verde apunta hacia abajo (DirectX): invertir la componente y antes de codificar',
    en: 'Green points down (DirectX): flip y before encoding',
  },
};

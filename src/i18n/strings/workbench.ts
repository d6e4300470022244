/** The compression workbench: its explanation, tables, pictures, work line and messages (src/app/workbench.ts, src/ui/workbench-panel.ts). */
import type { Section } from '../i18n';

export const workbench: Section = {
  'workbench.profiles': { es: 'En cada dispositivo', en: 'On each device' },
  'workbench.title': { es: 'Banco de compresión', en: 'Compression workbench' },
  'workbench.explain': {
    es: 'DXT1 (BC1) guarda cada bloque de 4×4 como dos colores de 16 bits y dieciséis índices de 2 bits: cuatro direcciones por bloque, y por eso un mapa de normales en DXT1 sale a bloques («blocky»). El objetivo extra del enunciado quita el azul (z) antes de comprimir y lo reconstruye en el shader a partir de x² + y² + z² = 1. Mídelo: las cifras de abajo son el ángulo, en grados, entre cada normal decodificada y la original. Reconstruir z multiplica el error de x e y por 1 / z, más o menos, así que quitar la Z ayuda en las pendientes suaves y perjudica en las pronunciadas; lo que de verdad elimina los bloques es un formato que codifique x e y por separado (BC5, o DXT5nm con x en alfa).',
    en: 'DXT1 (BC1) stores each 4×4 block as two 16-bit colours and sixteen 2-bit indices: four directions per block, which is why a DXT1 normal map looks blocky. The course’s extra objective removes blue (z) before compressing and rebuilds it in the shader from x² + y² + z² = 1. Measure it: the numbers below are the angle, in degrees, between each decoded normal and the source. Rebuilding z magnifies the error of x and y by about 1 / z, so Z-stripping helps gentle slopes and hurts steep ones; what truly removes the blocks is a format that codes x and y separately (BC5, or DXT5nm with x in alpha).',
  },
  'workbench.bring': {
    es: 'Trae tu propio mapa de normales (PNG, JPEG, DDS, KTX2 o .astc; convención de OpenGL, verde hacia arriba), o suéltalo sobre el cubo:',
    en: 'Bring your own normal map (PNG, JPEG, DDS, KTX2 or .astc; OpenGL convention, green up), or drop it on the cube:',
  },
  'workbench.doctor': {
    es: 'El doctor: qué les pasa a tu mapa o a tu modelo',
    en: 'The doctor: what is wrong with your map or your model',
  },
  'workbench.choose': { es: 'Elegir un archivo…', en: 'Choose a file…' },
  'workbench.effort': { es: 'Esfuerzo del codificador', en: 'Encoder effort' },
  'workbench.measureAll': { es: 'Medir todos los formatos', en: 'Measure every format' },
  'workbench.progress': { es: 'Progreso de la codificación', en: 'Encoding progress' },
  'workbench.cancel': { es: 'Cancelar', en: 'Cancel' },
  'workbench.numbers': {
    es: 'Error angular respecto al original, nivel 0 (grados), y lo que cuesta cada formato y esfuerzo: bytes en la GPU y tiempo del codificador en este navegador (todos los niveles de mipmap)',
    en: 'Angular error against the source, level 0 (degrees), and what each format and effort costs: bytes on the GPU, and the encoder’s time in this browser (all mip levels)',
  },
  'workbench.col.format': { es: 'Formato', en: 'Format' },
  'workbench.col.effort': { es: 'esfuerzo', en: 'effort' },
  'workbench.col.bits': { es: 'bits / texel', en: 'bits / texel' },
  'workbench.col.bytes': { es: 'bytes en la GPU', en: 'GPU bytes' },
  'workbench.col.mean': { es: 'media', en: 'mean' },
  'workbench.col.rms': { es: 'RMS', en: 'RMS' },
  'workbench.col.p99': { es: 'percentil 99', en: '99th pct.' },
  'workbench.col.max': { es: 'máx.', en: 'max' },
  'workbench.col.encode': { es: 'codificación', en: 'encode' },
  'workbench.col.file': { es: 'archivo', en: 'DDS' },
  'workbench.tilt': {
    es: 'Error angular medio según cuánto se inclina la normal original respecto a la normal de la superficie',
    en: 'Mean angular error by how far the source normal leans from the surface normal',
  },
  'workbench.tilt.effort': {
    es: 'Error angular medio según cuánto se inclina la normal original respecto a la normal de la superficie (esfuerzo {effort})',
    en: 'Mean angular error by how far the source normal leans from the surface normal ({effort} effort)',
  },
  'workbench.tilt.texels': { es: 'texels en la franja', en: 'texels in the band' },
  'workbench.tilt.band': { es: '{from}–{to}°', en: '{from}–{to}°' },
  'workbench.errorLeft': { es: 'Error angular del mapa de la izquierda, por texel', en: 'Angular error of the left map, per texel' },
  'workbench.errorRight': { es: 'Error angular del mapa de la derecha, por texel', en: 'Angular error of the right map, per texel' },
  'workbench.legend': { es: 'Leyenda de colores del error angular', en: 'Colour legend of the angular error' },
  'workbench.legend.top': { es: '≥ {value}°', en: '≥ {value}°' },
  /** A side's label over the cube: "DXT1 (BC1) · 4 bits/texel · 170.7 KiB · mean 0.72° · max 3.44°". */
  'workbench.side.bits': { es: '{bits} bits/texel', en: '{bits} bits/texel' },
  'workbench.side.mean': { es: 'media {value}', en: 'mean {value}' },
  'workbench.side.max': { es: 'máx. {value}', en: 'max {value}' },
  'workbench.side.measuring': { es: 'midiendo…', en: 'measuring…' },
  'workbench.side.failed': { es: 'no se ha podido medir', en: 'could not be measured' },
  'workbench.caption': { es: '{format}: media {mean}, máx. {max}', en: '{format}: mean {mean}, max {max}' },
  'workbench.caption.measuring': { es: '{format}: midiendo…', en: '{format}: measuring…' },
  'workbench.encodeTime': { es: '{ms} ms ({rate} MPix/s)', en: '{ms} ms ({rate} MPix/s)' },
  'workbench.download': { es: 'Descargar', en: 'Download' },
  'workbench.download.label': {
    es: 'Descargar {format}, esfuerzo {effort}, como {container}',
    en: 'Download {format}, {effort} effort, as {container}',
  },
  'workbench.gain.lower': {
    es: 'En este mapa, quitar la Z reduce el error angular medio de DXT1 un {percent} % ({from} → {to}) y lleva el peor texel de {maxFrom} a {maxTo}, con los mismos 4 bits por texel.',
    en: "On this map, Z-stripping lowers DXT1's mean angular error by {percent} % ({from} → {to}) and changes the worst texel from {maxFrom} to {maxTo}, at the same 4 bits per texel.",
  },
  'workbench.gain.raise': {
    es: 'En este mapa, quitar la Z aumenta el error angular medio de DXT1 un {percent} % ({from} → {to}) y lleva el peor texel de {maxFrom} a {maxTo}, con los mismos 4 bits por texel.',
    en: "On this map, Z-stripping raises DXT1's mean angular error by {percent} % ({from} → {to}) and changes the worst texel from {maxFrom} to {maxTo}, at the same 4 bits per texel.",
  },
  'workbench.reading': { es: 'Leyendo {name}…', en: 'Reading {name}…' },
  'workbench.encoding': {
    es: 'Codificando: {format}, esfuerzo {effort}, {percent} %',
    en: 'Encoding: {format}, {effort} effort, {percent} %',
  },
  'workbench.encodingFile': {
    es: 'Codificando {name}: {format}, esfuerzo {effort}, {percent} %',
    en: 'Encoding {name}: {format}, {effort} effort, {percent} %',
  },
  'workbench.bringFailed': {
    es: '{name} no se ha podido usar: {reason} Se mantienen los mapas anteriores.',
    en: '{name} could not be used: {reason} The previous maps stay.',
  },
  'workbench.cancelledFile': {
    es: 'Se ha cancelado {name}; se mantienen los mapas anteriores.',
    en: 'Cancelled {name}; the previous maps stay.',
  },
  'workbench.cancelledMeasure': {
    es: 'Se ha cancelado la medida de {name}; vuelve a pedirla con «Medir todos los formatos».',
    en: 'Cancelled the measurement of {name}; ask again with “Measure every format”.',
  },
  'workbench.failure': { es: '{format} de {name}: {reason}', en: '{format} of {name}: {reason}' },
  'workbench.notEncoded': {
    es: '{name} no se ha podido codificar; se mantienen los mapas anteriores.',
    en: '{name} could not be encoded; the previous maps stay.',
  },
  'workbench.nowShowing': { es: 'Ahora se muestra {name} ({width}×{height}).', en: 'Now showing {name} ({width}×{height}).' },
  'workbench.encoderStopped': {
    es: 'El codificador se ha detenido de forma inesperada; no se ha perdido nada, y volverá a arrancar con el próximo mapa.',
    en: 'The encoder stopped unexpectedly; nothing was lost, and it will restart for the next map.',
  },
  'workbench.outOfTurn': { es: 'El codificador ha respondido fuera de turno.', en: 'The encoder answered out of turn.' },
  'workbench.basis.codec': { es: 'Codificar en Basis Universal', en: 'Encode as Basis Universal' },
  'workbench.basis.uastc': { es: 'UASTC (8 bits/téxel, zstd)', en: 'UASTC (8 bits/texel, zstd)' },
  'workbench.basis.etc1s': { es: 'ETC1S (unos 1–2 bits/téxel, BasisLZ)', en: 'ETC1S (about 1–2 bits/texel, BasisLZ)' },
  'workbench.basis.encode': { es: 'Codificar', en: 'Encode' },
  'workbench.basis.save': { es: 'Guardar el .ktx2', en: 'Save the .ktx2' },
  'workbench.basis.shipped': { es: 'Usar el archivo de basisu', en: 'Use basisu’s file' },
  'workbench.basis.shipped.label': {
    es: 'Usar el archivo de basisu: medir el archivo Basis {codec} de {name} que hizo basisu, la herramienta de línea de órdenes (viene con la lección)',
    en: 'Use basisu’s file: measure the Basis {codec} file of {name} that basisu, the command-line tool, made (it comes with the lesson)',
  },
  'workbench.basis.stage.shipped': {
    es: 'Basis {codec}: descargando el archivo de basisu y el transcodificador…',
    en: 'Basis {codec}: fetching basisu’s file and the transcoder…',
  },
  'workbench.basis.save.label': {
    es: 'Guardar el archivo Basis {codec} (.ktx2) de {name}',
    en: 'Save the Basis {codec} file (.ktx2) of {name}',
  },
  'workbench.basis.stage.loading': {
    es: 'Basis {codec}: cargando el codificador (3,4 MB la primera vez)…',
    en: 'Basis {codec}: loading the encoder (3.4 MB the first time)…',
  },
  'workbench.basis.stage.loaded': { es: 'Basis {codec}: preparando el mapa…', en: 'Basis {codec}: handing in the map…' },
  'workbench.basis.stage.source': {
    es: 'Basis {codec}: codificando todos los niveles (el codificador no informa de su avance)…',
    en: 'Basis {codec}: encoding every level (the encoder reports no progress of its own)…',
  },
  'workbench.basis.stage.encoded': {
    es: 'Basis {codec}: leyendo y midiendo el archivo escrito…',
    en: 'Basis {codec}: reading and measuring the written file…',
  },
  'workbench.basis.done': {
    es: 'Basis {codec} de {name}: {kib} en el archivo ({bits} bits/téxel con todos los niveles), codificado en {seconds} s. {measured}',
    en: 'Basis {codec} of {name}: {kib} in the file ({bits} bits/texel with every level), encoded in {seconds} s. {measured}',
  },
  'workbench.basis.cancelled': {
    es: 'Se ha cancelado la codificación Basis {codec}; se mantienen los mapas anteriores.',
    en: 'Cancelled the Basis {codec} encode; the previous maps stay.',
  },
  'workbench.basis.loadFailed': {
    es: 'No se ha podido cargar el codificador Basis Universal ({reason}); se mantienen los mapas anteriores.',
    en: 'The Basis Universal encoder could not be loaded ({reason}); the previous maps stay.',
  },
  'workbench.basis.failed': {
    es: 'El codificador Basis Universal no ha podido codificar {codec} ({reason}); se mantienen los mapas anteriores.',
    en: 'The Basis Universal encoder could not encode {codec} ({reason}); the previous maps stay.',
  },
  'workbench.basis.refused': {
    es: 'El archivo Basis {codec} recién escrito no se ha podido leer ({reason}); se mantienen los mapas anteriores.',
    en: 'The Basis {codec} file just written could not be read ({reason}); the previous maps stay.',
  },
  'workbench.noMap': { es: 'No hay ningún mapa cargado.', en: 'No map is loaded.' },
};

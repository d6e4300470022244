/**
 * What is wrong with a file someone brings: an image the browser cannot read, or a texture file
 * (DDS, KTX2, .astc) the lesson does not read (src/texture/, src/workbench/encode-worker.ts).
 * Container and format names (DDS, KTX2, FourCC, DXGI, vkFormat, DFD) are proper names.
 */
import type { Section } from '../i18n';

export const files: Section = {
  'file.gpu.measured': {
    es: '{name} es ahora el lado {format} de {map}: subido comprimido, decodificado por la GPU y medido contra {map}.',
    en: '{name} is now the {format} side of {map}: uploaded compressed, decoded by the GPU and measured against {map}.',
  },
  'file.gpu.size': {
    es: 'Es un archivo {format} de {width}×{height}, y el mapa en pantalla, {map}, mide {mapWidth}×{mapHeight}. Un archivo {format} se mide contra el mapa del que se hizo: trae antes ese mapa (PNG).',
    en: 'It is a {width}×{height} {format} file, and the map on screen, {map}, is {mapWidth}×{mapHeight}. A {format} file is measured against the map it was made from: bring that map (PNG) first.',
  },
  'file.gpu.unavailable': {
    es: 'Es un archivo {format}, y este dispositivo no lo puede mostrar: a su GPU le falta {extension} y la lección no tiene decodificador en la CPU para él.',
    en: 'It is a {format} file, and this device cannot show it: its GPU lacks {extension} and the lesson has no CPU decoder for it.',
  },
  'file.gpu.srgb': {
    es: 'Es un archivo {format} sRGB: guarda colores, y un mapa de normales son datos lineales (en astcenc, -cl y no -cs).',
    en: 'It is an sRGB {format} file: it holds colours, and a normal map is linear data (with astcenc, -cl rather than -cs).',
  },
  'file.gpu.astcColour': {
    es: 'Es un archivo ASTC 4×4 que guarda x, y, z en RGB (hecho sin -normal); la lección lee mapas ASTC como los hace astcenc -normal: x en RGB, y en alfa.',
    en: 'It is an ASTC 4×4 file that stores x, y, z in RGB (made without -normal); the lesson reads ASTC normal maps as astcenc -normal makes them: x in RGB, y in alpha.',
  },
  'file.gpu.noContext': {
    es: 'La GPU no está disponible ahora (el contexto WebGL se ha perdido), y solo ella decodifica este archivo. Vuelve a traerlo cuando regrese.',
    en: 'The GPU is not available just now (the WebGL context is lost), and only it decodes this file. Bring it again once it is back.',
  },
  'file.notImage': {
    es: 'Este archivo no es una imagen que el navegador sepa decodificar (se espera PNG o JPEG).',
    en: 'This file is not an image the browser can decode (PNG or JPEG expected).',
  },
  'file.imageTooBig': {
    es: 'La imagen mide {width}×{height}; el banco admite hasta {max}×{max}.',
    en: 'The image is {width}×{height}; the workbench takes up to {max}×{max}.',
  },
  'file.noPixels': {
    es: 'Este navegador no puede leer los píxeles de una imagen en un Worker.',
    en: 'This browser cannot read image pixels in a Worker.',
  },
  'file.ktx1': {
    es: 'Un archivo KTX 1: la lección lee KTX 2 (vuelve a guardarlo con `ktx create` o toktx) y DDS.',
    en: 'A KTX 1 file: the lesson reads KTX 2 (re-save it with `ktx create` or toktx) and DDS.',
  },
  'file.unknown': {
    es: 'No es un archivo de textura que la lección sepa leer: no empieza por "DDS ", ni por el identificador de KTX 2.0, ni por la marca de .astc.',
    en: 'Not a texture file the lesson reads: it starts with none of "DDS ", the KTX 2.0 identifier or the .astc magic.',
  },
  'file.noCPUDecoder': {
    es: '{format} no tiene aquí decodificador en la CPU: solo se puede mostrar donde la GPU lo muestrea.',
    en: '{format} has no decoder on the CPU here: it can only be shown where the GPU samples it.',
  },
  'file.dds.notBytes': { es: 'No es un archivo DDS: se esperaban bytes.', en: 'Not a DDS file: expected bytes.' },
  'file.dds.short': {
    es: 'No es un archivo DDS: {bytes} bytes no llegan a la cabecera de 128 bytes.',
    en: 'Not a DDS file: {bytes} bytes is shorter than the 128-byte header.',
  },
  'file.dds.magic': { es: 'No es un archivo DDS: no empieza por "DDS ".', en: 'Not a DDS file: it does not start with "DDS ".' },
  'file.dds.headerSize': {
    es: 'Cabecera DDS rota: el tamaño de la cabecera es {size}, no 124.',
    en: 'Broken DDS header: header size is {size}, not 124.',
  },
  'file.dds.pixelFormatSize': {
    es: 'Cabecera DDS rota: el tamaño del formato de píxel es {size}, no 32.',
    en: 'Broken DDS header: pixel-format size is {size}, not 32.',
  },
  'file.dds.size': {
    es: 'Tamaño de DDS no admitido, {width}×{height}: cada lado debe medir de 1 a {max}.',
    en: 'Unsupported DDS size {width}×{height}: each side must be 1 to {max}.',
  },
  'file.dds.cube': {
    es: 'DDS no admitido: los cube maps y las texturas de volumen no son mapas de normales.',
    en: 'Unsupported DDS: cube maps and volume textures are not normal maps.',
  },
  'file.dds.dx10Cut': { es: 'DDS truncado: la cabecera DX10 está cortada.', en: 'Truncated DDS: the DX10 header is cut off.' },
  'file.dds.dxgi': {
    es: 'Formato DDS no admitido: formato DXGI {format}; la lección lee RGBA8, BC1, BC3, BC4, BC5, BC7 y ASTC 4×4.',
    en: 'Unsupported DDS format: DXGI format {format}; the lesson reads RGBA8, BC1, BC3, BC4, BC5, BC7 and ASTC 4×4.',
  },
  'file.dds.not2D': { es: 'DDS no admitido: solo se leen texturas 2D sencillas.', en: 'Unsupported DDS: only plain 2D textures are read.' },
  'file.dds.array': {
    es: 'DDS no admitido: un array de texturas de {layers} capas.',
    en: 'Unsupported DDS: a texture array of {layers} layers.',
  },
  'file.dds.fourCC': {
    es: 'Compresión DDS no admitida, "{fourCC}"{hint}; la lección lee archivos DXT1, DXT5, ATI1/BC4U, ATI2/BC5U y DX10.',
    en: 'Unsupported DDS compression "{fourCC}"{hint}; the lesson reads DXT1, DXT5, ATI1/BC4U, ATI2/BC5U and DX10 files.',
  },
  /** What tools call a FourCC the lesson does not read, after its name. */
  'file.dds.fourCCHint': { es: ' ({hint})', en: ' ({hint})' },
  'file.dds.yuv': { es: 'Formato de píxel DDS no admitido: YUV.', en: 'Unsupported DDS pixel format: YUV.' },
  'file.dds.pixelFormat': {
    es: 'Formato de píxel DDS no admitido (flags 0x{flags}): ni está comprimido (FourCC) ni lo describen máscaras de bits RGB, de luminancia o de alfa.',
    en: 'Unsupported DDS pixel format (flags 0x{flags}): neither compressed (FourCC) nor described by RGB, luminance or alpha bit masks.',
  },
  'file.dds.levels': {
    es: 'DDS roto: declara {levels} niveles de mipmap, pero {width}×{height} tiene como mucho {most}.',
    en: 'Broken DDS: {levels} mip levels declared, but {width}×{height} has at most {most}.',
  },
  'file.dds.truncated': {
    es: 'DDS truncado: su cabecera pide {needed} bytes y el archivo tiene {bytes}.',
    en: 'Truncated DDS: its header needs {needed} bytes, the file has {bytes}.',
  },
  'file.dds.bitCount': {
    es: 'Formato de píxel DDS no admitido: {bits} bits por texel (se leen 8, 16, 24 o 32).',
    en: 'Unsupported DDS pixel format: {bits} bits per texel (8, 16, 24 or 32 are read).',
  },
  'file.dds.emptyMask': {
    es: 'Formato de píxel DDS roto: la máscara de {channel} está vacía.',
    en: 'Broken DDS pixel format: the {channel} mask is empty.',
  },
  'file.dds.maskTooWide': {
    es: 'Formato de píxel DDS roto: la máscara 0x{mask} no cabe en {bits} bits.',
    en: 'Broken DDS pixel format: mask 0x{mask} does not fit in {bits} bits.',
  },
  'file.dds.maskRuns': {
    es: 'Formato de píxel DDS roto: la máscara 0x{mask} no es un único tramo de bits.',
    en: 'Broken DDS pixel format: mask 0x{mask} is not one run of bits.',
  },
  'file.dds.masksOverlap': {
    es: 'Formato de píxel DDS roto: las máscaras de dos canales se solapan.',
    en: 'Broken DDS pixel format: two channel masks overlap.',
  },
  'file.ktx2.notBytes': { es: 'No es un archivo KTX2: se esperaban bytes.', en: 'Not a KTX2 file: expected bytes.' },
  'file.ktx2.short': {
    es: 'No es un archivo KTX2: {bytes} bytes no llegan a su identificador.',
    en: 'Not a KTX2 file: {bytes} bytes is shorter than its identifier.',
  },
  'file.ktx2.identifier': {
    es: 'No es un archivo KTX2: no empieza por el identificador de KTX 2.0.',
    en: 'Not a KTX2 file: it does not start with the KTX 2.0 identifier.',
  },
  'file.ktx2.format': {
    es: 'Formato KTX2 no admitido: vkFormat {format}; la lección lee RGBA8/RGB8/RG8/R8, BC1, BC3, BC4, BC5, BC7, ETC2 RGB, EAC R11/RG11 y ASTC 4×4.',
    en: 'Unsupported KTX2 format: vkFormat {format}; the lesson reads RGBA8/RGB8/RG8/R8, BC1, BC3, BC4, BC5, BC7, ETC2 RGB, EAC R11/RG11 and ASTC 4×4.',
  },
  'file.ktx2.supercompressed': {
    es: 'KTX2 no admitido: sus niveles están supercomprimidos con {scheme}; guárdalo sin supercompresión.',
    en: 'Unsupported KTX2: its levels are supercompressed with {scheme}; save it without supercompression.',
  },
  'file.ktx2.scheme': { es: 'el esquema {scheme}', en: 'scheme {scheme}' },
  'file.ktx2.size': {
    es: 'Tamaño de KTX2 no admitido, {width}×{height}: cada lado debe medir de 1 a {max} (las texturas 1D no son mapas de normales).',
    en: 'Unsupported KTX2 size {width}×{height}: each side must be 1 to {max} (1D textures are not normal maps).',
  },
  'file.ktx2.volume': {
    es: 'KTX2 no admitido: una textura 3D no es un mapa de normales.',
    en: 'Unsupported KTX2: a 3D texture is not a normal map.',
  },
  'file.ktx2.cube': {
    es: 'KTX2 no admitido: los cube maps no son mapas de normales.',
    en: 'Unsupported KTX2: cube maps are not normal maps.',
  },
  'file.ktx2.faces': { es: 'Cabecera KTX2 rota: faceCount vale {faces}.', en: 'Broken KTX2 header: faceCount is {faces}.' },
  'file.ktx2.array': {
    es: 'KTX2 no admitido: un array de texturas de {layers} capas.',
    en: 'Unsupported KTX2: a texture array of {layers} layers.',
  },
  'file.ktx2.noLevels': {
    es: 'KTX2 roto: levelCount 0 (mipmaps hechos por el cargador) no está permitido en un formato comprimido por bloques.',
    en: 'Broken KTX2: levelCount 0 (mips made by the loader) is not allowed for a block-compressed format.',
  },
  'file.ktx2.levels': {
    es: 'KTX2 roto: declara {levels} niveles de mipmap, pero {width}×{height} tiene como mucho {most}.',
    en: 'Broken KTX2: {levels} mip levels declared, but {width}×{height} has at most {most}.',
  },
  'file.ktx2.indexCut': { es: 'KTX2 truncado: el índice de niveles está cortado.', en: 'Truncated KTX2: the level index is cut off.' },
  'file.ktx2.region': {
    es: 'KTX2 truncado: {part} (bytes {from}–{to}) queda más allá del final del archivo, que tiene {bytes} bytes.',
    en: 'Truncated KTX2: its {part} (bytes {from}–{to}) lies past the end of the {bytes}-byte file.',
  },
  'file.ktx2.part.dfd': { es: 'el Data Format Descriptor', en: 'Data Format Descriptor' },
  'file.ktx2.part.keyValue': { es: 'el bloque de datos clave/valor', en: 'key/value data' },
  'file.ktx2.part.supercompression': { es: 'el bloque de datos de supercompresión', en: 'supercompression data' },
  'file.ktx2.part.level': { es: 'el nivel de mipmap {level}', en: 'mip level {level}' },
  'file.ktx2.dfdShort': {
    es: 'KTX2 roto: falta el Data Format Descriptor o es demasiado corto.',
    en: 'Broken KTX2: the Data Format Descriptor is missing or too short.',
  },
  'file.ktx2.levelLength': {
    es: 'KTX2 roto: el nivel de mipmap {level} ({width}×{height}) ocupa {length} bytes y su formato necesita {expected}.',
    en: 'Broken KTX2: mip level {level} ({width}×{height}) holds {length} bytes, its format needs {expected}.',
  },
  'file.ktx2.levelUncompressed': {
    es: 'KTX2 roto: la longitud sin comprimir del nivel de mipmap {level} no coincide con su longitud.',
    en: "Broken KTX2: mip level {level}'s uncompressed length disagrees with its length.",
  },
  'file.ktx2.parse': { es: 'KTX2 roto: {reason}', en: 'Broken KTX2: {reason}' },
  'file.ktx2.orientation': {
    es: 'KTX2 no admitido: KTXorientation "{orientation}" no guarda las filas de izquierda a derecha; la lección lee "rd" (la fila de arriba primero) y "ru" (la de abajo primero).',
    en: 'Unsupported KTX2: KTXorientation "{orientation}" does not store rows left to right; the lesson reads "rd" (top row first) and "ru" (bottom row first).',
  },
  'file.ktx2.model': {
    es: 'KTX2 roto: su Data Format Descriptor dice modelo de color {model}, y vkFormat {format} significa {expected}.',
    en: 'Broken KTX2: its Data Format Descriptor says colour model {model}, vkFormat {format} means {expected}.',
  },
  'file.basis.model': {
    es: 'KTX2 no admitido: vkFormat 0 con modelo de color {model}, que no es Basis Universal (ETC1S es 163, UASTC 166).',
    en: 'Unsupported KTX2: vkFormat 0 with colour model {model}, which is not Basis Universal (ETC1S is 163, UASTC 166).',
  },
  'file.basis.scheme': {
    es: 'Archivo Basis {codec} roto: su supercompresión es {scheme}, y {codec} va con {expected}.',
    en: 'Broken Basis {codec} file: its supercompression is {scheme}, and {codec} goes with {expected}.',
  },
  'file.basis.refused': {
    es: 'El transcodificador Basis de three.js rechaza este archivo (en {step}): está roto o no es un KTX2 de Basis que sepa leer.',
    en: 'three.js’s Basis transcoder refuses this file (at {step}): it is broken or not a Basis KTX2 it can read.',
  },
  'file.basis.noTarget': {
    es: 'KTX2Loader transcodificaría este archivo Basis a {target} en este dispositivo, y la lección no tiene ese formato.',
    en: 'KTX2Loader would transcode this Basis file to {target} on this device, and the lesson has no such format.',
  },
  'file.basis.noAlpha': {
    es: 'Este archivo Basis no tiene alfa: un mapa de normales en Basis guarda y en alfa (basisu -normal_map -separate_rg_to_color_alpha), así que no se puede leer como tal.',
    en: 'This Basis file has no alpha: a normal map in Basis keeps y in alpha (basisu -normal_map -separate_rg_to_color_alpha), so it cannot be read as one.',
  },
  'file.basis.load': {
    es: 'No se pudo cargar el transcodificador Basis de three.js: {reason}',
    en: 'three.js’s Basis transcoder could not be loaded: {reason}',
  },
  'file.basis.measured': {
    es: '{name} (Basis {codec}) se transcodificó a {target}, como haría KTX2Loader en este dispositivo; se muestra en el lugar de ASTC (x en RGB, y en alfa, como lo lee el shader) y se mide contra {map}.',
    en: '{name} (Basis {codec}) was transcoded to {target}, as KTX2Loader would on this device; it is shown in ASTC’s place (x in RGB, y in alpha, as the shader reads it) and measured against {map}.',
  },
  'file.basis.label': {
    es: 'Basis {codec} → {target} (x en RGB, y en alfa)',
    en: 'Basis {codec} → {target} (x in RGB, y in alpha)',
  },
  'file.basis.timeout': {
    es: 'no estaba listo al cabo de {seconds} s.',
    en: 'it was not ready after {seconds} s.',
  },
  'file.basis.fetch': {
    es: 'no llegó el archivo {url} (estado {status}).',
    en: 'the file {url} did not arrive (status {status}).',
  },
  'file.astc.magic': {
    es: 'No es un archivo .astc: no empieza por 0x5CA1AB13.',
    en: 'Not an .astc file: it does not start with 0x5CA1AB13.',
  },
  'file.astc.short': {
    es: 'Archivo .astc truncado: {bytes} bytes no llegan a su cabecera de 16 bytes.',
    en: 'Truncated .astc file: {bytes} bytes is shorter than its 16-byte header.',
  },
  'file.astc.blocks': {
    es: 'Archivo .astc no admitido: bloques de {blocks}; la lección lee ASTC 4×4.',
    en: 'Unsupported .astc file: {blocks} blocks; the lesson reads ASTC 4×4.',
  },
  'file.astc.slices': {
    es: 'Archivo .astc no admitido: {slices} cortes (una textura 3D no es un mapa de normales).',
    en: 'Unsupported .astc file: {slices} slices (a 3D texture is not a normal map).',
  },
  'file.astc.size': {
    es: 'Tamaño de .astc no admitido, {width}×{height}: cada lado debe medir de 1 a {max}.',
    en: 'Unsupported .astc size {width}×{height}: each side must be 1 to {max}.',
  },
  'file.astc.truncated': {
    es: 'Archivo .astc truncado: {width}×{height} necesita {needed} bytes y el archivo tiene {bytes}.',
    en: 'Truncated .astc file: {width}×{height} needs {needed} bytes, the file has {bytes}.',
  },
};

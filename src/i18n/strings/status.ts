/** "What the GPU got": the renderer's status in sentences (src/ui/messages.ts). */
import type { Section } from '../i18n';

export const status: Section = {
  'status.contextLost': {
    es: 'Se ha perdido el contexto de la GPU, así que no se dibuja nada hasta que el navegador lo devuelva; entonces se reconstruye todo. Tu texto del editor se conserva.',
    en: 'The GPU context was lost, so nothing is drawn until the browser gives it back; then everything is rebuilt. Your text in the editor is kept.',
  },
  'status.compressed': {
    es: '{format} subido comprimido con compressedTexImage2D como {internal}, con todos sus niveles de mipmap: {size} en la GPU.',
    en: '{format} uploaded compressed with compressedTexImage2D as {internal}, all mip levels, {size} on the GPU.',
  },
  'status.rgba8': { es: '{format} subido como RGBA8: {size} en la GPU.', en: '{format} uploaded as RGBA8, {size} on the GPU.' },
  'status.notFlippable': {
    es: '{format} se ha decodificado en la CPU y se ha subido como {internal} ({size} en la GPU): el laboratorio da la vuelta a cada textura para GL, y estos bloques no se pueden voltear sin decodificarlos. Los texels son los del propio formato.',
    en: "{format} was decoded on the CPU and uploaded as {internal} ({size} on the GPU): the lab turns every texture upside down for GL, and these blocks cannot be turned without decoding them. The texels are the format's own.",
  },
  'status.unavailable': {
    es: '{format} no está disponible en este dispositivo: su GPU no lo muestrea (le falta {extension}) y la lección no tiene decodificador en la CPU para él. Este lado muestra una normal plana (0, 0, 1); los demás mapas siguen en pantalla.',
    en: '{format} is not available on this device: its GPU does not sample it ({extension} is missing) and the lesson has no CPU decoder for it. This side shows a flat normal (0, 0, 1); the other maps stay on screen.',
  },
  'status.rowsTopDown': {
    es: '{format} subido comprimido como {internal} ({size} en la GPU) tal como viene en el archivo, con la fila de arriba primero: sus bloques no se pueden voltear sin decodificarlos, así que el sombreador del laboratorio lo lee en (u, 1 − v) (NORMAL_ROWS_TOP_DOWN). Un sombreador tuyo que lea tex_normals en v_uv lo verá al revés.',
    en: '{format} uploaded compressed as {internal} ({size} on the GPU) as the file holds it, top row first: its blocks cannot be turned over without decoding them, so the lab’s shader reads it at (u, 1 − v) (NORMAL_ROWS_TOP_DOWN). A shader of yours that reads tex_normals at v_uv sees it upside down.',
  },
  'status.noExtension': {
    es: 'esta GPU no puede muestrear {format} (le falta su extensión de texturas comprimidas, como a muchos móviles). El mapa se ha decodificado en la CPU y se ha subido como {internal}: los mismos texels, {size} en la GPU.',
    en: 'this GPU cannot sample {format} (its compressed-texture extension is missing, as on many phones). The map was decoded on the CPU and uploaded as {internal}: the same texels, {size} on the GPU.',
  },
  'status.noNormalMap': {
    es: 'No se lee ningún mapa de normales: no hay ninguna textura de mapa de normales en la GPU.',
    en: 'No normal map is read: no normal-map texture is on the GPU.',
  },
  'status.missingUniform': {
    es: 'El programa no tiene la variable uniform "{name}": el shader no declara "{name}", que la aplicación fija, así que getUniformLocation devuelve null (−1 en C) y cada llamada glUniform sobre ella no hace nada.',
    en: 'The program has no uniform "{name}": the shader does not declare "{name}", which the app sets, so getUniformLocation returns null (−1 in C) and every uniform call on it does nothing.',
  },
  'status.missingUniform.diffuse': {
    es: 'Si el color se sigue viendo es solo porque un sampler sin fijar lee la unidad de textura 0, donde está la textura de color: intercambia las unidades y se rompe sin avisar.',
    en: 'The colour still shows only because an unset sampler reads texture unit 0, where the colour texture is bound: swap the units and it breaks without a word.',
  },
  'status.compileError': { es: '{message}{place}.', en: '{message}{place}.' },
  'status.compileError.place': { es: ' ({file}, línea {line})', en: ' ({file}, line {line})' },
  'status.compileError.fallback': {
    es: 'Aún no ha compilado nada de tu texto, así que en su lugar se dibuja el shader del propio paso; tu texto sigue en el editor.',
    en: 'Nothing of your text has built yet, so the step’s own shader is drawn in its place; your text stays in the editor.',
  },
  'status.compileError.lastGood': { es: 'Se mantiene la última imagen buena.', en: 'The last good image stays.' },
};

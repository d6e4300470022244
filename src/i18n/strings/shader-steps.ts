/**
 * The comments of the steps' shaders: each step's worked example (shaders/steps/) and its
 * exercise's starter (shaders/exercise/), one entry per comment, in both languages; the shader
 * files hold a marker per comment line (src/shader/shader-comments.ts). `shader.shared.*` are
 * comments several files carry; a comment of several lines is one entry whose lines, in each
 * language, match its markers one for one.
 */
import type { Section } from '../i18n';

const lines = (...parts: string[]) => parts.join('\n');

export const shaderSteps: Section = {
  'shader.shared.world-space': { es: 'espacio de mundo', en: 'world space' },
  'shader.shared.unit-0-colour': {
    es: 'unidad 0: la textura de color (sRGB; el sampler la decodifica a lineal)',
    en: 'unit 0: the colour texture (sRGB; the sampler decodes it to linear)',
  },
  'shader.shared.unit-0': { es: 'unidad 0', en: 'unit 0' },
  'shader.shared.light-direction': { es: 'espacio de mundo, unitario, hacia la luz', en: 'world space, unit, towards the light' },
  'shader.shared.screen-expects-srgb': { es: 'la pantalla espera sRGB', en: 'the screen expects sRGB' },
  'shader.shared.unit-1': { es: 'unidad 1', en: 'unit 1' },
  'shader.shared.shininess': { es: 'el exponente del brillo', en: "the highlight's exponent" },
  'shader.colour.header': {
    es: lines(
      'Paso 1 — solo el texel de color.',
      'La textura de color está en la unidad de textura 0; el programa fijó tex_diffuse a 0 una sola vez, al iniciar.',
    ),
    en: lines(
      'Step 1 — the colour texel alone.',
      'The colour texture is bound to texture unit 0; the program set tex_diffuse to 0 once, at start-up.',
    ),
  },
  'shader.colour.course-slip': {
    es: 'El error del enunciado: el shader dice tex_image y el programa busca "tex_diffuse".',
    en: 'The course text\'s slip: the shader says tex_image, the program looks up "tex_diffuse".',
  },
  'shader.colour.starter.header': {
    es: lines(
      'Paso 1 — solo el texel de color. Tu ejercicio: leer la textura de color.',
      'La textura de color está en la unidad de textura 0; el programa fijó tex_diffuse a 0 una sola vez, al iniciar.',
    ),
    en: lines(
      'Step 1 — the colour texel alone. Your exercise: read the colour texture.',
      'The colour texture is bound to texture unit 0; the program set tex_diffuse to 0 once, at start-up.',
    ),
  },
  'shader.colour.starter.todo': {
    es: 'TODO: lee de tex_diffuse el texel de color en v_uv, en lugar de este color plano provisional.',
    en: 'TODO: read the colour texel at v_uv from tex_diffuse, instead of this flat stand-in.',
  },
  'shader.diffuse.header': {
    es: 'Paso 2 — luz difusa con la normal del vértice: color × (ambiente + max(N·L, 0)).',
    en: 'Step 2 — diffuse light with the vertex normal: colour × (ambient + max(N·L, 0)).',
  },
  'shader.diffuse.renormalise': { es: 'la interpolación la acorta entre vértices', en: 'interpolation shortens it between vertices' },
  'shader.diffuse.mistake': {
    es: 'luz lineal escrita como si fuera sRGB: todo sale demasiado oscuro',
    en: 'linear light written as if it were sRGB: too dark',
  },
  'shader.diffuse.starter.header': {
    es: 'Paso 2 — luz difusa con la normal del vértice. Tu ejercicio: color × (ambiente + max(N·L, 0)).',
    en: 'Step 2 — diffuse light with the vertex normal. Your exercise: colour × (ambient + max(N·L, 0)).',
  },
  'shader.diffuse.starter.todo': {
    es: lines(
      'TODO: N es la normal del vértice (la interpolación la acorta: renormalízala), y la luz sobre',
      'la superficie es max(N·L, 0). Mientras tanto, cada píxel recibe toda la luz.',
    ),
    en: lines(
      'TODO: N is the vertex normal (interpolation shortens it: renormalise it), and the light on',
      'the surface is max(N·L, 0). Until then every pixel gets the full light.',
    ),
  },
  'shader.no-tbn.header': {
    es: 'Paso 3 — el mapa de normales leído sin TBN: la normal del texel, usada como si estuviera en espacio de mundo.',
    en: "Step 3 — the normal map read without TBN: the texel's normal used as if it were in world space.",
  },
  'shader.no-tbn.face-frame': {
    es: 'El mapa guarda direcciones en la base propia de cada cara: x según u, la y según v, z hacia fuera de la cara.',
    en: "The map stores directions in the face's own frame: x along u, y along v, z out of the face.",
  },
  'shader.no-tbn.wrong': {
    es: 'Mal: aquí se toman como direcciones del mundo, lo que solo es correcto en la cara +Z.',
    en: 'Wrong: this treats them as world directions, which is right only on the +Z face.',
  },
  'shader.no-tbn.starter.header': {
    es: 'Paso 3 — el mapa de normales leído sin TBN. Tu ejercicio: tomar N del mapa de normales.',
    en: 'Step 3 — the normal map read without TBN. Your exercise: take N from the normal map.',
  },
  'shader.no-tbn.starter.todo': {
    es: lines(
      'TODO: lee N de tex_normals en su lugar: sus texels guardan [0, 1]; una dirección necesita [−1, 1]',
      'y longitud 1. (Úsala como si fuera una dirección del mundo: este paso muestra por qué está mal.)',
    ),
    en: lines(
      'TODO: read N from tex_normals instead: its texels hold [0, 1]; a direction needs [−1, 1],',
      'and unit length. (Use it as if it were a world direction: this step shows why that is wrong.)',
    ),
  },
  'shader.tbn.header': {
    es: 'Paso 4 — del espacio tangente al de mundo: TBN = mat3(T, B, N) con B = cross(N, T).',
    en: 'Step 4 — tangent space to world space: TBN = mat3(T, B, N) with B = cross(N, T).',
  },
  'shader.tbn.mistake': {
    es: 'los factores intercambiados: B apunta hacia abajo en la imagen y cada relieve se ilumina al revés',
    en: 'the factors swapped: B points down the picture, every bump is lit upside down',
  },
  'shader.tbn.along-v': { es: 'según +v, para UV de mano derecha', en: 'along +v, for right-handed UVs' },
  'shader.tbn.not-normalised': { es: 'aún sin normalizar: es el paso siguiente', en: 'not yet normalised: the next step' },
  'shader.tbn.starter.header': {
    es: 'Paso 4 — del espacio tangente al de mundo. Tu ejercicio: construir TBN y llevar con ella la normal del mapa al mundo.',
    en: "Step 4 — tangent space to world space. Your exercise: build TBN and take the map's normal through it.",
  },
  'shader.tbn.starter.not-normalised': {
    es: 'espacio tangente (aún sin normalizar: es el paso siguiente)',
    en: 'tangent space (not normalised yet: the next step)',
  },
  'shader.tbn.starter.todo': {
    es: lines(
      'TODO: N y T llegan del vértice en espacio de mundo (renormaliza las dos); B completa la',
      'base; la matriz de columnas T, B, N lleva n al espacio de mundo. Mientras tanto n se usa tal',
      'cual, como en el paso 3: solo sale bien en la cara +Z.',
    ),
    en: lines(
      'TODO: N and T arrive from the vertex in world space (renormalise both); B completes the',
      'basis; the matrix with columns T, B, N takes n to world space. Until then n is used as it',
      'is, as in step 3: right only on the +Z face.',
    ),
  },
  'shader.normalize.header': {
    es: 'Paso 5 — desempaquetar y normalizar, como lo escribe la lección: N = normalize(texel × 2 − 1) y luego N = TBN · N.',
    en: 'Step 5 — unpack and normalise, as the lesson writes it: N = normalize(texel × 2 − 1), then N = TBN · N.',
  },
  'shader.normalize.unpack': { es: 'de [0, 1] a [−1, 1]', en: 'from [0, 1] to [−1, 1]' },
  'shader.normalize.not-unit': {
    es: 'los texels de 8 bits y de DXT1 no son vectores unitarios; el filtrado los acorta aún más',
    en: '8-bit and DXT1 texels are not unit vectors; filtering shortens them further',
  },
  'shader.normalize.orthonormal': {
    es: 'TBN es ortonormal: una n unitaria sigue siéndolo, y una corta sigue corta',
    en: 'TBN is orthonormal: a unit n stays unit, a short one stays short',
  },
  'shader.normalize.starter.header': {
    es: 'Paso 5 — desempaquetar y normalizar. Tu ejercicio: convertir el texel en una normal unitaria.',
    en: 'Step 5 — unpack and normalise. Your exercise: turn the texel into a unit normal.',
  },
  'shader.normalize.starter.todo': {
    es: lines(
      'TODO: el texel guarda [0, 1]; una dirección necesita [−1, 1]. Y los texels de 8 bits o de DXT1 no',
      'son vectores unitarios: dale a n longitud 1.',
    ),
    en: lines(
      'TODO: the texel holds [0, 1]; a direction needs [−1, 1]. And 8-bit or DXT1 texels are not',
      'unit vectors: give n length 1.',
    ),
  },
  'shader.z-stripped.header': {
    es: lines(
      'Paso 6 — el objetivo extra: DXT1 a la izquierda, DXT1 sin Z a la derecha.',
      'La mitad derecha se compila con Z_FROM_XY: su mapa no tiene azul, así que z sale de x² + y² + z² = 1.',
      'Con SPECULAR (activo al abrir el paso) se suma un brillo especular de Blinn–Phong: en él se ven los bloques de DXT1.',
    ),
    en: lines(
      'Step 6 — the extra objective: DXT1 on the left, Z-stripped DXT1 on the right.',
      'The right half is compiled with Z_FROM_XY: its map has no blue, so z comes from x² + y² + z² = 1.',
      "With SPECULAR (on when the step opens) a Blinn–Phong highlight is added: DXT1's blocks show in it.",
    ),
  },
  'shader.z-stripped.mistake': {
    es: 'NaN allí donde la compresión dejó (x, y) fuera del círculo unidad',
    en: 'NaN wherever compression left (x, y) outside the unit circle',
  },
  'shader.z-stripped.clamped': {
    es: 'recortado a 0: esa normal queda en el plano de la superficie',
    en: 'clamped: such a normal lies in the surface',
  },
  'shader.z-stripped.half-vector': {
    es: lines(
      'El vector medio entre la luz y el ojo: el brillo cambia con N mucho más deprisa que',
      'N·L (por su exponente), así que en él se ve cada error del mapa. (n + 8) / 8 da a un brillo',
      'más estrecho casi la misma energía total; no hay brillo donde la luz queda detrás de la superficie.',
    ),
    en: lines(
      'The half vector between the light and the eye: the highlight turns with N far faster than',
      'N·L does (its exponent), so every error of the map shows in it. (n + 8) / 8 keeps a sharper',
      'highlight about as bright in total; none where the light is behind the surface.',
    ),
  },
  'shader.z-stripped.starter.header': {
    es: lines(
      'Paso 6 — el objetivo extra: DXT1 a la izquierda, DXT1 sin Z a la derecha.',
      'La mitad derecha se compila con Z_FROM_XY: su mapa no tiene azul. Tu ejercicio: reconstruir z allí.',
      'Con SPECULAR (activo al abrir el paso) se suma un brillo especular de Blinn–Phong: en él se ven los bloques de DXT1.',
    ),
    en: lines(
      'Step 6 — the extra objective: DXT1 on the left, Z-stripped DXT1 on the right.',
      'The right half is compiled with Z_FROM_XY: its map has no blue. Your exercise: rebuild z there.',
      "With SPECULAR (on when the step opens) a Blinn–Phong highlight is added: DXT1's blocks show in it.",
    ),
  },
  'shader.z-stripped.starter.todo': {
    es: lines(
      'TODO: una normal unitaria cumple x² + y² + z² = 1: reconstruye z a partir de x e y. (La compresión',
      'puede dejar (x, y) justo fuera del círculo unidad: cuidado con la raíz cuadrada de un negativo.)',
    ),
    en: lines(
      'TODO: a unit normal has x² + y² + z² = 1: rebuild z from x and y. (Compression can leave',
      '(x, y) just outside the unit circle: mind what a square root does with a negative.)',
    ),
  },
  'shader.z-stripped.starter.half-vector': {
    es: 'El vector medio entre la luz y el ojo: cada error del mapa se ve en el brillo.',
    en: 'The half vector between the light and the eye: every error of the map shows in the highlight.',
  },
};

/**
 * Texts of a check's outcome (src/ui/exercise-panel.ts): the verdicts, why a check could not be
 * made, the heat map's caption,
 * the known mistakes in plain words and the progress report. Loaded with the first check or
 * report (i18n/table.ts, `loadTexts('exerciseResults')`), not with the page.
 */
import type { Section } from '../i18n';

export const exerciseResults: Section = {
  'exercise.result.passed': {
    es: '✓ Correcto: tu shader da la misma imagen que la solución en las {poses} poses. En ninguna vista difiere en más de un paso de 8 bits más del {worst} de los píxeles (se admite hasta el {limit}).',
    en: '✓ Correct: your shader gives the same picture as the solution in all {poses} poses. In no view do more than {worst} of the pixels differ by more than one 8-bit step ({limit} is allowed).',
  },
  'exercise.result.failed': {
    es: '✗ Aún no: el {share} de los píxeles difiere de la solución en más de un paso de 8 bits, hasta {steps} pasos; en la vista que más difiere, el {worst} (se admite hasta el {limit}). {poses} poses comprobadas.',
    en: '✗ Not yet: {share} of the pixels differ from the solution by more than one 8-bit step, by up to {steps} steps; in the view that differs most, {worst} ({limit} is allowed). {poses} poses checked.',
  },
  'exercise.result.failedInterface': {
    es: '✗ Aún no: la imagen coincide con la de la solución, pero el programa no llega a tu shader como debe.',
    en: '✗ Not yet: the picture matches the solution’s, but the program cannot reach your shader as it should.',
  },
  'exercise.result.normal': {
    es: 'La normal con la que iluminas difiere de la de la solución en el {share} de los píxeles, hasta {degrees}° (se lee de tu propia imagen con seis luces en los ejes).',
    en: 'The normal you light with differs from the solution’s in {share} of the pixels, by up to {degrees}° (read back from your own picture under six lights along the axes).',
  },
  'exercise.result.nan': {
    es: '{count} píxeles no son un número (NaN) donde la solución sí tiene uno.',
    en: '{count} pixels are not a number (NaN) where the solution has one.',
  },
  'exercise.result.missing': {
    es: 'Tu shader no declara {names}, que el programa fija: glGetUniformLocation devuelve −1 y ese valor nunca llega al shader.',
    en: 'Your shader does not declare {names}, which the program sets: glGetUniformLocation returns −1 and that value never reaches the shader.',
  },
  'exercise.result.mistakeExact': {
    es: 'Se comporta exactamente como un error conocido: {name}.',
    en: 'It behaves exactly like a known mistake: {name}.',
  },
  'exercise.result.mistakeClose': {
    es: 'De los errores conocidos de este paso, al que más se parece es: {name}.',
    en: 'Of this step’s known mistakes, it looks most like: {name}.',
  },
  'exercise.result.noMistake': {
    es: 'No se parece a ninguno de los errores conocidos de este paso: mira en el mapa de calor dónde difiere.',
    en: 'It looks like none of this step’s known mistakes: the heat map shows where it differs.',
  },
  'exercise.result.time': { es: 'Comprobado en {seconds} s.', en: 'Checked in {seconds} s.' },

  'exercise.heat.label': {
    es: 'Mapa de calor de las diferencias entre tu shader y la solución',
    en: 'Heat map of the differences between your shader and the solution',
  },
  'exercise.heat.caption': {
    es: 'Cada cuadro es una vista: el cubo desde dos esquinas opuestas{more}. {rows} Gris: igual que la solución; de amarillo a rojo: de 1 a 64 veces la tolerancia; magenta: NaN.',
    en: 'Each tile is a view: the cube from two opposite corners{more}. {rows} Grey: as the solution; yellow to red: 1 to 64 times the tolerance; magenta: NaN.',
  },
  'exercise.heat.scaled': { es: ', el cubo con escala no uniforme', en: ', the cube under a non-uniform scale' },
  'exercise.heat.mirrored': { es: ' y dos cuadrados con los UV en espejo', en: ' and two quads with mirrored UVs' },
  'exercise.heat.rowsColour': {
    es: 'La fila muestra el color (el mayor de todas las luces de la vista).',
    en: 'The row shows the colour (the largest over the view’s lights).',
  },
  'exercise.heat.rowsNormal': {
    es: 'Arriba, el color (el mayor de todas las luces de la vista); abajo, la normal.',
    en: 'Top, the colour (the largest over the view’s lights); bottom, the normal.',
  },
  'exercise.heat.rowsMaps': {
    es: 'Las dos primeras filas, con el mapa DXT1; las dos últimas, con el DXT1 sin Z. En cada par: color arriba, normal abajo.',
    en: 'The first two rows with the DXT1 map, the last two with Z-stripped DXT1. In each pair: colour on top, normal below.',
  },

  'exercise.report.title': { es: 'Mi progreso en los ejercicios de Normal Map Lab', en: 'My progress in the Normal Map Lab exercises' },
  'exercise.report.step': { es: 'Paso', en: 'Step' },
  'exercise.report.state': { es: 'Estado', en: 'State' },
  'exercise.report.passedAt': { es: 'Aprobado el', en: 'Passed on' },
  'exercise.report.checks': { es: 'Comprobaciones', en: 'Checks' },
  'exercise.report.state.passed': { es: 'aprobado', en: 'passed' },
  'exercise.report.state.tried': { es: 'intentado', en: 'tried' },
  'exercise.report.state.untried': { es: 'sin intentar', en: 'not tried' },
  'exercise.report.summary': { es: '{passed} de {total} ejercicios aprobados.', en: '{passed} of {total} exercises passed.' },
  'exercise.report.note': {
    es: 'Generado el {date} por este navegador a partir de lo que guardó. El laboratorio no tiene servidor: nadie más ha visto estas comprobaciones.',
    en: 'Made on {date} by this browser from what it saved. The lab has no server: nobody else has seen these checks.',
  },
  'exercise.report.print': { es: 'Imprimir', en: 'Print' },
  'exercise.report.close': { es: 'Cerrar', en: 'Close' },

  'exercise.mistake.tex-image.name': {
    es: 'el sampler se llama tex_image y no tex_diffuse',
    en: 'the sampler is called tex_image, not tex_diffuse',
  },
  'exercise.mistake.tex-image.why': {
    es: 'El programa busca «tex_diffuse»: glGetUniformLocation devuelve −1 y glUniform1i no hace nada. La imagen sale bien solo por suerte, porque un sampler sin fijar lee la unidad 0, donde está el color. Llama al sampler como lo busca el programa.',
    en: 'The program looks up "tex_diffuse": glGetUniformLocation returns −1 and glUniform1i does nothing. The picture is right only by luck, because an unset sampler reads unit 0, where the colour is. Name the sampler as the program looks it up.',
  },
  'exercise.mistake.texel-without-srgb.name': {
    es: 'el color se escribe sin codificar a sRGB',
    en: 'the colour is written without encoding it to sRGB',
  },
  'exercise.mistake.texel-without-srgb.why': {
    es: 'El sampler decodifica la textura sRGB a luz lineal; la pantalla espera sRGB, así que hay que volver a codificar con linearToSrgb(). Sin eso todo sale más oscuro.',
    en: 'The sampler decodes the sRGB texture to linear light; the screen expects sRGB, so it must be encoded again with linearToSrgb(). Without that everything comes out darker.',
  },
  'exercise.mistake.v-flipped.name': { es: 'la textura sale al revés (v invertida)', en: 'the texture is upside down (v flipped)' },
  'exercise.mistake.v-flipped.why': {
    es: 'Los UV del cubo ya tienen v hacia arriba y el laboratorio sube las imágenes volteadas para GL: 1 − v le da la vuelta otra vez. Lee la textura en v_uv tal cual.',
    en: 'The cube’s UVs already have v pointing up, and the lab uploads images flipped for GL: 1 − v turns the picture over again. Read the texture at v_uv as it is.',
  },
  'exercise.mistake.linear-without-srgb.name': {
    es: 'luz lineal escrita sin codificar a sRGB',
    en: 'linear light written without encoding it to sRGB',
  },
  'exercise.mistake.linear-without-srgb.why': {
    es: 'La luz se calcula en valores lineales; la pantalla espera sRGB. Sin linearToSrgb() los tonos medios salen demasiado oscuros.',
    en: 'Light is computed in linear values; the screen expects sRGB. Without linearToSrgb() the mid-tones come out too dark.',
  },
  'exercise.mistake.gamma-22.name': {
    es: 'pow(color, 1/2.2) en lugar de la curva sRGB',
    en: 'pow(colour, 1/2.2) instead of the sRGB curve',
  },
  'exercise.mistake.gamma-22.why': {
    es: 'Es una aproximación: cerca del negro la curva sRGB es una recta, no una potencia, y la diferencia se ve en las sombras. Usa linearToSrgb() del chunk <srgb>, que es la curva exacta.',
    en: 'It is an approximation: near black the sRGB curve is a straight line, not a power, and the difference shows in the shadows. Use linearToSrgb() from the <srgb> chunk, which is the exact curve.',
  },
  'exercise.mistake.no-max.name': { es: 'falta max(N·L, 0)', en: 'max(N·L, 0) is missing' },
  'exercise.mistake.no-max.why': {
    es: 'Donde la luz llega por detrás, N·L es negativo y resta luz: las caras en sombra salen más oscuras que la luz ambiente, negras. La luz difusa nunca es negativa.',
    en: 'Where the light comes from behind, N·L is negative and takes light away: the faces in shadow come out darker than the ambient light, black. Diffuse light is never negative.',
  },
  'exercise.mistake.light-reversed.name': { es: 'la dirección de la luz va al revés', en: 'the light direction is reversed' },
  'exercise.mistake.light-reversed.why': {
    es: 'u_lightDirection apunta hacia la luz; −u_lightDirection apunta desde ella, y se iluminan justo las caras que no la ven.',
    en: 'u_lightDirection points towards the light; −u_lightDirection points away from it, and exactly the faces that do not see it get lit.',
  },
  'exercise.mistake.no-ambient.name': { es: 'falta la luz ambiente', en: 'the ambient light is missing' },
  'exercise.mistake.no-ambient.why': {
    es: 'El paso suma u_ambient: color × (ambiente + (1 − ambiente) · max(N·L, 0)). Sin ella las caras que no ven la luz quedan negras.',
    en: 'The step adds u_ambient: colour × (ambient + (1 − ambient) · max(N·L, 0)). Without it the faces that do not see the light stay black.',
  },
  'exercise.mistake.vertex-normal-not-normalised.name': {
    es: 'la normal del vértice no se renormaliza',
    en: 'the vertex normal is not renormalised',
  },
  'exercise.mistake.vertex-normal-not-normalised.why': {
    es: 'La interpolación acorta la normal entre vértices, y mat3(model) con una escala no uniforme la alarga o la acorta: sin normalize() la luz se escala con su longitud. Se ve en el cubo escalado.',
    en: 'Interpolation shortens the normal between vertices, and mat3(model) under a non-uniform scale lengthens or shortens it: without normalize() the light scales with its length. It shows on the scaled cube.',
  },
  'exercise.mistake.map-not-read.name': { es: 'no se lee el mapa de normales', en: 'the normal map is not read' },
  'exercise.mistake.map-not-read.why': {
    es: 'N sigue siendo la normal del vértice. Lee tex_normals en v_uv, pasa de [0, 1] a [−1, 1] y normaliza.',
    en: 'N is still the vertex normal. Read tex_normals at v_uv, take it from [0, 1] to [−1, 1] and normalise it.',
  },
  'exercise.mistake.no-unpack.name': { es: 'falta × 2 − 1', en: '× 2 − 1 is missing' },
  'exercise.mistake.no-unpack.why': {
    es: 'El texel guarda la normal en [0, 1]; una dirección necesita [−1, 1]: n = texel × 2 − 1. Sin eso todas las normales se inclinan hacia (1, 1, 1).',
    en: 'The texel stores the normal in [0, 1]; a direction needs [−1, 1]: n = texel × 2 − 1. Without it every normal leans towards (1, 1, 1).',
  },
  'exercise.mistake.colour-as-normals.name': {
    es: 'se lee la textura de color como mapa de normales',
    en: 'the colour texture is read as the normal map',
  },
  'exercise.mistake.colour-as-normals.why': {
    es: 'texture(tex_diffuse, …) lee la unidad 0, el color. El mapa de normales está en la unidad 1, detrás de tex_normals.',
    en: 'texture(tex_diffuse, …) reads unit 0, the colour. The normal map is on unit 1, behind tex_normals.',
  },
  'exercise.mistake.sampler-misspelt.name': {
    es: 'el sampler del mapa tiene otro nombre (tex_normal)',
    en: 'the map’s sampler has another name (tex_normal)',
  },
  'exercise.mistake.sampler-misspelt.why': {
    es: 'El programa fija «tex_normals» a la unidad 1; un sampler con otro nombre no se fija nunca y lee la unidad 0: la textura de color. glGetUniformLocation devuelve −1 sin avisar.',
    en: 'The program sets "tex_normals" to unit 1; a sampler with another name is never set and reads unit 0: the colour texture. glGetUniformLocation returns −1 without a word.',
  },
  'exercise.mistake.cross-t-n.name': { es: 'cross(T, N) en lugar de cross(N, T)', en: 'cross(T, N) instead of cross(N, T)' },
  'exercise.mistake.cross-t-n.why': {
    es: 'El producto vectorial cambia de signo al cambiar el orden: B apunta hacia −v y cada relieve se ilumina desde el lado equivocado.',
    en: 'The cross product changes sign with the order: B points towards −v, and every bump is lit from the wrong side.',
  },
  'exercise.mistake.map-normal-as-world.name': {
    es: 'la normal del mapa se usa como normal del mundo',
    en: 'the map’s normal is used as a world normal',
  },
  'exercise.mistake.map-normal-as-world.why': {
    es: 'El mapa guarda direcciones relativas a cada cara (espacio tangente). Sin TBN solo sale bien la cara +Z, cuyo espacio tangente coincide con el del mundo.',
    en: 'The map stores directions relative to each face (tangent space). Without TBN only the +Z face, whose tangent space matches the world’s, comes out right.',
  },
  'exercise.mistake.tbn-transposed.name': { es: 'n * TBN en lugar de TBN * n', en: 'n * TBN instead of TBN * n' },
  'exercise.mistake.tbn-transposed.why': {
    es: 'En GLSL, vector × matriz multiplica por la traspuesta, que lleva del mundo al espacio tangente: el camino contrario. La normal del mapa se lleva al mundo con TBN * n.',
    en: 'In GLSL, vector × matrix multiplies by the transpose, which goes from world to tangent space: the opposite way. The map’s normal goes to the world with TBN * n.',
  },
  'exercise.mistake.tangent-not-normalised.name': { es: 'la tangente no se renormaliza', en: 'the tangent is not renormalised' },
  'exercise.mistake.tangent-not-normalised.why': {
    es: 'Si el modelo tiene escala, mat3(model) cambia la longitud de T; sin normalize() TBN deja de ser ortonormal y la normal se deforma. Se ve en el cubo escalado y en los cuadrados, no en el cubo de la lección.',
    en: 'When the model is scaled, mat3(model) changes the length of T; without normalize() TBN is no longer orthonormal and the normal is distorted. It shows on the scaled cube and the quads, not on the lesson’s cube.',
  },
  'exercise.mistake.no-normalise.name': { es: 'falta normalize() tras desempaquetar', en: 'normalize() is missing after unpacking' },
  'exercise.mistake.no-normalise.why': {
    es: 'Los texeles de 8 bits, y más aún los de DXT1, no son vectores unitarios, y el filtrado los acorta: sin normalize() cada normal corta o larga escala la luz.',
    en: '8-bit texels, and DXT1 ones even more, are not unit vectors, and filtering shortens them: without normalize() each short or long normal scales the light.',
  },
  'exercise.mistake.normalise-before-unpack.name': { es: 'se normaliza antes de × 2 − 1', en: 'it normalises before × 2 − 1' },
  'exercise.mistake.normalise-before-unpack.why': {
    es: 'normalize() da longitud 1 al texel en [0, 1]; después, × 2 − 1 ya no da un vector unitario ni en la dirección buena. Primero desempaqueta, luego normaliza.',
    en: 'normalize() gives the texel in [0, 1] length 1; × 2 − 1 after it gives neither a unit vector nor the right direction. Unpack first, then normalise.',
  },
  'exercise.mistake.sqrt-no-clamp.name': { es: 'sqrt(1 − x² − y²) sin max(0, …)', en: 'sqrt(1 − x² − y²) without max(0, …)' },
  'exercise.mistake.sqrt-no-clamp.why': {
    es: 'La compresión deja algunos (x, y) fuera del círculo unidad; la raíz de un número negativo es NaN, y ese píxel sale negro o sin valor.',
    en: 'Compression leaves some (x, y) outside the unit circle; the square root of a negative number is NaN, and that pixel comes out black or without a value.',
  },
  'exercise.mistake.no-sqrt.name': { es: 'falta la raíz cuadrada al reconstruir z', en: 'the square root is missing when rebuilding z' },
  'exercise.mistake.no-sqrt.why': {
    es: 'De x² + y² + z² = 1 sale z = √(1 − x² − y²); sin la raíz, z queda demasiado pequeña y la normal se inclina más de lo que debe.',
    en: 'From x² + y² + z² = 1 comes z = √(1 − x² − y²); without the root, z is too small and the normal leans further than it should.',
  },
  'exercise.mistake.z-from-blue.name': { es: 'z se lee del canal azul', en: 'z is read from the blue channel' },
  'exercise.mistake.z-from-blue.why': {
    es: 'El mapa sin Z no tiene azul (vale 0): z = 0 × 2 − 1 = −1 apunta hacia dentro de la superficie. En ese mapa z se reconstruye de x e y.',
    en: 'The Z-stripped map has no blue (it reads 0): z = 0 × 2 − 1 = −1 points into the surface. In that map z is rebuilt from x and y.',
  },
  'exercise.mistake.xy-not-unpacked.name': { es: 'x e y sin × 2 − 1', en: 'x and y without × 2 − 1' },
  'exercise.mistake.xy-not-unpacked.why': {
    es: 'Los canales rojo y verde guardan x e y en [0, 1]; hay que pasarlos a [−1, 1] antes de reconstruir z.',
    en: 'The red and green channels store x and y in [0, 1]; they must go to [−1, 1] before z is rebuilt.',
  },
  'exercise.problem.refused': {
    es: 'Este texto tiene {length} caracteres; la comprobación admite como mucho {limit} (la solución de un paso tiene unos 1500). No se ha comprobado nada; tu texto sigue en el editor.',
    en: 'This text is {length} characters long; the check takes at most {limit} (a step’s solution is about 1,500). Nothing was checked; your text stays in the editor.',
  },
  'exercise.problem.compile': {
    es: 'Tu shader no compila, así que no se puede comprobar. El primer error: {message}',
    en: 'Your shader does not compile, so it cannot be checked. The first error: {message}',
  },
  'exercise.problem.compileAt': {
    es: 'Tu shader no compila, así que no se puede comprobar. El primer error, en la línea {line}: {message}',
    en: 'Your shader does not compile, so it cannot be checked. The first error, on line {line}: {message}',
  },
  'exercise.problem.contextLost': {
    es: 'Se perdió el contexto de la GPU durante la comprobación: la GPU abandonó un dibujo, como hace con un shader que no termina. El laboratorio lo reconstruye todo cuando el navegador lo devuelve; tu texto sigue en el editor. Vuelve a comprobar entonces.',
    en: 'The GPU context was lost during the check: the GPU gave up on a draw, as it does with a shader that never ends. The lab rebuilds everything when the browser gives it back; your text stays in the editor. Check again then.',
  },
  'exercise.problem.tooSlow': {
    es: 'Tu shader tardó {ms} ms en dibujar una sola pose de la comprobación (el límite es {limit} ms), así que se detuvo. Un bucle largo o muchas lecturas de textura por píxel lo hacen lento.',
    en: 'Your shader took {ms} ms to draw a single pose of the check (the limit is {limit} ms), so the check stopped. A long loop or many texture reads per pixel make it slow.',
  },
  'exercise.problem.noFloat': {
    es: 'Esta GPU no puede dibujar en texturas de coma flotante (EXT_color_buffer_float), y la comprobación las necesita para ver los NaN.',
    en: 'This GPU cannot draw into floating-point textures (EXT_color_buffer_float), which the check needs in order to see NaN.',
  },
  'exercise.problem.maps': {
    es: 'Los mapas de normales del paso aún no han llegado; vuelve a comprobar en un momento.',
    en: 'The step’s normal maps have not arrived yet; check again in a moment.',
  },
  'exercise.problem.noGL': {
    es: 'Sin WebGL2 no se puede dibujar nada, así que tampoco comprobar.',
    en: 'Without WebGL2 nothing can be drawn, so nothing can be checked.',
  },
  'exercise.problem.busy': { es: 'Ya hay una comprobación en marcha.', en: 'A check is already running.' },
  'exercise.problem.failed': { es: 'La comprobación falló: {message}', en: 'The check failed: {message}' },
};

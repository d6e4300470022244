/**
 * The comments of the Free lab's shader (shaders/cube.frag), one entry per comment, in both
 * languages: the shader file holds a marker per comment line, and the page assembles the text
 * in its language (src/shader/shader-comments.ts). A comment of several lines is one entry whose
 * lines, in each language, match its markers one for one.
 */
import type { Section } from '../i18n';

const lines = (...parts: string[]) => parts.join('\n');

export const shaderLab: Section = {
  'shader.lab.header': {
    es: lines(
      'El fragment shader de la lección: luz difusa por el color del texel, con mapa de normales.',
      'Los efectos llegan de la escena como #defines: DIFFUSE, SPECULAR, LIGHTING_ONLY, NORMAL_MAP,',
      'Z_FROM_XY, NORMAL_XY_AG, NORMAL_XY_RA, ERROR_VIEW, COURSE_SAMPLER_NAME, NORMAL_MATRIX (lo lee',
      'el vertex shader), y de las mediciones FLOAT_TARGET, LINEAR_OUTPUT, GBUFFER, SAMPLE_LEVEL0 y las variantes',
      'de precisión NO_NORMALIZE, NO_REORTHOGONALIZE, DERIVATIVE_TBN, MEDIUMP; un canal de depuración es',
      'DEBUG_VIEW con un DEBUG_<NOMBRE> (DEBUG_UV, DEBUG_TANGENT, DEBUG_TANGENT_W, DEBUG_TEXEL…). Solo se',
      'compila lo que la escena declara; TOKSVIG y GEOMETRIC_AA ensanchan el brillo lejos.',
    ),
    en: lines(
      "The lesson's fragment shader: diffuse light times the colour texel, normal-mapped.",
      'Effects arrive as #defines from the scene: DIFFUSE, SPECULAR, LIGHTING_ONLY, NORMAL_MAP,',
      'Z_FROM_XY, NORMAL_XY_AG, NORMAL_XY_RA, ERROR_VIEW, COURSE_SAMPLER_NAME, NORMAL_MATRIX (read',
      'by the vertex shader), and from the measurements FLOAT_TARGET, LINEAR_OUTPUT, GBUFFER, SAMPLE_LEVEL0 and the',
      'accuracy variants NO_NORMALIZE, NO_REORTHOGONALIZE, DERIVATIVE_TBN, MEDIUMP; a debug channel is',
      'DEBUG_VIEW with one DEBUG_<NAME> (DEBUG_UV, DEBUG_TANGENT, DEBUG_TANGENT_W, DEBUG_TEXEL…). Only',
      'what a scene declares is compiled in; TOKSVIG and GEOMETRIC_AA widen a distant highlight.',
    ),
  },
  'shader.lab.mediump': {
    es: 'la mitad de bits en muchos móviles; SwiftShader calcula en 32 bits de todos modos',
    en: 'half the bits on many phones; SwiftShader computes in 32 bits anyway',
  },
  'shader.lab.gbuffer': {
    es: lines(
      'Para la medición de precisión: dónde está cada píxel (uv) y en qué cara (su normal en espacio de',
      'objeto, antes de la matriz de modelo), para que la CPU calcule allí la normal exacta en doble precisión.',
    ),
    en: lines(
      'For the accuracy measurement: where each pixel is (uv) and which face (its normal in object',
      'space, before the model matrix), so the CPU can compute the exact normal there in double precision.',
    ),
  },
  'shader.lab.error-view': {
    es: lines(
      'unidad 2: el ángulo entre la normal de cada texel decodificado y la del mapa original, como rampa de color.',
      'Sus texels ya son colores de pantalla: ni iluminación ni codificación sRGB.',
    ),
    en: lines(
      "unit 2: the angle between each decoded texel's normal and the source's, as a colour ramp.",
      'Its texels are already display colours: no lighting, no sRGB encoding.',
    ),
  },
  'shader.lab.course-slip': {
    es: lines(
      'El error del enunciado: declara tex_image, pero el programa busca "tex_diffuse".',
      'Esa búsqueda no encuentra nada, así que uniform1i(…, 0) no hace nada, y la imagen sale bien solo',
      'porque un sampler sin fijar lee la unidad 0, que es justo donde está la textura de color.',
    ),
    en: lines(
      'The course text\'s slip: it declares tex_image but the program looks up "tex_diffuse".',
      'That lookup finds nothing, so uniform1i(…, 0) does nothing, and the picture is right only',
      'because an unset sampler reads unit 0, where the colour texture happens to be bound.',
    ),
  },
  'shader.lab.unit-0': {
    es: 'unidad 0: la textura de color, sRGB; el sampler la decodifica a lineal',
    en: 'unit 0: the colour texture, sRGB, decoded to linear by the sampler',
  },
  'shader.lab.unit-1': { es: 'unidad 1: el mapa de normales, datos lineales', en: 'unit 1: the normal map, linear data' },
  'shader.lab.rows-top-down': {
    es: lines(
      'true para un mapa cuyas filas van de arriba abajo en la GPU (un archivo ASTC o BC7 que alguien trajo, cuyos',
      'bloques no se pueden voltear sin decodificarlos): se lee en (u, 1 − v), como glTF y three.js',
      'leen las texturas comprimidas. Los mapas de la lección están en el orden de GL y lo dejan en false.',
    ),
    en: lines(
      'True for a map whose rows run top first on the GPU (an ASTC or BC7 file someone brought, whose',
      'blocks cannot be turned over without decoding them): it is read at (u, 1 − v), as glTF and',
      "three.js read compressed textures. The lesson's own maps are in GL's order and leave it false.",
    ),
  },
  'shader.lab.light-direction': {
    es: 'espacio de mundo, longitud 1, apunta hacia la luz',
    en: 'world space, unit length, pointing towards the light',
  },
  'shader.lab.ambient': {
    es: 'para que las caras de espaldas a la luz se sigan viendo',
    en: 'so that the faces turned away stay readable',
  },
  'shader.lab.shininess': { es: 'el exponente de Blinn–Phong', en: 'the Blinn–Phong exponent' },
  'shader.lab.lighting-only': {
    es: 'un gris neutro: solo varía la luz, así que solo se ven las normales',
    en: 'a neutral grey: only the light varies, so only the normals show',
  },
  'shader.lab.renormalise': {
    es: lines(
      'La interpolación acorta la normal del vértice entre vértices: se renormaliza (con protección:',
      'un triángulo degenerado puede interpolar a un vector nulo).',
    ),
    en: lines(
      'Interpolation shortens the vertex normal between vertices: renormalise (guarded: a',
      'degenerate triangle can interpolate to nothing).',
    ),
  },
  'shader.lab.derivative-tbn': {
    es: lines(
      'Sin atributo de tangente: T y B salen de cómo cambian la posición y las uv por la pantalla',
      '(Schüler, «Normal Mapping without Precomputed Tangents», ShaderX5 / 2013).',
    ),
    en: lines(
      'No tangent attribute at all: T and B from how position and uv change across the screen',
      '(Schüler, "Normal Mapping without Precomputed Tangents", ShaderX5 / 2013).',
    ),
  },
  'shader.lab.frame-scale': {
    es: 'Base invariante a la escala; la protección evita que una derivada nula (una cara del tamaño de un píxel) dé NaN.',
    en: 'Scale-invariant frame; the guard stops a zero derivative (a pixel-sized face) becoming NaN.',
  },
  'shader.lab.gram-schmidt': {
    es: lines(
      'La T de cada vértice es perpendicular a su N, pero su mezcla dentro del triángulo no tiene por qué',
      'serlo (en una esfera no lo es), ni lo son bajo mat3(model) con escala no uniforme: Gram–Schmidt,',
      'por fragmento. (La matriz de normales ya las mantiene perpendiculares: (M t)·(M⁻ᵀ n) = t·n = 0.)',
    ),
    en: lines(
      "Each vertex's T is perpendicular to its N, but their blend across a triangle need not be",
      '(on a sphere it is not), nor are they under mat3(model) with a non-uniform scale: Gram–Schmidt,',
      'per fragment. (The normal matrix keeps them perpendicular by itself: (M t)·(M⁻ᵀ n) = t·n = 0.)',
    ),
  },
  'shader.lab.any-perpendicular': {
    es: 'Una tangente que se ha quedado sin dirección (paralela a N, o de una cara degenerada): cualquier perpendicular.',
    en: 'A tangent with no direction left (parallel to N, or from a degenerate face): any perpendicular.',
  },
  'shader.lab.derivative-handedness': {
    es: 'el sentido de la base viene con las derivadas',
    en: 'the handedness comes with the derivatives',
  },
  'shader.lab.bitangent': {
    es: 'La B = cross(N, T) de la lección, por el signo de la base: −1 donde las UV están reflejadas.',
    en: "The lesson's B = cross(N, T), times the handedness: −1 where the UVs are mirrored.",
  },
  'shader.lab.ignore-handedness': {
    es: 'la B de la lección sin el signo w: bien en el cubo, invertida donde un modelo refleja sus UV',
    en: "the lesson's B without the sign w: right on the cube, inverted where a model mirrors its UVs",
  },
  'shader.lab.normal-scale-uniform': { es: 'normalTexture.scale del material glTF', en: "the glTF material's normalTexture.scale" },
  'shader.lab.normal-scale': {
    es: 'como dice glTF: x e y por la escala, z igual, y se renormaliza',
    en: 'as glTF says: x and y times the scale, z as it is, renormalised',
  },
  'shader.lab.tbn-columns': { es: 'columnas: espacio tangente → espacio de mundo', en: 'columns: tangent space → world space' },
  'shader.lab.level-uniform': { es: 'el nivel de mip forzado de este lado', en: "this side's forced mip level" },
  'shader.lab.bias-uniform': { es: 'el sesgo de LOD de este lado, en niveles', en: "this side's LOD bias, in levels" },
  'shader.lab.force-level': { es: 'el nivel elegido, sea cual sea la distancia', en: 'the chosen level, whatever the distance' },
  'shader.lab.lod-bias': { es: 'el nivel de la GPU, movido por el sesgo', en: "the GPU's level, moved by the bias" },
  'shader.lab.level-0': {
    es: 'la medición de precisión: nivel 0, como su referencia en la CPU',
    en: 'the accuracy measurement: level 0, as its CPU reference',
  },
  'shader.lab.dxt5nm': { es: 'DXT5nm: x en alfa, la y en verde; z reconstruida', en: 'DXT5nm: x in alpha, y in green; z rebuilt' },
  'shader.lab.astc-normal': {
    es: 'ASTC tal como lo guarda astcenc -normal de ARM: x en rojo (también en verde y en azul), la y en alfa; z reconstruida.',
    en: "ASTC as ARM's astcenc -normal stores it: x in red (and green and blue), y in alpha; z rebuilt.",
  },
  'shader.lab.z-from-xy': { es: 'z reconstruida a partir de x² + y² + z² = 1', en: 'z rebuilt from x² + y² + z² = 1' },
  'shader.lab.unpack': {
    es: lines(
      'Desempaquetar [0,1] → [−1,1] y normalizar: los texels de 8 bits y de BC1 no son unitarios (un',
      'texel gris medio sería el vector nulo, de ahí la protección).',
    ),
    en: lines(
      'Unpack [0,1] → [−1,1] and normalise: 8-bit and BC1 texels are not unit (a mid-grey texel',
      'would be the zero vector, hence the guard).',
    ),
  },
  'shader.lab.as-it-comes': { es: 'la variante de precisión: tal como llega', en: 'the accuracy variant: as it comes' },
  'shader.lab.no-normalize': {
    es: 'sin renormalizar en ningún sitio: de eso trata la variante',
    en: "no renormalising anywhere: the variant's whole point",
  },
  'shader.lab.blinn-phong': {
    es: lines(
      'Blinn–Phong: el vector medio entre la luz y el ojo. El brillo especular cambia con la',
      'normal mucho más deprisa que N·L (por su exponente), así que en él se ven los errores del mapa.',
      '(n + 8) / 8 da a un brillo más estrecho casi la misma energía total (Akenine-Möller et al.,',
      'Real-Time Rendering, 4.ª ed., §9.8); no hay brillo donde la luz queda detrás de la superficie.',
    ),
    en: lines(
      'Blinn–Phong: the half vector between the light and the eye. A highlight turns with the',
      "normal much faster than N·L does (its exponent), so a normal map's errors show in it.",
      '(n + 8) / 8 keeps a sharper highlight about as bright in total (Akenine-Möller et al.,',
      'Real-Time Rendering, 4th ed., §9.8); none where the light is behind the surface.',
    ),
  },
  'shader.lab.length-uniform': {
    es: 'la longitud que conserva cada nivel, en su propia textura',
    en: 'the length each level keeps, in a texture of its own',
  },
  'shader.lab.kept-length': {
    es: lines(
      'Toksvig: cuánto ha encogido la media de las normales de este texel. Se guarda aparte, en una',
      'textura con los niveles del mapa (DXT1 no la conserva; los formatos de dos canales no tienen sitio),',
      'como √(1 − |n̄|); siempre sube con la primera fila abajo, así que se lee en v_uv, no en normalUV.',
    ),
    en: lines(
      "Toksvig: how much the mean of this texel's normals has shrunk. Kept apart, in a texture with",
      "the map's levels (DXT1 does not keep it; two-channel formats have no room for it), as",
      '√(1 − |n̄|); it always goes up bottom row first, so it is read at v_uv, not normalUV.',
    ),
  },
  'shader.lab.kept-length-decode': { es: '|n̄| de vuelta', en: '|n̄| back' },
  'shader.lab.toksvig': {
    es: lines(
      'Toksvig (2005): una media corta dice que las normales de debajo se separan; el brillo se',
      'ensancha en la misma medida: s′ = s · |n̄| / (|n̄| + s (1 − |n̄|)). En el nivel 0 |n̄| = 1 y',
      'nada cambia; lejos, el brillo afilado y parpadeante se vuelve el brillo suave y estable',
      'que tendría la media de los baches. (s′ + 8) / 8 mantiene su energía.',
    ),
    en: lines(
      'Toksvig (2005): a short mean says the normals under it spread apart; the highlight widens',
      'to match: s′ = s · |n̄| / (|n̄| + s (1 − |n̄|)). At level 0 |n̄| = 1 and nothing changes;',
      'far away, the sharp flickering highlight becomes the soft steady one that the bumps',
      'average out to. (s′ + 8) / 8 keeps its energy.',
    ),
  },
  'shader.lab.geometric-aa': {
    es: lines(
      'Antialiasing especular geométrico (Kaplanyan et al. 2016; Tokuyoshi y Kaplanyan 2019): cuánto',
      'cambia N de un píxel al vecino (dFdx, dFdy) se suma a la rugosidad, α² = 2 / (s + 2) de Beckmann,',
      'con varianza σ² = 0,25 y tope κ = 0,18; se deriva la N del mapa, lo único que varía en una cara',
      'plana. No lee ninguna textura, pero solo ve lo que cambia entre píxeles, no lo que cabe en uno.',
    ),
    en: lines(
      'Geometric specular anti-aliasing (Kaplanyan et al. 2016; Tokuyoshi and Kaplanyan 2019): how',
      "much N changes from one pixel to the next (dFdx, dFdy) is added to the roughness, Beckmann's",
      'α² = 2 / (s + 2), with variance σ² = 0.25 and cap κ = 0.18, on the mapped N (all that varies on a',
      'flat face). It reads no texture, but it sees only what changes between pixels, not within one.',
    ),
  },
  'shader.lab.linear-output': {
    es: 'la medición del brillo lejano: la luz sin recortar ni codificar, en coma flotante',
    en: 'the distant-highlight measurement: the light neither clamped nor encoded, in floats',
  },
  'shader.lab.float-target': {
    es: 'La comprobación de estabilidad: la normal sombreada y la luz, sin recortar, en un destino de coma flotante.',
    en: 'The stability check: the shaded normal and the light, unclamped, into a float target.',
  },
  'shader.lab.tangent-frame': {
    es: 'La base tangente: donde el mapa de normales la usa, o el canal de depuración de T o de B.',
    en: "The tangent frame: where the normal map needs it, or T's or B's debug channel.",
  },
  'shader.lab.texel-read': {
    es: 'El texel del mapa: donde se aplica, o donde su canal de depuración lo muestra.',
    en: "The map's texel: where it is applied, or where its debug channel shows it.",
  },
  'shader.lab.debug-geometry': {
    es: 'la normal de la geometría, antes del mapa, para su canal de depuración',
    en: "the geometry's normal, before the map, for its debug channel",
  },
  'shader.lab.debug-view': {
    es: lines(
      'Un canal de depuración (DEBUG_VIEW) dibuja una magnitud en vez de la iluminación: value es la',
      'magnitud tal como la tiene este shader, shown su color. Vectores: xyz × 0,5 + 0,5 (+X rojo claro,',
      '+Y verde claro, +Z azul claro); UV: u en rojo, v en verde; w: rojo −1, verde +1; N·L: gris,',
      'negro donde es negativo.',
    ),
    en: lines(
      'A debug channel (DEBUG_VIEW) draws one quantity instead of the lighting: value is the quantity',
      'as this shader has it, shown its colour. Vectors: xyz × 0.5 + 0.5 (+X light red, +Y light green,',
      '+Z light blue); UV: u as red, v as green; w: red for −1, green for +1; N·L: grey, black where',
      'it is negative.',
    ),
  },
  'shader.lab.debug-uv': { es: 'rojo u, verde v', en: 'red u, green v' },
  'shader.lab.debug-w': {
    es: 'rojo: UV reflejadas (w = −1); verde: w = +1',
    en: 'red: mirrored UVs (w = −1); green: w = +1',
  },
  'shader.lab.debug-n-dot-l': {
    es: 'con la normal sombreada, sin ambiente ni color',
    en: 'with the shading normal, no ambient, no colour',
  },
  'shader.lab.debug-bitangent': {
    es: 'la bitangente que usa este shader: w · cross(N, T)',
    en: 'the bitangent this shader uses: w · cross(N, T)',
  },
  'shader.lab.debug-texel': {
    es: 'el texel del mapa, desempaquetado al espacio tangente',
    en: "the map's texel, unpacked to tangent space",
  },
  'shader.lab.debug-shading': { es: 'la normal que ve la iluminación', en: 'the normal the lighting sees' },
  'shader.lab.debug-float': {
    es: 'los números de la lupa: la magnitud misma, sin recortar; alfa 1 donde hay malla',
    en: "the loupe's numbers: the quantity itself, unclamped; alpha 1 on the mesh",
  },
  'shader.lab.debug-levels': {
    es: 'sin curva sRGB: cada nivel de 8 bits es el del valor',
    en: "no sRGB curve: each 8-bit level is the value's own",
  },
};

/** Texts of the cost-of-accuracy panel (src/ui/cost-panel.ts), its plot and its choices. */
import type { Section } from '../i18n';

export const cost: Section = {
  'cost.explain': {
    es: 'Cada decisión de precisión, medida en este navegador: cuánto se apartan sus normales sombreadas de una referencia calculada en doble precisión a partir del mapa sin comprimir (en grados, y cuánto se aparta su luz N·L), y cuánto tarda la GPU en sombrear cada fragmento. Para que se vea el trabajo y no el ruido, cada variante se dibuja sobre todo un objetivo fuera de pantalla, tantas veces como haga falta para que lo que cuesta cada dibujo sin contar sus fragmentos no pase del 5 %; lo que cuesta tener los fragmentos (los mismos dibujos con un shader de un solo color) se mide aparte y se resta, y las variantes se alternan en orden aleatorio con la referencia antes y después de cada una. Cada cociente lleva su intervalo de confianza del 95 %; si el intervalo contiene el 1, no hay diferencia medible. Mientras este panel está cerrado no se mide nada.',
    en: 'Every accuracy choice, measured in this browser: how far its shaded normals are from a reference computed in double precision from the uncompressed map (degrees; and how far its light N·L is), and how long the GPU takes to shade each fragment. So that the work shows rather than the noise, each variant is drawn over a whole off-screen target, as many times as it takes for what a draw costs apart from its fragments to stay under 5 %; what having the fragments costs (the same draws with a one-colour shader) is measured on its own and subtracted, and the variants take turns in random order with the reference timed before and after each. Every ratio comes with its 95 % confidence interval; where the interval contains 1 there is no measurable difference. Nothing is measured while this panel is closed.',
  },
  'cost.precision.label': { es: 'Cronometraje', en: 'Timing' },
  'cost.precision.quick': { es: 'rápido: unos 15 s de cronometraje', en: 'quick: about 15 s of timing' },
  'cost.precision.full': { es: 'cuidadoso: alrededor de un minuto de cronometraje', en: 'careful: about a minute of timing' },
  'cost.measure': { es: 'Medir', en: 'Measure' },
  'cost.stop': { es: 'Parar', en: 'Stop' },
  'cost.caption': {
    es: 'Error y tiempo de sombreado por fragmento de cada decisión (mediana de las repeticiones, coste fijo restado), y el tiempo frente a la referencia muestreada igual, con su intervalo del 95 %; ★ el frente de Pareto',
    en: 'Error and shading time per fragment of each choice (median over the repeats, fixed cost subtracted), and the time against the reference sampled the same way, with its 95 % interval; ★ the Pareto front',
  },
  'cost.col.choice': { es: 'Decisión', en: 'Choice' },
  'cost.col.meanError': { es: 'error medio', en: 'mean error' },
  'cost.col.maxError': { es: 'error máximo', en: 'max error' },
  'cost.col.diffuseError': { es: 'error de N·L', en: 'N·L error' },
  'cost.col.shading': { es: 'ns por fragmento', en: 'ns per fragment' },
  'cost.col.magnified': { es: '× referencia, ampliada', en: '× reference, magnified' },
  'cost.col.minified': { es: '× referencia, reducida', en: '× reference, minified' },
  'cost.col.mapError': { es: 'error del mapa (medio / máx.)', en: 'map error (mean / max)' },
  'cost.col.encode': { es: 'codificación ms (MPíx/s)', en: 'encode ms (MPix/s)' },
  'cost.col.pareto': { es: 'Pareto', en: 'Pareto' },
  'cost.col.show': { es: 'En el cubo', en: 'On the cube' },

  'cost.status.measuring': { es: 'Midiendo…', en: 'Measuring…' },
  'cost.status.maps': {
    es: 'Midiendo: preparando los mapas ({done} de {total})…',
    en: 'Measuring: preparing the maps ({done} of {total})…',
  },
  'cost.status.accuracy': { es: 'Midiendo el error ({done} de {total})…', en: 'Measuring the error ({done} of {total})…' },
  'cost.status.timing': { es: 'Midiendo el tiempo: repetición {done} de {total}…', en: 'Measuring the time: repeat {done} of {total}…' },
  'cost.status.done': { es: 'Medidas {count} decisiones en {renderer}.', en: 'Measured {count} choices on {renderer}.' },
  'cost.status.stopped': {
    es: 'Medición detenida; la tabla muestra la última medición completa, si la hay.',
    en: 'Measurement stopped; the table shows the last complete measurement, if any.',
  },
  'cost.status.failed': { es: 'La medición ha fallado: {message}', en: 'The measurement failed: {message}' },

  'cost.show': { es: 'Ver', en: 'Show' },
  'cost.show.label': { es: 'Ver {choice} en el cubo', en: 'Show {choice} on the cube' },
  'cost.percent': { es: '{value} %', en: '{value} %' },
  'cost.time.ratio': { es: '× {value} ({low}–{high})', en: '× {value} ({low}–{high})' },
  'cost.time.same': { es: 'sin diferencia medible ({low}–{high})', en: 'no measurable difference ({low}–{high})' },
  'cost.time.reference': { es: 'la referencia', en: 'the reference' },
  'cost.time.referenceProgram': { es: 'el mismo programa que la referencia', en: 'the reference’s own program' },
  'cost.time.unknown': { es: 'sin medir', en: 'not measured' },
  'cost.ns': { es: '{value} ({low}–{high})', en: '{value} ({low}–{high})' },
  'cost.encode': { es: '{ms} ({rate})', en: '{ms} ({rate})' },

  'cost.method.timer-query': {
    es: 'el temporizador de la GPU (EXT_disjoint_timer_query_webgl2)',
    en: 'the GPU’s timer (EXT_disjoint_timer_query_webgl2)',
  },
  'cost.method.cpu-readback': {
    es: 'el reloj de la CPU hasta que vuelve la lectura de un píxel (readPixels), porque este navegador no ofrece temporizador de GPU (gl.finish() no sirve: en Chromium solo vacía la cola, no espera): incluye el viaje de ida y vuelta al proceso de la GPU, y el coste fijo de abajo dice cuánto',
    en: 'the CPU’s clock until a one-pixel readPixels returns, as this browser offers no GPU timer (gl.finish() will not do: Chromium only flushes there, it does not wait): it includes the round trip to the GPU process, and the fixed cost below says how much',
  },
  'cost.harness.heading': { es: 'Cómo se ha cronometrado', en: 'How it was timed' },
  'cost.harness.setup': {
    es: 'Con {method}, en {renderer}: {draws} × {size}² fragmentos por muestra, {repeats} repeticiones, cada una en orden aleatorio y con la referencia cronometrada antes y después de cada decisión.',
    en: 'With {method}, on {renderer}: {draws} × {size}² fragments per sample, {repeats} repeats, each in random order with the reference timed before and after every choice.',
  },
  'cost.harness.raised': {
    es: 'Se han pasado de {asked} a {draws} cuadriláteros por muestra para que el coste fijo quede por debajo del 5 %.',
    en: 'The quads per sample were raised from {asked} to {draws} so that the fixed cost stays under 5 %.',
  },
  'cost.harness.fixed': {
    es: 'Coste fijo (los mismos dibujos sin ningún fragmento): {share} del tiempo de la referencia.',
    en: 'Fixed cost (the same draws with no fragments at all): {share} of the reference’s time.',
  },
  'cost.harness.constant': {
    es: 'Un shader de un solo color sobre los mismos fragmentos: {ns} ns por fragmento ({share} de la referencia); se resta de todos los tiempos.',
    en: 'A one-colour shader on the same fragments: {ns} ns per fragment ({share} of the reference); subtracted from every time.',
  },
  'cost.harness.again': {
    es: 'La referencia cronometrada otra vez como si fuera una decisión más (comprueba el ruido): {ratio}.',
    en: 'The reference timed again as if it were one more choice (a check of the noise): {ratio}.',
  },
  'cost.harness.noisy': {
    es: 'Esta vez la referencia ha salido distinta de sí misma: el ruido de esta máquina es mayor de lo que dicen los intervalos, así que conviene no fiarse de diferencias de pocos puntos porcentuales y repetir la medición.',
    en: 'This time the reference came out different from itself: the noise on this machine is larger than the intervals say, so differences of a few per cent are not to be trusted; measure again.',
  },
  'cost.harness.loop': {
    es: 'La referencia más un bucle de {n} pasos (comprueba que la medida ve una diferencia): {ratio}, {ns} ns más por fragmento.',
    en: 'The reference plus a {n}-step loop (a check that the harness sees a difference): {ratio}, {ns} ns more per fragment.',
  },
  'cost.harness.textures': {
    es: 'Los formatos se muestrean de un mapa de {side}² con {levels} niveles de mipmap: ampliado (media texel por píxel, nivel 0) y reducido (4 texels por píxel, nivel 2).',
    en: 'The formats are sampled from a {side}² map with {levels} mip levels: magnified (half a texel per pixel, level 0) and minified (4 texels per pixel, level 2).',
  },
  'cost.harness.decoded': {
    es: 'Esta GPU no muestrea {formats} comprimidos: se descomprimen en la CPU y se cronometran como RGBA8.',
    en: 'This GPU cannot sample {formats} compressed: they are decoded on the CPU and timed as RGBA8.',
  },

  'cost.plot.title': {
    es: 'Error frente a tiempo por fragmento (elige un punto para verlo)',
    en: 'Error against time per fragment (choose a point to show it)',
  },
  'cost.plot.xLabel': {
    es: 'tiempo de sombreado × el de la referencia (intervalo del 95 %)',
    en: 'shading time × the reference’s (95 % interval)',
  },
  'cost.plot.yLabel': { es: 'error angular medio (escala logarítmica)', en: 'mean angular error (log scale)' },
  'cost.plot.shader': { es: 'shader', en: 'shader choice' },
  'cost.plot.texture': { es: 'formato de textura', en: 'texture format' },
  'cost.plot.same': { es: 'hueco: sin diferencia medible', en: 'hollow: no measurable difference' },
  'cost.plot.front': { es: 'frente de Pareto', en: 'Pareto front' },
  'cost.plot.zero': { es: '0 exacto', en: 'exactly 0' },
  'cost.plot.reference': { es: 'referencia', en: 'reference' },
  'cost.plot.group': {
    es: 'Error frente a tiempo de cada decisión; el frente de Pareto, a trazos',
    en: 'Error against time for each choice; the Pareto front dashed',
  },
  'cost.plot.point': {
    es: '{short}: {choice}; error medio {error}; tiempo {time}',
    en: '{short}: {choice}; mean error {error}; time {time}',
  },

  'cost.effort.fast': { es: 'codificador rápido', en: 'fast encoder' },
  'cost.effort.high': { es: 'codificador de alta calidad', en: 'high encoder' },
  'cost.effort.short.fast': { es: 'rápido', en: 'fast' },
  'cost.effort.short.high': { es: 'alta', en: 'high' },
  'cost.format.bc1': { es: 'DXT1 (BC1), con z', en: 'DXT1 (BC1), z stored' },
  'cost.format.bc1-xy': { es: 'DXT1 sin z, z reconstruida', en: 'Z-stripped DXT1, z rebuilt' },
  'cost.format.bc3n': { es: 'DXT5nm (BC3)', en: 'DXT5nm (BC3)' },
  'cost.format.bc5': { es: 'BC5 (RGTC2)', en: 'BC5 (RGTC2)' },
  'cost.format.short.bc1': { es: 'DXT1', en: 'DXT1' },
  'cost.format.short.bc1-xy': { es: 'DXT1 sin z', en: 'Z-stripped DXT1' },
  'cost.format.short.bc3n': { es: 'DXT5nm', en: 'DXT5nm' },
  'cost.format.short.bc5': { es: 'BC5', en: 'BC5' },
  'cost.variant.texture': { es: '{format}, {effort}', en: '{format}, {effort}' },
  'cost.short.texture': { es: '{format}, {effort}', en: '{format}, {effort}' },

  'cost.variant.reference': {
    es: 'referencia: highp, normalizar, tangentes precalculadas, RGBA8',
    en: 'reference: highp, normalise, precomputed tangents, RGBA8',
  },
  'cost.variant.no-normalize': { es: 'sin normalizar tras desempaquetar', en: 'no normalise after unpacking' },
  'cost.variant.derivative-tbn': {
    es: 'base tangente a partir de derivadas en pantalla (sin atributo de tangente)',
    en: 'tangent frame from screen-space derivatives (no tangent attribute)',
  },
  'cost.variant.mediump': { es: 'mediump en lugar de highp', en: 'mediump instead of highp' },
  'cost.variant.sphere': {
    es: 'esfera: tangentes por vértice, T reortogonalizada en cada fragmento',
    en: 'sphere: per-vertex tangents, T re-orthogonalised per fragment',
  },
  'cost.variant.sphere-no-reorthogonalize': {
    es: 'esfera: tangentes por vértice, T tal como llega interpolada',
    en: 'sphere: per-vertex tangents, T as interpolated',
  },
  'cost.variant.sphere-derivative-tbn': {
    es: 'esfera: base tangente a partir de derivadas en pantalla',
    en: 'sphere: tangent frame from screen-space derivatives',
  },
  'cost.variant.scaled-normal-matrix': {
    es: 'escala no uniforme: N con la inversa traspuesta',
    en: 'non-uniform scale: N through the inverse transpose',
  },
  'cost.variant.scaled-derivative-tbn': {
    es: 'escala no uniforme: base tangente a partir de derivadas en pantalla',
    en: 'non-uniform scale: tangent frame from screen-space derivatives',
  },
  'cost.variant.scaled-model-matrix': {
    es: 'escala no uniforme: el mat3(model) de la lección para N',
    en: 'non-uniform scale: the lesson’s mat3(model) for N',
  },

  'cost.variant.specular': { es: 'con brillo especular (Blinn–Phong)', en: 'with the specular highlight (Blinn–Phong)' },
  'cost.variant.toksvig': { es: 'brillo con Toksvig (longitud conservada)', en: 'highlight with Toksvig (kept length)' },
  'cost.variant.geometric-aa': {
    es: 'brillo con antialiasing geométrico (derivadas de N)',
    en: 'highlight with geometric anti-aliasing (derivatives of N)',
  },
  'cost.short.reference': { es: 'referencia', en: 'reference' },
  'cost.short.no-normalize': { es: 'sin normalizar', en: 'no normalise' },
  'cost.short.derivative-tbn': { es: 'derivadas', en: 'derivatives' },
  'cost.short.mediump': { es: 'mediump', en: 'mediump' },
  'cost.short.sphere': { es: 'esfera', en: 'sphere' },
  'cost.short.sphere-no-reorthogonalize': { es: 'esfera, T interpolada', en: 'sphere, T interpolated' },
  'cost.short.sphere-derivative-tbn': { es: 'esfera, derivadas', en: 'sphere, derivatives' },
  'cost.short.scaled-normal-matrix': { es: 'escalado, inversa traspuesta', en: 'scaled, normal matrix' },
  'cost.short.scaled-derivative-tbn': { es: 'escalado, derivadas', en: 'scaled, derivatives' },
  'cost.short.scaled-model-matrix': { es: 'escalado, mat3(model)', en: 'scaled, mat3(model)' },
  'cost.short.specular': { es: 'brillo', en: 'highlight' },
  'cost.short.toksvig': { es: 'Toksvig', en: 'Toksvig' },
  'cost.short.geometric-aa': { es: 'AA geométrico', en: 'geometric AA' },
};

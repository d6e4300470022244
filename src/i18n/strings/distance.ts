/**
 * Why a distant highlight flickers, what Toksvig and the geometric method do, and what they cost:
 * the Free lab's section under the two effects (src/ui/distance-panel.ts), loaded when it is
 * first opened. The figures come from src/lesson/distance.ts, which quotes the shipped results.
 */
import type { Section } from '../i18n';

export const distance: Section = {
  'distance.why': {
    es: 'De cerca, cada píxel lee un texel del nivel 0 y el brillo de cada bache cae donde debe. De lejos, un píxel cubre decenas de texels y la GPU lee uno solo, filtrado, de un nivel de mip: la media de las normales de debajo, renormalizada. Esa media apunta casi recta, así que el brillo, que con exponente {shininess} es estrechísimo, se enciende entero donde la verdad sería un brillo tenue y repartido; al girar el cubo, cada píxel salta de apagado a encendido: parpadea. Renormalizar tira la pista: en el mapa «{map}» la media pierde el {lost4} de su longitud en el nivel 4 y el {lost5} en el nivel 5 (bench/results/mip-figures.json).',
    en: 'From close by, each pixel reads one texel of level 0 and each bump’s highlight lands where it should. From afar, a pixel covers dozens of texels and the GPU reads one, filtered, from a mip level: the mean of the normals under it, renormalised. That mean points almost straight up, so the highlight, very narrow at exponent {shininess}, lights up whole where the truth is a faint, spread-out one; as the cube turns, each pixel jumps from dark to lit: it flickers. Renormalising throws the clue away: on the “{map}” map the mean loses {lost4} of its length at level 4 and {lost5} at level 5 (bench/results/mip-figures.json).',
  },
  'distance.toksvig': {
    es: 'Toksvig (2005) guarda esa longitud |n̄| (aquí, en una textura de un canal con los mismos niveles que el mapa, porque DXT1 no la conserva y los formatos de dos canales no tienen sitio) y baja el exponente en la misma medida: s′ = s · |n̄| / (|n̄| + s (1 − |n̄|)). Con esas longitudes, {shininess} pasa a {exponent4} en el nivel 4 y a {exponent5} en el nivel 5; en el nivel 0 no cambia nada. El método geométrico (Kaplanyan et al. 2016) no lee textura: ensancha el brillo según cuánto cambia N de un píxel al vecino, así que sirve con cualquier mapa, pero no ve lo que cabe dentro de un píxel.',
    en: 'Toksvig (2005) keeps that length |n̄| (here, in a one-channel texture with the map’s levels, because DXT1 does not keep it and two-channel formats have no room for it) and lowers the exponent to match: s′ = s · |n̄| / (|n̄| + s (1 − |n̄|)). With those lengths, {shininess} becomes {exponent4} at level 4 and {exponent5} at level 5; at level 0 nothing changes. The geometric method (Kaplanyan et al. 2016) reads no texture: it widens the highlight by how much N changes from one pixel to the next, so it works with any map, but it cannot see what fits inside one pixel.',
  },
  'distance.figures': {
    es: 'Medido contra la verdad (el cubo a unos 26 píxeles, girando de −6° a +6°, dibujado 16 × 16 veces más fino desde el nivel 0 del mapa sin comprimir y promediado en luz lineal; bench/results/highlight-results.json), en parte de la luz media: con el mapa sin comprimir, el parpadeo baja del {flickerOff} al {flickerToksvig} con Toksvig y al {flickerGeometric} con el método geométrico, y el error medio del {errorOff} al {errorToksvig} y al {errorGeometric}. En DXT1, cuyos bloques también parpadean, del {bc1Off} al {bc1Toksvig} con Toksvig; en BC5, de dos canales, del {bc5Off} al {bc5Toksvig}. El precio, en tiempo por fragmento respecto al shader de referencia sin brillo ({renderer}): el brillo solo, {timeSpecular}; con Toksvig, {timeToksvig}; con el geométrico, {timeGeometric}.',
    en: 'Measured against the truth (the cube about 26 pixels wide, turning from −6° to +6°, drawn 16 × 16 times as fine from level 0 of the uncompressed map and averaged in linear light; bench/results/highlight-results.json), as a share of the mean light: on the uncompressed map, flicker falls from {flickerOff} to {flickerToksvig} with Toksvig and {flickerGeometric} with the geometric method, and the mean error from {errorOff} to {errorToksvig} and {errorGeometric}. On DXT1, whose blocks flicker too, from {bc1Off} to {bc1Toksvig} with Toksvig; on BC5, two channels, from {bc5Off} to {bc5Toksvig}. The price, in time per fragment against the reference shader without a highlight ({renderer}): the highlight alone, {timeSpecular}; with Toksvig, {timeToksvig}; with the geometric method, {timeGeometric}.',
  },
  'distance.try': {
    es: '«Enséñamelo de lejos» aleja el cubo, pone el brillo a {shininess} y lo hace girar: mira el parpadeo, marca Toksvig y compara. Acércate con la rueda para ver que de cerca los dos dibujan lo mismo.',
    en: '“Show me from afar” moves the cube away, sets the highlight to {shininess} and turns it: watch it flicker, tick Toksvig and compare. Come close with the wheel to see that, near by, both draw the same.',
  },
};

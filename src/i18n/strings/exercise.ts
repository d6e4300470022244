/**
 * Texts of the exercise mode (src/exercise/, src/ui/exercise-panel.ts): the mode switch, the
 * check and its verdicts, the known mistakes in plain words, the progress and its report, and
 * the loop guard's refusals (src/shader/loop-guard.ts, reported by the program cache).
 */
import type { Section } from '../i18n';

export const exercise: Section = {
  'exercise.mode.legend': { es: 'Modo del paso', en: 'This step as' },
  'exercise.mode.exercise': { es: 'Ejercicio: lo escribes tú', en: 'Exercise: you write it' },
  'exercise.mode.solution': { es: 'Ejemplo resuelto', en: 'Worked example' },
  'exercise.hint.solution': {
    es: 'Este es el shader resuelto del paso. Cambia a «Ejercicio» para escribirlo tú y que el laboratorio lo compruebe.',
    en: 'This is the step’s worked shader. Switch to “Exercise” to write it yourself and have the lab check it.',
  },
  'exercise.hint.exercise': {
    es: 'Completa los TODO del shader y pulsa «Comprobar mi shader»: el laboratorio lo dibuja junto a la solución desde varias cámaras y luces y compara cada píxel.',
    en: 'Fill in the shader’s TODOs and press “Check my shader”: the lab draws it beside the solution from several cameras and lights and compares every pixel.',
  },
  'exercise.check': { es: 'Comprobar mi shader', en: 'Check my shader' },
  'exercise.checking': { es: 'Comprobando: dibujando tu shader y la solución…', en: 'Checking: drawing your shader and the solution…' },
  'exercise.link.exercise': { es: 'Enlace a este ejercicio', en: 'Link to this exercise' },
  'exercise.link.solution': { es: 'Enlace al ejemplo resuelto', en: 'Link to the worked example' },

  'exercise.problem.progress': {
    es: 'El progreso guardado en este navegador no se pudo leer entero (estaba dañado o es de otra versión): se ha descartado lo que no era válido.',
    en: 'The progress saved in this browser could not all be read (it was damaged or from another version): what was not valid has been dropped.',
  },
  'exercise.problem.progressSave': {
    es: 'Este navegador no deja guardar el progreso; el informe solo muestra esta visita.',
    en: 'This browser does not let the page save the progress; the report shows this visit only.',
  },

  'exercise.progress.open': { es: 'Mi progreso', en: 'My progress' },
  'exercise.progress.passed': { es: '(aprobado)', en: '(passed)' },
  'exercise.progress.tried': { es: '(intentado, aún sin aprobar)', en: '(tried, not passed yet)' },
  'exercise.guard.while': {
    es: 'El laboratorio no ejecuta bucles while: sus vueltas dependen de los datos y podrían no acabar nunca, lo que en una GPU por software congela la página. Usa un for con un límite fijo, como for (int i = 0; i < 16; i++).',
    en: 'The lab does not run while loops: their turns depend on the data and might never end, which freezes the page on a software GPU. Use a for loop with a fixed bound, such as for (int i = 0; i < 16; i++).',
  },
  'exercise.guard.do': {
    es: 'El laboratorio no ejecuta bucles do … while: sus vueltas dependen de los datos y podrían no acabar nunca. Usa un for con un límite fijo, como for (int i = 0; i < 16; i++).',
    en: 'The lab does not run do … while loops: their turns depend on the data and might never end. Use a for loop with a fixed bound, such as for (int i = 0; i < 16; i++).',
  },
  'exercise.guard.shape': {
    es: 'El laboratorio no puede saber antes de ejecutarlo cuántas vueltas da este for. Escríbelo como for (int i = 0; i < 16; i++): un índice, un inicio, un límite y un paso que sean números (un literal, una const o un #define).',
    en: 'The lab cannot tell before it runs how many turns this for loop takes. Write it as for (int i = 0; i < 16; i++): one index, with a start, a bound and a step that are numbers (a literal, a const or a #define).',
  },
  'exercise.guard.modified': {
    es: 'El cuerpo del bucle cambia su índice {index}: entonces ya no se sabe cuántas vueltas da, y podría no acabar nunca.',
    en: 'The loop’s body changes its index {index}: then nobody knows how many turns it takes, and it might never end.',
  },
  'exercise.guard.endless': {
    es: 'Este bucle no llega nunca a su límite ({index} se aleja de él o no avanza): no terminaría nunca.',
    en: 'This loop never reaches its bound ({index} moves away from it, or does not move): it would never end.',
  },
  'exercise.guard.too-many': {
    es: 'Los bucles dan {turns} vueltas por píxel (los anidados se multiplican); el laboratorio admite como mucho {max}, para que ningún dibujo congele la página.',
    en: 'The loops take {turns} turns per pixel (nested loops multiply); the lab allows at most {max}, so that no drawing freezes the page.',
  },
};

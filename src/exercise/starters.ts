/**
 * The exercises: for each lesson step that teaches a piece of the shader, the text a student
 * starts from (what the step teaches left as TODOs; it compiles and draws something sensible)
 * and the solution, which is the step's own shader (src/lesson/steps.ts): the worked example,
 * and the reference the check compares against. The free lab has no exercise.
 *
 * `kind` says what the check must look at: `unlit` only the colour; `lit` also the normal the
 * shader lights with; `tbn` also the meshes where a tangent frame can go wrong (mirrored UVs).
 */
import starter1 from '../../shaders/exercise/1-colour.frag?raw';
import starter2 from '../../shaders/exercise/2-diffuse.frag?raw';
import starter3 from '../../shaders/exercise/3-no-tbn.frag?raw';
import starter4 from '../../shaders/exercise/4-tbn.frag?raw';
import starter5 from '../../shaders/exercise/5-normalize.frag?raw';
import starter6 from '../../shaders/exercise/6-z-stripped.frag?raw';
import type { Language } from '../i18n/i18n';
import { shaderText } from '../lesson/shader-text';
import { stepById, type Step } from '../lesson/steps';

export type ExerciseMode = 'exercise' | 'solution';
export const EXERCISE_MODES: readonly ExerciseMode[] = ['exercise', 'solution'];

export type ExerciseKind = 'unlit' | 'lit' | 'tbn';

export interface Exercise {
  step: Step;
  /** The starter's template: its code, a marker per comment line (src/shader/shader-comments.ts). */
  starter: string;
  /** The step's own shader (its template): the check draws it and its known mistakes, whose code is the same in every language. */
  solution: string;
  kind: ExerciseKind;
}

const STARTERS: ReadonlyArray<readonly [id: string, starter: string, kind: ExerciseKind]> = [
  ['colour', starter1, 'unlit'],
  ['diffuse', starter2, 'lit'],
  ['no-tbn', starter3, 'lit'],
  ['tbn', starter4, 'tbn'],
  ['normalize', starter5, 'tbn'],
  ['z-stripped', starter6, 'tbn'],
];

export const EXERCISES: readonly Exercise[] = STARTERS.map(([id, starter, kind]) => {
  const step = stepById(id);
  if (!step) throw new Error(`The exercise "${id}" names no lesson step.`);
  return { step, starter, solution: step.shader, kind };
});

export function exerciseFor(step: Pick<Step, 'id'>): Exercise | null {
  return EXERCISES.find((exercise) => exercise.step.id === step.id) ?? null;
}

/** The mode a link asks for (`?mode=exercise|solution`); anything else is no choice. */
export function modeFromQuery(search: string): ExerciseMode | null {
  const value = new URLSearchParams(search.length > 2000 ? '' : search).get('mode');
  return (EXERCISE_MODES as readonly string[]).includes(value ?? '') ? (value as ExerciseMode) : null;
}

/** The template a step starts from in a mode: the starter's in the exercise, the step's shader's otherwise. */
export function originalTemplate(step: Step, mode: ExerciseMode): string {
  const exercise = exerciseFor(step);
  return mode === 'exercise' && exercise ? exercise.starter : step.shader;
}

/** The text a step starts from in a mode, its comments in `lang`. */
export function originalText(step: Step, mode: ExerciseMode, lang: Language): string {
  return shaderText(originalTemplate(step, mode), lang);
}

/** Where a step's text is saved: the worked example keeps the key it always had. */
export function storageKey(step: Pick<Step, 'id'>, mode: ExerciseMode): string {
  return mode === 'exercise' && exerciseFor(step) ? `${step.id}:exercise` : step.id;
}

/**
 * What the page hands the lesson and exercise panels (src/ui/ takes data and callbacks): each
 * step's text in the current mode, where it is saved, and the exercise book — which steps have
 * an exercise, the student's record in this browser, and the check, loaded on the first press.
 */
import { clearStepText, loadStepText, saveStepText } from '../editor/storage';
import { loadProgress, recordCheck, saveProgress, stateOf } from '../exercise/progress';
import { EXERCISES, exerciseFor, originalTemplate, originalText, storageKey } from '../exercise/starters';
import type { ExerciseBook, ModeHolder } from '../ui/exercise-panel';
import type { StepTexts } from '../ui/lesson-panel';

/** Where each step's text comes from and goes to in the current mode (the lesson panel's). */
export function exerciseTexts(mode: ModeHolder): StepTexts {
  return {
    original: (step, lang) => originalText(step, mode.current, lang),
    template: (step) => originalTemplate(step, mode.current),
    load: (step) => loadStepText(storageKey(step, mode.current)),
    save: (step, text) => saveStepText(storageKey(step, mode.current), text),
    clear: (step) => clearStepText(storageKey(step, mode.current)),
    // "Show me the mistake" switches the step's own shader's SHOW_MISTAKE blocks: the starter has none.
    showsMistake: (step) => !(mode.current === 'exercise' && exerciseFor(step)),
  };
}

const stepIds = EXERCISES.map((exercise) => exercise.step.id);

/** The exercises, the student's record and the check (src/exercise/), for the exercise panel. */
export const EXERCISE_BOOK: ExerciseBook = {
  stepIds,
  exerciseFor,
  loadProgress: () => loadProgress(stepIds),
  recordCheck,
  saveProgress,
  stateOf,
  checkRunner: () => import('../exercise/check-runner').then((module) => module.CheckRunner),
};

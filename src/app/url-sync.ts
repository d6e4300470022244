/**
 * One URL sync: the whole query is written from the state (scene, step, language) after each
 * change settles, with history.replaceState (no history entry per drag); the hash (a shared
 * shader) is kept. The step is always written: the lesson's address without one opens where the
 * visitor left off, so only a link that names its step opens the same view for everyone. The
 * same moment keeps that place for the next visit without a step (src/exercise/resume.ts).
 */
import type { ExerciseMode } from '../exercise/starters';
import { savePlace } from '../exercise/resume';
import { openingOf, type Language, type Step } from '../lesson/steps';
import { formatLink } from '../ui/url-state';
import type { Store } from './store';

const SETTLE_MS = 200;

export function syncUrl(store: Store, lesson: () => { step: Step; language: Language; mode: ExerciseMode }): { now(): void } {
  let timer = 0;
  const write = () => {
    const { step, language, mode } = lesson();
    const { scene } = store.state;
    const query = formatLink({ ...scene, mesh: scene.mesh, step: step.id, language, opening: openingOf(step), mode });
    history.replaceState(null, '', `${location.pathname}${query}${location.hash}`);
    savePlace({ step: step.id, mode });
  };
  const later = () => {
    clearTimeout(timer);
    timer = window.setTimeout(write, SETTLE_MS);
  };
  store.subscribe(later);
  return { now: later };
}

/**
 * Where a visit opens. A link that names a step (`?step=…`, the Free lab's `?step=workbench`
 * included) opens exactly that. The lesson's own address, with no step, opens where this browser
 * left off: the last step opened (kept in localStorage), else, for a student whose checks are
 * recorded but not the step (progress kept before that record existed), the first exercise not
 * yet passed; else the lesson's first step. A link without `step=` that names a view or carries a
 * shader was written when the Free lab was the address's default, and still opens the Free lab.
 * What is stored may be missing, full or hold anything at all: it is validated on every read,
 * and nothing stored can keep the page from opening.
 */
import type { ExerciseMode } from './starters';
import type { Progress } from './progress';

/** The lesson's first step: what a first visit to the lesson's address opens. */
export const FIRST_STEP = 'colour';
/** The Free lab: one click away in the step list, and its own link. */
export const FREE_LAB = 'workbench';

export const PLACE_KEY = 'normal-map-lab:place';
const VERSION = 1;
/** A place is two short names: anything longer is not ours. */
const MAX_PLACE_CHARS = 200;
const MODES: readonly ExerciseMode[] = ['exercise', 'solution'];

/** The step a student was last on, and in which mode. */
export interface Place {
  step: string;
  mode: ExerciseMode;
}

/** What a visit opens: the step, the mode (null: the link's own, else the worked example), and why. */
export interface WhereToOpen {
  step: string;
  mode: ExerciseMode | null;
  from: 'link' | 'free-lab-link' | 'last-place' | 'progress' | 'first-step';
}

/** Query parameters that say nothing about the view: a link with only these is the lesson's address. */
const NOT_A_VIEW = new Set(['lang', 'mode']);

/**
 * Decides what a visit opens. `stepIds` is the lesson's order (the Free lab last); `exercises`
 * the steps that have an exercise. A `step=` the lesson does not know falls back like no step.
 */
export function whereToOpen(
  search: string,
  hash: string,
  place: Place | null,
  progress: Progress,
  stepIds: readonly string[],
  exercises: readonly string[],
): WhereToOpen {
  const params = new URLSearchParams(search.length > 2000 ? '' : search);
  const named = params.get('step');
  if (named !== null && stepIds.includes(named)) return { step: named, mode: null, from: 'link' };
  if (named === null && (hash.replace(/^#/, '') !== '' || [...params.keys()].some((key) => !NOT_A_VIEW.has(key)))) {
    return { step: FREE_LAB, mode: null, from: 'free-lab-link' };
  }
  if (place && stepIds.includes(place.step)) return { step: place.step, mode: place.mode, from: 'last-place' };
  const checked = exercises.filter((id) => progress[id]);
  if (checked.length > 0) {
    const next = exercises.find((id) => progress[id]?.passedAt == null);
    return { step: next ?? FREE_LAB, mode: next ? 'exercise' : null, from: 'progress' };
  }
  return { step: FIRST_STEP, mode: null, from: 'first-step' };
}

/** Reads a stored place: null when nothing is stored or what is stored is not a place this lab wrote. */
export function parsePlace(raw: string | null, stepIds: readonly string[]): Place | null {
  if (raw === null || raw.length > MAX_PLACE_CHARS) return null;
  let value: unknown;
  try {
    value = JSON.parse(raw);
  } catch {
    return null;
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return null;
  const { version, step, mode } = value as Record<string, unknown>;
  if (version !== VERSION || typeof step !== 'string' || !stepIds.includes(step)) return null;
  if (typeof mode !== 'string' || !(MODES as readonly string[]).includes(mode)) return null;
  return { step, mode: mode as ExerciseMode };
}

export function serializePlace(place: Place): string {
  return JSON.stringify({ version: VERSION, step: place.step, mode: place.mode });
}

function storage(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null; // some browsers throw on the very access when storage is disabled
  }
}

export function loadPlace(stepIds: readonly string[]): Place | null {
  try {
    return parsePlace(storage()?.getItem(PLACE_KEY) ?? null, stepIds);
  } catch {
    return null; // a storage that refuses to be read holds nothing we can use
  }
}

/** Keeps the place; a storage that refuses (private mode, full) only means the next visit starts at the first step. */
export function savePlace(place: Place): void {
  try {
    const s = storage();
    const text = serializePlace(place);
    if (s && s.getItem(PLACE_KEY) !== text) s.setItem(PLACE_KEY, text);
  } catch {
    // nothing to do: the place is a convenience
  }
}

/**
 * The student's progress: for each exercise, whether a check has passed, when, and how many
 * checks it took. Kept in localStorage as one small JSON record, which may be missing, full or
 * hold anything at all (another version, a hand edit, a broken write): every read is validated,
 * field by field, and what cannot be trusted is dropped, never shown. A pass stays a pass: a
 * later failed check (an edit after passing) does not take it back.
 */
export interface StepProgress {
  /** When a check of this step first passed (ms since 1970), or null. */
  passedAt: number | null;
  /** Checks run, passed or not. */
  checks: number;
  /** When the last check ran. */
  lastCheckAt: number;
  /** The last check's verdict. */
  lastPassed: boolean;
}

export type Progress = Readonly<Record<string, StepProgress>>;

export interface ReadProgress {
  progress: Progress;
  /** Why what was stored could not be used (then `progress` holds what could): null when all was well or nothing was stored. */
  problem: 'unreadable' | 'partly' | null;
}

export const PROGRESS_KEY = 'normal-map-lab:progress';
const VERSION = 1;
/** Far more than six steps' records take: anything longer is not ours. */
const MAX_RECORD_CHARS = 16 * 1024;
const MAX_CHECKS = 1_000_000;
/** 2020-01-01 to 2200-01-01: a time outside is not a time this lab wrote. */
const EARLIEST = Date.UTC(2020, 0, 1);
const LATEST = Date.UTC(2200, 0, 1);

const isTime = (value: unknown): value is number =>
  typeof value === 'number' && Number.isFinite(value) && value >= EARLIEST && value <= LATEST;

/** One step's record, or null when any field is not what this lab writes. */
function stepRecord(value: unknown): StepProgress | null {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return null;
  const { passedAt, checks, lastCheckAt, lastPassed } = value as Record<string, unknown>;
  if (!(passedAt === null || isTime(passedAt))) return null;
  if (typeof checks !== 'number' || !Number.isInteger(checks) || checks < 1 || checks > MAX_CHECKS) return null;
  if (!isTime(lastCheckAt) || typeof lastPassed !== 'boolean') return null;
  if (passedAt !== null && passedAt > lastCheckAt) return null;
  if (lastPassed && passedAt === null) return null;
  return { passedAt, checks, lastCheckAt, lastPassed };
}

/** Reads the stored text: only the steps in `stepIds`, each validated. */
export function parseProgress(raw: string | null, stepIds: readonly string[]): ReadProgress {
  if (raw === null) return { progress: {}, problem: null };
  if (raw.length > MAX_RECORD_CHARS) return { progress: {}, problem: 'unreadable' };
  let value: unknown;
  try {
    value = JSON.parse(raw);
  } catch {
    return { progress: {}, problem: 'unreadable' };
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return { progress: {}, problem: 'unreadable' };
  const { version, steps } = value as Record<string, unknown>;
  if (version !== VERSION || typeof steps !== 'object' || steps === null || Array.isArray(steps))
    return { progress: {}, problem: 'unreadable' };
  const progress: Record<string, StepProgress> = {};
  let dropped = false;
  for (const [id, record] of Object.entries(steps as Record<string, unknown>)) {
    const valid = stepIds.includes(id) ? stepRecord(record) : null;
    if (valid) progress[id] = valid;
    else dropped = true;
  }
  return { progress, problem: dropped ? 'partly' : null };
}

export function serializeProgress(progress: Progress): string {
  return JSON.stringify({ version: VERSION, steps: progress });
}

/** The progress after a check of `stepId` at time `at`. */
export function recordCheck(progress: Progress, stepId: string, passed: boolean, at: number): Progress {
  const before = progress[stepId];
  const record: StepProgress = {
    passedAt: before?.passedAt ?? (passed ? at : null),
    checks: Math.min(MAX_CHECKS, (before?.checks ?? 0) + 1),
    lastCheckAt: at,
    lastPassed: passed,
  };
  return { ...progress, [stepId]: record };
}

/** What the step list and the report show for a step. */
export type StepState = 'passed' | 'tried' | 'untried';

export function stateOf(progress: Progress, stepId: string): StepState {
  const record = progress[stepId];
  return !record ? 'untried' : record.passedAt !== null ? 'passed' : 'tried';
}

function storage(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null; // some browsers throw on the very access when storage is disabled
  }
}

export function loadProgress(stepIds: readonly string[]): ReadProgress {
  let raw: string | null;
  try {
    raw = storage()?.getItem(PROGRESS_KEY) ?? null;
  } catch {
    raw = null; // a storage that refuses to be read holds nothing we can use
  }
  return parseProgress(raw, stepIds);
}

/** Saves the progress; false when the browser refused (private mode, full storage). */
export function saveProgress(progress: Progress): boolean {
  const s = storage();
  if (!s) return false;
  try {
    s.setItem(PROGRESS_KEY, serializeProgress(progress));
    return true;
  } catch {
    return false;
  }
}

/**
 * Whether an error is a measurement stopped on request. Kept apart from run.ts, which is loaded
 * only when a measurement starts, so the panel can tell without loading it.
 */
export function isStopped(error: unknown): boolean {
  return error instanceof Error && error.name === 'MeasureStopped';
}

/**
 * A measurement stopped on request, and how to tell one. Kept apart from run.ts, which is
 * loaded only when a measurement starts, so the panel can tell without loading it.
 */
export class MeasureStopped extends Error {
  override readonly name = 'MeasureStopped';
}

export function isStopped(error: unknown): boolean {
  return error instanceof Error && error.name === 'MeasureStopped';
}

/**
 * Waiting for the page without polling: a test looked at again whenever one of the targets says
 * something changed, given up after a time or when stopped. The measurements wait with it for
 * maps to be made and frames to be drawn.
 */
import { MeasureStopped } from './stopped';

/**
 * Resolves once `test()` holds, looking again whenever one of `targets` says something changed
 * (a map set's 'change', the renderer's 'frame'); rejects when stopped or after `timeoutMs`.
 */
export function until(
  test: () => boolean,
  what: string,
  targets: readonly EventTarget[],
  signal?: AbortSignal,
  timeoutMs = 120_000,
): Promise<void> {
  return new Promise((resolve, reject) => {
    const events = ['change', 'frame'];
    const done = (error?: Error) => {
      clearTimeout(timer);
      for (const target of targets) for (const type of events) target.removeEventListener(type, look);
      signal?.removeEventListener('abort', stopped);
      if (error) reject(error);
      else resolve();
    };
    const look = () => {
      if (test()) done();
    };
    const stopped = () => done(new MeasureStopped('The measurement was stopped.'));
    const timer = setTimeout(() => done(new Error(`Timed out waiting for ${what}.`)), timeoutMs);
    if (signal?.aborted) return stopped();
    signal?.addEventListener('abort', stopped);
    for (const target of targets) for (const type of events) target.addEventListener(type, look);
    look();
  });
}

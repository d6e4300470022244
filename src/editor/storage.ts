/**
 * The editor's text per step, in localStorage, saved on every change before anything is
 * compiled. Storage may be missing (private modes), full, or hold anything at all (another
 * version, a user's hand edit): every read is validated, every failure becomes a result, and
 * the editor works on without saving.
 */
import type { Phrase } from '../i18n/phrase';

export const MAX_STORED_TEXT = 256 * 1024;
const PREFIX = 'normal-map-lab:step:';

/** Why a save failed, as a phrase the page says in its language (src/i18n/strings/lesson.ts). */
export type SaveResult = { ok: true } | { ok: false; reason: Phrase };

function storage(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null; // some browsers throw on the very access when storage is disabled
  }
}

export function saveStepText(step: string, text: string): SaveResult {
  const s = storage();
  if (!s) return { ok: false, reason: { key: 'editor.save.noStorage' } };
  if (text.length > MAX_STORED_TEXT) return { ok: false, reason: { key: 'editor.save.tooLong' } };
  try {
    s.setItem(PREFIX + step, JSON.stringify({ version: 1, text }));
    return { ok: true };
  } catch {
    return { ok: false, reason: { key: 'editor.save.full' } };
  }
}

/** The saved text of a step, or null when there is none or what is stored is not ours. */
export function loadStepText(step: string): string | null {
  const s = storage();
  if (!s) return null;
  let raw: string | null;
  try {
    raw = s.getItem(PREFIX + step);
  } catch {
    return null;
  }
  if (raw === null || raw.length > MAX_STORED_TEXT * 2) return null;
  try {
    const value: unknown = JSON.parse(raw);
    if (typeof value !== 'object' || value === null) return null;
    const { version, text } = value as { version?: unknown; text?: unknown };
    if (version !== 1 || typeof text !== 'string' || text.length > MAX_STORED_TEXT) return null;
    return text;
  } catch {
    return null;
  }
}

export function clearStepText(step: string): void {
  try {
    storage()?.removeItem(PREFIX + step);
  } catch {
    // nothing to remove, or nothing we may remove: either way the editor goes on
  }
}

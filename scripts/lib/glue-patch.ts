/**
 * Rewriting Emscripten glue at fixed places (scripts/lib/basis-transcoder-patch.ts and
 * basis-encoder-patch.ts, for `npm run vendor`): each site's text, found exactly once, is
 * replaced, and the result is checked for what it must no longer hold (code made from text,
 * module syntax). What each file's sites are, and why, is in those files.
 */
import { createHash } from 'node:crypto';

export class BasisPatchError extends Error {
  override name = 'BasisPatchError';
}

export const sha256 = (text: string): string => createHash('sha256').update(text, 'utf8').digest('hex');

/**
 * What a patched file must not contain: the Function constructor used (called, constructed,
 * handed on, compared with, returned) or eval. Function in a sentence ("Function 'x' called
 * with…", an error message) is left alone.
 */
export const CODE_FROM_STRINGS = /\bnew\s+Function\b|\bFunction\s*[()},;]|\binstanceof\s+Function\b|\breturn\s+Function\b|\beval\b/;

/** One site: the text from `from` through `to` (each once in the file; no `to`: `from` itself) becomes `by`. */
export interface Site {
  name: string;
  from: string;
  to?: string;
  by: string;
}

function onlyIndex(file: string, text: string, marker: string, after: number, site: string): number {
  const at = text.indexOf(marker, after);
  if (at < 0 || text.indexOf(marker, at + 1) >= 0) {
    throw new BasisPatchError(`${file}: "${marker}" (${site}) is not in the file exactly once after offset ${after}.`);
  }
  return at;
}

/**
 * `upstream` with every site replaced, in order, and `header` as its first line. Throws a
 * BasisPatchError for a site not found exactly once, and if the result matches any of `forbidden`.
 */
export function applySites(file: string, upstream: string, sites: readonly Site[], header: string, forbidden: readonly RegExp[]): string {
  let text = upstream;
  for (const site of sites) {
    const start = onlyIndex(file, text, site.from, 0, site.name);
    const end = site.to === undefined ? start + site.from.length : onlyIndex(file, text, site.to, start, site.name) + site.to.length;
    text = text.slice(0, start) + site.by + text.slice(end);
  }
  const patched = `${header}\n${text}`;
  for (const pattern of forbidden) {
    const left = pattern.exec(patched);
    if (left) throw new BasisPatchError(`The patched ${file} still says "${left[0]}" at ${left.index}.`);
  }
  return patched;
}

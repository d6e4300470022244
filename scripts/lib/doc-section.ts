/**
 * The generated parts of the docs: a script writes what lies between `<!-- NAME:start -->` and
 * `<!-- NAME:end -->` in a Markdown file, and a test or `--check` reads it back.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

/** Where each generated section lives, from the repository's root. */
export const GENERATED_DOCS = {
  phones: 'docs/benchmarks/phones.md',
  encoders: 'docs/benchmarks/encoders.md',
  cost: 'docs/benchmarks/cost-of-accuracy.md',
  mips: 'docs/benchmarks/mip-chains.md',
  multiCore: 'docs/benchmarks/multi-core.md',
} as const;

export function markersOf(name: string): readonly [string, string] {
  return [`<!-- ${name}:start -->`, `<!-- ${name}:end -->`];
}

/** What lies between the markers (with its surrounding newlines), or null where they are missing. */
export function sectionOf(text: string, name: string): string | null {
  const [start, end] = markersOf(name);
  const a = text.indexOf(start),
    b = text.indexOf(end);
  return a < 0 || b < a ? null : text.slice(a + start.length, b);
}

/** The text with `body` between the markers; `file` names the text in the error when they are missing. */
export function withSection(text: string, name: string, body: readonly string[], file: string): string {
  const [start, end] = markersOf(name);
  const a = text.indexOf(start),
    b = text.indexOf(end);
  if (a < 0 || b < a) throw new Error(`${file} has no ${start} … ${end} markers.`);
  return `${text.slice(0, a + start.length)}\n${body.join('\n')}\n${text.slice(b)}`;
}

/** Rewrites the sections of one file under `root`; says whether anything changed. */
export function writeSections(root: string, file: string, sections: Readonly<Record<string, readonly string[]>>): boolean {
  const path = join(root, file);
  const before = readFileSync(path, 'utf8');
  let text = before;
  for (const [name, body] of Object.entries(sections)) text = withSection(text, name, body, file);
  if (text !== before) writeFileSync(path, text);
  return text !== before;
}

/**
 * A script's generated files (path under `root` → the whole text they should hold): with
 * `--check` among the arguments, says whether they hold it and exits (1 when one is stale, naming
 * `command` to remake them); otherwise writes the stale ones. Returns the stale files it wrote.
 */
export function writeOrCheck(root: string, fresh: Readonly<Record<string, string>>, command: string): string[] {
  const current = (file: string) => {
    try {
      return readFileSync(join(root, file), 'utf8');
    } catch {
      return null;
    }
  };
  const stale = Object.keys(fresh).filter((file) => current(file) !== fresh[file]);
  if (process.argv.includes('--check')) {
    console.log(
      stale.length === 0
        ? `${Object.keys(fresh).join(' and ')} hold the figures measured now.`
        : `${stale.join(', ')}: stale; run ${command}.`,
    );
    process.exit(stale.length === 0 ? 0 : 1);
  }
  for (const file of stale) writeFileSync(join(root, file), fresh[file]);
  return stale;
}

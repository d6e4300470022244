/**
 * The project's lint rule for user text: nothing in src/ may turn a string into markup or code.
 * Shader logs, file names and URL data reach the page only through textContent and attributes.
 * Fails (exit 1, file:line listed) on innerHTML, outerHTML, insertAdjacentHTML, document.write,
 * DOMParser, createContextualFragment, eval and new Function. `npm test` runs it first
 * (scripts/test.ts, `checkMarkup`).
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

export const FORBIDDEN: ReadonlyArray<readonly [RegExp, string]> = [
  [/\.innerHTML\b/, 'innerHTML'],
  [/\.outerHTML\b/, 'outerHTML'],
  [/\binsertAdjacentHTML\b/, 'insertAdjacentHTML'],
  [/\bdocument\.write(ln)?\b/, 'document.write'],
  [/\bDOMParser\b/, 'DOMParser'],
  [/\bcreateContextualFragment\b/, 'createContextualFragment'],
  [/(^|[^\w.])eval\s*\(/, 'eval'],
  [/\bnew\s+Function\s*\(/, 'new Function'],
];

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? files(path) : /\.(ts|js|mjs|html)$/.test(name) ? [path] : [];
  });
}

/** Every forbidden use under `root`, as "file:line: what". */
export function findMarkupSinks(root: string): string[] {
  const found: string[] = [];
  for (const file of files(root)) {
    readFileSync(file, 'utf8')
      .split('\n')
      .forEach((line, i) => {
        const code = line.replace(/\/\/.*$/, '');
        for (const [pattern, what] of FORBIDDEN) if (pattern.test(code)) found.push(`${relative(process.cwd(), file)}:${i + 1}: ${what}`);
      });
  }
  return found;
}

/** Says what it finds under `root` (on stderr) or that there is nothing; true when there is nothing. */
export function checkMarkup(root: string): boolean {
  const found = findMarkupSinks(root);
  if (found.length) {
    console.error(`User text must never become markup or code. Use textContent instead of:\n${found.join('\n')}`);
    return false;
  }
  console.log(`check-markup: no markup or code sinks in ${root}/`);
  return true;
}

// `npx tsx scripts/lib/check-markup.ts [folder]` runs it alone.
if (process.argv[1] === fileURLToPath(import.meta.url) && !checkMarkup(process.argv[2] ?? 'src')) process.exit(1);

/**
 * The README and every page under docs/ point at what exists: each relative link (and picture) at
 * a file, each #anchor at a heading of its page, and each repository path they name in backticks
 * (`src/…`, `scripts/…`, `tests/…`…) at a file or folder; and the README links every page of docs/.
 * A file moved without its docs fails here.
 */
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = join(import.meta.dirname, '..', '..', '..');

function markdownUnder(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return markdownUnder(path);
    return entry.name.endsWith('.md') ? [path] : [];
  });
}

const pages = [join(root, 'README.md'), ...markdownUnder(join(root, 'docs'))];

/** The text outside fenced code blocks, where a path may be an example rather than a claim. */
function prose(text: string): string {
  return text.replace(/^```[\s\S]*?^```/gm, '');
}

/** GitHub's anchor for a heading: lower case, punctuation dropped, spaces as hyphens. */
function anchorOf(heading: string): string {
  return heading
    .trim()
    .toLowerCase()
    .replace(/[^\p{L}\p{N} _-]/gu, '')
    .replace(/ /g, '-');
}

function anchorsOf(file: string): Set<string> {
  const headings = prose(readFileSync(file, 'utf8')).match(/^#{1,6} .*$/gm) ?? [];
  return new Set(headings.map((line) => anchorOf(line.replace(/^#+ /, ''))));
}

/** Every `[text](target)` and `![alt](target)` that is not a web address. */
function linksOf(text: string): string[] {
  return [...prose(text).matchAll(/!?\[[^\]]*\]\(([^)\s]+)\)/g)].map((m) => m[1]).filter((target) => !/^[a-z]+:/i.test(target));
}

/** Repository paths named in backticks; globs and placeholders (`*`, `<id>`, `…`) are not paths. */
function pathsOf(text: string): string[] {
  const named = [...prose(text).matchAll(/`((?:src|scripts|tests|bench|docs|shaders|public)\/[^`\s]*)`/g)].map((m) => m[1]);
  return named.filter((path) => !/[*<>…{}|]/.test(path));
}

describe('the README and docs/', () => {
  it('are found: the README and more than one page under docs/', () => {
    expect(pages.length).toBeGreaterThan(2);
  });

  it('every page under docs/ is linked from the README', () => {
    const readme = join(root, 'README.md');
    const linked = new Set(linksOf(readFileSync(readme, 'utf8')).map((target) => join(root, decodeURIComponent(target.split('#')[0]))));
    expect(pages.filter((page) => page !== readme && !linked.has(page)).map((page) => relative(root, page))).toEqual([]);
  });

  for (const page of pages) {
    const name = relative(root, page);
    const text = readFileSync(page, 'utf8');

    it(`${name}: every relative link points at a file, every #anchor at a heading`, () => {
      const broken = linksOf(text).filter((target) => {
        const [path, anchor] = target.split('#') as [string, string | undefined];
        const file = path === '' ? page : join(dirname(page), decodeURIComponent(path));
        if (!existsSync(file)) return true;
        return anchor !== undefined && file.endsWith('.md') && !anchorsOf(file).has(anchor);
      });
      expect(broken).toEqual([]);
    });

    it(`${name}: every repository path it names exists`, () => {
      expect(pathsOf(text).filter((path) => !existsSync(join(root, path)))).toEqual([]);
    });
  }
});

/**
 * The generated parts of the docs (scripts/lib/doc-section.ts): a script's new text lands between
 * its markers and nowhere else, a file without the markers is refused by name, and every file
 * that holds generated sections has the markers its scripts write.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { GENERATED_DOCS, sectionOf, withSection } from '../../../scripts/lib/doc-section';

const root = join(import.meta.dirname, '..', '..', '..');

describe('generated sections of the docs', () => {
  const page = 'before\n<!-- a:start -->\nold a\n<!-- a:end -->\nmiddle\n<!-- b:start -->\nold b\n<!-- b:end -->\nafter\n';

  it('replace what lies between one pair of markers and keep the rest, byte for byte', () => {
    const fresh = withSection(page, 'a', ['new 1', 'new 2'], 'page.md');
    expect(fresh).toBe('before\n<!-- a:start -->\nnew 1\nnew 2\n<!-- a:end -->\nmiddle\n<!-- b:start -->\nold b\n<!-- b:end -->\nafter\n');
    expect(sectionOf(fresh, 'a')).toBe('\nnew 1\nnew 2\n');
    expect(sectionOf(fresh, 'b')).toBe('\nold b\n');
    expect(withSection(fresh, 'a', ['old a'], 'page.md')).toBe(page);
  });

  it('refuse a file without the markers, naming it', () => {
    expect(sectionOf(page, 'c')).toBeNull();
    expect(() => withSection(page, 'c', ['x'], 'docs/page.md')).toThrow(/docs\/page\.md has no <!-- c:start -->/);
    expect(sectionOf('<!-- a:end -->\n<!-- a:start -->', 'a'), 'markers in the wrong order').toBeNull();
  });

  it('are where the scripts write them', () => {
    const expected: Record<keyof typeof GENERATED_DOCS, string[]> = {
      phones: ['phones'],
      encoders: ['bench:encode'],
      cost: ['bench:cost', 'bench:three', 'bench:tangents'],
      mips: ['mip-figures'],
      multiCore: ['pool-scaling'],
    };
    for (const [doc, names] of Object.entries(expected) as Array<[keyof typeof GENERATED_DOCS, string[]]>) {
      const text = readFileSync(join(root, GENERATED_DOCS[doc]), 'utf8');
      for (const name of names) expect(sectionOf(text, name), `${GENERATED_DOCS[doc]}: ${name}`).not.toBeNull();
    }
  });
});

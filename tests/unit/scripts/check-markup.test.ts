/**
 * The markup lint (scripts/check-markup.mjs) finds every way of turning text into markup or code,
 * and finds none in src/.
 */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { findMarkupSinks } from '../../../scripts/lib/check-markup';

describe('the markup lint rule', () => {
  it('finds every way of turning text into markup or code', () => {
    const dir = mkdtempSync(join(tmpdir(), 'nml-lint-'));
    writeFileSync(
      join(dir, 'bad.ts'),
      [
        'el.innerHTML = log;',
        'el.insertAdjacentHTML("beforeend", name);',
        'const x = eval(hash);',
        'const f = new Function(code);',
        'new DOMParser().parseFromString(s, "text/html");',
        '// el.innerHTML in a comment is fine',
        'el.textContent = log;',
      ].join('\n'),
    );
    const found = findMarkupSinks(dir).map((f) => f.replace(/^.*bad\.ts:/, ''));
    expect(found).toEqual(['1: innerHTML', '2: insertAdjacentHTML', '3: eval', '4: new Function', '5: DOMParser']);
  });

  it('finds none in the project', () => {
    expect(findMarkupSinks('src')).toEqual([]);
  });
});

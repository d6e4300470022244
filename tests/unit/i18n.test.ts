import { describe, expect, it } from 'vitest';
import { fill, num, placeholders, t } from '../../src/i18n/i18n';
import { SECTIONS, TABLE } from '../../src/i18n/table';

describe('the table of texts', () => {
  it('has every key in both languages, non-empty, with the same placeholders', () => {
    const problems: string[] = [];
    for (const [key, entry] of Object.entries(TABLE)) {
      if (!entry.es.trim()) problems.push(`${key}: no Spanish`);
      if (!entry.en.trim()) problems.push(`${key}: no English`);
      if (placeholders(entry.es).join() !== placeholders(entry.en).join()) problems.push(`${key}: placeholders differ`);
    }
    expect(problems).toEqual([]);
    expect(Object.keys(TABLE).length).toBeGreaterThan(0);
  });

  it('joins every section and keeps each key once', () => {
    const count = Object.values(SECTIONS).reduce((n, section) => n + Object.keys(section).length, 0);
    expect(Object.keys(TABLE)).toHaveLength(count);
  });

  it('fills placeholders and leaves unknown ones visible', () => {
    expect(fill('{a} and {b}', { a: 1 })).toBe('1 and {b}');
    expect(t('no.such.key')).toBe('no.such.key');
    expect(num(3.25, 2, 'es')).toBe('3,25');
    expect(num(3.25, 2, 'en')).toBe('3.25');
  });
});

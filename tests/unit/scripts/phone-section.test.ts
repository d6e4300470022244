/**
 * The README's "On phones and in glTF" tables are what the shipped figures give (the page's own
 * profile rows, src/workbench/profiles.ts): `npm run phones` wrote them, and they cannot drift.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { phoneSection, README_MARKERS } from '../../../scripts/phone-section';

const root = join(import.meta.dirname, '..', '..', '..');

describe('the README’s profile tables', () => {
  it('equal a fresh computation from public/assets/*-figures.json', () => {
    const readme = readFileSync(join(root, 'README.md'), 'utf8');
    const [start, end] = README_MARKERS;
    const a = readme.indexOf(start), b = readme.indexOf(end);
    expect(a, 'the markers are in the README').toBeGreaterThan(0);
    expect(readme.slice(a + start.length, b)).toBe(`\n${phoneSection(root).join('\n')}\n`);
  });

  it('list no DXT1 on a phone and no ETC2 on the desktop; every device has RGBA8', () => {
    const text = phoneSection(root).join('\n');
    expect(text).not.toMatch(/\| (Android|iPhone) \| DXT1/);
    expect(text).not.toMatch(/\| Desktop \| ETC2/);
    for (const device of ['Desktop', 'Android', 'iPhone', 'WebGL2 core']) expect(text).toContain(`| ${device} | RGBA8 (uncompressed) |`);
  });
});

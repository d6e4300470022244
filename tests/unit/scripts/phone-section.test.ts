/**
 * The "On phones and in glTF" tables (docs/benchmarks/phones.md) are what the shipped figures
 * give (the page's own profile rows, src/workbench/profiles.ts): `npm run phones` wrote them, and
 * they cannot drift.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { GENERATED_DOCS, sectionOf } from '../../../scripts/lib/doc-section';
import { PHONE_SECTION, phoneSection } from '../../../scripts/lib/phone-section';

const root = join(import.meta.dirname, '..', '..', '..');

describe('the profile tables of docs/benchmarks/phones.md', () => {
  it('equal a fresh computation from public/assets/*-figures.json', () => {
    const section = sectionOf(readFileSync(join(root, GENERATED_DOCS.phones), 'utf8'), PHONE_SECTION);
    expect(section, 'the markers are in the file').not.toBeNull();
    expect(section).toBe(`\n${phoneSection(root).join('\n')}\n`);
  });

  it('list no DXT1 on a phone and no ETC2 on the desktop; every device has RGBA8', () => {
    const text = phoneSection(root).join('\n');
    expect(text).not.toMatch(/\| (Android|iPhone) \| DXT1/);
    expect(text).not.toMatch(/\| Desktop \| ETC2/);
    for (const device of ['Desktop', 'Android', 'iPhone', 'WebGL2 core']) expect(text).toContain(`| ${device} | RGBA8 (uncompressed) |`);
  });
});

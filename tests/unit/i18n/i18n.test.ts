/**
 * Every text in both languages with the same placeholders, every key the code and the markup use in
 * the table, and phrases said in the language asked for.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { fill, num, placeholders, t } from '../../../src/i18n/i18n';
import { asIs, PhrasedError, phraseOf, say } from '../../../src/i18n/phrase';
import { SECTIONS, TABLE } from '../../../src/i18n/sections';
import { MESH_NAMES } from '../../../src/mesh/scene-meshes';
import { NORMAL_FORMAT_NAMES } from '../../../src/texture/normal-codec';

/**
 * The keys whose Spanish and English are the same on purpose: proper names (formats, languages),
 * symbols and units, and texts made only of placeholders. Any other key with the same text in
 * both languages is one someone forgot to translate.
 */
const SAME_IN_BOTH = new Set([
  'cost.short.toksvig', // a name
  'language.es',
  'language.en',
  'unit.degrees',
  'unit.kib',
  'unit.mb',
  'unit.ms',
  'unit.percent',
  'controls.anisotropy.degree', // {degree}×: a number and a sign
  'common.asIs',
  'format.bc1',
  'format.bc5',
  'format.etc2',
  'format.eac-rg',
  'format.bc7',
  'workbench.col.bits',
  'workbench.col.rms',
  'workbench.tilt.band',
  'workbench.legend.top',
  'workbench.side.bits',
  'workbench.encodeTime',
  'lesson.errors.one',
  'status.compileError',
  'file.dds.fourCCHint',
  'views.difference.times',
  'views.difference.tick.zero',
  'debug.channel.uv',
  'debug.channel.n-dot-l',
  'cost.col.pareto',
  'cost.percent',
  'cost.time.ratio',
  'cost.ns',
  'cost.encode',
  'cost.format.bc3n',
  'cost.format.bc5',
  'cost.format.short.bc1',
  'cost.format.short.bc3n',
  'cost.format.short.bc5',
  'cost.variant.texture',
  'cost.short.texture',
  'cost.short.mediump',
  'controls.device.android',
  'controls.device.iphone',
  'profiles.entry',
  'profiles.target.astc-4x4',
  'profiles.target.bc7',
  'profiles.target.bc1',
  'profiles.target.bc3',
  'profiles.target.etc1',
  'profiles.target.etc2',
  'profiles.target.pvrtc',
]);

const html = readFileSync('index.html', 'utf8');
const pageHtml = html;

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sourceFiles(path) : path.endsWith('.ts') ? [path] : [];
  });
}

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

  it('has a Spanish text different from the English one, except for the listed proper names and symbols', () => {
    const same = Object.entries(TABLE)
      .filter(([, entry]) => entry.es === entry.en)
      .map(([key]) => key);
    expect(same.filter((key) => !SAME_IN_BOTH.has(key))).toEqual([]);
    expect([...SAME_IN_BOTH].filter((key) => !(key in TABLE))).toEqual([]); // the list names only real keys
  });

  it('prefixes every key with its room', () => {
    expect(Object.keys(TABLE).filter((key) => !/^[a-z]+(\.[\w-]+)+$/.test(key))).toEqual([]);
  });

  it('fills placeholders and leaves unknown ones visible', () => {
    expect(fill('{a} and {b}', { a: 1 })).toBe('1 and {b}');
    expect(t('no.such.key')).toBe('no.such.key');
    expect(num(3.25, 2, 'es')).toBe('3,25');
    expect(num(3.25, 2, 'en')).toBe('3.25');
  });
});

describe('the keys the code and the markup use', () => {
  it('index.html names only keys of the table, and its English text is the table’s', () => {
    const used = [...pageHtml.matchAll(/data-i18n(?:-[\w-]+)?="([^"]+)"/g)].map((m) => m[1]);
    expect(used.length).toBeGreaterThan(60);
    expect(used.filter((key) => !(key in TABLE))).toEqual([]);
    // The markup keeps the English text (what shows before the script runs): the table's, word for
    // word (white space collapsed, as HTML shows it).
    const drift: string[] = [];
    const collapsed = (text: string) => text.replace(/\s+/g, ' ').trim();
    for (const m of pageHtml.matchAll(/<(\w+)[^>]*\sdata-i18n="([^"]+)"[^>]*>([^<]*)</g)) {
      if (collapsed(m[3]) !== collapsed(TABLE[m[2]].en)) drift.push(`${m[2]}: "${m[3]}"`);
    }
    for (const tag of pageHtml.matchAll(/<\w+\s[^>]*>/g)) {
      const attributes = new Map([...tag[0].matchAll(/\s([\w-]+)="([^"]*)"/g)].map((m) => [m[1], m[2]]));
      for (const [name, key] of attributes) {
        const target = name.match(/^data-i18n-(.+)$/)?.[1];
        if (target && attributes.get(target) !== TABLE[key].en) drift.push(`${key} (${target}): "${attributes.get(target)}"`);
      }
      // Every accessible name or hint in the markup comes from the table.
      for (const name of ['aria-label', 'title', 'placeholder', 'alt', 'content']) {
        if (
          attributes.has(name) &&
          !attributes.has(`data-i18n-${name}`) &&
          !(name === 'content' && attributes.get('name') !== 'description')
        )
          drift.push(`${name}="${attributes.get(name)}" without data-i18n-${name}`);
      }
    }
    expect(drift).toEqual([]);
  });

  it('index.html has no visible text outside data-i18n elements but proper names, code and symbols', () => {
    const bare = pageHtml
      .replace(/<head>[\s\S]*?<\/head>/, '')
      .replace(/<(\w+)[^>]*\sdata-i18n="[^"]+"[^>]*>[^<]*<\/\1>/g, '')
      .replace(/<code>[^<]*<\/code>/g, '')
      .replace(/<script[\s\S]*?<\/script>/g, '')
      .replace(/<[^>]+>/g, ' ');
    const words = bare.split(/\s+/).filter(Boolean);
    expect(words.filter((word) => !['Normal', 'Map', 'Lab', '4×', '8×', '()', ')', '°'].includes(word))).toEqual([]);
  });

  it('every literal key in the code is in the table', () => {
    const missing: string[] = [];
    for (const file of sourceFiles('src')) {
      const text = readFileSync(file, 'utf8');
      for (const m of text.matchAll(/(?:\bt\(|\bkey: )'([a-z]+\.[\w.-]+)'/g)) if (!(m[1] in TABLE)) missing.push(`${file}: ${m[1]}`);
      for (const m of text.matchAll(/\bt\(\w+ \? '([a-z]+\.[\w.-]+)' : '([a-z]+\.[\w.-]+)'/g)) {
        for (const key of [m[1], m[2]]) if (!(key in TABLE)) missing.push(`${file}: ${key}`);
      }
    }
    expect(missing).toEqual([]);
  });

  it('has a key for every format, effort and mesh the controls name', () => {
    const keys = [
      ...NORMAL_FORMAT_NAMES.map((format) => `format.${format}`),
      'effort.fast',
      'effort.high',
      ...MESH_NAMES.map((mesh) => `controls.mesh.${mesh}`),
      'lesson.errors.one',
      'lesson.errors.other',
      'lesson.warnings.one',
      'lesson.warnings.other',
    ];
    expect(keys.filter((key) => !(key in TABLE))).toEqual([]);
  });
});

describe('phrases', () => {
  it('are said in the language asked for, nested phrases and both-language values too', () => {
    const phrase = { key: 'workbench.bringFailed', vars: { name: 'x.png', reason: { key: 'file.notImage' } } };
    expect(say(phrase, 'en')).toBe(
      'x.png could not be used: This file is not an image the browser can decode (PNG or JPEG expected). The previous maps stay.',
    );
    expect(say(phrase, 'es')).toBe(
      'x.png no se ha podido usar: Este archivo no es una imagen que el navegador sepa decodificar (se espera PNG o JPEG). Se mantienen los mapas anteriores.',
    );
    expect(say({ key: 'page.mapFailed', vars: { map: { es: 'Roca', en: 'Rock' }, reason: asIs('404') } }, 'es')).toBe(
      'No se ha podido cargar el mapa «Roca»: 404',
    );
  });

  it('give an error an English message and keep the phrase for the page', () => {
    const error = new PhrasedError({ key: 'file.dds.short', vars: { bytes: 12 } });
    expect(error.message).toBe('Not a DDS file: 12 bytes is shorter than the 128-byte header.');
    expect(say(phraseOf(error), 'es')).toBe('No es un archivo DDS: 12 bytes no llegan a la cabecera de 128 bytes.');
    expect(say(phraseOf(new Error('a browser’s own words')), 'es')).toBe('a browser’s own words');
  });
});

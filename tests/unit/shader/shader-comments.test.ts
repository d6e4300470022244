/**
 * The lesson's shaders in both languages, from one template each (src/shader/shader-comments.ts):
 * every starter, every worked example and the Free lab's shader, assembled in Spanish, has no
 * English comment, and in English no Spanish one; both languages' texts are one code, line for
 * line; the known mistakes apply to either and give the same code.
 *
 * How a language is told, two ways, so that neither alone has to be right:
 * - by source: each comment line of the Spanish text is its marker's Spanish line in the table,
 *   and differs from that marker's English line (and the other way round);
 * - by words: no comment of the Spanish text has a common English word, and no comment of the
 *   English text a common Spanish one (lists below, words a comment of this lesson would use).
 */
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { mistakesOf, mistakeText } from '../../../src/exercise/mistakes';
import { EXERCISES } from '../../../src/exercise/starters';
import { LANGUAGES, type Language } from '../../../src/i18n/i18n';
import { TABLE } from '../../../src/i18n/sections';
import { shaderText } from '../../../src/lesson/shader-text';
import { STEPS } from '../../../src/lesson/steps';
import { ProgramCache } from '../../../src/scene/program-cache';
import { composeShader } from '../../../src/shader/compose';
import { CHUNKS } from '../../../src/shader/lesson-shaders';
import { assembleShader, commentRuns, shaderCode, ShaderTextError } from '../../../src/shader/shader-comments';
import { declaredUniforms } from '../../../src/shader/uniforms';

/** Every shader a student reads in the editor: the starters, the worked examples, the Free lab's. */
const READ: ReadonlyArray<readonly [file: string, template: string]> = [
  ...readdirSync('shaders/exercise').map((name) => [`shaders/exercise/${name}`, readFileSync(`shaders/exercise/${name}`, 'utf8')] as const),
  ...readdirSync('shaders/steps').map((name) => [`shaders/steps/${name}`, readFileSync(`shaders/steps/${name}`, 'utf8')] as const),
  ['shaders/cube.frag', readFileSync('shaders/cube.frag', 'utf8')],
];

const WORDS: Record<Language, ReadonlySet<string>> = {
  en: new Set([
    'the',
    'and',
    'of',
    'is',
    'are',
    'to',
    'with',
    'from',
    'where',
    'which',
    'this',
    'that',
    'it',
    'its',
    'only',
    'each',
    'every',
    'by',
    'for',
    'as',
    'until',
    'then',
    'your',
    'read',
    'light',
    'unit',
    'space',
    'step',
    'face',
    'map',
    'wrong',
    'rebuilt',
    'normalised',
  ]),
  es: new Set([
    'el',
    'la',
    'los',
    'las',
    'del',
    'que',
    'una',
    'por',
    'con',
    'para',
    'sin',
    'es',
    'se',
    'su',
    'sus',
    'cada',
    'donde',
    'luz',
    'unidad',
    'espacio',
    'paso',
    'cara',
    'mapa',
    'mal',
    'tu',
    'lee',
    'aún',
  ]),
};

/** The comments of a text, with their 0-based lines: what follows `//` on each line. */
function comments(text: string): Array<{ line: number; text: string }> {
  return text.split('\n').flatMap((line, index) => {
    const at = line.indexOf('//');
    return at < 0 ? [] : [{ line: index, text: line.slice(at + 2).trim() }];
  });
}

/** A comment's words, leaving out the code it names (tex_normals, Z_FROM_XY, normalize()). */
const wordsOf = (text: string) =>
  text
    .replace(/\w*_\w*|\w+\(/g, ' ')
    .toLowerCase()
    .split(/[^a-záéíóúüñ]+/)
    .filter(Boolean);

describe('assembleShader and shaderCode', () => {
  const template = ['//@t.head', '//@t.head', 'float x = 1.0;   //@t.tail', '//@t.blank', 'void main() {}'].join('\n');
  const table: Record<string, string> = { 't.head': 'first\nsecond', 't.tail': 'why', 't.blank': '' };

  it('puts each comment’s lines where its markers are, and keeps every line in its place', () => {
    const out = assembleShader(template, (key) => table[key]);
    expect(out.split('\n')).toEqual(['// first', '// second', 'float x = 1.0;   // why', '//', 'void main() {}']);
    expect(commentRuns(template)).toEqual([
      { key: 't.head', first: 0, lines: 2 },
      { key: 't.tail', first: 2, lines: 1 },
      { key: 't.blank', first: 3, lines: 1 },
    ]);
  });

  it('refuses a text whose lines do not match its markers, and shows the key of a text it lacks', () => {
    expect(() => assembleShader(template, (key) => (key === 't.head' ? 'one line' : table[key]))).toThrow(ShaderTextError);
    expect(assembleShader(template, () => undefined).split('\n')).toEqual([
      '// t.head',
      '// t.head',
      'float x = 1.0;   // t.tail',
      '// t.blank',
      'void main() {}',
    ]);
  });

  it('takes out every comment, line comments carried on by a backslash and block comments too, keeping the lines', () => {
    expect(shaderCode('a; // one\nb;')).toBe('a;\nb;');
    expect(shaderCode('a/**/b')).toBe('a b');
    expect(shaderCode('a /* x\ny */ b\nc')).toBe('a\n b\nc');
    expect(shaderCode('// carried \\\nstill comment\ncode')).toBe('\n\ncode');
    expect(shaderCode('x = 1; // a\n#define Y // b')).toBe('x = 1;\n#define Y');
  });
});

describe('the lesson’s shaders in Spanish and in English', () => {
  it('mark every comment, each with a text of the table that has as many lines in each language as it has markers', () => {
    for (const [file, template] of READ) {
      const runs = commentRuns(template);
      expect(runs.length, file).toBeGreaterThan(0);
      // A comment line that is not a marker would stay in one language.
      expect(
        comments(template).filter((c) => !c.text.startsWith('@')),
        file,
      ).toEqual([]);
      expect(template, file).not.toContain('/*');
      for (const run of runs) {
        const entry = TABLE[run.key];
        expect(entry, `${file}: ${run.key}`).toBeDefined();
        for (const lang of LANGUAGES) expect(entry[lang].split('\n'), `${file}: ${run.key} (${lang})`).toHaveLength(run.lines);
      }
    }
  });

  for (const lang of LANGUAGES) {
    const other: Language = lang === 'es' ? 'en' : 'es';
    it(`assembled in ${lang}: every comment is its marker’s ${lang} line, none is the ${other} line, and none has a common ${other} word`, () => {
      for (const [file, template] of READ) {
        const text = shaderText(template, lang);
        const byLine = new Map<number, { own: string; other: string }>();
        for (const run of commentRuns(template)) {
          const own = TABLE[run.key][lang].split('\n');
          const theirs = TABLE[run.key][other].split('\n');
          own.forEach((line, i) => byLine.set(run.first + i, { own: line.trim(), other: theirs[i].trim() }));
        }
        const found = comments(text);
        expect(
          found.map((c) => c.line),
          file,
        ).toEqual([...byLine.keys()]);
        for (const comment of found) {
          const expected = byLine.get(comment.line)!;
          expect(comment.text, `${file}:${comment.line + 1}`).toBe(expected.own);
          expect(comment.text, `${file}:${comment.line + 1}`).not.toBe(expected.other);
          const foreign = wordsOf(comment.text).filter((word) => WORDS[other].has(word));
          expect(foreign, `${file}:${comment.line + 1}: ${comment.text}`).toEqual([]);
        }
      }
    });
  }

  it('are one code in both languages, line for line, the template’s', () => {
    for (const [file, template] of READ) {
      const es = shaderText(template, 'es');
      const en = shaderText(template, 'en');
      expect(es.split('\n'), file).toHaveLength(template.split('\n').length);
      expect(en.split('\n'), file).toHaveLength(template.split('\n').length);
      expect(shaderCode(es), file).toBe(shaderCode(template));
      expect(shaderCode(en), file).toBe(shaderCode(template));
      expect(es).not.toBe(en);
    }
  });

  it('compose to the same lines, the same line map and the same uniforms in both languages', () => {
    for (const [file, template] of READ) {
      const [es, en] = (['es', 'en'] as const).map((lang) =>
        composeShader({
          name: 'f.frag',
          source: shaderText(template, lang),
          chunks: CHUNKS,
          defines: { DIFFUSE: true, NORMAL_MAP: true, SPECULAR: true, Z_FROM_XY: true },
        }),
      );
      expect(es.lineMap, file).toEqual(en.lineMap);
      expect(shaderCode(es.code), file).toBe(shaderCode(en.code));
      expect([...declaredUniforms(es.code)].sort(), file).toEqual([...declaredUniforms(en.code)].sort());
    }
  });

  it('give the steps and the exercises their texts from the templates the shader files are', () => {
    for (const step of STEPS)
      expect(
        READ.some(([, template]) => template === step.shader),
        step.id,
      ).toBe(true);
    for (const exercise of EXERCISES)
      expect(
        READ.some(([, template]) => template === exercise.starter),
        exercise.step.id,
      ).toBe(true);
  });
});

describe('the known mistakes in both languages', () => {
  it('apply to the worked example in either language, and give the same code as from the template', () => {
    for (const exercise of EXERCISES) {
      for (const mistake of mistakesOf(exercise.step.id)) {
        const code = shaderCode(mistakeText(exercise.solution, mistake));
        for (const lang of LANGUAGES) {
          expect(
            shaderCode(mistakeText(shaderText(exercise.solution, lang), mistake)),
            `${exercise.step.id}: ${mistake.id} (${lang})`,
          ).toBe(code);
        }
      }
    }
  });
});

describe('the programs’ cache', () => {
  const pass = { key: '#define DIFFUSE' } as Parameters<typeof ProgramCache.keyOf>[0];
  it('keys a program on its code: both languages of a shader share one, a change of code does not', () => {
    for (const [file, template] of READ) {
      const key = (source: string) => ProgramCache.keyOf(pass, { name: 'f.frag', source });
      expect(key(shaderText(template, 'es')), file).toBe(key(shaderText(template, 'en')));
      expect(key(template), file).toBe(key(shaderText(template, 'en')));
      expect(key(`${template}\n#define OTHER`)).not.toBe(key(template));
    }
  });
});

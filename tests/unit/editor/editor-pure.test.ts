/**
 * The editor's parts that need no browser: the uniforms a shader declares, share links (zip bombs
 * refused), per-step storage, the GLSL colouring, and language and step from the link.
 */
import { StringStream } from '@codemirror/language';
import { deflateSync, strToU8 } from 'fflate';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { glslParser } from '../../../src/editor/glsl';
import { decodeShare, encodeShare, MAX_SHARE_CHARS, ShareError } from '../../../src/editor/share';
import { clearStepText, loadStepText, saveStepText } from '../../../src/editor/storage';
import { languageFrom } from '../../../src/lesson/steps';
import { activeLines, declaredUniforms, samplerClashes } from '../../../src/shader/uniforms';
import { parseViewQuery } from '../../../src/ui/url-state';

describe('declared uniforms', () => {
  const code = [
    '#define NORMAL_MAP',
    'uniform mat4 u_model; // uniform float u_commented;',
    '/* uniform float u_blockComment; */',
    '#ifdef COURSE_SAMPLER_NAME',
    'uniform sampler2D tex_image;',
    '#else',
    'uniform sampler2D tex_diffuse;',
    '#endif',
    '#ifdef NORMAL_MAP',
    'uniform highp sampler2D tex_normals;',
    '#endif',
    '#if defined(DIFFUSE) && !defined(ERROR_VIEW)',
    'uniform vec3 u_lightDirection, u_other[2];',
    '#elif defined(ERROR_VIEW)',
    'uniform sampler2D tex_error;',
    '#endif',
  ].join('\n');

  it('reads the declarations the defines keep, and none in comments', () => {
    expect([...declaredUniforms(code, {})].sort()).toEqual(['tex_diffuse', 'tex_normals', 'u_model']);
    expect([...declaredUniforms(code, { COURSE_SAMPLER_NAME: true })]).toContain('tex_image');
    expect([...declaredUniforms(code, { COURSE_SAMPLER_NAME: true })]).not.toContain('tex_diffuse');
    expect([...declaredUniforms(code, { DIFFUSE: true })]).toEqual(expect.arrayContaining(['u_lightDirection', 'u_other']));
    expect([...declaredUniforms(code, { DIFFUSE: true, ERROR_VIEW: true })]).toContain('tex_error');
  });

  it('nested conditionals follow their parent', () => {
    const nested = '#ifdef A\n#ifdef B\nab\n#else\na\n#endif\n#else\nnone\n#endif';
    expect(activeLines(nested, new Set(['A']))).toEqual(['a']);
    expect(activeLines(nested, new Set(['A', 'B']))).toEqual(['ab']);
    expect(activeLines(nested, new Set(['B']))).toEqual(['none']);
  });

  it('finds samplers that share a unit', () => {
    expect(
      samplerClashes(
        new Map([
          ['tex_diffuse', 0],
          ['tex_normals', 1],
          ['tex_extra', 0],
        ]),
      ),
    ).toEqual([['tex_diffuse', 'tex_extra', 0]]);
    expect(
      samplerClashes(
        new Map([
          ['a', 0],
          ['b', 1],
        ]),
      ),
    ).toEqual([]);
  });
});

describe('share links', () => {
  it('round-trip any text, unicode included', () => {
    const text = '// ñandú → TBN\nvoid main() { fragColor = vec4(1.0); }\n';
    expect(decodeShare(`#${encodeShare(text)}`)).toBe(text);
  });

  it('carry nothing when the hash has no src', () => {
    expect(decodeShare('')).toBeNull();
    expect(decodeShare('#other=1')).toBeNull();
  });

  it.each([
    ['characters outside base64url', '#src=<img src=x onerror=alert(1)>'],
    ['base64 that is not deflate', '#src=aGVsbG8gd29ybGQ'],
    ['an oversized hash', `#src=${'A'.repeat(MAX_SHARE_CHARS + 1)}`],
  ])('reject %s with ShareError', (_, hash) => {
    expect(() => decodeShare(hash)).toThrow(ShareError);
  });

  it('refuse a small link that inflates to megabytes (a zip bomb)', () => {
    const bomb = encodeShareUnchecked(' '.repeat(2_000_000));
    expect(bomb.length).toBeLessThan(MAX_SHARE_CHARS);
    expect(() => decodeShare(`#${bomb}`)).toThrow(/too long|damaged/);
  });

  it('refuse to make a link for a shader too long to share', () => {
    let seed = 1;
    const random = Array.from({ length: 40_000 }, () =>
      String.fromCharCode(33 + (((seed = (seed * 1103515245 + 12345) >>> 0) >>> 8) % 90)),
    ).join('');
    expect(() => encodeShare(random)).toThrow(ShareError);
  });
});

// A link made without encodeShare's length check, as a hostile page could.
function encodeShareUnchecked(text: string): string {
  const bytes = deflateSync(strToU8(text), { level: 9 });
  return `src=${Buffer.from(bytes).toString('base64url')}`;
}

describe('per-step storage', () => {
  afterEach(() => vi.unstubAllGlobals());

  function fakeStorage(options: { full?: boolean } = {}): Storage {
    const data = new Map<string, string>();
    return {
      get length() {
        return data.size;
      },
      clear: () => data.clear(),
      getItem: (key) => data.get(key) ?? null,
      key: (i) => [...data.keys()][i] ?? null,
      removeItem: (key) => void data.delete(key),
      setItem: (key, value) => {
        if (options.full) throw new DOMException('full', 'QuotaExceededError');
        data.set(key, String(value));
      },
    };
  }

  it('saves and loads a step’s text', () => {
    vi.stubGlobal('localStorage', fakeStorage());
    expect(saveStepText('tbn', 'void main(){}')).toEqual({ ok: true });
    expect(loadStepText('tbn')).toBe('void main(){}');
    expect(loadStepText('colour')).toBeNull();
    clearStepText('tbn');
    expect(loadStepText('tbn')).toBeNull();
  });

  it('says why it cannot save when storage is full or missing', () => {
    vi.stubGlobal('localStorage', fakeStorage({ full: true }));
    expect(saveStepText('tbn', 'x')).toMatchObject({ ok: false, reason: { key: 'editor.save.full' } });
    vi.stubGlobal('localStorage', undefined);
    expect(saveStepText('tbn', 'x')).toMatchObject({ ok: false });
    expect(loadStepText('tbn')).toBeNull();
  });

  it('ignores anything stored that is not what it saved', () => {
    const storage = fakeStorage();
    vi.stubGlobal('localStorage', storage);
    for (const junk of [
      'not json',
      '{"version":1,"text":42}',
      '{"version":2,"text":"x"}',
      'null',
      '[]',
      `{"version":1,"text":"${'x'.repeat(300_000)}"}`,
    ]) {
      storage.setItem('normal-map-lab:step:tbn', junk);
      expect(loadStepText('tbn')).toBeNull();
    }
  });
});

describe('the GLSL mode', () => {
  function tokens(line: string): Array<[string, string | null]> {
    const stream = new StringStream(line, 2, 2);
    const state = glslParser.startState!(2);
    const out: Array<[string, string | null]> = [];
    while (!stream.eol()) {
      const style = glslParser.token(stream, state);
      if (stream.current().trim()) out.push([stream.current(), style]);
      stream.start = stream.pos;
    }
    return out;
  }

  it('colours keywords, types, qualifiers, built-ins, numbers and comments', () => {
    const t = Object.fromEntries(tokens('uniform sampler2D tex; if (x) return inversesqrt(1.5e3); // note'));
    expect(t.uniform).toBe('modifier');
    expect(t.sampler2D).toBe('typeName');
    expect(t.tex).toBe('variableName');
    expect(t.if).toBe('keyword');
    expect(t.inversesqrt).toBe('variableName.standard');
    expect(t['1.5e3']).toBe('number');
    expect(t['// note']).toBe('comment');
    expect(tokens('#include <srgb>')[0][1]).toBe('meta');
  });
});

describe('language and step from the link', () => {
  it('defaults to Spanish for Spanish browsers, English otherwise', () => {
    expect(languageFrom(['es-MX', 'en'])).toBe('es');
    expect(languageFrom(['fr-FR', 'en-GB'])).toBe('en');
    expect(languageFrom([])).toBe('en');
  });

  it('reads step and lang from the query, and whether the link names effects or maps', () => {
    const parsed = parseViewQuery('?step=tbn&lang=es&left=bc5');
    expect(parsed).toMatchObject({ step: 'tbn', language: 'es', given: { effects: false, maps: true } });
  });
});

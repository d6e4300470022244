/**
 * composeShader writes #version, the sorted defines and the source with its chunks inlined, maps
 * each compiled line back to its file, and parseInfoLog puts every compiler message on the
 * student's line.
 */
import { describe, expect, it } from 'vitest';
import { composeShader, ShaderComposeError } from '../../../src/shader/compose';
import { parseInfoLog, summarise } from '../../../src/shader/info-log';

const source = ['precision highp float;', '#include <light>', 'void main() {', '  gl_FragColor;', '}'].join('\n');
const chunks = { light: '// needs: nothing\nfloat light() { return 1.0; }', outer: '#include <inner>', inner: '#include <outer>' };

describe('composeShader', () => {
  it('writes #version first, then the defines in sorted order, then the source with chunks inlined', () => {
    const out = composeShader({ name: 'a.frag', source, chunks, defines: { NORMAL_MAP: true, DIFFUSE: true, OFF: false, COUNT: 3 } });
    const lines = out.code.split('\n');
    expect(lines.slice(0, 4)).toEqual(['#version 300 es', '#define COUNT 3', '#define DIFFUSE', '#define NORMAL_MAP']);
    expect(out.prefixLines).toBe(4);
    expect(lines[4]).toBe('precision highp float;');
    expect(lines[5]).toBe('// needs: nothing');
    expect(lines[6]).toBe('float light() { return 1.0; }');
    expect(lines[7]).toBe('void main() {');
    expect(out.code).not.toContain('OFF');
  });

  it('maps every compiled line back to its file and line', () => {
    const out = composeShader({ name: 'a.frag', source, chunks, defines: { X: true } });
    expect(out.lineMap[0]).toBeNull();
    expect(out.lineMap[1]).toBeNull();
    expect(out.lineMap[2]).toEqual({ file: 'a.frag', line: 1 });
    expect(out.lineMap[3]).toEqual({ file: 'light', line: 1 });
    expect(out.lineMap[4]).toEqual({ file: 'light', line: 2 });
    expect(out.lineMap[5]).toEqual({ file: 'a.frag', line: 3 });
    expect(out.lineMap[7]).toEqual({ file: 'a.frag', line: 5 });
    expect(out.lineMap.length).toBe(out.code.split('\n').length);
  });

  it('gives equal text for equal define sets, whatever their order', () => {
    const a = composeShader({ name: 'a', source: 'x', defines: { A: true, B: true } });
    const b = composeShader({ name: 'a', source: 'x', defines: { B: true, A: true } });
    expect(a.code).toBe(b.code);
    expect(a.defineKey).toBe('#define A\n#define B');
  });

  it('throws on an unknown chunk, naming it and the line', () => {
    expect(() => composeShader({ name: 'a.frag', source: 'x\n#include <nope>' })).toThrow(/a\.frag:2: unknown chunk <nope>/);
    expect(() => composeShader({ name: 'a.frag', source: 'x\n#include <nope>' })).toThrow(ShaderComposeError);
  });

  it('throws on a chunk that includes itself', () => {
    expect(() => composeShader({ name: 'a', source: '#include <outer>', chunks })).toThrow(/includes itself/);
  });

  it('rejects a #version in the source and a define name that is not an identifier', () => {
    expect(() => composeShader({ name: 'a', source: '#version 300 es\nvoid main(){}' })).toThrow(/leave out #version/);
    expect(() => composeShader({ name: 'a', source: '', defines: { 'A B': true } })).toThrow(ShaderComposeError);
  });
});

describe('parseInfoLog', () => {
  const composed = composeShader({ name: 'cube.frag', source, chunks, defines: { NORMAL_MAP: true } });

  it('turns every entry of an ANGLE log into a diagnostic on the user’s line', () => {
    const log = [
      "ERROR: 0:6: 'foo' : undeclared identifier",
      "WARNING: 0:3: 'x' : unused",
      "ERROR: 0:6: '' : compilation terminated",
      'ERROR: 2 compilation errors.  No code generated.',
      '',
    ].join('\n');
    const diagnostics = parseInfoLog(log, composed.lineMap);
    expect(diagnostics).toHaveLength(4);
    expect(diagnostics[0]).toEqual({ severity: 'error', at: { file: 'cube.frag', line: 3 }, message: "'foo' : undeclared identifier" });
    expect(diagnostics[1]).toEqual({ severity: 'warning', at: { file: 'cube.frag', line: 1 }, message: "'x' : unused" });
    expect(diagnostics[3].at).toBeNull();
    expect(summarise(diagnostics)).toBe('3 errors, 1 warning');
  });

  it('gives no line for an entry that points into the composer’s own prefix', () => {
    const [d] = parseInfoLog("ERROR: 0:1: 'version' : bad", composed.lineMap);
    expect(d.at).toBeNull();
  });
});

/**
 * The shader composer: one pure function from a stage's source file, its chunks and the scene's
 * defines to the GLSL the GPU compiles.
 *
 * Output layout:
 *   #version 300 es          ← always line 1, as GLSL ES 3.00 requires
 *   #define NORMAL_MAP       ← one line per define, sorted, so equal sets give equal text
 *   …the source, with each `#include <name>` replaced by that chunk (recursively)
 *
 * Compilers report lines of the composed text; `lineMap` maps each back to the file and line
 * it came from, so an error shows where the student wrote it. `prefixLines` is how many lines
 * the composer adds before the source's first line.
 */

export class ShaderComposeError extends Error {
  override readonly name = 'ShaderComposeError';
}

export type DefineValue = boolean | number | string;

export interface ComposeInput {
  /** File name shown in messages, e.g. "cube.frag". */
  name: string;
  source: string;
  /** Chunk name → text, for `#include <name>`. */
  chunks?: Readonly<Record<string, string>>;
  /** `true` → `#define NAME`, a number or string → `#define NAME value`, `false` → left out. */
  defines?: Readonly<Record<string, DefineValue>>;
}

export interface SourceLine {
  /** The file the line came from: the stage's name, or the chunk's. */
  file: string;
  /** 1-based line in that file. */
  line: number;
}

export interface ComposedShader {
  code: string;
  /** Lines added before the source's first line (#version and the defines). */
  prefixLines: number;
  /** lineMap[n - 1] is where line n of `code` came from; null for the lines the composer wrote. */
  lineMap: Array<SourceLine | null>;
  /** The define lines as one string: equal sets of defines give equal text (the renderer keys its programs on the same lines, `defineLines`). */
  defineKey: string;
}

const INCLUDE = /^\s*#\s*include\s*<([\w./-]+)>\s*$/;
const VERSION = /^\s*#\s*version\b/;
const DEFINE_NAME = /^[A-Za-z_]\w*$/;

export function defineLines(defines: Readonly<Record<string, DefineValue>> = {}): string[] {
  return Object.keys(defines)
    .sort()
    .filter((name) => defines[name] !== false)
    .map((name) => {
      if (!DEFINE_NAME.test(name)) throw new ShaderComposeError(`"${name}" is not a valid #define name.`);
      const value = defines[name];
      return value === true ? `#define ${name}` : `#define ${name} ${String(value)}`;
    });
}

export function composeShader(input: ComposeInput): ComposedShader {
  const lines: string[] = ['#version 300 es'];
  const lineMap: Array<SourceLine | null> = [null];
  const defines = defineLines(input.defines);
  for (const define of defines) {
    lines.push(define);
    lineMap.push(null);
  }
  const prefixLines = lines.length;
  const chunks = input.chunks ?? {};

  const expand = (file: string, text: string, stack: string[]) => {
    text.split(/\r\n|\r|\n/).forEach((line, index) => {
      if (VERSION.test(line)) {
        throw new ShaderComposeError(`${file}:${index + 1}: leave out #version; the lab writes "#version 300 es" itself.`);
      }
      const include = INCLUDE.exec(line);
      if (!include) {
        lines.push(line);
        lineMap.push({ file, line: index + 1 });
        return;
      }
      const chunkName = include[1];
      if (!Object.prototype.hasOwnProperty.call(chunks, chunkName)) {
        throw new ShaderComposeError(`${file}:${index + 1}: unknown chunk <${chunkName}>.`);
      }
      if (stack.includes(chunkName)) {
        throw new ShaderComposeError(`${file}:${index + 1}: chunk <${chunkName}> includes itself (${[...stack, chunkName].join(' → ')}).`);
      }
      expand(chunkName, chunks[chunkName], [...stack, chunkName]);
    });
  };
  expand(input.name, input.source, []);
  return { code: lines.join('\n'), prefixLines, lineMap, defineKey: defines.join('\n') };
}

/**
 * The lesson's shaders in the student's language. A shader under `shaders/` is written as code
 * with a marker in place of each comment line, `//@key`: the comment's text is the table of
 * texts' entry `key` (src/i18n/strings/shader-*.ts, Spanish and English side by side), one line
 * of it per marker, so the code exists once and only the comments change with the language.
 * A comment of several lines repeats its key on each of its lines:
 *
 *   //@shader.tbn.starter.todo          →   // TODO: N y T llegan del vértice en espacio de mundo…
 *   //@shader.tbn.starter.todo          →   // base; la matriz de columnas T, B, N lleva n al…
 *   vec3 B = cross(N, T);   //@shader.tbn.along-v   →   vec3 B = cross(N, T);   // según +v, …
 *
 * Every language's text of a comment has as many lines as it has markers (assembling refuses
 * anything else), so each code line keeps its line number in every language: a compiler's line
 * is the same line of the file whatever the language. Pure: Vitest runs it in Node.
 */

export class ShaderTextError extends Error {
  override readonly name = 'ShaderTextError';
}

const MARKER = /\/\/@([a-z]+(?:\.[\w-]+)+)[ \t]*$/;

/** One comment of a template: its key, where its lines are (0-based) and how many. */
export interface CommentRun {
  key: string;
  first: number;
  lines: number;
}

/** The comments a template marks, in order: each run of consecutive lines with the same key is one. */
export function commentRuns(template: string): CommentRun[] {
  const runs: CommentRun[] = [];
  template.split('\n').forEach((line, index) => {
    const key = MARKER.exec(line)?.[1];
    if (!key) return;
    const last = runs[runs.length - 1];
    if (last && last.key === key && last.first + last.lines === index) last.lines++;
    else runs.push({ key, first: index, lines: 1 });
  });
  return runs;
}

/**
 * The template with each comment's text in place of its markers. `text(key)` gives the comment
 * in the wanted language, its lines separated by "\n", or undefined when the table lacks it (the
 * page's texts could not be loaded): the comment then shows its key, on each of its lines, and
 * the code is unchanged. Throws a ShaderTextError when a text's lines do not match its markers.
 */
export function assembleShader(template: string, text: (key: string) => string | undefined): string {
  const lines = template.split('\n');
  for (const run of commentRuns(template)) {
    const found = text(run.key);
    const parts = found === undefined ? Array<string>(run.lines).fill(run.key) : found.split('\n');
    if (parts.length !== run.lines) {
      throw new ShaderTextError(
        `The comment "${run.key}" has ${parts.length} line(s) of text for ${run.lines} marker line(s) (line ${run.first + 1}).`,
      );
    }
    parts.forEach((part, i) => {
      const at = run.first + i;
      lines[at] = lines[at].replace(MARKER, part === '' ? '//' : `// ${part}`);
    });
  }
  return lines.join('\n');
}

/**
 * A GLSL text's code: every comment (`//` to the end of its line, with GLSL's line continuation,
 * and `/* … *\/`) taken out, the end of each line trimmed, every line kept in its place. Two
 * texts with equal code build the same program and report their errors on the same lines.
 */
export function shaderCode(source: string): string {
  let out = '';
  let i = 0;
  while (i < source.length) {
    const two = source.startsWith('//', i) ? '//' : source.startsWith('/*', i) ? '/*' : null;
    if (two === null) {
      out += source[i++];
      continue;
    }
    if (two === '//') {
      // To the end of the line; a backslash before the newline carries the comment on to the next.
      let end = i;
      for (;;) {
        const newline = source.indexOf('\n', end);
        if (newline < 0) {
          end = source.length;
          break;
        }
        const continued = source[newline - 1] === '\\' || (source[newline - 1] === '\r' && source[newline - 2] === '\\');
        if (!continued) {
          end = newline;
          break;
        }
        out += '\n'; // the continued line's break stays, so later lines keep their numbers
        end = newline + 1;
      }
      i = end;
    } else {
      const close = source.indexOf('*/', i + 2);
      const end = close < 0 ? source.length : close + 2;
      out += source.slice(i, end).replace(/[^\n]/g, '') || ' ';
      i = end;
    }
  }
  return out
    .split('\n')
    .map((line) => line.trimEnd())
    .join('\n');
}

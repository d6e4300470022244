/**
 * What a shader's text declares, as opposed to what the linked program keeps active.
 *
 * getUniformLocation returns null both for a uniform that was never declared (the lesson's
 * `tex_image` / `tex_diffuse` slip: a bug) and for one that is declared but unused, which the
 * compiler removes (a shader that outputs a constant: fine). To tell them apart the lab reads
 * the declarations from the composed source, honouring #ifdef / #ifndef / #if defined(…) /
 * #elif / #else / #endif for the defines in force. Any other #if expression counts as true,
 * so a declaration is never missed because the reader did not understand a condition.
 */

/** Lines of `code` that survive the preprocessor's conditionals for the given defines. */
export function activeLines(code: string, defined: ReadonlySet<string>): string[] {
  const lines = code.split(/\r\n|\r|\n/);
  const active = activeLineFlags(code, defined);
  return lines.filter((_, i) => active[i]);
}

/** For each line of `code`, whether it survives the preprocessor's conditionals (directive lines: false). */
export function activeLineFlags(code: string, defined: ReadonlySet<string>): boolean[] {
  const out: boolean[] = [];
  // Each level: is this branch on, has any branch of the group been taken, was the parent on?
  const stack: Array<{ on: boolean; taken: boolean; parent: boolean }> = [];
  const on = () => stack.every((level) => level.on);
  const evaluate = (expression: string): boolean => {
    const e = expression.trim();
    if (/^!?\s*defined\s*\(?\s*\w+\s*\)?\s*((&&|\|\|)\s*!?\s*defined\s*\(?\s*\w+\s*\)?\s*)*$/.test(e)) {
      const terms = e.split(/\s*(&&|\|\|)\s*/);
      let value = term(terms[0]);
      for (let i = 1; i < terms.length; i += 2) value = terms[i] === '&&' ? value && term(terms[i + 1]) : value || term(terms[i + 1]);
      return value;
    }
    if (/^\d+$/.test(e)) return Number(e) !== 0;
    return true;
  };
  const term = (t: string) => {
    const negated = t.trim().startsWith('!');
    const name = /defined\s*\(?\s*(\w+)/.exec(t)?.[1] ?? '';
    return defined.has(name) !== negated;
  };
  for (const line of code.split(/\r\n|\r|\n/)) {
    const directive = /^\s*#\s*(ifdef|ifndef|if|elif|else|endif)\b(.*)$/.exec(line);
    out.push(false);
    if (!directive) {
      out[out.length - 1] = on();
      continue;
    }
    const [, keyword, rest] = directive;
    const parent = on();
    if (keyword === 'ifdef' || keyword === 'ifndef' || keyword === 'if') {
      const value = keyword === 'if' ? evaluate(rest) : defined.has(rest.trim()) === (keyword === 'ifdef');
      stack.push({ on: value, taken: value, parent });
    } else if (keyword === 'elif') {
      const level = stack[stack.length - 1];
      if (level) {
        level.on = !level.taken && evaluate(rest);
        level.taken ||= level.on;
      }
    } else if (keyword === 'else') {
      const level = stack[stack.length - 1];
      if (level) {
        level.on = !level.taken;
        level.taken = true;
      }
    } else {
      stack.pop();
    }
  }
  return out;
}

/** Comments blanked (newlines kept, so lines stay where they were; a block comment's columns too). */
export function withoutComments(code: string): string {
  return code.replace(/\/\*[\s\S]*?\*\//g, (comment) => comment.replace(/[^\n]/g, ' ')).replace(/\/\/[^\n]*/g, '');
}

/** Names of the uniforms the code declares under the given defines. */
export function declaredUniforms(code: string, defines: Readonly<Record<string, boolean>> = {}): Set<string> {
  const defined = new Set(Object.keys(defines).filter((name) => defines[name]));
  // #define lines in the code itself count too (the composer writes them at the top).
  for (const match of code.matchAll(/^\s*#\s*define\s+(\w+)/gm)) defined.add(match[1]);
  const text = activeLines(withoutComments(code), defined).join('\n');
  const names = new Set<string>();
  for (const match of text.matchAll(/\buniform\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+([^;]+);/g)) {
    for (const declarator of match[1].split(',')) {
      const name = /^\s*(\w+)/.exec(declarator)?.[1];
      if (name) names.add(name);
    }
  }
  return names;
}

/** Pairs of active samplers that read the same texture unit, e.g. [["tex_extra", "tex_diffuse", 0]]. */
export function samplerClashes(units: ReadonlyMap<string, number>): Array<[string, string, number]> {
  const byUnit = new Map<number, string>();
  const clashes: Array<[string, string, number]> = [];
  for (const [name, unit] of units) {
    const other = byUnit.get(unit);
    if (other !== undefined) clashes.push([other, name, unit]);
    else byUnit.set(unit, name);
  }
  return clashes;
}

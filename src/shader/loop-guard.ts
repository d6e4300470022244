/**
 * The static guard against shaders that never end. A fragment shader with an endless loop does
 * not fail: it runs until the GPU's watchdog kills the context, and on a software GPU
 * (SwiftShader, what many school machines fall back to) it can freeze the whole page first.
 * Nothing at run time can stop a draw call, so the lab looks before it compiles:
 *
 * - `while` and `do … while` are refused: their number of turns is whatever the data makes it.
 * - A `for` loop must have the shape GLSL ES 1.00 required (Appendix A, §4): one index set from a
 *   number, compared with a number, stepped by a number (`i++`, `i--`, `i += 2`, …), the index
 *   never assigned in the body. "A number" is a literal, a `const` set from one, or a `#define`
 *   of one. The loop's turns are then known before it runs.
 * - Every loop's turns, times those of the loops around it and of the loops in the functions
 *   calling it, add up to the turns one fragment may take; above MAX_LOOP_TURNS the text is refused.
 *
 * What it does not cover: the time a bounded shader takes (a thousand texture reads per pixel
 * are bounded but slow on a software GPU; the exercise's check times each pose for that), and
 * an index passed to a function as `out`/`inout` (the compiler allows it; a student does not).
 * Pure: works on the composed text, reports composed-text line numbers for the caller to map.
 */
import { activeLineFlags, withoutComments } from './uniforms';

/** Loop turns one fragment may take, every loop and call counted. */
export const MAX_LOOP_TURNS = 1024;

export type LoopProblemKind = 'while' | 'do' | 'shape' | 'modified' | 'endless' | 'too-many';

export interface LoopProblem {
  kind: LoopProblemKind;
  /** 1-based line of the composed text. */
  line: number;
  /** The index name (shape problems may have none). */
  index?: string;
  /** For 'too-many': the turns counted. */
  turns?: number;
}

interface Token {
  text: string;
  line: number;
}

const TOKEN =
  /\s+|([A-Za-z_]\w*)|(\d+\.\d*(?:[eE][+-]?\d+)?[fF]?|\.\d+(?:[eE][+-]?\d+)?[fF]?|\d+[eE][+-]?\d+[fF]?|0[xX][0-9a-fA-F]+[uU]?|\d+[uU]?)|(\+\+|--|<<=|>>=|[+\-*/%&|^<>!=]=|&&|\|\||\^\^|<<|>>|[{}()[\];,.+\-*/%<>=!~?:&|^])/y;

/**
 * The tokens of the lines the preprocessor keeps (for the defines the text itself writes: the
 * composer puts them at the top), and the object-like macros with a number for a value.
 */
function tokenize(code: string): { tokens: Token[]; macros: Map<string, number> } {
  const tokens: Token[] = [];
  const macros = new Map<string, number>();
  const plain = withoutComments(code);
  const defined = new Set([...plain.matchAll(/^\s*#\s*define\s+(\w+)/gm)].map((match) => match[1]));
  const active = activeLineFlags(plain, defined);
  plain.split(/\r\n|\r|\n/).forEach((text, i) => {
    if (!active[i]) return;
    const directive = /^\s*#\s*define\s+([A-Za-z_]\w*)\s+(.*?)\s*$/.exec(text);
    if (directive) {
      const value = numberOf(directive[2]);
      if (value !== null) macros.set(directive[1], value);
      return;
    }
    if (/^\s*#/.test(text)) return; // other directives: the preprocessor's, not code
    TOKEN.lastIndex = 0;
    while (TOKEN.lastIndex < text.length) {
      const at = TOKEN.lastIndex;
      const match = TOKEN.exec(text);
      if (!match) {
        tokens.push({ text: text[at], line: i + 1 }); // a character GLSL does not know: the compiler will say
        TOKEN.lastIndex = at + 1;
        continue;
      }
      if (match[1] ?? match[2] ?? match[3]) tokens.push({ text: match[0], line: i + 1 });
    }
  });
  return { tokens, macros };
}

function numberOf(text: string): number | null {
  const t = text.trim().replace(/[uUfF]$/, '');
  if (!/^[-+]?(\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?|0[xX][0-9a-fA-F]+)$/.test(t)) return null;
  const value = Number(t);
  return Number.isFinite(value) ? value : null;
}

/** Index of the token that closes the bracket opened at `open`, or the last token. */
function closing(tokens: readonly Token[], open: number): number {
  const pairs: Record<string, string> = { '(': ')', '{': '}', '[': ']' };
  const want = pairs[tokens[open].text];
  let depth = 0;
  for (let i = open; i < tokens.length; i++) {
    if (tokens[i].text === tokens[open].text) depth++;
    else if (tokens[i].text === want && --depth === 0) return i;
  }
  return tokens.length - 1;
}

interface Loop {
  /** The `for` or `while` token. */
  at: number;
  /** Body: first and last token (inclusive). */
  from: number;
  to: number;
  turns: number;
}

const TYPES = new Set(['int', 'uint', 'float']);
const PRECISIONS = new Set(['highp', 'mediump', 'lowp']);
const ASSIGNMENTS = new Set(['=', '+=', '-=', '*=', '/=', '%=', '<<=', '>>=', '&=', '|=', '^=', '++', '--']);

export function findLoopProblems(code: string, maxTurns = MAX_LOOP_TURNS): LoopProblem[] {
  const { tokens, macros } = tokenize(code);
  const constants = new Map(macros);
  // `const int N = 16;` (any precision), at any depth: a name the bound may use.
  for (let i = 0; i + 4 < tokens.length; i++) {
    if (tokens[i].text !== 'const') continue;
    let j = i + 1;
    if (PRECISIONS.has(tokens[j].text)) j++;
    if (!TYPES.has(tokens[j]?.text ?? '')) continue;
    const name = tokens[j + 1]?.text;
    if (tokens[j + 2]?.text !== '=') continue;
    const value = valueAt(tokens, j + 3, constants);
    if (name && value && tokens[value.next]?.text === ';') constants.set(name, value.value);
  }

  const problems: LoopProblem[] = [];
  const loops: Loop[] = [];
  const closesDo = new Set<number>();
  for (let i = 0; i < tokens.length; i++) {
    const word = tokens[i].text;
    if (word === 'while' && !closesDo.has(i)) {
      problems.push({ kind: 'while', line: tokens[i].line });
    } else if (word === 'do') {
      problems.push({ kind: 'do', line: tokens[i].line });
      // Its `} while (…);` is the same loop: reported once, at the `do`.
      const body = bodyOf(tokens, i + 1);
      if (tokens[body.to + 1]?.text === 'while') closesDo.add(body.to + 1);
    } else if (word === 'for') {
      const loop = forLoop(tokens, i, constants, problems);
      if (loop) loops.push(loop);
    }
  }
  if (problems.length) return problems;

  const turns = totalTurns(tokens, loops);
  if (turns > maxTurns) {
    const first = loops[0];
    problems.push({ kind: 'too-many', line: first ? tokens[first.at].line : 1, turns });
  }
  return problems;
}

/** A number at `at`: a literal, a signed literal, or a known constant's name. */
function valueAt(tokens: readonly Token[], at: number, constants: ReadonlyMap<string, number>): { value: number; next: number } | null {
  let sign = 1;
  let i = at;
  if (tokens[i]?.text === '-' || tokens[i]?.text === '+') {
    sign = tokens[i].text === '-' ? -1 : 1;
    i++;
  }
  const token = tokens[i];
  if (!token) return null;
  const literal = numberOf(token.text);
  if (literal !== null) return { value: sign * literal, next: i + 1 };
  const known = constants.get(token.text);
  if (known !== undefined) return { value: sign * known, next: i + 1 };
  return null;
}

/** Parses the `for` at `at`; a loop it cannot bound becomes a problem (and null). */
function forLoop(tokens: readonly Token[], at: number, constants: ReadonlyMap<string, number>, problems: LoopProblem[]): Loop | null {
  const line = tokens[at].line;
  const open = at + 1;
  if (tokens[open]?.text !== '(') {
    problems.push({ kind: 'shape', line });
    return null;
  }
  const close = closing(tokens, open);
  // The three clauses, split at the semicolons of the header's own depth.
  const clauses: Token[][] = [[]];
  let depth = 0;
  for (let i = open + 1; i < close; i++) {
    const text = tokens[i].text;
    if (text === '(' || text === '[') depth++;
    if (text === ')' || text === ']') depth--;
    if (text === ';' && depth === 0) clauses.push([]);
    else clauses[clauses.length - 1].push(tokens[i]);
  }
  const body = bodyOf(tokens, close + 1);
  if (clauses.length !== 3) {
    problems.push({ kind: 'shape', line });
    return null;
  }
  const [init, condition, step] = clauses;
  // init: [precision] type name = number, or name = number
  let k = 0;
  if (PRECISIONS.has(init[k]?.text ?? '')) k++;
  if (TYPES.has(init[k]?.text ?? '')) k++;
  const index = init[k]?.text;
  const start = init[k + 1]?.text === '=' ? valueAt(init, k + 2, constants) : null;
  if (!index || !/^[A-Za-z_]\w*$/.test(index) || !start || start.next !== init.length) {
    problems.push({ kind: 'shape', line, index });
    return null;
  }
  // condition: index op number, or number op index
  let op: string | undefined;
  let bound: number | null = null;
  if (condition[0]?.text === index && condition.length >= 3) {
    op = condition[1].text;
    const value = valueAt(condition, 2, constants);
    if (value && value.next === condition.length) bound = value.value;
  } else {
    const value = valueAt(condition, 0, constants);
    if (value && condition[value.next]?.text && condition[value.next + 1]?.text === index && value.next + 2 === condition.length) {
      const flipped: Record<string, string> = { '<': '>', '>': '<', '<=': '>=', '>=': '<=', '!=': '!=' };
      op = flipped[condition[value.next].text];
      bound = value.value;
    }
  }
  // step: index++ / ++index / index-- / --index / index += number / index -= number
  let delta: number | null = null;
  const s = step.map((t) => t.text);
  if (s.length === 2 && ((s[0] === index && s[1] === '++') || (s[0] === '++' && s[1] === index))) delta = 1;
  else if (s.length === 2 && ((s[0] === index && s[1] === '--') || (s[0] === '--' && s[1] === index))) delta = -1;
  else if (s[0] === index && (s[1] === '+=' || s[1] === '-=')) {
    const value = valueAt(step, 2, constants);
    if (value && value.next === step.length) delta = s[1] === '+=' ? value.value : -value.value;
  }
  if (op === undefined || bound === null || delta === null || !['<', '<=', '>', '>=', '!='].includes(op)) {
    problems.push({ kind: 'shape', line, index });
    return null;
  }
  for (let i = body.from; i <= body.to; i++) {
    const text = tokens[i].text;
    const modifies =
      (text === index && ASSIGNMENTS.has(tokens[i + 1]?.text ?? '')) || ((text === '++' || text === '--') && tokens[i + 1]?.text === index);
    if (modifies) {
      problems.push({ kind: 'modified', line: tokens[i].line, index });
      return null;
    }
  }
  const turns = loopTurns(start.value, op, bound, delta);
  if (turns === null) {
    problems.push({ kind: 'endless', line, index });
    return null;
  }
  return { at, from: body.from, to: body.to, turns };
}

/** How often a loop from `start`, while `index op bound`, stepped by `delta`, runs; null when it never stops. */
export function loopTurns(start: number, op: string, bound: number, delta: number): number | null {
  if (delta === 0 || !Number.isFinite(start) || !Number.isFinite(bound)) return null;
  const runs = (value: number) =>
    op === '<' ? value < bound : op === '<=' ? value <= bound : op === '>' ? value > bound : op === '>=' ? value >= bound : value !== bound;
  if (!runs(start)) return 0;
  const span = bound - start;
  // Moving away from the bound: it holds until the index overflows (or, for floats, forever).
  if (op !== '!=' && Math.sign(span) !== Math.sign(delta) && span !== 0) return null;
  if (op === '!=') {
    const steps = span / delta;
    return Number.isInteger(steps) && steps > 0 ? steps : null;
  }
  const exact = span / delta;
  const inclusive = op === '<=' || op === '>=';
  // +1 guards float rounding on the last turn; for integers it is exact.
  const turns = inclusive ? Math.floor(exact) + 1 : Math.ceil(exact);
  return Number.isInteger(start) && Number.isInteger(bound) && Number.isInteger(delta) ? turns : turns + 1;
}

/** A statement's extent from `at`: a `{ … }` block, or everything up to its `;`. */
function bodyOf(tokens: readonly Token[], at: number): { from: number; to: number } {
  if (tokens[at]?.text === '{') return { from: at, to: closing(tokens, at) };
  if (tokens[at]?.text === 'for' || tokens[at]?.text === 'if' || tokens[at]?.text === 'while') {
    // A nested header's own semicolons sit inside its parentheses: skip them, then its statement.
    const open = at + 1;
    if (tokens[open]?.text === '(') {
      const inner = bodyOf(tokens, closing(tokens, open) + 1);
      let to = inner.to;
      if (tokens[at].text === 'if' && tokens[to + 1]?.text === 'else') to = bodyOf(tokens, to + 2).to;
      return { from: at, to };
    }
  }
  let depth = 0;
  for (let i = at; i < tokens.length; i++) {
    const text = tokens[i].text;
    if (text === '(' || text === '{' || text === '[') depth++;
    if (text === ')' || text === '}' || text === ']') depth--;
    if (text === ';' && depth <= 0) return { from: at, to: i };
  }
  return { from: at, to: tokens.length - 1 };
}

/**
 * The turns one fragment may take: in each function, every loop's turns times those around it,
 * and each call times the turns of the function it calls (GLSL has no recursion, so this ends;
 * a cycle, which the compiler refuses anyway, counts nothing twice).
 */
function totalTurns(tokens: readonly Token[], loops: readonly Loop[]): number {
  // Function definitions at the top level: `type name ( … ) {`.
  const functions = new Map<string, Array<{ from: number; to: number }>>();
  let depth = 0;
  for (let i = 0; i < tokens.length; i++) {
    const text = tokens[i].text;
    if (depth === 0 && /^[A-Za-z_]\w*$/.test(text) && tokens[i + 1]?.text === '(') {
      const close = closing(tokens, i + 1);
      if (tokens[close + 1]?.text === '{') {
        const end = closing(tokens, close + 1);
        const list = functions.get(text) ?? [];
        list.push({ from: close + 1, to: end });
        functions.set(text, list);
        i = end;
        continue;
      }
    }
    if (text === '{') depth++;
    if (text === '}') depth--;
  }
  const memo = new Map<string, number>();
  const visiting = new Set<string>();
  const turnsOf = (name: string): number => {
    const known = memo.get(name);
    if (known !== undefined) return known;
    if (visiting.has(name)) return 0;
    visiting.add(name);
    let sum = 0;
    for (const range of functions.get(name) ?? []) sum += turnsIn(range);
    visiting.delete(name);
    memo.set(name, sum);
    return sum;
  };
  const multiplier = (i: number) =>
    loops.filter((loop) => loop.from <= i && i <= loop.to).reduce((product, loop) => product * loop.turns, 1);
  const turnsIn = (range: { from: number; to: number }): number => {
    let sum = 0;
    for (let i = range.from; i <= range.to; i++) {
      const loop = loops.find((l) => l.at === i);
      if (loop) sum += multiplier(loop.from); // its own turns times the loops around it
      const text = tokens[i].text;
      if (functions.has(text) && tokens[i + 1]?.text === '(' && tokens[i - 1]?.text !== '.') sum += multiplier(i) * turnsOf(text);
    }
    return sum;
  };
  return functions.has('main') ? turnsOf('main') : loops.reduce((sum, loop) => sum + loop.turns, 0);
}

/**
 * The renderer's programs: one per (set of #defines, fragment code), built on first use.
 *
 * - A variant that fails to build is remembered with its error (tried once, not every frame),
 *   and the last good program with the same #defines keeps drawing in its place: an edit that
 *   does not compile never blanks the picture. Where nothing built before (a page opened on a
 *   saved or shared text that does not build), the step's own shader — the `fallback` — draws
 *   instead, so a student is never left without a picture or locked out of the editor.
 * - At link time it records what the checks beyond the compiler need: the uniforms the source
 *   *declares* (a declared-but-unused uniform is fine; an undeclared one is the lesson's
 *   tex_image slip), and which texture unit each active sampler reads.
 * - It holds at most MAX_PROGRAMS programs; the oldest unused ones are deleted.
 * - `prepare` starts a program's compile and link without waiting for them (the page's first
 *   picture: its programs compile in the GPU process while the page builds its panels); the
 *   lookup that needs it then waits only for what is left (src/gl/program.ts, `startProgram`).
 * - A text with a loop that might never end is refused before it reaches the GPU, like a
 *   compile error on the loop's line (src/shader/loop-guard.ts): on a software GPU such a draw
 *   would freeze the page, and nothing can stop a draw call once it runs.
 */
import { abandonProgram, finishProgram, ShaderCompileError, startProgram, type BuiltProgram, type StartedProgram } from '../gl/program';
import { VERTEX_ATTRIBUTES } from '../mesh/vertex-layout';
import { t } from '../i18n/i18n';
import { composeShader, type ComposedShader } from '../shader/compose';
import { findLoopProblems, MAX_LOOP_TURNS } from '../shader/loop-guard';
import { CHUNKS, CUBE_VERTEX, type ShaderFile } from '../shader/lesson-shaders';
import { shaderCode } from '../shader/shader-comments';
import { declaredUniforms } from '../shader/uniforms';
import type { Pass } from './scene';

export interface ProgramEntry extends BuiltProgram {
  /** Uniforms the composed source declares under its defines. */
  declared: Set<string>;
  /** Texture unit of each active sampler, after the samplers were set. */
  samplerUnits: Map<string, number>;
  /** Compile and link time, ms. */
  buildMs: number;
}

export interface ProgramLookup {
  /** The program to draw with: this variant's, or the last good one with the same #defines. */
  entry: ProgramEntry | null;
  /** Why this variant did not build, or null. */
  error: ShaderCompileError | null;
  /** True when `entry` was built just now. */
  fresh: boolean;
  /** True when `entry` is the fallback shader's program, drawn because this variant failed and nothing built before. */
  fallback: boolean;
}

/** A program whose build has begun: its composed stages and the main thread's ms spent so far. */
interface Started {
  started: StartedProgram;
  vertex: ComposedShader;
  fragment: ComposedShader;
  ms: number;
}

const MAX_PROGRAMS = 24;
const ATTRIBUTES = Object.fromEntries(VERTEX_ATTRIBUTES.map((a) => [a.name, a.location]));

/**
 * `shaderCode` of the texts seen last. A key is asked for at every plan (every move of the
 * camera) and, while a text does not build, for its fallback at every frame; the texts change far
 * less often than that, and stripping the comments reads the whole text.
 */
const CODES = new Map<string, string>();
function codeOf(source: string): string {
  let code = CODES.get(source);
  if (code === undefined) {
    code = shaderCode(source);
    if (CODES.size >= 16) CODES.delete(CODES.keys().next().value!);
    CODES.set(source, code);
  }
  return code;
}

export class ProgramCache {
  private readonly programs = new Map<string, ProgramEntry>();
  private readonly failures = new Map<string, ShaderCompileError>();
  private readonly lastGood = new Map<string, ProgramEntry>();
  /** Programs asked for by `prepare`, compiling, not yet waited on. */
  private readonly started = new Map<string, Started>();
  builds = 0;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    /** Sampler name → texture unit, set once on every program right after it links. */
    private readonly samplerUnits: ReadonlyArray<readonly [string, number]>,
  ) {}

  /**
   * The cache key of a pass drawn with a fragment shader; computed when either changes, not per
   * frame. The source counts by its code alone (src/shader/shader-comments.ts): texts that differ
   * only in their comments (a step's shader in Spanish and in English, a comment being typed) build
   * the same program, with its messages on the same lines.
   */
  static keyOf(pass: Pass & { key: string }, fragment: ShaderFile): string {
    return `${pass.key}\u0000${fragment.name}\u0000${codeOf(fragment.source)}`;
  }

  /**
   * The program for a pass drawn with `fragment`; when that does not build, the last good one
   * with the same #defines, else the `fallback` shader's (the step's own), else none.
   */
  get(pass: Pass & { key: string }, fragment: ShaderFile, key = ProgramCache.keyOf(pass, fragment), fallback?: ShaderFile): ProgramLookup {
    const own = this.lookup(pass, fragment, key);
    if (own.entry || !own.error || !fallback || fallback.source === fragment.source) return own;
    const stand = this.lookup(pass, fallback, ProgramCache.keyOf(pass, fallback), false);
    return { entry: stand.entry, error: own.error, fresh: stand.fresh, fallback: stand.entry !== null };
  }

  /**
   * The program for a frame of its own (the exercise's check draws the student's shader, the
   * solution and the known mistakes): built and kept like any, but never the "last good" program
   * that stands in for the page's own text when an edit does not build.
   */
  forCheck(pass: Pass & { key: string }, fragment: ShaderFile): ProgramLookup {
    return this.lookup(pass, fragment, ProgramCache.keyOf(pass, fragment), false);
  }

  /**
   * Starts building the program for a pass drawn with `fragment`, and returns before it is
   * built; a later `get` for it finishes it. Nothing is started for a text the composer or the
   * loop guard refuses: the lookup will say why.
   */
  prepare(pass: Pass & { key: string }, fragment: ShaderFile, key = ProgramCache.keyOf(pass, fragment)): void {
    if (this.programs.has(key) || this.failures.has(key) || this.started.has(key)) return;
    try {
      this.started.set(key, this.start(pass, fragment));
    } catch {
      // Said by the lookup, which composes and builds it again.
    }
  }

  /** Composes both stages under the pass's defines, refuses a loop that might never end, and starts the build. */
  private start(pass: Pass, fragment: ShaderFile): Started {
    const vertex = composeShader({ name: CUBE_VERTEX.name, source: CUBE_VERTEX.source, chunks: CHUNKS, defines: pass.defines });
    const composed = composeShader({ name: fragment.name, source: fragment.source, chunks: CHUNKS, defines: pass.defines });
    // A loop that might never end never reaches the GPU (src/shader/loop-guard.ts).
    const loops = findLoopProblems(composed.code);
    if (loops.length) throw loopFailure(loops, composed);
    const began = performance.now();
    const started = startProgram(this.gl, { vertex, fragment: composed, attributeLocations: ATTRIBUTES });
    return { started, vertex, fragment: composed, ms: performance.now() - began };
  }

  private lookup(pass: Pass & { key: string }, fragment: ShaderFile, key: string, remember = true): ProgramLookup {
    const cached = this.programs.get(key);
    if (cached) {
      // Re-insert: Map order is the eviction order, oldest first.
      this.programs.delete(key);
      this.programs.set(key, cached);
      if (remember) this.lastGood.set(pass.key, cached);
      return { entry: cached, error: null, fresh: false, fallback: false };
    }
    const failed = this.failures.get(key);
    if (failed) return { entry: this.lastGood.get(pass.key) ?? null, error: failed, fresh: false, fallback: false };

    const prepared = this.started.get(key);
    this.started.delete(key);
    let entry: ProgramEntry;
    try {
      const begun = prepared ?? this.start(pass, fragment);
      const began = performance.now();
      const built = finishProgram(this.gl, begun.started);
      // The main thread's time for it: what the page waited (for a prepared one, what was left).
      const buildMs = begun.ms + performance.now() - began;
      const { vertex, fragment: composed } = begun;
      const declared = new Set([...declaredUniforms(vertex.code), ...declaredUniforms(composed.code)]);
      entry = { ...built, declared, samplerUnits: this.setSamplers(built), buildMs };
    } catch (error) {
      const failure = error instanceof ShaderCompileError ? error : composeFailure(error, fragment.name);
      if (this.failures.size > 64) this.failures.clear();
      this.failures.set(key, failure);
      return { entry: this.lastGood.get(pass.key) ?? null, error: failure, fresh: false, fallback: false };
    }
    this.builds++;
    this.programs.set(key, entry);
    // The fallback is not "last good" for the student's text: once the student's text builds, it draws.
    if (remember) this.lastGood.set(pass.key, entry);
    this.evict(remember ? null : entry);
    return { entry, error: null, fresh: true, fallback: false };
  }

  dispose(): void {
    for (const entry of this.programs.values()) deleteEntry(this.gl, entry);
    for (const { started } of this.started.values()) abandonProgram(this.gl, started);
    this.started.clear();
    this.programs.clear();
    this.failures.clear();
    this.lastGood.clear();
  }

  /**
   * Sets each sampler's unit once, when the variant starts, and says which unit every active
   * sampler reads: the one set, else 0, the value GL gives every sampler uniform at link time
   * (the lesson's `tex_image` slip). Known without asking GL (`getUniform` would make the page
   * wait for the GPU process, once per sampler, in the first frame).
   */
  private setSamplers(built: BuiltProgram): Map<string, number> {
    const gl = this.gl;
    gl.useProgram(built.program);
    const set = new Map(this.samplerUnits);
    const units = new Map<string, number>();
    for (const [name, location] of built.uniforms) {
      if (!built.samplers.has(name)) continue;
      const unit = set.get(name);
      if (unit !== undefined) gl.uniform1i(location, unit);
      units.set(name, unit ?? 0);
    }
    return units;
  }

  private evict(keep: ProgramEntry | null): void {
    const inUse = new Set(this.lastGood.values());
    if (keep) inUse.add(keep);
    for (const [key, entry] of this.programs) {
      if (this.programs.size <= MAX_PROGRAMS) break;
      if (inUse.has(entry)) continue;
      deleteEntry(this.gl, entry);
      this.programs.delete(key);
    }
  }
}

function deleteEntry(gl: WebGL2RenderingContext, entry: ProgramEntry): void {
  entry.logs.release();
  gl.deleteProgram(entry.program);
}

/** A composer error (unknown chunk, a #version line) reported like a compile error on its line. */
function composeFailure(error: unknown, file: string): ShaderCompileError {
  const message = error instanceof Error ? error.message : String(error);
  const line = Number(/:(\d+):/.exec(message)?.[1] ?? NaN);
  return new ShaderCompileError('fragment', message, '', [
    {
      severity: 'error',
      at: Number.isFinite(line) ? { file, line } : null,
      message: message.replace(/^[^:]*:\d+:\s*/, ''),
    },
  ]);
}

/** The loop guard's findings, reported like compile errors on the student's own lines. */
function loopFailure(problems: ReturnType<typeof findLoopProblems>, composed: ComposedShader): ShaderCompileError {
  const diagnostics = problems.map((problem) => ({
    severity: 'error' as const,
    at: composed.lineMap[problem.line - 1] ?? null,
    message: t(`exercise.guard.${problem.kind}`, { index: problem.index ?? '', turns: problem.turns ?? 0, max: MAX_LOOP_TURNS }),
  }));
  return new ShaderCompileError('fragment', diagnostics.map((d) => d.message).join('\n'), composed.code, diagnostics);
}

/**
 * A linked GL program built from composed shaders, with errors that say where.
 *
 * Compile both stages and link (`startProgram`), then check the link's status, and each stage's
 * when it failed (`finishProgram`); `buildProgram` does both at once. On any failure every GL object made so
 * far is deleted and a typed error is thrown carrying the stage, the raw log, the
 * source and the diagnostics mapped back to the user's files — nothing is logged and left
 * half-built.
 */
import type { ComposedShader } from '../shader/compose';
import { parseInfoLog, type Diagnostic } from '../shader/info-log';

export type ShaderStage = 'vertex' | 'fragment';

export class ShaderCompileError extends Error {
  override readonly name = 'ShaderCompileError';
  constructor(
    readonly stage: ShaderStage | 'link',
    readonly log: string,
    readonly source: string,
    readonly diagnostics: Diagnostic[],
  ) {
    super(
      `${stage === 'link' ? 'Link' : `${stage[0].toUpperCase()}${stage.slice(1)} shader`} failed: ${diagnostics[0]?.message ?? log.trim()}`,
    );
  }
}

export interface ProgramSources {
  vertex: ComposedShader;
  fragment: ComposedShader;
  /** Attribute name → location, bound before linking. */
  attributeLocations: Readonly<Record<string, number>>;
}

export interface BuiltProgram {
  program: WebGLProgram;
  /** The stages' info logs: the warnings a program can link with, read when first asked for. */
  logs: StageLogs;
  uniforms: Map<string, WebGLUniformLocation>;
  /** The active uniforms that are samplers. */
  samplers: Set<string>;
}

/** A program whose compile and link were asked for and not yet waited on (see `startProgram`). */
export interface StartedProgram {
  readonly program: WebGLProgram;
  readonly vertex: WebGLShader;
  readonly fragment: WebGLShader;
  readonly sources: ProgramSources;
}

function shaderOf(gl: WebGL2RenderingContext, stage: ShaderStage, composed: ComposedShader): WebGLShader {
  const shader = gl.createShader(stage === 'vertex' ? gl.VERTEX_SHADER : gl.FRAGMENT_SHADER);
  if (!shader) throw new ShaderCompileError(stage, 'createShader returned null (is the context lost?)', composed.code, []);
  gl.shaderSource(shader, composed.code);
  gl.compileShader(shader);
  return shader;
}

/**
 * Asks GL to compile both stages and link them, without asking how it went. GL runs commands
 * in order but need not finish them before returning: the browser's GPU process compiles while
 * the page goes on, until a query (a status, a log, a uniform's location) makes the page wait
 * for the answer. So a program started early and finished later costs the page only what is
 * left of its compile by then (KHR_parallel_shader_compile lets one ask whether it is done; the
 * order alone already gives the overlap).
 */
export function startProgram(gl: WebGL2RenderingContext, sources: ProgramSources): StartedProgram {
  const vertex = shaderOf(gl, 'vertex', sources.vertex);
  let fragment: WebGLShader;
  try {
    fragment = shaderOf(gl, 'fragment', sources.fragment);
  } catch (error) {
    gl.deleteShader(vertex);
    throw error;
  }
  const program = gl.createProgram();
  if (!program) {
    gl.deleteShader(vertex);
    gl.deleteShader(fragment);
    throw new ShaderCompileError('link', 'createProgram returned null (is the context lost?)', '', []);
  }
  gl.attachShader(program, vertex);
  gl.attachShader(program, fragment);
  for (const [name, location] of Object.entries(sources.attributeLocations)) {
    gl.bindAttribLocation(program, location, name);
  }
  gl.linkProgram(program);
  return { program, vertex, fragment, sources };
}

/** Lets go of a started program that will never be finished (its GL objects are deleted). */
export function abandonProgram(gl: WebGL2RenderingContext, started: StartedProgram): void {
  gl.deleteShader(started.vertex);
  gl.deleteShader(started.fragment);
  gl.deleteProgram(started.program);
}

/**
 * The warnings in a linked program's stage logs. Reading a log makes the page wait for the GPU
 * process, as every question does, and a frame does not need the answer: so the logs are read
 * when first asked for (`warnings`), and until then the shaders stay attached to the program
 * (a deleted shader's log can no longer be read). `release` lets them go unread.
 * (Chrome keeps the shaders it compiled: a text compiled again in the same browser, by this page
 * or another, is not compiled again, and its log is then empty.)
 */
export class StageLogs {
  private read: readonly Diagnostic[] | null = null;
  /** The program and its shaders until the logs are read or let go. */
  private started: StartedProgram | null;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    started: StartedProgram,
  ) {
    this.started = started;
  }

  /** The warnings if they were read already (asking costs nothing then), else null. */
  get known(): readonly Diagnostic[] | null {
    return this.read;
  }

  /** Reads both stages' logs, once, and lets go of the shaders. */
  warnings(): readonly Diagnostic[] {
    if (this.read) return this.read;
    const { vertex, fragment, sources } = this.started!;
    const stages = [
      [vertex, sources.vertex],
      [fragment, sources.fragment],
    ] as const;
    this.read = stages.flatMap(([shader, composed]) =>
      parseInfoLog(this.gl.getShaderInfoLog(shader) ?? '', composed.lineMap).filter((d) => d.severity === 'warning'),
    );
    this.release();
    return this.read;
  }

  /** Lets go of the shaders (the program keeps what it needs); unread warnings are then none. */
  release(): void {
    const started = this.started;
    if (!started) return;
    this.started = null;
    this.read ??= [];
    const gl = this.gl;
    gl.detachShader(started.program, started.vertex);
    gl.detachShader(started.program, started.fragment);
    gl.deleteShader(started.vertex);
    gl.deleteShader(started.fragment);
  }
}

/**
 * Waits for a started program: the link's status first (a program links only if both stages
 * compiled); when it did not link, each stage's status and log, to say which failed and where.
 * A linked program's logs (its warnings) are read later, when asked for (`StageLogs`). Every
 * question here makes the page wait for the GPU process, which on a software GPU is often busy
 * drawing the page: so as few as the answers need.
 */
export function finishProgram(gl: WebGL2RenderingContext, started: StartedProgram): BuiltProgram {
  const { program, sources } = started;
  if (!(gl.getProgramParameter(program, gl.LINK_STATUS) as boolean)) {
    const stages = [
      ['vertex', started.vertex, sources.vertex],
      ['fragment', started.fragment, sources.fragment],
    ] as const;
    for (const [stage, shader, composed] of stages) {
      if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) continue;
      const log = gl.getShaderInfoLog(shader) ?? '';
      abandonProgram(gl, started);
      throw new ShaderCompileError(stage, log, composed.code, parseInfoLog(log, composed.lineMap));
    }
    const log = gl.getProgramInfoLog(program) ?? '';
    abandonProgram(gl, started);
    throw new ShaderCompileError('link', log, '', parseInfoLog(log, []));
  }
  const uniforms = new Map<string, WebGLUniformLocation>();
  const samplers = new Set<string>();
  const samplerTypes = new Set<number>([
    gl.SAMPLER_2D,
    gl.SAMPLER_3D,
    gl.SAMPLER_CUBE,
    gl.SAMPLER_2D_ARRAY,
    gl.SAMPLER_2D_SHADOW,
    gl.INT_SAMPLER_2D,
    gl.UNSIGNED_INT_SAMPLER_2D,
  ]);
  const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
  for (let i = 0; i < count; i++) {
    const info = gl.getActiveUniform(program, i);
    if (!info) continue;
    const name = info.name.replace(/\[0\]$/, '');
    const location = gl.getUniformLocation(program, name);
    if (!location) continue;
    uniforms.set(name, location);
    if (samplerTypes.has(info.type)) samplers.add(name);
  }
  return { program, logs: new StageLogs(gl, started), uniforms, samplers };
}

/** Builds a program whose warnings no one reads (the lab's own tools): its shaders go at once. */
export function buildProgram(gl: WebGL2RenderingContext, sources: ProgramSources): BuiltProgram {
  const built = finishProgram(gl, startProgram(gl, sources));
  built.logs.release();
  return built;
}

/**
 * The uniforms the app means to set that the shader does not declare. getUniformLocation
 * returns null for them (a signed -1 in C), and every uniform* call on null silently does
 * nothing: the lesson's `tex_image` / `tex_diffuse` trap. A uniform that is declared but
 * unused (the compiler removed it) is not missing: a shader may ignore its inputs.
 */
export function missingUniforms(
  built: Pick<BuiltProgram, 'uniforms'> & { declared: ReadonlySet<string> },
  wanted: readonly string[],
): string[] {
  return wanted.filter((name) => !built.uniforms.has(name) && !built.declared.has(name));
}

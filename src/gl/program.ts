/**
 * A linked GL program built from composed shaders, with errors that say where.
 *
 * Compile both stages and link (`startProgram`), then check each stage's status and the link's
 * (`finishProgram`); `buildProgram` does both at once. On any failure every GL object made so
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
    super(`${stage === 'link' ? 'Link' : `${stage[0].toUpperCase()}${stage.slice(1)} shader`} failed: ${diagnostics[0]?.message ?? log.trim()}`);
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
  /** Info-log warnings of both stages (a program can compile with warnings). */
  warnings: Diagnostic[];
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
 * Waits for a started program: the link's status first (a program links only if both stages
 * compiled), each stage's status only when it did not link, then the stages' logs (warnings)
 * and the uniforms. Every question here makes the page wait for the GPU process, which on a
 * software GPU is often busy drawing the page: so as few as the answers need.
 */
export function finishProgram(gl: WebGL2RenderingContext, started: StartedProgram): BuiltProgram {
  const { program, sources } = started;
  const stages = [['vertex', started.vertex, sources.vertex], ['fragment', started.fragment, sources.fragment]] as const;
  const linked = gl.getProgramParameter(program, gl.LINK_STATUS) as boolean;
  const warnings: Diagnostic[] = [];
  for (const [stage, shader, composed] of stages) {
    const log = gl.getShaderInfoLog(shader) ?? '';
    const diagnostics = parseInfoLog(log, composed.lineMap);
    if (!linked && !gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
      abandonProgram(gl, started);
      throw new ShaderCompileError(stage, log, composed.code, diagnostics);
    }
    warnings.push(...diagnostics.filter((d) => d.severity === 'warning'));
  }
  // Once linked the shaders can go; the program keeps what it needs.
  gl.detachShader(program, started.vertex);
  gl.detachShader(program, started.fragment);
  gl.deleteShader(started.vertex);
  gl.deleteShader(started.fragment);
  if (!linked) {
    const log = gl.getProgramInfoLog(program) ?? '';
    gl.deleteProgram(program);
    throw new ShaderCompileError('link', log, '', parseInfoLog(log, []));
  }
  const uniforms = new Map<string, WebGLUniformLocation>();
  const samplers = new Set<string>();
  const samplerTypes = new Set<number>([gl.SAMPLER_2D, gl.SAMPLER_3D, gl.SAMPLER_CUBE, gl.SAMPLER_2D_ARRAY, gl.SAMPLER_2D_SHADOW, gl.INT_SAMPLER_2D, gl.UNSIGNED_INT_SAMPLER_2D]);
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
  return { program, warnings, uniforms, samplers };
}

export function buildProgram(gl: WebGL2RenderingContext, sources: ProgramSources): BuiltProgram {
  return finishProgram(gl, startProgram(gl, sources));
}

/**
 * The uniforms the app means to set that the shader does not declare. getUniformLocation
 * returns null for them (a signed -1 in C), and every uniform* call on null silently does
 * nothing: the lesson's `tex_image` / `tex_diffuse` trap. A uniform that is declared but
 * unused (the compiler removed it) is not missing: a shader may ignore its inputs.
 */
export function missingUniforms(built: Pick<BuiltProgram, 'uniforms'> & { declared: ReadonlySet<string> }, wanted: readonly string[]): string[] {
  return wanted.filter((name) => !built.uniforms.has(name) && !built.declared.has(name));
}

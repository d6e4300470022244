/**
 * A linked GL program built from composed shaders, with errors that say where.
 *
 * Compile both stages, check each status, link, check again. On any failure every GL object
 * made so far is deleted and a typed error is thrown carrying the stage, the raw log, the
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

function compile(gl: WebGL2RenderingContext, stage: ShaderStage, composed: ComposedShader): { shader: WebGLShader; warnings: Diagnostic[] } {
  const shader = gl.createShader(stage === 'vertex' ? gl.VERTEX_SHADER : gl.FRAGMENT_SHADER);
  if (!shader) throw new ShaderCompileError(stage, 'createShader returned null (is the context lost?)', composed.code, []);
  gl.shaderSource(shader, composed.code);
  gl.compileShader(shader);
  const log = gl.getShaderInfoLog(shader) ?? '';
  const diagnostics = parseInfoLog(log, composed.lineMap);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
    gl.deleteShader(shader);
    throw new ShaderCompileError(stage, log, composed.code, diagnostics);
  }
  return { shader, warnings: diagnostics.filter((d) => d.severity === 'warning') };
}

export function buildProgram(gl: WebGL2RenderingContext, sources: ProgramSources): BuiltProgram {
  const vertex = compile(gl, 'vertex', sources.vertex);
  let fragment: ReturnType<typeof compile>;
  try {
    fragment = compile(gl, 'fragment', sources.fragment);
  } catch (error) {
    gl.deleteShader(vertex.shader);
    throw error;
  }
  const program = gl.createProgram();
  const cleanUp = () => {
    gl.deleteShader(vertex.shader);
    gl.deleteShader(fragment.shader);
  };
  if (!program) {
    cleanUp();
    throw new ShaderCompileError('link', 'createProgram returned null (is the context lost?)', '', []);
  }
  gl.attachShader(program, vertex.shader);
  gl.attachShader(program, fragment.shader);
  for (const [name, location] of Object.entries(sources.attributeLocations)) {
    gl.bindAttribLocation(program, location, name);
  }
  gl.linkProgram(program);
  // Once linked the shaders can go; the program keeps what it needs.
  gl.detachShader(program, vertex.shader);
  gl.detachShader(program, fragment.shader);
  cleanUp();
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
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
  return { program, warnings: [...vertex.warnings, ...fragment.warnings], uniforms, samplers };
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

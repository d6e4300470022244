/**
 * A WebGL2 context stand-in for unit tests in Node: just the calls that src/gl/program.ts,
 * src/gl/texture.ts, src/scene/program-cache.ts and src/scene/texture-cache.ts make.
 *
 * It records every call, counts the GL objects alive (created and not yet deleted, so leaks and
 * double deletes are testable), and keeps what a test needs to ask afterwards: each program's
 * uniform values, each texture's uploaded levels and parameters.
 *
 * The "compiler":
 * - Runs the preprocessor's conditionals (#ifdef, #ifndef, #if with defined()/!/&&/||/0/1,
 *   #elif, #else, #endif, #define), so only the lines a real compiler would see count.
 * - Fails a shader when `compileLog` returns a log with an ERROR line; the default fails on an
 *   active `#error` directive, the way GLSL ES 3.00 §3.4 says. Logs are written in ANGLE's
 *   shape, `ERROR: 0:12: 'x' : undeclared identifier` (source string 0, line of the composed text).
 * - Makes every uniform declared on an active line active, in declaration order (vertex stage
 *   first). A real compiler drops the unused ones; tests that need that use their own sources.
 *
 * Enum values are the ones in the WebGL 2.0 IDL (khronos.org/registry/webgl/specs/latest/2.0/),
 * so code that compares `gl.SAMPLER_2D` etc. sees what a browser gives.
 */

export type FakeStage = 'vertex' | 'fragment';

export interface FakeGLOptions {
  /** Extensions the fake GPU has. Default: none (a GPU without S3TC or RGTC, like many phones). */
  extensions?: ReadonlyArray<keyof typeof EXTENSIONS>;
  /** The info log for a shader's source: compile fails when it has an ERROR line. Default: `errorDirectives`. */
  compileLog?: (source: string, stage: FakeStage) => string;
  /** The link log for a program's two sources: link fails when it is not empty. Default: links. */
  linkLog?: (vertex: string, fragment: string) => string;
}

/** Default compile log: an ERROR for each active `#error` line (GLSL ES 3.00 §3.4). */
export function errorDirectives(source: string): string {
  return activeSourceLines(source)
    .filter(({ text }) => /^\s*#\s*error\b/.test(text))
    .map(({ line, text }) => `ERROR: 0:${line}: '#error' : ${text.replace(/^\s*#\s*error\s*/, '')}\n`)
    .join('');
}

/** A compile log that reports `name` as an undeclared identifier on each active line that uses it. */
export function undeclaredIdentifier(name: string): (source: string) => string {
  const word = new RegExp(`\\b${name}\\b`);
  return (source) =>
    activeSourceLines(source)
      .filter(({ text }) => word.test(text))
      .map(({ line }) => `ERROR: 0:${line}: '${name}' : undeclared identifier\n`)
      .join('') || errorDirectives(source);
}

const ENUMS = {
  NO_ERROR: 0,
  INVALID_ENUM: 0x0500,
  INVALID_VALUE: 0x0501,
  INVALID_OPERATION: 0x0502,
  VERTEX_SHADER: 0x8b31,
  FRAGMENT_SHADER: 0x8b30,
  DELETE_STATUS: 0x8b80,
  COMPILE_STATUS: 0x8b81,
  LINK_STATUS: 0x8b82,
  ACTIVE_UNIFORMS: 0x8b86,
  ATTACHED_SHADERS: 0x8b85,
  FLOAT: 0x1406,
  FLOAT_VEC2: 0x8b50,
  FLOAT_VEC3: 0x8b51,
  FLOAT_VEC4: 0x8b52,
  INT: 0x1404,
  BOOL: 0x8b56,
  FLOAT_MAT2: 0x8b5a,
  FLOAT_MAT3: 0x8b5b,
  FLOAT_MAT4: 0x8b5c,
  SAMPLER_2D: 0x8b5e,
  SAMPLER_3D: 0x8b5f,
  SAMPLER_CUBE: 0x8b60,
  SAMPLER_2D_SHADOW: 0x8b62,
  SAMPLER_2D_ARRAY: 0x8dc1,
  INT_SAMPLER_2D: 0x8dca,
  UNSIGNED_INT_SAMPLER_2D: 0x8dd2,
  TEXTURE_2D: 0x0de1,
  TEXTURE_MAG_FILTER: 0x2800,
  TEXTURE_MIN_FILTER: 0x2801,
  TEXTURE_WRAP_S: 0x2802,
  TEXTURE_WRAP_T: 0x2803,
  TEXTURE_MAX_LEVEL: 0x813d,
  NEAREST: 0x2600,
  LINEAR: 0x2601,
  LINEAR_MIPMAP_LINEAR: 0x2703,
  REPEAT: 0x2901,
  RGBA: 0x1908,
  RGBA8: 0x8058,
  SRGB8_ALPHA8: 0x8c43,
  UNSIGNED_BYTE: 0x1401,
  UNPACK_ALIGNMENT: 0x0cf5,
} as const;

const EXTENSIONS = {
  WEBGL_compressed_texture_s3tc: {
    COMPRESSED_RGB_S3TC_DXT1_EXT: 0x83f0,
    COMPRESSED_RGBA_S3TC_DXT1_EXT: 0x83f1,
    COMPRESSED_RGBA_S3TC_DXT3_EXT: 0x83f2,
    COMPRESSED_RGBA_S3TC_DXT5_EXT: 0x83f3,
  },
  WEBGL_compressed_texture_s3tc_srgb: {
    COMPRESSED_SRGB_S3TC_DXT1_EXT: 0x8c4c,
    COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT: 0x8c4d,
    COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT: 0x8c4e,
    COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT: 0x8c4f,
  },
  EXT_texture_compression_rgtc: {
    COMPRESSED_RED_RGTC1_EXT: 0x8dbb,
    COMPRESSED_SIGNED_RED_RGTC1_EXT: 0x8dbc,
    COMPRESSED_RED_GREEN_RGTC2_EXT: 0x8dbd,
    COMPRESSED_SIGNED_RED_GREEN_RGTC2_EXT: 0x8dbe,
  },
  EXT_texture_compression_bptc: {
    COMPRESSED_RGBA_BPTC_UNORM_EXT: 0x8e8c,
    COMPRESSED_SRGB_ALPHA_BPTC_UNORM_EXT: 0x8e8d,
  },
  WEBGL_compressed_texture_astc: {
    COMPRESSED_RGBA_ASTC_4x4_KHR: 0x93b0,
    COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR: 0x93d0,
  },
} as const;

const UNIFORM_TYPES: Readonly<Record<string, number>> = {
  float: ENUMS.FLOAT,
  vec2: ENUMS.FLOAT_VEC2,
  vec3: ENUMS.FLOAT_VEC3,
  vec4: ENUMS.FLOAT_VEC4,
  int: ENUMS.INT,
  bool: ENUMS.BOOL,
  mat2: ENUMS.FLOAT_MAT2,
  mat3: ENUMS.FLOAT_MAT3,
  mat4: ENUMS.FLOAT_MAT4,
  sampler2D: ENUMS.SAMPLER_2D,
  sampler3D: ENUMS.SAMPLER_3D,
  samplerCube: ENUMS.SAMPLER_CUBE,
  sampler2DShadow: ENUMS.SAMPLER_2D_SHADOW,
  sampler2DArray: ENUMS.SAMPLER_2D_ARRAY,
  isampler2D: ENUMS.INT_SAMPLER_2D,
  usampler2D: ENUMS.UNSIGNED_INT_SAMPLER_2D,
};

let serial = 0;

export class FakeShader {
  readonly id = ++serial;
  source = '';
  compiled = false;
  log = '';
  deleted = false;
  constructor(readonly stage: FakeStage) {}
}

export interface FakeActiveUniform {
  name: string;
  type: number;
  size: number;
}

export class FakeProgram {
  readonly id = ++serial;
  readonly attached = new Set<FakeShader>();
  readonly attributeLocations = new Map<string, number>();
  linked = false;
  log = '';
  deleted = false;
  uniforms: FakeActiveUniform[] = [];
  /** Values set with uniform1i, by uniform name. */
  readonly values = new Map<string, number>();
}

export class FakeUniformLocation {
  constructor(
    readonly program: FakeProgram,
    readonly name: string,
  ) {}
}

export interface FakeLevel {
  level: number;
  internalFormat: number;
  width: number;
  height: number;
  compressed: boolean;
  byteLength: number;
}

export class FakeTexture {
  readonly id = ++serial;
  deleted = false;
  readonly levels: FakeLevel[] = [];
  readonly parameters = new Map<number, number>();
  mipmapsGenerated = false;
}

export interface FakeCall {
  name: string;
  args: unknown[];
}

// eslint-disable-next-line @typescript-eslint/no-unsafe-declaration-merging -- the enums' interface below
export class FakeGL {
  readonly calls: FakeCall[] = [];
  /** GL errors raised so far, as getError would return them, with the call that raised them. */
  readonly errors: Array<{ call: string; error: number; why: string }> = [];
  /** Deletes of an object already deleted: harmless in GL, but a sign of muddled ownership. */
  readonly repeatedDeletes: Array<{ call: string; id: number }> = [];
  readonly shaders = new Set<FakeShader>();
  readonly programs = new Set<FakeProgram>();
  readonly textures = new Set<FakeTexture>();
  current: FakeProgram | null = null;
  bound: FakeTexture | null = null;
  contextLost = false;
  private readonly compileLog: (source: string, stage: FakeStage) => string;
  private readonly linkLog: (vertex: string, fragment: string) => string;
  private readonly extensions: ReadonlySet<string>;

  constructor(options: FakeGLOptions = {}) {
    Object.assign(this, ENUMS);
    this.compileLog = options.compileLog ?? errorDirectives;
    this.linkLog = options.linkLog ?? (() => '');
    this.extensions = new Set(options.extensions ?? []);
  }

  /** Objects created and not deleted, by kind. */
  live(): { shaders: number; programs: number; textures: number } {
    const count = (set: Set<{ deleted: boolean }>) => [...set].filter((o) => !o.deleted).length;
    return { shaders: count(this.shaders), programs: count(this.programs), textures: count(this.textures) };
  }

  /** How many times `name` was called. */
  count(name: string): number {
    return this.calls.filter((c) => c.name === name).length;
  }

  /** Sources handed to compileShader, in order. */
  compiledSources(): string[] {
    return this.calls.filter((c) => c.name === 'compileShader').map((c) => (c.args[0] as FakeShader).source);
  }

  // --- state and extensions ---------------------------------------------------------------

  isContextLost(): boolean {
    this.record('isContextLost', []);
    return this.contextLost;
  }

  getError(): number {
    this.record('getError', []);
    return this.errors.shift()?.error ?? ENUMS.NO_ERROR;
  }

  getExtension(name: string): object | null {
    this.record('getExtension', [name]);
    if (this.contextLost || !this.extensions.has(name)) return null;
    return { ...EXTENSIONS[name as keyof typeof EXTENSIONS] };
  }

  pixelStorei(pname: number, param: number): void {
    this.record('pixelStorei', [pname, param]);
  }

  // --- shaders and programs ---------------------------------------------------------------

  createShader(type: number): FakeShader | null {
    this.record('createShader', [type]);
    if (this.contextLost) return null;
    if (type !== ENUMS.VERTEX_SHADER && type !== ENUMS.FRAGMENT_SHADER)
      return (this.fail('createShader', ENUMS.INVALID_ENUM, 'not a shader type'), null);
    const shader = new FakeShader(type === ENUMS.VERTEX_SHADER ? 'vertex' : 'fragment');
    this.shaders.add(shader);
    return shader;
  }

  shaderSource(shader: FakeShader, source: string): void {
    this.record('shaderSource', [shader, source]);
    if (this.usable('shaderSource', shader)) shader.source = source;
  }

  compileShader(shader: FakeShader): void {
    this.record('compileShader', [shader]);
    if (!this.usable('compileShader', shader)) return;
    shader.log = this.compileLog(shader.source, shader.stage);
    shader.compiled = !/^\s*ERROR\b/m.test(shader.log);
  }

  getShaderParameter(shader: FakeShader, pname: number): unknown {
    this.record('getShaderParameter', [shader, pname]);
    if (!this.usable('getShaderParameter', shader)) return null;
    if (pname === ENUMS.COMPILE_STATUS) return shader.compiled;
    if (pname === ENUMS.DELETE_STATUS) return shader.deleted;
    return (this.fail('getShaderParameter', ENUMS.INVALID_ENUM, `pname ${pname}`), null);
  }

  getShaderInfoLog(shader: FakeShader): string | null {
    this.record('getShaderInfoLog', [shader]);
    return this.usable('getShaderInfoLog', shader) ? shader.log : null;
  }

  deleteShader(shader: FakeShader | null): void {
    this.record('deleteShader', [shader]);
    if (!shader) return;
    if (shader.deleted) this.repeatedDeletes.push({ call: 'deleteShader', id: shader.id });
    shader.deleted = true;
  }

  createProgram(): FakeProgram | null {
    this.record('createProgram', []);
    if (this.contextLost) return null;
    const program = new FakeProgram();
    this.programs.add(program);
    return program;
  }

  attachShader(program: FakeProgram, shader: FakeShader): void {
    this.record('attachShader', [program, shader]);
    if (this.usable('attachShader', program) && this.usable('attachShader', shader)) program.attached.add(shader);
  }

  detachShader(program: FakeProgram, shader: FakeShader): void {
    this.record('detachShader', [program, shader]);
    if (!this.usable('detachShader', program)) return;
    if (!program.attached.delete(shader)) this.fail('detachShader', ENUMS.INVALID_OPERATION, 'shader not attached');
  }

  bindAttribLocation(program: FakeProgram, index: number, name: string): void {
    this.record('bindAttribLocation', [program, index, name]);
    if (this.usable('bindAttribLocation', program)) program.attributeLocations.set(name, index);
  }

  linkProgram(program: FakeProgram): void {
    this.record('linkProgram', [program]);
    if (!this.usable('linkProgram', program)) return;
    const vertex = [...program.attached].find((s) => s.stage === 'vertex');
    const fragment = [...program.attached].find((s) => s.stage === 'fragment');
    if (!vertex?.compiled || !fragment?.compiled) {
      program.linked = false;
      program.log = 'ERROR: Link failed: a stage is missing or did not compile.\n';
      return;
    }
    program.log = this.linkLog(vertex.source, fragment.source);
    program.linked = program.log.trim() === '';
    program.uniforms = program.linked ? [...declaredUniforms(vertex.source), ...declaredUniforms(fragment.source)] : [];
    program.values.clear();
  }

  getProgramParameter(program: FakeProgram, pname: number): unknown {
    this.record('getProgramParameter', [program, pname]);
    if (!this.usable('getProgramParameter', program)) return null;
    switch (pname) {
      case ENUMS.LINK_STATUS:
        return program.linked;
      case ENUMS.DELETE_STATUS:
        return program.deleted;
      case ENUMS.ACTIVE_UNIFORMS:
        return program.uniforms.length;
      case ENUMS.ATTACHED_SHADERS:
        return program.attached.size;
      default:
        return (this.fail('getProgramParameter', ENUMS.INVALID_ENUM, `pname ${pname}`), null);
    }
  }

  getProgramInfoLog(program: FakeProgram): string | null {
    this.record('getProgramInfoLog', [program]);
    return this.usable('getProgramInfoLog', program) ? program.log : null;
  }

  getActiveUniform(program: FakeProgram, index: number): FakeActiveUniform | null {
    this.record('getActiveUniform', [program, index]);
    if (!this.usable('getActiveUniform', program)) return null;
    const info = program.uniforms[index];
    if (!info) return (this.fail('getActiveUniform', ENUMS.INVALID_VALUE, `index ${index}`), null);
    return { ...info };
  }

  getUniformLocation(program: FakeProgram, name: string): FakeUniformLocation | null {
    this.record('getUniformLocation', [program, name]);
    if (!this.usable('getUniformLocation', program)) return null;
    if (!program.linked) return (this.fail('getUniformLocation', ENUMS.INVALID_OPERATION, 'program not linked'), null);
    const found = program.uniforms.some((u) => u.name === name || u.name === `${name}[0]`);
    return found ? new FakeUniformLocation(program, name.replace(/\[0\]$/, '')) : null;
  }

  useProgram(program: FakeProgram | null): void {
    this.record('useProgram', [program]);
    if (program && !this.usable('useProgram', program)) return;
    if (program && !program.linked) return this.fail('useProgram', ENUMS.INVALID_OPERATION, 'program not linked');
    this.current = program;
  }

  uniform1i(location: FakeUniformLocation | null, value: number): void {
    this.record('uniform1i', [location, value]);
    if (!location) return; // WebGL: a null location is silently ignored
    if (location.program !== this.current) return this.fail('uniform1i', ENUMS.INVALID_OPERATION, 'location is not of the current program');
    location.program.values.set(location.name, value);
  }

  getUniform(program: FakeProgram, location: FakeUniformLocation): unknown {
    this.record('getUniform', [program, location]);
    if (!this.usable('getUniform', program)) return null;
    if (location.program !== program) return (this.fail('getUniform', ENUMS.INVALID_OPERATION, 'location of another program'), null);
    return program.values.get(location.name) ?? 0; // GL initialises every uniform to zero
  }

  deleteProgram(program: FakeProgram | null): void {
    this.record('deleteProgram', [program]);
    if (!program) return;
    if (program.deleted) this.repeatedDeletes.push({ call: 'deleteProgram', id: program.id });
    program.deleted = true;
  }

  // --- textures ---------------------------------------------------------------------------

  createTexture(): FakeTexture | null {
    this.record('createTexture', []);
    if (this.contextLost) return null;
    const texture = new FakeTexture();
    this.textures.add(texture);
    return texture;
  }

  bindTexture(target: number, texture: FakeTexture | null): void {
    this.record('bindTexture', [target, texture]);
    if (target !== ENUMS.TEXTURE_2D) return this.fail('bindTexture', ENUMS.INVALID_ENUM, `target ${target}`);
    if (texture && !this.usable('bindTexture', texture)) return;
    this.bound = texture;
  }

  texImage2D(target: number, level: number, internalFormat: number, ...rest: unknown[]): void {
    this.record('texImage2D', [target, level, internalFormat, ...rest]);
    const texture = this.boundFor('texImage2D', target);
    if (!texture) return;
    // Two overloads: (…, width, height, border, format, type, pixels) and (…, format, type, source).
    if (rest.length >= 6) {
      const [width, height, , , , pixels] = rest as [number, number, number, number, number, ArrayBufferView | null];
      texture.levels.push({ level, internalFormat, width, height, compressed: false, byteLength: pixels?.byteLength ?? 0 });
    } else {
      const source = rest[2] as { width: number; height: number };
      texture.levels.push({ level, internalFormat, width: source.width, height: source.height, compressed: false, byteLength: 0 });
    }
  }

  compressedTexImage2D(
    target: number,
    level: number,
    internalFormat: number,
    width: number,
    height: number,
    border: number,
    data: ArrayBufferView,
  ): void {
    this.record('compressedTexImage2D', [target, level, internalFormat, width, height, border, data]);
    const texture = this.boundFor('compressedTexImage2D', target);
    if (!texture) return;
    const known = Object.values(EXTENSIONS).some((ext) => Object.values(ext).includes(internalFormat as never));
    if (!known) return this.fail('compressedTexImage2D', ENUMS.INVALID_ENUM, `internal format ${internalFormat}`);
    texture.levels.push({ level, internalFormat, width, height, compressed: true, byteLength: data.byteLength });
  }

  texParameteri(target: number, pname: number, param: number): void {
    this.record('texParameteri', [target, pname, param]);
    this.boundFor('texParameteri', target)?.parameters.set(pname, param);
  }

  generateMipmap(target: number): void {
    this.record('generateMipmap', [target]);
    const texture = this.boundFor('generateMipmap', target);
    if (texture) texture.mipmapsGenerated = true;
  }

  deleteTexture(texture: FakeTexture | null): void {
    this.record('deleteTexture', [texture]);
    if (!texture) return;
    if (texture.deleted) this.repeatedDeletes.push({ call: 'deleteTexture', id: texture.id });
    texture.deleted = true;
    if (this.bound === texture) this.bound = null; // GL unbinds a deleted texture from the current unit
  }

  // --- internals --------------------------------------------------------------------------

  private record(name: string, args: unknown[]): void {
    this.calls.push({ name, args });
  }

  private fail(call: string, error: number, why: string): void {
    this.errors.push({ call, error, why });
  }

  /** WebGL raises INVALID_OPERATION for a deleted object, INVALID_VALUE for one of another kind. */
  private usable(call: string, object: unknown): boolean {
    if (!(object instanceof FakeShader || object instanceof FakeProgram || object instanceof FakeTexture)) {
      this.fail(call, ENUMS.INVALID_VALUE, 'not an object of this context');
      return false;
    }
    if (object.deleted) {
      this.fail(call, ENUMS.INVALID_OPERATION, `object ${object.id} was deleted`);
      return false;
    }
    return true;
  }

  private boundFor(call: string, target: number): FakeTexture | null {
    if (target !== ENUMS.TEXTURE_2D) return (this.fail(call, ENUMS.INVALID_ENUM, `target ${target}`), null);
    if (!this.bound) return (this.fail(call, ENUMS.INVALID_OPERATION, 'no texture bound'), null);
    return this.bound;
  }
}

// The enums are instance properties (set in the constructor), as on a real context; the
// interface only tells TypeScript so, which is what declaration merging is for here.
// eslint-disable-next-line @typescript-eslint/no-unsafe-declaration-merging, @typescript-eslint/no-empty-object-type
export interface FakeGL extends Readonly<typeof ENUMS> {}

/**
 * The fake as the type the code under test asks for. The one cast of this module: FakeGL has
 * only the members those modules call, and its objects (FakeShader, FakeProgram, …) stand in
 * for the browser's opaque WebGL handles, which Node does not have.
 */
export function asWebGL2(fake: FakeGL): WebGL2RenderingContext {
  return fake as unknown as WebGL2RenderingContext;
}

/** The fake's own object behind a handle the code under test returned. */
export function fakeOf<T extends FakeShader | FakeProgram | FakeTexture>(
  handle: WebGLShader | WebGLProgram | WebGLTexture,
  kind: new (...args: never[]) => T,
): T {
  if (!(handle instanceof kind)) throw new Error(`Not a ${kind.name}: this handle did not come from a FakeGL.`);
  return handle;
}

// --- the preprocessor's conditionals ------------------------------------------------------

/** Lines of `source` (1-based numbers) that the preprocessor keeps, directives included when active. */
export function activeSourceLines(source: string): Array<{ line: number; text: string }> {
  const defined = new Set<string>();
  const stack: Array<{ on: boolean; taken: boolean }> = [];
  const on = () => stack.every((level) => level.on);
  const out: Array<{ line: number; text: string }> = [];
  source.split(/\r\n|\r|\n/).forEach((text, index) => {
    const directive = /^\s*#\s*(ifdef|ifndef|if|elif|else|endif|define)\b(.*)$/.exec(text);
    if (!directive) {
      if (on()) out.push({ line: index + 1, text });
      return;
    }
    const [, keyword, rest] = directive;
    const level = stack[stack.length - 1];
    if (keyword === 'ifdef' || keyword === 'ifndef' || keyword === 'if') {
      const value = keyword === 'if' ? evaluateCondition(rest, defined) : defined.has(rest.trim()) === (keyword === 'ifdef');
      stack.push({ on: value, taken: value });
    } else if (keyword === 'elif' && level) {
      level.on = !level.taken && evaluateCondition(rest, defined);
      level.taken ||= level.on;
    } else if (keyword === 'else' && level) {
      level.on = !level.taken;
      level.taken = true;
    } else if (keyword === 'endif') {
      stack.pop();
    } else if (keyword === 'define' && on()) {
      const name = /^\s*(\w+)/.exec(rest)?.[1];
      if (name) defined.add(name);
      out.push({ line: index + 1, text });
    }
  });
  return out;
}

/** `defined(X)`, `defined X`, !, &&, ||, parentheses and integers; anything else counts as true. */
function evaluateCondition(expression: string, defined: ReadonlySet<string>): boolean {
  const tokens =
    expression
      .replace(/\/\/.*$/, '')
      .replace(/defined\s*\(\s*(\w+)\s*\)|defined\s+(\w+)/g, (_, a: string | undefined, b: string | undefined) =>
        defined.has(a ?? b ?? '') ? ' 1 ' : ' 0 ',
      )
      .match(/\d+|&&|\|\||[!()]|\S+/g) ?? [];
  let at = 0;
  let understood = true;
  const or = (): boolean => {
    let value = and();
    while (tokens[at] === '||') {
      at++;
      const right = and();
      value = value || right;
    }
    return value;
  };
  const and = (): boolean => {
    let value = unary();
    while (tokens[at] === '&&') {
      at++;
      const right = unary();
      value = value && right;
    }
    return value;
  };
  const unary = (): boolean => {
    const token = tokens[at++];
    if (token === '!') return !unary();
    if (token === '(') {
      const value = or();
      if (tokens[at++] !== ')') understood = false;
      return value;
    }
    if (token !== undefined && /^\d+$/.test(token)) return Number(token) !== 0;
    understood = false;
    return true;
  };
  const value = or();
  return understood && at === tokens.length ? value : true;
}

function declaredUniforms(source: string): FakeActiveUniform[] {
  const text = activeSourceLines(source)
    .map(({ text }) => text.replace(/\/\/.*$/, ''))
    .join('\n')
    .replace(/\/\*[\s\S]*?\*\//g, ' ');
  const out: FakeActiveUniform[] = [];
  for (const match of text.matchAll(/\buniform\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+([^;]+);/g)) {
    const type = UNIFORM_TYPES[match[1]];
    if (type === undefined) continue; // a uniform block or a struct: nothing here declares one
    for (const declarator of match[2].split(',')) {
      const parts = /^\s*(\w+)\s*(?:\[\s*(\d+)\s*\])?/.exec(declarator);
      if (!parts) continue;
      out.push(parts[2] ? { name: `${parts[1]}[0]`, type, size: Number(parts[2]) } : { name: parts[1], type, size: 1 });
    }
  }
  return out;
}

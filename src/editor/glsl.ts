/**
 * A small GLSL ES 3.00 language for CodeMirror 6 (there is no official one): a stream tokenizer
 * for comments, preprocessor lines, numbers, keywords, types, qualifiers and built-in functions,
 * mapped to CodeMirror's standard highlighting tags.
 */
import { StreamLanguage, type StreamParser } from '@codemirror/language';

const words = (list: string) => new Set(list.split(/\s+/).filter(Boolean));

export const GLSL_KEYWORDS = words(`
  if else for while do switch case default break continue return discard struct true false`);
export const GLSL_TYPES = words(`
  void bool int uint float vec2 vec3 vec4 bvec2 bvec3 bvec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4
  mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4
  sampler2D sampler3D samplerCube sampler2DShadow samplerCubeShadow sampler2DArray sampler2DArrayShadow
  isampler2D isampler3D isamplerCube isampler2DArray usampler2D usampler3D usamplerCube usampler2DArray`);
export const GLSL_QUALIFIERS = words(`
  const in out inout uniform layout centroid flat smooth invariant highp mediump lowp precision`);
export const GLSL_BUILTINS = words(`
  radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log exp2 log2
  sqrt inversesqrt abs sign floor trunc round roundEven ceil fract mod modf min max clamp mix step
  smoothstep isnan isinf floatBitsToInt floatBitsToUint intBitsToFloat uintBitsToFloat packSnorm2x16
  unpackSnorm2x16 packUnorm2x16 unpackUnorm2x16 packHalf2x16 unpackHalf2x16 length distance dot
  cross normalize faceforward reflect refract matrixCompMult outerProduct transpose determinant
  inverse lessThan lessThanEqual greaterThan greaterThanEqual equal notEqual any all not
  textureSize texture textureProj textureLod textureOffset texelFetch texelFetchOffset textureProjOffset
  textureLodOffset textureProjLod textureProjLodOffset textureGrad textureGradOffset textureProjGrad
  textureProjGradOffset dFdx dFdy fwidth
  gl_FragCoord gl_FrontFacing gl_PointCoord gl_FragDepth gl_Position gl_PointSize gl_VertexID gl_InstanceID`);

interface State {
  inBlockComment: boolean;
}

export const glslParser: StreamParser<State> = {
  name: 'glsl',
  startState: () => ({ inBlockComment: false }),
  token(stream, state) {
    if (state.inBlockComment) {
      if (stream.skipTo('*/')) {
        stream.match('*/');
        state.inBlockComment = false;
      } else {
        stream.skipToEnd();
      }
      return 'comment';
    }
    if (stream.eatSpace()) return null;
    if (stream.match('//')) {
      stream.skipToEnd();
      return 'comment';
    }
    if (stream.match('/*')) {
      state.inBlockComment = true;
      return 'comment';
    }
    if (stream.sol() && stream.match(/^\s*#\s*\w*/)) {
      stream.skipToEnd();
      return 'meta';
    }
    if (stream.match(/^(\d+\.\d*|\.\d+|\d+)([eE][+-]?\d+)?[fFuU]?/) || stream.match(/^0[xX][0-9a-fA-F]+[uU]?/)) return 'number';
    if (stream.match(/^[A-Za-z_]\w*/)) {
      const word = stream.current();
      if (GLSL_KEYWORDS.has(word)) return 'keyword';
      if (GLSL_TYPES.has(word)) return 'typeName';
      if (GLSL_QUALIFIERS.has(word)) return 'modifier';
      if (GLSL_BUILTINS.has(word)) return 'variableName.standard';
      return 'variableName';
    }
    if (stream.match(/^[+\-*/%=<>!&|^~?:]+/)) return 'operator';
    if (stream.match(/^[()[\]{}]/)) return 'bracket';
    stream.next();
    return null;
  },
  languageData: { commentTokens: { line: '//', block: { open: '/*', close: '*/' } } },
};

export const glsl = StreamLanguage.define(glslParser);

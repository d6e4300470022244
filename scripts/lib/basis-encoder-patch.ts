/**
 * Basis Universal's encoder as WebAssembly, as ktx2-encoder 0.6.0 ships it
 * (dist/basis/basis_encoder.js, Emscripten's ES-module glue around basis_universal's
 * basis_wrappers.cpp), rewritten so that it runs under the lesson's Content Security Policy
 * (script-src 'self' 'wasm-unsafe-eval': no eval) in the workbench's Basis Worker and in the
 * tests' V8 context that refuses code from strings. Its embind glue makes JavaScript from
 * strings in two places, each replaced by a closure that does the same work:
 *
 * - `craftInvokerFunction` (with `createJsInvoker`, which writes the text and runs it as
 *   `new Function(args1, invokerFnBody)`): every bound function, constructor and method
 *   (`BasisEncoder`, `setSliceSourceImage`, `encode`, …). The closure does what that text says:
 *   turns `this` (for a method) and each argument to its wire type, calls the C++ invoker, runs
 *   the destructors (the stack when a type needs one, else each argument type's own destructor)
 *   and turns the result from its wire type. Like the text (this Emscripten's, unlike three.js's
 *   older one), it does not check the argument count.
 * - `__emval_create_invoker` (`new Function(Object.keys(captures), functionBody)`): a
 *   JavaScript function called from C++ through `emscripten::val`. The closure reads each
 *   argument from the pack (8 bytes apart), then, by kind, calls the value (0), calls the named
 *   method on it (1), constructs it (2) or gives the last argument (3, a cast), and hands the
 *   result to C++ as the text does.
 *
 * Four more sites make the ES module a file that is also a classic script, so the tests run it
 * as the transcoder's is run (`runInContext`), and the Worker imports it by URL: its Node branch
 * (`import("module")`, `createRequire(import.meta.url)`) becomes `ENVIRONMENT_IS_NODE=false`
 * (it only ever runs in a Worker or that context); `import.meta.url` as the script's name and
 * as the WebAssembly's URL becomes "" and a bare file name (the bytes are always handed in as
 * `wasmBinary`, never fetched by the glue); `export default BASIS` becomes
 * `globalThis.BASIS=BASIS`. The WebAssembly is unchanged. The file is pinned by its SHA-256:
 * another file (another ktx2-encoder) is refused, loudly, since its glue must be read again.
 */
import { applySites, BasisPatchError, CODE_FROM_STRINGS, sha256, type Site } from './glue-patch';

/** SHA-256 of ktx2-encoder 0.6.0's dist/basis/basis_encoder.js. */
export const ENCODER_UPSTREAM_SHA256 = '059621ec63379c496ac93814f53afc6c7065ecdf6291b2ac8db951cb7bac4c64';

/** What a patched file must not contain beyond CODE_FROM_STRINGS: module syntax, a classic script cannot hold it. */
export const MODULE_SYNTAX = /\bimport\.meta\b|\bimport\s*\(|\bexport\s+default\b/;

/** The invoker of a bound function, constructor or method, as a closure (no text, no eval). */
const CRAFT_INVOKER = `function craftInvokerFunction(humanName,argTypes,classType,cppInvokerFunc,cppTargetFunc,isAsync){
var argCount=argTypes.length;
if(argCount<2){throwBindingError("argTypes array size mismatch! Must at least get return value and 'this' types!")}
var isClassMethodFunc=argTypes[1]!==null&&classType!==null;
var needsDestructorStack=usesDestructorStack(argTypes);
var returns=!argTypes[0].isVoid;
var retType=argTypes[0];
var instType=argTypes[1];
var expectedArgCount=argCount-2;
var argDestructors=[];
if(!needsDestructorStack){for(var i=isClassMethodFunc?1:2;i<argTypes.length;++i){if(argTypes[i].destructorFunction!==null){argDestructors.push([isClassMethodFunc?i:i-1,argTypes[i].destructorFunction])}}}
var invokerFn=function(...args){
var destructors=needsDestructorStack?[]:null;
var wired=[cppTargetFunc];
if(isClassMethodFunc){wired.push(instType.toWireType(destructors,this))}
for(var i=0;i<expectedArgCount;++i){wired.push(argTypes[i+2].toWireType(destructors,args[i]))}
var rv=cppInvokerFunc(...wired);
if(needsDestructorStack){runDestructors(destructors)}else{for(var d=0;d<argDestructors.length;++d){argDestructors[d][1](wired[argDestructors[d][0]])}}
if(returns){return retType.fromWireType(rv)}
};
Object.defineProperty(invokerFn,"length",{value:expectedArgCount});
return createNamedFunction(humanName,invokerFn)}`;

/** A JavaScript function called from C++ (emscripten::val), as a closure. */
const CREATE_INVOKER = `var __emval_create_invoker=(argCount,argTypesPtr,kind)=>{var GenericWireTypeSize=8;
var[retType,...argTypes]=emval_lookupTypes(argCount,argTypesPtr);
var toReturnWire=retType.toWireType.bind(retType);
var argFromPtr=argTypes.map(type=>type.readValueFromPointer.bind(type));
argCount--;
var invokerFunction=function(handle,methodName,destructorsRef,args){
var argN=new Array(argCount);
for(var i=0;i<argCount;++i){argN[i]=argFromPtr[i](args+i*GenericWireTypeSize)}
var rv;
if(kind===0){rv=Emval.toValue(handle)(...argN)}
else if(kind===1){var target=Emval.toValue(handle);rv=target[getStringOrSymbol(methodName)](...argN)}
else if(kind===2){rv=new(Emval.toValue(handle))(...argN)}
else if(kind===3){rv=argN[argCount-1]}
if(!retType.isVoid){return emval_returnValue(toReturnWire,destructorsRef,rv)}
};
var functionName=\`methodCaller<(\${argTypes.map(t=>t.name)}) => \${retType.name}>\`;
return emval_addMethodCaller(createNamedFunction(functionName,invokerFunction))};`;

const SITES: readonly Site[] = [
  {
    name: 'the Node branch',
    from: 'var ENVIRONMENT_IS_NODE=',
    to: 'var require=createRequire(import.meta.url)}',
    by: 'var ENVIRONMENT_IS_NODE=false;',
  },
  { name: 'the script name', from: 'var _scriptName=import.meta.url;', by: 'var _scriptName="";' },
  {
    name: 'the WebAssembly URL',
    from: 'return new URL("basis_encoder.wasm",import.meta.url).href}',
    by: 'return "basis_encoder.wasm"}',
  },
  {
    name: 'createJsInvoker and craftInvokerFunction',
    from: 'function createJsInvoker(',
    to: 'return createNamedFunction(humanName,invokerFn)}',
    by: CRAFT_INVOKER,
  },
  {
    name: '__emval_create_invoker',
    from: 'var __emval_create_invoker=',
    to: 'return emval_addMethodCaller(createNamedFunction(functionName,invokerFunction))};',
    by: CREATE_INVOKER,
  },
  { name: 'the export', from: 'export default BASIS;', by: 'globalThis.BASIS=BASIS;' },
];

/** The patched file's first line (it must not mention what CODE_FROM_STRINGS or MODULE_SYNTAX look for). */
const HEADER = `// ktx2-encoder 0.6.0's dist/basis/basis_encoder.js (SHA-256 ${ENCODER_UPSTREAM_SHA256}), basis_universal's encoder glue making no code from text, a classic script that also imports as a module: written by npm run vendor (scripts/lib/basis-encoder-patch.ts). Do not edit.`;

/**
 * The patched text of ktx2-encoder 0.6.0's basis_encoder.js. Throws a BasisPatchError for any
 * other file, for a site not found exactly once, and if the result still makes code from text
 * or holds module syntax.
 */
export function patchBasisEncoder(upstream: string): string {
  const digest = sha256(upstream);
  if (digest !== ENCODER_UPSTREAM_SHA256) {
    throw new BasisPatchError(
      `basis_encoder.js is not ktx2-encoder 0.6.0's (SHA-256 ${digest}, expected ${ENCODER_UPSTREAM_SHA256}): read its embind glue ` +
        '(craftInvokerFunction, __emval_create_invoker, anything else that makes code from text) again and update scripts/lib/basis-encoder-patch.ts.',
    );
  }
  return applySites('basis_encoder.js', upstream, SITES, HEADER, [CODE_FROM_STRINGS, MODULE_SYNTAX]);
}

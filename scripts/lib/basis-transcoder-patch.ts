/**
 * three.js's Basis Universal transcoder (three/examples/jsm/libs/basis/basis_transcoder.js,
 * r187), rewritten so that it runs under the lesson's Content Security Policy (script-src
 * 'self' 'wasm-unsafe-eval': no eval). Emscripten's embind glue in that file makes JavaScript
 * from strings in three places, each replaced here by a closure that does the same work:
 *
 * - `craftInvokerFunction` (with `createJsInvoker`, which writes its text, and `newFunc`, which
 *   runs it as `new Function`): every bound function, constructor and method (`KTX2File`,
 *   `transcodeImage`, …) is made at the runtime's start as a function written for its argument
 *   types. The closure does what that text says: checks the argument count, turns `this` (for a
 *   method) and each argument to its wire type, calls the C++ invoker, runs the destructors
 *   (the stack when a type needs one, else each argument type's own destructor, as the text
 *   does) and turns the result from its wire type.
 * - `__emval_get_method_caller`: a JavaScript function or constructor called from C++ through
 *   `emscripten::val`. The closure reads each argument from the argument pack at its offset,
 *   calls `func` with `obj` as `this` (kind 0), constructs it (kind 1) or calls it with the
 *   first argument as `this` (any other kind, as the text's `func.call(arg0, …)` does), and
 *   hands the result to C++ as the text does.
 * - `emval_get_global`'s fallback for engines without `globalThis`
 *   (`Function("return this")()`), never reached in a browser the lesson runs in.
 *
 * This is what Emscripten itself emits when built with -sDYNAMIC_EXECUTION=0 (its
 * src/embind/embind.js and emval.js, `#if DYNAMIC_EXECUTION == 0`), written for this file; the
 * WebAssembly is unchanged. The file is pinned by its SHA-256: another file (a new three.js)
 * is refused, loudly, since its glue must be read again before it is patched.
 */
import { applySites, BasisPatchError, CODE_FROM_STRINGS, sha256, type Site } from './glue-patch';

export { BasisPatchError, CODE_FROM_STRINGS, sha256 } from './glue-patch';

/** SHA-256 of three 0.187.0's examples/jsm/libs/basis/basis_transcoder.js. */
export const UPSTREAM_SHA256 = '8478b5b6d6b74e7d3082b89f6417321d8d1dc0307f2b30d4484bb11b441696a1';

/** The invoker of a bound function, constructor or method, as a closure (no text, no eval). */
const CRAFT_INVOKER = `function craftInvokerFunction(humanName,argTypes,classType,cppInvokerFunc,cppTargetFunc,isAsync){
var argCount=argTypes.length;
if(argCount<2){throwBindingError("argTypes array size mismatch! Must at least get return value and 'this' types!")}
var isClassMethodFunc=argTypes[1]!==null&&classType!==null;
var needsDestructorStack=usesDestructorStack(argTypes);
var returns=argTypes[0].name!=="void";
var expectedArgCount=argCount-2;
var argDestructors=[];
if(!needsDestructorStack){for(var i=isClassMethodFunc?1:2;i<argTypes.length;++i){if(argTypes[i].destructorFunction!==null){argDestructors.push([isClassMethodFunc?i:i-1,argTypes[i].destructorFunction])}}}
var invokerFn=function(...args){
if(args.length!==expectedArgCount){throwBindingError("function "+humanName+" called with "+args.length+" arguments, expected "+expectedArgCount)}
var destructors=needsDestructorStack?[]:null;
var wired=[cppTargetFunc];
if(isClassMethodFunc){wired.push(argTypes[1]["toWireType"](destructors,this))}
for(var i=0;i<expectedArgCount;++i){wired.push(argTypes[i+2]["toWireType"](destructors,args[i]))}
var rv=cppInvokerFunc(...wired);
if(needsDestructorStack){runDestructors(destructors)}else{for(var d=0;d<argDestructors.length;++d){argDestructors[d][1](wired[argDestructors[d][0]])}}
if(returns){return argTypes[0]["fromWireType"](rv)}
};
Object.defineProperty(invokerFn,"length",{value:expectedArgCount});
return createNamedFunction(humanName,invokerFn)}`;

/** A JavaScript function called from C++ (emscripten::val), as a closure. */
const METHOD_CALLER = `var __emval_get_method_caller=(argCount,argTypes,kind)=>{
var types=emval_lookupTypes(argCount,argTypes);
var retType=types.shift();
argCount--;
var invokerFunction=function(obj,func,destructorsRef,args){
var argN=new Array(argCount);
var offset=0;
for(var i=0;i<argCount;++i){argN[i]=types[i].readValueFromPointer(args+offset);offset+=types[i]["argPackAdvance"]}
var rv=kind===1?reflectConstruct(func,argN):kind===0?func.apply(obj,argN):func.apply(argN[0],argN.slice(1));
if(!retType.isVoid){return emval_returnValue(retType,destructorsRef,rv)}
};
var functionName=\`methodCaller<(\${types.map(t=>t.name).join(", ")}) => \${retType.name}>\`;
return emval_addMethodCaller(createNamedFunction(functionName,invokerFunction))};`;

const SITES: readonly Site[] = [
  // Only the two sites below called it; its `constructor instanceof Function` goes with it.
  { name: 'newFunc', from: 'function newFunc(', to: 'return r instanceof Object?r:obj}', by: '' },
  {
    name: 'createJsInvoker and craftInvokerFunction',
    from: 'function createJsInvoker(',
    to: 'return createNamedFunction(humanName,invokerFn)}',
    by: CRAFT_INVOKER,
  },
  {
    name: '__emval_get_method_caller',
    from: 'var __emval_get_method_caller=',
    to: 'return emval_addMethodCaller(createNamedFunction(functionName,invokerFunction))};',
    by: METHOD_CALLER,
  },
  {
    name: 'emval_get_global',
    from: 'var emval_get_global=',
    to: 'return function(){return Function}()("return this")()};',
    by: 'var emval_get_global=()=>globalThis;',
  },
];

/** The patched file's first line (it must not mention what CODE_FROM_STRINGS looks for). */
const HEADER = `// three 0.187.0's examples/jsm/libs/basis/basis_transcoder.js (SHA-256 ${UPSTREAM_SHA256}), its embind glue making no code from text: written by npm run vendor (scripts/lib/basis-transcoder-patch.ts). Do not edit.`;

/**
 * The patched text of three 0.187's basis_transcoder.js. Throws a BasisPatchError for any other
 * file, for a site not found exactly once, and if the result still mentions Function or eval.
 */
export function patchBasisTranscoder(upstream: string): string {
  const digest = sha256(upstream);
  if (digest !== UPSTREAM_SHA256) {
    throw new BasisPatchError(
      `basis_transcoder.js is not three 0.187's (SHA-256 ${digest}, expected ${UPSTREAM_SHA256}): read its embind glue ` +
        '(craftInvokerFunction, __emval_get_method_caller, anything else that makes code from text) again and update scripts/lib/basis-transcoder-patch.ts.',
    );
  }
  return applySites('basis_transcoder.js', upstream, SITES, HEADER, [CODE_FROM_STRINGS]);
}

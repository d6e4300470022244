/**
 * The timing harness's shaders: the one-colour shader of the fixed cost, and the synthetic
 * variant, which is the lab's own fragment shader with its `main` renamed and called from a new
 * `main` that adds a loop of known length (shaders/measure/synthetic_work.glsl).
 */
import constantFragment from '../../shaders/measure/constant.frag?raw';
import syntheticWork from '../../shaders/measure/synthetic_work.glsl?raw';
import type { ShaderFile } from '../shader/lesson-shaders';

export const CONSTANT_FRAGMENT: ShaderFile = { name: 'constant.frag', source: constantFragment };

const MAIN = /\bvoid\s+main\s*\(\s*(?:void\s*)?\)/g;

/**
 * The lab's fragment shader with the synthetic loop after it: every `void main()` of it (one
 * per #if branch) becomes `labMain()`, which the loop's `main` calls first. Throws when the
 * source has no main to wrap.
 */
export function syntheticFragment(lab: ShaderFile): ShaderFile {
  const renamed = lab.source.replace(MAIN, 'void labMain()');
  if (renamed === lab.source) throw new Error(`${lab.name} has no main() for the synthetic variant to wrap.`);
  return { name: `${lab.name} + synthetic_work.glsl`, source: `${renamed}\n${syntheticWork}` };
}

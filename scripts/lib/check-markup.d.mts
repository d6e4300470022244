/** Types of check-markup.mjs: the uses that would turn text into markup or code. */
export const FORBIDDEN: ReadonlyArray<readonly [RegExp, string]>;
/** Every forbidden use under `root`, as "file:line: what". */
export function findMarkupSinks(root: string): string[];

/**
 * `npm run wasm`: compiles the WebAssembly encoders from their AssemblyScript sources (wasm/*.ts,
 * AssemblyScript 0.28 from npm, SIMD on, the stub runtime: they allocate nothing after start) and
 * writes each module's bytes, as base64, into a TypeScript module the encoders import
 * (src/texture/codecs/bc4/bc4-wasm-bytes.ts, bc1/bc1-wasm-bytes.ts), so that the page, its Workers, Node and the CLI all
 * instantiate it the same way, with nothing to fetch. `--check` only says whether the committed
 * modules are what the sources compile to now (tests/unit/texture/codecs/bc4-wasm.test.ts runs it).
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

/**
 * The compiler's API, as far as this uses it. Imported by a name TypeScript does not follow: its
 * own declarations bring AssemblyScript's global types (i32, …), which would change how the whole
 * project type-checks.
 */
interface Asc {
  main(
    argv: string[],
    options: { writeFile(name: string, contents: Uint8Array | string): void },
  ): Promise<{ error: Error | null; stderr: { toString(): string } }>;
}
const COMPILER = 'assemblyscript/asc';
const asc = ((await import(COMPILER)) as { default: Asc }).default;

const root = join(import.meta.dirname, '..');

/** The modules: source, and the TypeScript file that carries its bytes. */
export const WASM_MODULES = [
  { source: 'wasm/bc4.ts', bytes: 'src/texture/codecs/bc4/bc4-wasm-bytes.ts', name: 'BC4_WASM' },
  { source: 'wasm/bc1.ts', bytes: 'src/texture/codecs/bc1/bc1-wasm-bytes.ts', name: 'BC1_WASM' },
] as const;

/**
 * The flags every module is compiled with. `--uncheckedBehavior always`: array reads and writes
 * without the bounds check each would otherwise make (a call, a compare and a branch: 10 % of
 * BC1 `fast`'s time and 15 % of `high`'s, measured with node --no-liftoff on wavy 256²). Every
 * index in wasm/ is bounded by its loop (blocks of 16 texels, 17 prefix sums, the tables' known
 * lengths); a mistake would give other bytes than the TypeScript encoders, which the tests compare
 * byte for byte on every map, instead of an abort.
 */
export const ASC_FLAGS = ['--enable', 'simd', '-O3', '--runtime', 'stub', '--noAssert', '--uncheckedBehavior', 'always'];

export async function compile(source: string): Promise<Uint8Array> {
  let binary: Uint8Array | null = null;
  const { error, stderr } = await asc.main([join(root, source), ...ASC_FLAGS, '--outFile', 'out.wasm'], {
    writeFile: (name: string, contents: Uint8Array | string) => {
      if (name.endsWith('.wasm')) binary = typeof contents === 'string' ? new TextEncoder().encode(contents) : contents;
    },
  });
  if (error) throw new Error(`${source} does not compile: ${error.message}\n${stderr.toString()}`);
  if (!binary) throw new Error(`${source}: the compiler wrote no module.`);
  return binary;
}

export function bytesModule(name: string, source: string, binary: Uint8Array): string {
  return [
    `/** ${source} compiled by \`npm run wasm\` (scripts/build-wasm.ts): do not edit; ${binary.byteLength} bytes. */`,
    `export const ${name} = '${Buffer.from(binary).toString('base64')}';`,
    '',
  ].join('\n');
}

if (process.argv[1] && import.meta.filename === process.argv[1]) {
  const stale: string[] = [];
  for (const { source, bytes, name } of WASM_MODULES) {
    const text = bytesModule(name, source, await compile(source));
    let current = '';
    try {
      current = readFileSync(join(root, bytes), 'utf8');
    } catch {
      // not made yet
    }
    if (current === text) continue;
    stale.push(bytes);
    if (!process.argv.includes('--check')) writeFileSync(join(root, bytes), text);
  }
  if (process.argv.includes('--check')) {
    console.log(
      stale.length ? `${stale.join(', ')}: stale; run npm run wasm.` : 'Every WebAssembly module is what its source compiles to.',
    );
    process.exit(stale.length ? 1 : 0);
  }
  console.log(stale.length ? `wrote ${stale.join(', ')}` : 'nothing changed');
}

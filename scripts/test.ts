/**
 * `npm test`: the markup check, the formatting check, the lint and the type check, then the unit tests (Vitest, in
 * Node), then the browser tests (Playwright, headless Chromium with WebGL2 on SwiftShader), then
 * one closing line over both:
 *   N passed, N failed
 * `--e2e-only` skips the unit tests. Exits non-zero when anything failed or could not run.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { checkMarkup } from './lib/check-markup';
import { CHROMIUM_HELP, findChromium } from './lib/chromium';

const e2eOnly = process.argv.includes('--e2e-only');
const results = 'test-results';
mkdirSync(results, { recursive: true });
let passed = 0;
let failed = 0;
let broken = false;

function run(command: string, args: string[]): number {
  const child = spawnSync(command, args, { stdio: 'inherit', env: process.env });
  return child.status ?? 1;
}

/** What Vitest's JSON reporter writes, as far as this script reads it. */
interface UnitReport {
  numPassedTests: number;
  numFailedTests: number;
}
/** What Playwright's JSON reporter writes, as far as this script reads it. */
interface E2EReport {
  stats?: { expected: number; unexpected: number; flaky?: number };
}

function readJson<T>(path: string): T | null {
  try {
    return JSON.parse(readFileSync(path, 'utf8')) as T;
  } catch {
    return null;
  }
}

if (!checkMarkup('src')) broken = true;

// The formatter's check: the tree as Prettier writes it (.prettierrc.json; `npm run format` fixes it).
if (run('npx', ['prettier', '--check', '--log-level', 'warn', '.']) !== 0) {
  console.error('\nThe formatting check failed: run `npm run format` (npx prettier --write .).');
  broken = true;
}

// typescript-eslint's type-checked rules, import-x/no-cycle and the layers' zones over everything, no warning allowed.
if (run('npx', ['eslint', '--max-warnings', '0', '.']) !== 0) {
  console.error('\nThe lint failed (npx eslint --max-warnings 0 .).');
  broken = true;
}

if (run('npx', ['tsc', '--noEmit', '-p', '.']) !== 0) {
  console.error('\nThe type check failed (npx tsc --noEmit).');
  broken = true;
}

if (!e2eOnly) {
  const unitReport = `${results}/unit.json`;
  rmSync(unitReport, { force: true });
  const status = run('npx', ['vitest', 'run', '--reporter=default', '--reporter=json', `--outputFile.json=${unitReport}`]);
  const report = readJson<UnitReport>(unitReport);
  if (report) {
    passed += report.numPassedTests;
    failed += report.numFailedTests;
  }
  if (!report || (status !== 0 && report.numFailedTests === 0)) broken = true;
}

const chromium = await findChromium();
if (!chromium) {
  console.error(`\n${CHROMIUM_HELP}\n`);
  broken = true;
} else {
  const e2eReport = `${results}/e2e.json`;
  rmSync(e2eReport, { force: true });
  const status = run('npx', ['playwright', 'test']);
  const report = existsSync(e2eReport) ? readJson<E2EReport>(e2eReport) : null;
  if (report?.stats) {
    passed += report.stats.expected + (report.stats.flaky ?? 0);
    failed += report.stats.unexpected;
  }
  if (!report?.stats || (status !== 0 && report.stats.unexpected === 0)) broken = true;
}

console.log(`\n${passed} passed, ${failed} failed`);
process.exit(failed > 0 || broken ? 1 : 0);

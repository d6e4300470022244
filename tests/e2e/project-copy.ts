/**
 * The README's first command, `npm run dev`, run on a copy of this checkout, so that a test may
 * edit the copy's sources (and never the checkout's own) and see what the dev server does with
 * the edit. The copy's node_modules is hard-linked (a second or so, no disk), without Vite's
 * cache, which the copy's dev server makes for itself.
 */
import { spawn } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, readdirSync, rmSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { freePort, untilAnswers } from '../../scripts/lib/preview-server';

const ROOT = resolve(import.meta.dirname, '../..');
/** What the checkout makes or caches; the copy makes its own or needs none. */
const LEFT_OUT = new Set(['.git', 'node_modules', 'dist', 'dist-bench', 'test-results', 'playwright-report', '.cache']);

export interface DevServer {
  url: string;
  /** The copy's root: edit its files to see the dev server follow. */
  root: string;
  /** Everything the dev server printed so far (its errors go to the terminal, not the page). */
  log: () => string;
  /** Ends the dev server and removes the copy. */
  stop: () => Promise<void>;
}

/** `npm run dev` in a fresh copy of the checkout, on a free port; resolves once it answers. */
export async function startDevServer(name = 'dev-server'): Promise<DevServer> {
  const root = join(ROOT, '.cache', name);
  rmSync(root, { recursive: true, force: true });
  mkdirSync(root, { recursive: true });
  for (const entry of readdirSync(ROOT)) {
    if (!LEFT_OUT.has(entry)) cpSync(join(ROOT, entry), join(root, entry), { recursive: true });
  }
  await new Promise<void>((done, fail) => {
    const link = spawn('cp', ['-al', join(ROOT, 'node_modules'), join(root, 'node_modules')], { stdio: 'inherit' });
    link.on('exit', (code) => (code === 0 ? done() : fail(new Error(`cp -al exited ${code}`))));
  });
  rmSync(join(root, 'node_modules', '.vite'), { recursive: true, force: true });
  if (!existsSync(join(root, 'index.html'))) throw new Error(`The copy at ${root} has no index.html.`);

  const port = await freePort();
  let output = '';
  // Its own process group, so that stop() ends npm, Vite and whatever Vite started.
  const child = spawn('npm', ['run', 'dev', '--', '--port', String(port), '--strictPort', '--host', '127.0.0.1'], {
    cwd: root,
    detached: true,
    stdio: ['ignore', 'pipe', 'pipe'],
    env: { ...process.env, FORCE_COLOR: '0' },
  });
  child.stdout.on('data', (chunk: Buffer) => (output += chunk.toString()));
  child.stderr.on('data', (chunk: Buffer) => (output += chunk.toString()));
  const exited = new Promise<void>((done) => child.on('exit', () => done()));
  const stop = async () => {
    try {
      if (child.pid !== undefined) process.kill(-child.pid, 'SIGTERM');
    } catch (error) {
      if ((error as NodeJS.ErrnoException).code !== 'ESRCH') throw error;
    }
    await exited;
    rmSync(root, { recursive: true, force: true });
  };
  const url = `http://127.0.0.1:${port}/`;
  try {
    await untilAnswers(url, 'npm run dev', 60_000, () => child.exitCode !== null);
  } catch (error) {
    await stop();
    throw new Error(`${error instanceof Error ? error.message : String(error)}:\n${output}`, { cause: error });
  }
  return { url, root, log: () => output, stop };
}

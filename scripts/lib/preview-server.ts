/**
 * Builds the site and serves dist/ with `vite preview` on a free local port, for the scripts
 * that drive a browser (screenshot, benchmarks). Returns the URL and a stop function.
 */
import { spawn, spawnSync } from 'node:child_process';
import { createServer, type AddressInfo } from 'node:net';

/** A port no one listens on now, on the loopback address. */
export function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as AddressInfo;
      server.close(() => resolve(port));
    });
    server.on('error', reject);
  });
}

/**
 * Resolves once `url` answers 200, polling every 200 ms; throws after `ms`, or as soon as
 * `gone()` says the server's process has ended.
 */
export async function untilAnswers(url: string, what: string, ms = 60_000, gone: () => boolean = () => false): Promise<void> {
  const deadline = Date.now() + ms;
  for (;;) {
    try {
      if ((await fetch(url)).ok) return;
    } catch {
      // not listening yet
    }
    if (gone()) throw new Error(`${what} ended before it answered at ${url}`);
    if (Date.now() > deadline) throw new Error(`${what} did not answer at ${url} within ${ms / 1000} s`);
    await new Promise((wait) => setTimeout(wait, 200));
  }
}

/** NML_SKIP_BUILD=1 serves the dist/ already there (the browser tests build it once for all). */
export async function startPreview(): Promise<{ url: string; stop: () => void }> {
  if (process.env.NML_SKIP_BUILD !== '1') {
    const build = spawnSync('npx', ['vite', 'build', '--logLevel', 'warn'], { stdio: 'inherit' });
    if (build.status !== 0) throw new Error('vite build failed');
  }
  const port = await freePort();
  // --bypass-lock: Vite allows one preview per project, and the browser tests may hold it.
  const child = spawn('npx', ['vite', 'preview', '--port', String(port), '--strictPort', '--host', '127.0.0.1', '--bypass-lock'], {
    stdio: ['ignore', 'ignore', 'inherit'],
    detached: true,
  });
  const url = `http://127.0.0.1:${port}/`;
  await untilAnswers(url, 'vite preview');
  const stop = () => {
    try {
      if (child.pid !== undefined) process.kill(-child.pid);
    } catch (error) {
      if ((error as NodeJS.ErrnoException).code !== 'ESRCH') throw error; // already gone
    }
  };
  return { url, stop };
}

export const CHROMIUM_ARGS = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--no-first-run',
];

/**
 * A plain static file server for the benchmarks that compare two pages: every page is served the
 * same way (no compression, no cache headers), so neither gets an advantage from its server.
 * `mounts` maps a URL prefix to a folder; the longest matching prefix wins. `onServed(path, bytes)`,
 * if given, is told of each file once it has been sent whole (what a visit downloads).
 */
import { createReadStream, statSync } from 'node:fs';
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize } from 'node:path';

const TYPES: Readonly<Record<string, string>> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
  '.dds': 'application/octet-stream',
  '.ktx2': 'image/ktx2',
  '.wasm': 'application/wasm',
  '.webmanifest': 'application/manifest+json',
  '.map': 'application/json',
};

export function serveStatic(
  mounts: Readonly<Record<string, string>>,
  { onServed }: { onServed?: (path: string, bytes: number) => void } = {},
): Promise<{ url: string; stop: () => void }> {
  const prefixes = Object.keys(mounts).sort((a, b) => b.length - a.length);
  const server = createServer((request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname);
    const prefix = prefixes.find((p) => path.startsWith(p));
    let file = prefix ? join(mounts[prefix], normalize(path.slice(prefix.length)).replace(/^(\.\.[/\\])+/, '')) : null;
    try {
      if (file && statSync(file).isDirectory()) file = join(file, 'index.html');
      if (!file || !statSync(file).isFile()) throw new Error('not a file');
    } catch {
      response.writeHead(404).end();
      return;
    }
    const bytes = statSync(file).size;
    response.writeHead(200, { 'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream', 'Content-Length': bytes });
    if (onServed) response.on('finish', () => onServed(path, bytes));
    createReadStream(file).pipe(response);
  });
  return new Promise((resolve) => {
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as AddressInfo;
      resolve({ url: `http://127.0.0.1:${port}/`, stop: () => server.close() });
    });
  });
}

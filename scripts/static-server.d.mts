/** Types for static-server.mjs (a plain file server; `mounts` maps a URL prefix to a folder). */
export function serveStatic(mounts: Record<string, string>): Promise<{ url: string; stop: () => void }>;

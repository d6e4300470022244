/** Types of preview-server.mjs: the built site served for the scripts that drive a browser. */
export function startPreview(): Promise<{ url: string; stop: () => void }>;
export const CHROMIUM_ARGS: string[];

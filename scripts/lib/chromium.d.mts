/** Types of chromium.mjs: where the browser tests find Chromium. */
export const CHROMIUM_HELP: string;
/** $CHROMIUM_PATH, else Debian's /usr/bin/chromium, else Playwright's own, else null. */
export function findChromium(): Promise<string | null>;

/**
 * Finds a Chromium for the browser tests: $CHROMIUM_PATH, then Debian's /usr/bin/chromium,
 * then a browser Playwright installed itself. Returns null when there is none.
 */
import { existsSync } from 'node:fs';

export const CHROMIUM_HELP = [
  'The browser tests need Chromium, and none was found.',
  'On Debian or Ubuntu:   sudo apt-get update && sudo apt-get install -y chromium',
  'Or point to one:       CHROMIUM_PATH=/path/to/chromium npm test',
].join('\n');

/** $CHROMIUM_PATH, else Debian's /usr/bin/chromium, else Playwright's own, else null. */
export async function findChromium(): Promise<string | null> {
  const candidates = [process.env.CHROMIUM_PATH, '/usr/bin/chromium', '/usr/bin/chromium-browser'];
  for (const path of candidates) if (path && existsSync(path)) return path;
  try {
    const { chromium } = await import('@playwright/test');
    const own = chromium.executablePath();
    if (own && existsSync(own)) return own;
  } catch {
    // Playwright's own browsers are optional.
  }
  return null;
}

/** The browser a script drives, or the way to get one said on stderr and the process ended. */
export async function chromiumOrExit(): Promise<string> {
  const found = await findChromium();
  if (found) return found;
  console.error(CHROMIUM_HELP);
  process.exit(1);
}

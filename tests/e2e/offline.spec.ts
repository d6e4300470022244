/**
 * Offline, without paying for it up front: the first visit keeps what it showed and nothing
 * else; offline, every view opened before works again, and one never opened says it needs the
 * network once; "Make the whole lesson available offline" says its size first, downloads the
 * rest with a progress bar, makes every step work offline, and can be cancelled. The only tests
 * that let the service worker run (playwright.config.ts blocks it elsewhere).
 */
import { readdirSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { isFirstView } from '../../src/offline/first-view';
import { canvasShot, differingFraction, settle } from './helpers';

test.use({ serviceWorkers: 'allow' });
test.setTimeout(180_000);

/** Opens a view and waits for its first frame (the page may have a service worker by then, or not yet). */
async function open(page: Page, query: string): Promise<void> {
  await page.goto(`./${query}`);
  await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
  await settle(page);
}

/** The offline control shows once the service worker controls the page and has kept what the page fetched before it. */
async function offlineReady(page: Page): Promise<void> {
  await expect(page.locator('#offline')).toBeVisible({ timeout: 60_000 });
}

/** Every path held in this origin's Cache Storage, whatever the cache. */
function cachedPaths(page: Page): Promise<string[]> {
  return page.evaluate(async () => {
    const paths: string[] = [];
    for (const name of await caches.keys())
      for (const request of await (await caches.open(name)).keys()) paths.push(new URL(request.url).pathname);
    return paths.sort();
  });
}

/** The files this page fetched (resource timing), as paths. */
function fetchedPaths(page: Page): Promise<string[]> {
  return page.evaluate(() => performance.getEntriesByType('resource').map((entry) => new URL(entry.name).pathname));
}

/** Megabytes of the built site beyond the first view: what the whole-lesson button has to fetch after a visit that fetched nothing else. */
function restOfTheSite(): number {
  const walk = (dir: string): string[] =>
    readdirSync(dir).flatMap((name) => (statSync(join(dir, name)).isDirectory() ? walk(join(dir, name)) : [join(dir, name)]));
  const files = walk('dist')
    .map((path) => relative('dist', path))
    .filter((path) => path !== 'sw.js' && !path.endsWith('.map'))
    // The built-in maps' Basis files are not the lesson's (vite.config.ts, globIgnores): the page never fetches them.
    .filter((path) => !/^assets\/[^/]+-(?:uastc|etc1s)\.ktx2$/.test(path));
  return files.filter((path) => !isFirstView(path)).reduce((sum, path) => sum + statSync(join('dist', path)).size, 0) / 1e6;
}

test('offline, the views opened before work again; a step never opened says it needs the network once', async ({ page, context }) => {
  await open(page, '?step=tbn&lang=en'); // a first visit: no service worker yet while it loads
  await offlineReady(page);
  const fetched = new Set(await fetchedPaths(page));
  // A link that names a map, opened once the service worker is there.
  await open(page, '?step=tbn&map=rock&lang=en');
  const rock = await canvasShot(page);
  for (const path of await fetchedPaths(page)) fetched.add(path);
  // What the visits kept: what they fetched and the first view, nothing else (no other map, no three.js).
  const kept = await cachedPaths(page);
  expect(
    kept.filter((path) => /(wavy-bc|tiles-|rock-|three|-error\.png)/.test(path) && !fetched.has(path)),
    'nothing kept that no view used',
  ).toEqual([]);
  expect(kept).toContain('/assets/tiles-bc1.dds'); // step 4's map, fetched before the service worker was there
  expect(kept).toContain('/assets/rock-bc1.dds');
  await open(page, '?step=tbn&lang=en');
  const tiles = await canvasShot(page);

  await context.setOffline(true);
  await open(page, '?step=tbn&lang=en');
  await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
  expect(differingFraction(tiles, await canvasShot(page))).toBe(0);
  await expect(page.locator('#status')).not.toContainText(/could not|network/i);
  await open(page, '?step=tbn&map=rock&lang=en');
  expect(differingFraction(rock, await canvasShot(page))).toBe(0);

  // Step 6 was never opened on this device: its Z-stripped map never came.
  await page.goto('./?step=z-stripped&lang=en');
  await expect(page.locator('#status')).toContainText(
    '“6. Extra objective: DXT1 against Z-stripped DXT1” needs the network once: it has never been opened on this device',
  );
  await page.goto('./?step=z-stripped&lang=es');
  await expect(page.locator('#status')).toContainText('necesita la red una vez: no se ha abierto nunca en este dispositivo');
});

test('the whole lesson: its size shown first, then downloaded with a progress bar, and every step works offline', async ({
  page,
  context,
}) => {
  await open(page, '?step=colour&lang=en');
  await offlineReady(page);
  const button = page.locator('#offline-all');
  await expect(button).toHaveText(/^Make the whole lesson available offline \(\d+\.\d MB to download\)$/);
  const shown = Number(/\((\d+\.\d) MB/.exec((await button.textContent())!)![1]);
  // Step 1 fetched only the first view: the rest is the whole site beyond it (to the shown decimal).
  expect(Math.abs(shown - restOfTheSite())).toBeLessThanOrEqual(0.05);
  let sawProgress = false;
  const watching = page
    .locator('#offline-progress')
    .waitFor({ state: 'visible' })
    .then(() => (sawProgress = true));
  await button.click();
  await expect(page.locator('#offline-status')).toHaveText(/^The whole lesson is on this device \(\d+\.\d MB\): it works offline\.$/, {
    timeout: 120_000,
  });
  await watching;
  expect(sawProgress).toBe(true);
  await expect(button).toBeHidden();

  await context.setOffline(true);
  await open(page, '?step=z-stripped&lang=en');
  await expect.poll(() => page.evaluate(() => window.normalMapLab!.renderer.isWaiting)).toBe(false);
  await expect(page.locator('#status')).not.toContainText(/could not|network/i);
  // three.js (the sphere) and the error pictures were never used before: they are here now.
  await page.getByLabel('Mesh').selectOption('sphere');
  await page.locator('#fx-errorView').check();
  await expect.poll(() => page.evaluate(() => window.normalMapLab!.renderer.isWaiting)).toBe(false);
  await expect(page.locator('#status')).not.toContainText(/could not|network/i);
});

test('Cancel stops the download: the file on its way is not kept, and the rest is offered again', async ({ page, context }) => {
  await open(page, '?step=colour&lang=en');
  await offlineReady(page);
  const before = await page.locator('#offline-all').textContent();
  // One file of the rest is held on its way, so the download is certainly running when Cancel is pressed.
  let held: () => void = () => {};
  const holding = new Promise<void>((resolve) => (held = resolve));
  await context.route('**/assets/tiles-bc5.dds', async (route) => {
    held();
    await new Promise(() => {}); // never answered: the page has to give up on it
    await route.continue();
  });
  await page.locator('#offline-all').click();
  await holding;
  // The other files go on meanwhile: some have come when Cancel is pressed.
  await expect.poll(() => page.locator('#offline-progress').evaluate((bar: HTMLProgressElement) => bar.value)).toBeGreaterThan(0);
  await page.locator('#offline-cancel').click();
  await expect(page.locator('#offline-status')).toHaveText(/^Download cancelled: \d+\.\d MB still to download\.$/);
  await expect(page.locator('#offline-progress')).toBeHidden();
  await expect(page.locator('#offline-all')).toBeVisible();
  const size = (text: string | null) => Number(/\((\d+\.\d) MB/.exec(text ?? '')?.[1]);
  const after = await page.locator('#offline-all').textContent();
  expect(size(after)).toBeLessThan(size(before)); // part of it came before the Cancel
  expect(size(after)).toBeGreaterThan(0);
  expect(await cachedPaths(page)).not.toContain('/assets/tiles-bc5.dds');
  await context.unrouteAll({ behavior: 'ignoreErrors' });
});

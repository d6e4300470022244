/**
 * The workbench spreads an encode over a pool of Workers: the map's Worker and one helper per
 * core (src/workbench/encoder-client.ts, helperCount). In a real browser: the pool starts, the
 * files it makes are one thread's byte for byte, and Cancel stops every Worker of it.
 */
import { expect, test, type Worker } from '@playwright/test';
import { testMap } from '../../src/assets/test-maps';
import { decodeNormalsRGBA8, encodeNormalsRGBA8 } from '../../src/texture/normals/normal-map';
import { analyseVariant } from '../../src/workbench/analyse';
import { helperCount } from '../../src/workbench/encoder-client';
import { normalMapPng, openLesson } from './helpers';

test.describe('the encoder’s pool of Workers', () => {
  test('a map someone brings is encoded by the map’s Worker and one helper per core, into one thread’s files', async ({ page }) => {
    const started: Worker[] = [];
    page.on('worker', (worker) => void started.push(worker));
    await openLesson(page, '?step=workbench&lang=en');
    expect(started).toHaveLength(0); // nothing is encoded at load: the lesson's maps are shipped
    const cores = await page.evaluate(() => navigator.hardwareConcurrency);
    await page.setInputFiles('#map-file', { name: 'bumps.png', mimeType: 'image/png', buffer: normalMapPng(256) });
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().name), { timeout: 60_000 }).toBe('bumps.png');
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().busy), { timeout: 60_000 }).toBe(false);
    expect(started).toHaveLength(1 + helperCount(cores));
    expect(helperCount(cores)).toBeGreaterThan(0); // a pool, not one Worker: the machine has more than one core
    // The same image, one thread, the whole level as floats, in Node.
    const rgba = encodeNormalsRGBA8(testMap('bumps', 256));
    const source = decodeNormalsRGBA8(rgba, 256, 256, 'rgb');
    for (const format of ['bc1', 'bc1-xy'] as const) {
      const made = await page.evaluate((format) => {
        const variant = window.normalMapLab!.maps().variant(format, 'high')!;
        return { dds: Array.from(variant.dds), picture: Array.from(variant.errorImage), mean: variant.stats.mean };
      }, format);
      const one = analyseVariant(source, format, { quality: 'high' });
      expect(Buffer.from(made.dds).equals(Buffer.from(one.dds)), `${format}: the DDS file`).toBe(true);
      expect(Buffer.from(made.picture).equals(Buffer.from(one.errorImage)), `${format}: the error picture`).toBe(true);
      expect(made.mean).toBeCloseTo(one.stats.mean, 9); // summed by band, then added
    }
  });

  test('Cancel during an encode stops every Worker of the pool; the page keeps its maps', async ({ page }) => {
    const started: Worker[] = [];
    const closed = new Set<Worker>();
    page.on('worker', (worker) => {
      started.push(worker);
      worker.on('close', () => closed.add(worker));
    });
    await openLesson(page, '?step=workbench&lang=en');
    await page.setInputFiles('#map-file', { name: 'big.png', mimeType: 'image/png', buffer: normalMapPng(1024, 'grazing') });
    // Some progress first: the helpers are encoding bands.
    await expect
      .poll(() => page.locator('#progress').evaluate((p: HTMLProgressElement) => p.hasAttribute('value') && p.value > 0), {
        timeout: 60_000,
      })
      .toBe(true);
    const cores = await page.evaluate(() => navigator.hardwareConcurrency);
    expect(started).toHaveLength(1 + helperCount(cores));
    await page.locator('#cancel').click();
    await expect(page.locator('#work')).toBeHidden();
    await expect.poll(() => closed.size, { timeout: 10_000 }).toBe(started.length);
    expect(await page.evaluate(() => window.normalMapLab!.maps().name)).toBe('wavy');
  });
});

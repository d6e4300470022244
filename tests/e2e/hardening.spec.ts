/**
 * Nothing lost, nobody in: the Content Security Policy, markup in user-controlled text, GL
 * context loss at awkward moments, a Worker that dies, storage that is full. The page with the
 * network gone has its own file (offline.spec.ts), and so has accessibility (a11y.spec.ts).
 */
import { expect, test, type Page } from '@playwright/test';
import { CSP_HEADER, CSP_META } from '../../scripts/lib/csp.mjs';
import {
  canvasShot,
  currentShader,
  differingFraction,
  frames,
  glError,
  nextFrame,
  normalMapPng,
  openEditor,
  openLesson,
  setEditorText,
  settle,
} from './helpers';

type Probe = { violations: string[]; live: Record<string, number>; workers: Worker[] };
const probe = (page: Page) => page.evaluate(() => (window as unknown as { probe: Probe }).probe);

/**
 * Before the page runs: collects CSP violations, counts live GL objects per kind (create minus
 * delete, back to zero when the context is lost, since the objects die with it), and keeps a
 * handle on every Worker the page starts.
 */
async function instrument(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const state: Probe = { violations: [], live: {}, workers: [] };
    (window as unknown as { probe: Probe }).probe = state;
    document.addEventListener('securitypolicyviolation', (event) =>
      state.violations.push(`${event.effectiveDirective} ${event.blockedURI}`),
    );
    const kinds = ['Buffer', 'Texture', 'Program', 'Shader', 'VertexArray', 'Framebuffer', 'Renderbuffer', 'Query', 'Sampler'];
    const prototype = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
    for (const kind of kinds) {
      const create = prototype[`create${kind}`];
      const remove = prototype[`delete${kind}`];
      prototype[`create${kind}`] = function (this: WebGL2RenderingContext, ...args: unknown[]) {
        const made = create.apply(this, args);
        if (made) state.live[kind] = (state.live[kind] ?? 0) + 1;
        return made;
      };
      prototype[`delete${kind}`] = function (this: WebGL2RenderingContext, object: unknown) {
        if (object && !this.isContextLost()) state.live[kind] = (state.live[kind] ?? 0) - 1;
        return remove.call(this, object);
      };
    }
    document.addEventListener(
      'webglcontextlost',
      () => {
        for (const kind of Object.keys(state.live)) state.live[kind] = 0;
      },
      true,
    );
    const Original = window.Worker;
    window.Worker = class extends Original {
      constructor(url: string | URL, options?: WorkerOptions) {
        super(url, options);
        state.workers.push(this);
      }
    };
  });
}

/** Loses the context, restores it after `ms`, and waits until the lab has restored `count` times. */
async function loseAndRestore(page: Page, count: number, ms = 100): Promise<void> {
  await page.evaluate((ms) => {
    const lose = window.normalMapLab!.renderer.gl.getExtension('WEBGL_lose_context')!;
    lose.loseContext();
    setTimeout(() => lose.restoreContext(), ms);
  }, ms);
  await page.waitForFunction((n) => window.normalMapLab!.renderer.stats.contextRestores === n, count);
}

test.describe('the Content Security Policy', () => {
  test('the built page and the preview server both carry it: no inline script, no eval', async ({ page }) => {
    const response = await page.goto('./?step=workbench');
    expect(response!.headers()['content-security-policy']).toBe(CSP_HEADER);
    expect(await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content')).toBe(CSP_META);
    for (const policy of [CSP_HEADER, CSP_META] as string[]) {
      const scripts = policy
        .split(';')
        .map((d) => d.trim())
        .find((d) => d.startsWith('script-src'))!;
      expect(scripts).not.toMatch(/'unsafe-eval'|'unsafe-inline'|\*|data:|blob:/);
      expect(policy).toMatch(/object-src 'none'/);
    }
  });

  test('the lesson’s own work raises no violation; injected script and event handlers are refused', async ({ page }) => {
    test.setTimeout(120_000);
    await instrument(page);
    await openEditor(page);
    // The Worker (a map of one's own), three.js's chunk (the sphere), WebAssembly (MikkTSpace in the comparison).
    await page.setInputFiles('#map-file', { name: 'bumps.png', mimeType: 'image/png', buffer: normalMapPng(64) });
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().name), { timeout: 60_000 }).toBe('bumps.png');
    await page.getByLabel('Mesh').selectOption('sphere');
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.renderer.isWaiting)).toBe(false);
    await page.evaluate(() => window.normalMapLab!.compareWithThree());
    expect((await probe(page)).violations).toEqual([]);

    const ran = await page.evaluate(async () => {
      const script = document.createElement('script');
      script.textContent = 'window.inlineRan = true';
      document.body.append(script);
      await new Promise((resolve) => setTimeout(resolve, 100));
      return (window as unknown as { inlineRan?: boolean }).inlineRan === true;
    });
    expect(ran).toBe(false);
    // The classic injection: an event-handler attribute. (eval itself cannot be tried from here:
    // what Playwright evaluates runs through DevTools, which the policy does not govern.)
    const handled = await page.evaluate(async () => {
      const image = document.createElement('img');
      image.setAttribute('onerror', 'window.handlerRan = true');
      image.src = 'missing.png';
      document.body.append(image);
      await new Promise((resolve) => setTimeout(resolve, 300));
      image.remove();
      return (window as unknown as { handlerRan?: boolean }).handlerRan === true;
    });
    expect(handled).toBe(false);
    const violations = (await probe(page)).violations;
    expect(violations.some((v) => v.startsWith('script-src-elem'))).toBe(true);
    expect(violations.some((v) => v.startsWith('script-src-attr'))).toBe(true);
  });
});

test.describe('user-controlled text stays text', () => {
  test('a shader whose error log carries markup shows it as text, and nothing runs', async ({ page }) => {
    await openEditor(page);
    const hostile = '<img src=x onerror=window.pwned=1>';
    await setEditorText(page, `#error ${hostile}\n${await currentShader(page)}`);
    await expect(page.locator('#compile-status')).toHaveText(/\d+ errors?/);
    await expect.poll(() => page.evaluate((text) => document.body.textContent.includes(text), hostile)).toBe(true);
    expect(await page.locator('img[src="x"]').count()).toBe(0);
    expect(await page.evaluate(() => (window as unknown as { pwned?: number }).pwned)).toBeUndefined();
  });
});

test.describe('faults', () => {
  test('the context lost during a compile comes back with the same image, the edit and the view', async ({ page }) => {
    await instrument(page);
    await openEditor(page);
    await page.locator('#view').focus();
    await page.keyboard.press('ArrowLeft'); // a view of the student's own
    await settle(page);
    const view = await page.evaluate(() => window.normalMapLab!.scene().view);
    const before = await canvasShot(page);
    await setEditorText(page, `${await currentShader(page)}\n// my note, not yet compiled`);
    const edited = await currentShader(page);
    expect(edited).toContain('// my note, not yet compiled');
    // Lost inside the compile's 150 ms pause: the compile lands on a lost context.
    await loseAndRestore(page, 1, 400);
    await settle(page);
    expect(await currentShader(page)).toBe(edited);
    expect(await page.evaluate(() => window.normalMapLab!.scene().view)).toEqual(view);
    await expect(page.locator('#compile-status')).toHaveText(/compiled in \d+ ms/);
    // The same picture: a recompiled program may round one edge pixel differently (measured: 1 of 50 000).
    expect(differingFraction(before, await canvasShot(page))).toBeLessThan(0.0005);
    expect(await glError(page)).toBe(0);
    // The edit was saved before anything could go wrong.
    expect(await page.evaluate(() => JSON.stringify(localStorage))).toContain('my note, not yet compiled');
  });

  test('the context lost during an encode: the encode finishes and its map is drawn', async ({ page }) => {
    test.setTimeout(120_000);
    await openLesson(page, '?step=workbench');
    const wavy = await canvasShot(page);
    await page.setInputFiles('#map-file', { name: 'bumps.png', mimeType: 'image/png', buffer: normalMapPng(512) });
    await expect(page.locator('#work')).toBeVisible({ timeout: 30_000 });
    await loseAndRestore(page, 1);
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().name), { timeout: 90_000 }).toBe('bumps.png');
    await settle(page);
    expect(differingFraction(wavy, await canvasShot(page))).toBeGreaterThan(0.05);
    await expect(page.locator('#status')).not.toContainText('context was lost');
    expect(await glError(page)).toBe(0);
  });

  test('twenty losses and restores in a row leak no GL object and give the same image', async ({ page }) => {
    test.setTimeout(120_000);
    await instrument(page);
    await openLesson(page, '?step=workbench');
    const original = await canvasShot(page);
    const counts: string[] = [];
    for (let cycle = 1; cycle <= 20; cycle++) {
      await loseAndRestore(page, cycle, 20);
      await settle(page, 200);
      counts.push(JSON.stringify((await probe(page)).live));
    }
    const first = JSON.parse(counts[0]) as Record<string, number>;
    expect(first.Texture).toBeGreaterThan(0);
    expect(first.Program).toBeGreaterThan(0);
    // Every cycle rebuilds exactly what the first did: nothing piles up.
    expect(new Set(counts).size).toBe(1);
    const after = await canvasShot(page);
    expect(differingFraction(original, after)).toBe(0);
    expect(await glError(page)).toBe(0);
  });

  test('a Worker that dies mid-encode gives a message; the page stays usable and the next map encodes', async ({ page }) => {
    test.setTimeout(120_000);
    await instrument(page);
    await openLesson(page, '?step=workbench');
    await page.getByLabel('Encoder effort').selectOption('high');
    await page.setInputFiles('#map-file', { name: 'big.png', mimeType: 'image/png', buffer: normalMapPng(1024, 'grazing') });
    await expect
      .poll(() => page.locator('#progress').evaluate((p: HTMLProgressElement) => p.value), { timeout: 30_000 })
      .toBeGreaterThan(0);
    // As the browser reports a crashed Worker: it stops, and an error event reaches its owner.
    await page.evaluate(() => {
      const worker = (window as unknown as { probe: Probe }).probe.workers.at(-1)!;
      worker.terminate();
      worker.dispatchEvent(new ErrorEvent('error', { message: 'out of memory' }));
    });
    await expect(page.locator('#work-messages')).toContainText('stopped unexpectedly');
    expect(await page.evaluate(() => window.normalMapLab!.maps().name)).toBe('wavy');
    const frame = await frames(page);
    await page.locator('#view').focus();
    await page.keyboard.press('ArrowLeft');
    await nextFrame(page, frame);
    await page.setInputFiles('#map-file', { name: 'bumps.png', mimeType: 'image/png', buffer: normalMapPng(64) });
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().name), { timeout: 60_000 }).toBe('bumps.png');
  });

  test('with storage full the editor works and says it cannot save', async ({ page }) => {
    await page.addInitScript(() => {
      Storage.prototype.setItem = () => {
        throw new DOMException('full', 'QuotaExceededError');
      };
    });
    await openEditor(page);
    const frame = await frames(page);
    await setEditorText(
      page,
      (await currentShader(page)).replace('float diffuse = max(dot(N, u_lightDirection), 0.0);', 'float diffuse = 0.25;'),
    );
    await nextFrame(page, frame);
    await expect(page.locator('#editor-messages')).toContainText(/edits are not saved/);
    await expect(page.locator('#compile-status')).toHaveText(/compiled in \d+ ms/);
  });
});

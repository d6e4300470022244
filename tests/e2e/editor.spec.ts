/**
 * The live GLSL editor: errors show on their lines while the last good image stays, edits change
 * the picture, the text survives a reload and travels in a share link, and every step's shader
 * builds.
 */
import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import '../../src/i18n/sections';
import { shaderText } from '../../src/lesson/shader-text';
import {
  canvasShot,
  currentShader,
  differingFraction,
  erroredLines,
  frames,
  nextFrame,
  openEditor,
  setEditorText,
  settle,
} from './helpers';

test.describe('the live GLSL editor', () => {
  test('a syntax error shows on its line, the last good image stays, and fixing it brings the image back', async ({ page }) => {
    await openEditor(page);
    const good = await canvasShot(page);
    const original = await currentShader(page);
    const lines = original.split('\n');
    const target = lines.findIndex((l) => l.includes('vec3 T = normalize(v_tangent);'));
    lines[target] = lines[target].replace('v_tangent', 'v_tangnet');
    await setEditorText(page, lines.join('\n'));
    await expect(page.locator('#compile-status')).toHaveText(/\d+ errors?/);
    await expect.poll(() => erroredLines(page)).toContain(target + 1);
    await settle(page);
    expect(differingFraction(good, await canvasShot(page))).toBe(0);
    const before = await frames(page);
    await setEditorText(page, original);
    await expect(page.locator('#compile-status')).toHaveText(/compiled in \d+ ms/);
    await settle(page);
    expect(await frames(page)).toBeGreaterThan(before);
    expect(differingFraction(good, await canvasShot(page))).toBe(0);
  });

  test('two errors on two lines both show', async ({ page }) => {
    await openEditor(page);
    const lines = (await currentShader(page)).split('\n');
    const a = lines.findIndex((l) => l.includes('vec3 albedo ='));
    const b = lines.findIndex((l) => l.includes('float diffuse ='));
    lines[a] = '  vec3 albedo = undefinedThing;';
    lines[b] = '  float diffuse = alsoUndefined;';
    await setEditorText(page, lines.join('\n'));
    await expect(page.locator('#compile-status')).toHaveText(/\d+ errors/);
    await expect.poll(() => erroredLines(page)).toEqual(expect.arrayContaining([a + 1, b + 1]));
  });

  test('an edit that compiles changes the image', async ({ page }) => {
    await openEditor(page);
    const before = await canvasShot(page);
    const frame = await frames(page);
    await setEditorText(
      page,
      (await currentShader(page)).replace('float diffuse = max(dot(N, u_lightDirection), 0.0);', 'float diffuse = 1.0;'),
    );
    await nextFrame(page, frame);
    expect(differingFraction(before, await canvasShot(page))).toBeGreaterThan(0.05);
  });

  test('Ctrl+Enter compiles at once, without waiting for a pause in typing', async ({ page }) => {
    await openEditor(page);
    await page.evaluate(() => (window.normalMapLab!.lesson.compileDelayMs = 600_000));
    const frame = await frames(page);
    await setEditorText(page, (await currentShader(page)).replace('u_ambient + (1.0 - u_ambient) * diffuse', 'diffuse'));
    await page.waitForTimeout(500);
    expect(await frames(page)).toBe(frame); // saved, not compiled: the pause has not ended
    await page.keyboard.press('ControlOrMeta+Enter');
    await nextFrame(page, frame);
    await expect(page.locator('#compile-status')).toHaveText(/compiled in \d+ ms/);
  });

  test('reload brings the edited text back; Reset step restores the original, and undo undoes it', async ({ page }) => {
    await openEditor(page);
    const original = await currentShader(page);
    const edited = `${original}\n// my own note\n`;
    await setEditorText(page, edited);
    await page.reload();
    await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
    expect(await currentShader(page)).toBe(edited);
    await expect(page.locator('.cm-content')).toContainText('my own note');
    await page.getByRole('button', { name: 'Reset step' }).click();
    expect(await currentShader(page)).toBe(original);
    await page.locator('.cm-content').click();
    await page.keyboard.press('ControlOrMeta+z');
    await expect.poll(() => currentShader(page)).toBe(edited);
  });

  test('a share link restores the text in a fresh browser', async ({ page, browser }) => {
    await openEditor(page);
    const edited = (await currentShader(page)).replace(
      'float diffuse = max(dot(N, u_lightDirection), 0.0);',
      'float diffuse = 0.5; // shared',
    );
    await setEditorText(page, edited);
    await page.getByRole('button', { name: 'Share' }).click();
    await expect.poll(() => new URL(page.url()).hash).toMatch(/^#src=[\w-]+$/);
    const context = await browser.newContext();
    const fresh = await context.newPage();
    await fresh.goto(page.url());
    await fresh.waitForFunction(() => window.normalMapLab?.editorReady === true);
    expect(await fresh.evaluate(() => window.normalMapLab!.lesson.currentText())).toBe(edited);
    await context.close();
  });

  for (const [what, hash] of [
    ['garbage', '#src=%%%not-base64%%%'],
    ['oversized', `#src=${'A'.repeat(20_000)}`],
    ['not deflate', '#src=aGVsbG8gd29ybGQ'],
  ] as const) {
    test(`a ${what} share link gives a message and the step's own shader`, async ({ page }) => {
      await openEditor(page, `?step=tbn&lang=en${hash}`);
      await expect(page.locator('#editor-messages')).toContainText('The step’s own shader is shown');
      expect(await currentShader(page)).toBe(shaderText(readFileSync('shaders/steps/4-tbn.frag', 'utf8'), 'en'));
    });
  }

  test('warns about a uniform the app sets that the shader no longer declares', async ({ page }) => {
    await openEditor(page);
    await setEditorText(
      page,
      (await currentShader(page))
        .replace('uniform sampler2D tex_diffuse;', 'uniform sampler2D tex_image;')
        .replace('texture(tex_diffuse,', 'texture(tex_image,'),
    );
    await expect(page.locator('#editor-messages li.warning')).toContainText('does not declare "tex_diffuse"');
  });

  test('warns about two samplers on one texture unit', async ({ page }) => {
    await openEditor(page);
    const shader = (await currentShader(page))
      .replace('uniform sampler2D tex_normals;', 'uniform sampler2D tex_normals;\nuniform sampler2D tex_extra;')
      .replace(
        'vec3 albedo = texture(tex_diffuse, v_uv).rgb;',
        'vec3 albedo = texture(tex_diffuse, v_uv).rgb * texture(tex_extra, v_uv).r;',
      );
    await setEditorText(page, shader);
    await expect(page.locator('#editor-messages li.warning')).toContainText('"tex_diffuse" and "tex_extra" both read texture unit 0');
  });

  test('a shader that ignores its inputs is fine: no warning', async ({ page }) => {
    await openEditor(page);
    const shader = (await currentShader(page)).replace(
      /void main\(\) \{[\s\S]*\}\s*$/,
      'void main() {\n  fragColor = vec4(1.0, 0.5, 0.0, 1.0);\n}\n',
    );
    const frame = await frames(page);
    await setEditorText(page, shader);
    await nextFrame(page, frame);
    await expect(page.locator('#compile-status')).toHaveText(/compiled in/);
    await expect(page.locator('#editor-messages li.warning')).toHaveCount(0);
  });

  test('with storage disabled the editor works and says it cannot save', async ({ page }) => {
    await page.addInitScript(() => {
      Object.defineProperty(window, 'localStorage', {
        get() {
          throw new DOMException('denied', 'SecurityError');
        },
      });
    });
    await openEditor(page);
    const frame = await frames(page);
    await setEditorText(
      page,
      (await currentShader(page)).replace('float diffuse = max(dot(N, u_lightDirection), 0.0);', 'float diffuse = 0.25;'),
    );
    await nextFrame(page, frame);
    await expect(page.locator('#editor-messages')).toContainText('your edits are not saved');
  });
});

test.describe('the lesson’s steps', () => {
  test('every step’s shader compiles without error and renders something different from the step before', async ({ page }) => {
    test.setTimeout(120_000);
    await openEditor(page, '?step=colour&lang=en');
    let previous = await canvasShot(page);
    // The guided path; the free lab after it draws what step 6 draws, with the lesson's full shader.
    const steps = (
      await page.locator('#steps button').evaluateAll((buttons) => buttons.map((b) => (b as HTMLElement).dataset.step!))
    ).filter((id) => id !== 'workbench');
    expect(steps).toEqual(['colour', 'diffuse', 'no-tbn', 'tbn', 'normalize', 'z-stripped']);
    for (const id of steps.slice(1)) {
      const frame = await frames(page);
      await page.locator(`#steps button[data-step="${id}"]`).click();
      await nextFrame(page, frame);
      await expect(page.locator('#compile-status')).not.toHaveText(/error/);
      expect(await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.error)).toBeNull();
      const shot = await canvasShot(page);
      // Any change of colour counts (threshold 0): normalising changes brightness by a few levels.
      expect(differingFraction(previous, shot, 0), `step ${id} looks like the one before`).toBeGreaterThan(0.01);
      previous = shot;
    }
  });

  test('"show me the mistake" changes the picture on the steps that teach one, and the course slip warns', async ({ page }) => {
    await openEditor(page, '?step=tbn&lang=en');
    const right = await canvasShot(page);
    const frame = await frames(page);
    await page.locator('#fx-mistake').check();
    await nextFrame(page, frame);
    expect(differingFraction(right, await canvasShot(page))).toBeGreaterThan(0.02);
    await page.locator('#steps button[data-step="colour"]').click();
    await page.locator('#fx-mistake').check();
    await expect(page.locator('#editor-messages li.warning')).toContainText('"tex_diffuse"');
  });

  test('the language switch changes the text, and step and language live in the URL', async ({ page }) => {
    await openEditor(page, '?step=tbn&lang=en');
    await expect(page.locator('#step-title')).toHaveText('4. TBN: from tangent space to world space');
    await page.getByLabel('Language').selectOption('es');
    await expect(page.locator('#step-title')).toHaveText('4. TBN: del espacio tangente al de mundo');
    await expect(page.getByRole('button', { name: 'Restaurar el paso' })).toBeVisible();
    await expect.poll(() => new URL(page.url()).searchParams.get('lang')).toBe('es');
    expect(new URL(page.url()).searchParams.get('step')).toBe('tbn');
  });

  test('the default language follows the browser', async ({ browser }) => {
    const context = await browser.newContext({ locale: 'es-ES' });
    const page = await context.newPage();
    await page.goto('./?step=colour');
    await expect(page.locator('#step-title')).toHaveText('1. El texel de color');
    await context.close();
  });
});

/**
 * The lesson's shaders in the student's language, in a real browser (WebGL2 on SwiftShader):
 * - with `lang=es` a starter and a worked example open with their comments in Spanish;
 * - the Spanish and the English text of every starter, worked example and the Free lab's shader,
 *   each compiled from its own text (each saved as the student's text, on a page of its own, so
 *   that neither reuses the other's program), link programs with the same active uniforms and
 *   draw the same picture, byte for byte (tolerance 0: same code, same GPU);
 * - switching the language brings an untouched text in the new language, keeps an edited one as
 *   it is, and says so; "Reset step" gives the text of the page's language.
 * The expected texts are the shader files assembled in each language (src/lesson/shader-text.ts),
 * read here in Node.
 */
import { expect, test, type Browser, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import type { Language } from '../../src/i18n/i18n';
import '../../src/i18n/sections';
import { shaderText } from '../../src/lesson/shader-text';
import { shaderCode } from '../../src/shader/shader-comments';
import { canvasShot, currentShader, openEditor, setEditorText, settle, STEP_SHADER_FILES as FILES } from './helpers';

interface Text {
  step: string;
  mode: 'exercise' | 'solution';
  /** The file, a template: code, a marker per comment line. */
  template: string;
  /** Where the page saves the student's text (src/exercise/starters.ts, `storageKey`). */
  storageKey: string;
}

const TEXTS: Text[] = [
  ...Object.entries(FILES).flatMap(([step, file]): Text[] => [
    { step, mode: 'exercise', template: readFileSync(`shaders/exercise/${file}`, 'utf8'), storageKey: `${step}:exercise` },
    { step, mode: 'solution', template: readFileSync(`shaders/steps/${file}`, 'utf8'), storageKey: step },
  ]),
  { step: 'workbench', mode: 'solution', template: readFileSync('shaders/cube.frag', 'utf8'), storageKey: 'workbench' },
];

const urlOf = (text: Text, lang: Language) => `?step=${text.step}${text.mode === 'exercise' ? '&mode=exercise' : ''}&lang=${lang}`;

interface Drawn {
  /** Each program a frame drew with, in draw order: its active uniforms, sorted. */
  programs: string[][];
  /** The fragment shaders compiled since the page opened. */
  fragmentSources: string[];
}

/**
 * Records, from before the page's first script, every fragment shader's source handed to GL and,
 * for the frame asked for, the program each draw call used.
 */
async function recordGl(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const proto = WebGL2RenderingContext.prototype;
    const sources: string[] = [];
    const programs: WebGLProgram[] = [];
    const record = { sources, programs, on: false };
    (window as unknown as { glRecord: typeof record }).glRecord = record;
    const shaderSource = proto.shaderSource;
    proto.shaderSource = function (this: WebGL2RenderingContext, shader: WebGLShader, source: string) {
      if (this.getShaderParameter(shader, this.SHADER_TYPE) === this.FRAGMENT_SHADER) sources.push(source);
      shaderSource.call(this, shader, source);
    };
    const drawElements = proto.drawElements;
    proto.drawElements = function (this: WebGL2RenderingContext, ...args: Parameters<WebGL2RenderingContext['drawElements']>) {
      if (record.on) programs.push(this.getParameter(this.CURRENT_PROGRAM) as WebGLProgram);
      drawElements.apply(this, args);
    };
  });
}

/** The programs of one frame drawn now, and the fragment sources compiled so far. */
async function drawn(page: Page): Promise<Drawn> {
  await page.evaluate(() => {
    (window as unknown as { glRecord: { on: boolean; programs: unknown[] } }).glRecord.programs.length = 0;
    (window as unknown as { glRecord: { on: boolean } }).glRecord.on = true;
    window.normalMapLab!.renderer.requestFrame();
  });
  await page.waitForFunction(() => (window as unknown as { glRecord: { programs: unknown[] } }).glRecord.programs.length > 0);
  await settle(page);
  return page.evaluate(() => {
    const record = (window as unknown as { glRecord: { on: boolean; programs: WebGLProgram[]; sources: string[] } }).glRecord;
    record.on = false;
    const gl = window.normalMapLab!.renderer.gl;
    const programs = record.programs.map((program) => {
      const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
      const uniforms: string[] = [];
      for (let i = 0; i < count; i++) {
        const info = gl.getActiveUniform(program, i)!;
        uniforms.push(`${info.name}:${info.type}:${info.size}`);
      }
      return uniforms.sort();
    });
    return { programs, fragmentSources: [...record.sources] };
  });
}

/**
 * A fresh page in `lang` with every text saved as the student's own, in that language, opened on
 * the first: walking the texts from there compiles each one from its own text (programs are
 * keyed on code, and every text's code is its own).
 */
async function openWithAllSaved(browser: Browser, lang: Language): Promise<{ page: Page; close: () => Promise<void> }> {
  const context = await browser.newContext({ viewport: { width: 1100, height: 800 }, deviceScaleFactor: 1 });
  const saved = TEXTS.map((text) => [`normal-map-lab:step:${text.storageKey}`, shaderText(text.template, lang)] as const);
  await context.addInitScript((entries) => {
    if (!sessionStorage.getItem('seeded')) {
      for (const [key, value] of entries) localStorage.setItem(key, JSON.stringify({ version: 1, text: value }));
      sessionStorage.setItem('seeded', '1');
    }
  }, saved);
  const page = await context.newPage();
  await recordGl(page);
  await openEditor(page, urlOf(TEXTS[0], lang));
  return { page, close: () => context.close() };
}

/** Shows `text` on the open page as a student would (its mode, then its step's button) and waits until it is compiled. */
async function show(page: Page, text: Text, source: string, before: number): Promise<void> {
  // The mode first (on the step shown, whose texts are built already), then the step: only this text is new to the page.
  const mode = page.locator(`#exercise-mode-${text.mode}`);
  if (await mode.isVisible()) await mode.check();
  const step = await page.evaluate(() => window.normalMapLab!.lesson.currentStep().id);
  if (step !== text.step) await page.locator(`#steps button[data-step="${text.step}"]`).click();
  await expect.poll(() => currentShader(page)).toBe(source);
  const heading = source.split('\n')[0];
  await expect
    .poll(
      () =>
        page.evaluate(
          ([from, line]) =>
            (window as unknown as { glRecord: { sources: string[] } }).glRecord.sources
              .slice(from)
              .some((compiled) => compiled.includes(line)),
          [before, heading] as const,
        ),
      { message: `${text.step} (${text.mode}) is compiled from its own text` },
    )
    .toBe(true);
  await settle(page);
}

test.describe('the shaders in the student’s language', () => {
  test('with lang=es a starter and a worked example open with Spanish comments, and none in English', async ({ page }) => {
    await openEditor(page, '?step=tbn&mode=exercise&lang=es');
    const starter = TEXTS.find((t) => t.step === 'tbn' && t.mode === 'exercise')!;
    expect(await currentShader(page)).toBe(shaderText(starter.template, 'es'));
    await expect(page.locator('.cm-content')).toContainText('TODO: N y T llegan del vértice en espacio de mundo');
    await expect(page.locator('.cm-content')).not.toContainText('arrive from the vertex');

    await page.getByRole('radio', { name: 'Ejemplo resuelto' }).check();
    const solution = TEXTS.find((t) => t.step === 'tbn' && t.mode === 'solution')!;
    await expect.poll(() => currentShader(page)).toBe(shaderText(solution.template, 'es'));
    await expect(page.locator('.cm-content')).toContainText('según +v, para UV de mano derecha');
    await expect(page.locator('.cm-content')).not.toContainText('along +v');
  });

  test('every text, in Spanish and in English, compiled from its own text, links the same uniforms and draws the same picture', async ({
    browser,
  }) => {
    test.setTimeout(240_000);
    const seen: Record<Language, Array<Drawn & { picture: Buffer }>> = { es: [], en: [] };
    for (const lang of ['es', 'en'] as const) {
      const { page, close } = await openWithAllSaved(browser, lang);
      try {
        for (const text of TEXTS) {
          const source = shaderText(text.template, lang);
          const before = await page.evaluate(() => (window as unknown as { glRecord: { sources: string[] } }).glRecord.sources.length);
          // The first text is the page's first picture, compiled as it opened.
          if (text !== TEXTS[0]) await show(page, text, source, before);
          expect(await currentShader(page)).toBe(source);
          const frame = await drawn(page);
          // This text's own compiles: the program was built from this language's text, comments and all.
          const own = text === TEXTS[0] ? frame.fragmentSources : frame.fragmentSources.slice(before);
          const heading = (of: Language) => shaderText(text.template, of).split('\n')[0];
          expect(heading(lang)).toMatch(/^\/\/ /);
          expect(
            own.some((compiled) => compiled.includes(heading(lang))),
            `${text.step} (${text.mode}, ${lang}): compiled from its own text`,
          ).toBe(true);
          expect(own.some((compiled) => compiled.includes(heading(lang === 'es' ? 'en' : 'es')))).toBe(false);
          expect(frame.programs.length).toBeGreaterThan(0);
          seen[lang].push({ programs: frame.programs, fragmentSources: own, picture: (await canvasShot(page)).data });
        }
      } finally {
        await close();
      }
    }
    TEXTS.forEach((text, i) => {
      const [es, en] = [seen.es[i], seen.en[i]];
      const name = `${text.step} (${text.mode})`;
      expect(es.programs, `${name}: the same active uniforms`).toEqual(en.programs);
      expect(es.programs.flat().some((uniform) => uniform.startsWith('tex_') || uniform.startsWith('u_'))).toBe(true);
      // The code the GPU compiled is the same, comments aside.
      const code = (frame: Drawn) => frame.fragmentSources.map(shaderCode).sort();
      expect(code(es), `${name}: the same code`).toEqual(code(en));
      expect(es.picture.equals(en.picture), `${name}: the same picture, byte for byte`).toBe(true);
    });
  });

  for (const [query, passes] of [
    ['?step=tbn&mode=exercise&lang=es', 1],
    ['?step=workbench&lang=es', 2],
    ['?step=z-stripped&lang=en', 2],
  ] as const) {
    test(`${query}: the first picture's programs, built from the template before the texts are in, are the ones the editor's text draws with`, async ({
      page,
    }) => {
      await recordGl(page);
      await openEditor(page, query);
      await page.getByRole('button', { name: /Compile|Compilar/ }).click(); // the editor's own text, compiled now
      await settle(page);
      // One program per pass, built once: the text in the page's language found them built.
      expect(await page.evaluate(() => window.normalMapLab!.renderer.stats.programBuilds)).toBe(passes);
      const sources = await page.evaluate(() => (window as unknown as { glRecord: { sources: string[] } }).glRecord.sources);
      expect(sources).toHaveLength(passes);
      expect(sources.every((source) => source.includes('//@shader.'))).toBe(true);
    });
  }

  test('switching the language brings an untouched text in the new language, keeps an edited one and says so; reset gives the page’s language', async ({
    page,
  }) => {
    const starter = TEXTS.find((t) => t.step === 'tbn' && t.mode === 'exercise')!;
    await openEditor(page, '?step=tbn&mode=exercise&lang=en');
    expect(await currentShader(page)).toBe(shaderText(starter.template, 'en'));

    // Untouched: it follows the language, and nothing is said.
    await page.getByLabel('Language').selectOption('es');
    await expect.poll(() => currentShader(page)).toBe(shaderText(starter.template, 'es'));
    await expect(page.locator('#editor-messages')).not.toContainText('Se conserva tu texto');

    // Edited: it stays as it is, in both directions, and the page says so.
    const mine = shaderText(starter.template, 'es').replace('vec3 N = n;', 'vec3 N = normalize(v_normal); // mi intento');
    await setEditorText(page, mine);
    await page.getByLabel('Idioma').selectOption('en');
    await expect(page.locator('#step-title')).toHaveText('4. TBN: from tangent space to world space');
    expect(await currentShader(page)).toBe(mine);
    await expect(page.locator('#editor-messages')).toContainText('Your text is kept as it is: its comments do not change language.');
    await page.getByLabel('Language').selectOption('es');
    await expect(page.locator('#editor-messages')).toContainText(
      'Se conserva tu texto tal como está: sus comentarios no cambian de idioma.',
    );
    expect(await currentShader(page)).toBe(mine);
    await page.getByLabel('Idioma').selectOption('en');
    await expect.poll(() => new URL(page.url()).searchParams.get('lang')).toBe('en');
    await page.reload();
    await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
    expect(await currentShader(page)).toBe(mine); // saved as the student left it

    // Reset: the step's text in the page's language; then it follows the language again.
    await page.getByRole('button', { name: 'Reset step' }).click();
    await expect.poll(() => currentShader(page)).toBe(shaderText(starter.template, 'en'));
    await expect(page.locator('#editor-messages')).not.toContainText('Your text is kept');
    await page.getByLabel('Language').selectOption('es');
    await expect.poll(() => currentShader(page)).toBe(shaderText(starter.template, 'es'));
    await expect.poll(() => new URL(page.url()).searchParams.get('lang')).toBe('es');
    await page.reload();
    await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
    expect(await currentShader(page)).toBe(shaderText(starter.template, 'es'));
  });
});

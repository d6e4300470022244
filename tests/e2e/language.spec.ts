/**
 * The whole page in the lesson's language: with `?lang=es` no English text of the page's own is
 * on screen or in an accessible name, and the other way round with `?lang=en`; the Language
 * select switches every panel at once, without a reload.
 *
 * What is read: the visible text of every element (the editor's shadow root included) and every
 * accessible name or hint (aria-label, aria-valuetext, title, placeholder, alt), every option of
 * every select, the page's title and description. Left aside: the shader source in the editor,
 * <code>, the compiler's own log, and proper names (format names, "Normal Map Lab"). The cost
 * panel is opened, so its texts are read too.
 *
 * Two checks, so that an untranslated string is caught whatever it is:
 * - every text of the table whose two languages differ must not show in the other language
 *   (each literal piece of it, around its placeholders: a short piece as a whole word);
 * - a list of common words of the other language must not show as words.
 */
import { expect, test, type Page } from '@playwright/test';
import type { Language } from '../../src/i18n/i18n';
import { TABLE } from '../../src/i18n/sections';
import { normalMapPng, openLesson, settle } from './helpers';

/** Where the page is not the page's own words (code, the editor's text). */
const ASIDE = 'code, .cm-content, .cm-gutters, script, style, noscript';

/** Names that are the same in every language. */
const PROPER_NAMES = ['Normal Map Lab', 'Blinn–Phong', 'Español', 'English'];

const STOP_WORDS: Record<Language, string[]> = {
  en: [
    'the',
    'and',
    'of',
    'with',
    'to',
    'from',
    'is',
    'are',
    'was',
    'this',
    'that',
    'it',
    'on',
    'in',
    'by',
    'for',
    'at',
    'as',
    'be',
    'has',
    'not',
    'cannot',
    'could',
    'will',
    'your',
    'you',
    'here',
    'only',
    'each',
    'every',
    'when',
    'what',
    'where',
    'which',
    'map',
    'maps',
    'light',
    'left',
    'right',
    'show',
    'draw',
    'drag',
    'mean',
    'effort',
    'mesh',
    'cube',
    'view',
    'camera',
    'status',
    'loading',
    'download',
    'share',
    'reset',
    'compile',
    'compiled',
    'step',
    'steps',
    'format',
    'texture',
    'zoom',
    'grid',
    'pinned',
    'encoding',
    'measure',
    'measuring',
    'around',
    'height',
    'length',
    'none',
    'split',
    'off',
    'uploaded',
    'decoded',
    'lost',
    'bring',
    'file',
    'choose',
    'cancel',
    'waiting',
    'errors',
    'warning',
    'warnings',
    'lesson',
    'link',
    'copied',
  ],
  es: [
    'el',
    'la',
    'los',
    'las',
    'del',
    'con',
    'para',
    'por',
    'una',
    'sin',
    'que',
    'se',
    'es',
    'en',
    'su',
    'sus',
    'mapa',
    'mapas',
    'luz',
    'izquierda',
    'derecha',
    'malla',
    'cubo',
    'cargando',
    'esfuerzo',
    'media',
    'formato',
    'textura',
    'lupa',
    'rejilla',
    'cámara',
    'estado',
    'paso',
    'lección',
    'enlace',
    'archivo',
    'compilar',
    'compilado',
    'descargar',
  ],
};

interface Found {
  where: string;
  text: string;
}

/** Every text of the page a student sees or hears, with where it is. */
async function pageTexts(page: Page): Promise<Found[]> {
  return page.evaluate((aside) => {
    const found: Array<{ where: string; text: string }> = [];
    const clean = (text: string) => text.replace(/\s+/g, ' ').trim();
    const name = (element: Element) =>
      `${element.tagName.toLowerCase()}${element.id ? `#${element.id}` : ''}${element.className && typeof element.className === 'string' ? `.${element.className.split(' ')[0]}` : ''}`;
    const roots: Array<Document | ShadowRoot> = [document];
    for (let i = 0; i < roots.length; i++) {
      for (const element of roots[i].querySelectorAll('*')) {
        if (element.shadowRoot) roots.push(element.shadowRoot);
        // The element's own names and hints (an editor's content keeps its label, not its text).
        if (!element.parentElement?.closest(aside)) {
          for (const attribute of ['aria-label', 'aria-valuetext', 'aria-description', 'title', 'placeholder', 'alt']) {
            const value = element.getAttribute(attribute);
            if (value && clean(value)) found.push({ where: `${name(element)}[${attribute}]`, text: clean(value) });
          }
        }
        if (element.closest(aside) || element.matches('head, head *')) continue;
        const option = element instanceof HTMLOptionElement;
        // An option shows when its select does (a select inside a closed panel does not).
        const shown = option ? element.closest('select')?.checkVisibility?.() : (element as HTMLElement).checkVisibility?.();
        if (!shown) continue;
        const own = [...element.childNodes]
          .filter((node) => node.nodeType === Node.TEXT_NODE)
          .map((node) => node.textContent ?? '')
          .join(' ');
        if (clean(own)) found.push({ where: name(element), text: clean(own) });
      }
    }
    found.push({ where: 'title', text: document.title });
    found.push({ where: 'meta[description]', text: document.querySelector('meta[name="description"]')?.getAttribute('content') ?? '' });
    return found;
  }, ASIDE);
}

/** The literal pieces of a text around its placeholders, each worth looking for. */
function pieces(text: string): string[] {
  return text
    .split(/\{\w+\}/)
    .map((piece) => piece.trim().replace(/^[\s.,:;()«»“”"·–—-]+|[\s.,:;()«»“”"·–—-]+$/g, ''))
    .filter((piece) => {
      if (!/\p{L}.*\p{L}/u.test(piece)) return false; // symbols and numbers say nothing of a language
      return !/^[\p{Lu}\d\s/]+$/u.test(piece); // acronyms (DDS, GPU, RMS) are the same in both
    });
}

const escape = (text: string) => text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
/** A short piece counts only as a whole word: "Map" is not in "Mapa". */
const asWord = (piece: string) => new RegExp(`(?<![\\p{L}\\d_])${escape(piece)}(?![\\p{L}\\d_])`, 'u');

/** What of `other`'s language shows in the page's texts; [] when the page is all in `lang`. */
function otherLanguage(found: readonly Found[], lang: Language): string[] {
  const other: Language = lang === 'es' ? 'en' : 'es';
  const texts = found.map(({ where, text }) => {
    let plain = text;
    for (const proper of PROPER_NAMES) plain = plain.split(proper).join(' ');
    // A function call is GLSL (max(N·L, 0), cross(N, T)), not words of either language.
    plain = plain.replace(/\b[A-Za-z_]\w*\(/g, '(');
    return { where, text: plain };
  });
  const problems = new Set<string>();
  for (const [key, entry] of Object.entries(TABLE)) {
    if (entry.es === entry.en) continue;
    const own = entry[lang];
    for (const piece of pieces(entry[other])) {
      if (own.includes(piece)) continue; // a piece both languages share (a name inside the sentence)
      const pattern = piece.length >= 12 || piece.includes(' ') ? null : asWord(piece);
      for (const { where, text } of texts) {
        if (pattern ? pattern.test(text) : text.includes(piece)) problems.add(`${where}: "${piece}" (${key}) in "${text}"`);
      }
    }
  }
  for (const word of STOP_WORDS[other]) {
    const pattern = new RegExp(`(?<![\\p{L}\\d_])${escape(word)}(?![\\p{L}\\d_])`, 'iu');
    for (const { where, text } of texts) if (pattern.test(text)) problems.add(`${where}: the word "${word}" in "${text}"`);
  }
  return [...problems];
}

/** Brings a few of the page's messages on screen: a link's slip, bad files, the loupe, a share, a lost context. */
async function showMessages(page: Page): Promise<void> {
  await page.locator('#cost-panel summary').click();
  await expect(page.locator('#cost-measure')).toBeVisible();
  await page.locator('#profiles-panel summary').click();
  await expect(page.locator('#profiles-table tbody tr')).toHaveCount(4);
  await page.locator('#loupe-on').check();
  await expect(page.locator('#loupe-status')).not.toBeEmpty();
  await bringBrokenDDS(page);
  await page.setInputFiles('#map-file', { name: 'roto.png', mimeType: 'image/png', buffer: Buffer.from('this is not a PNG') });
  await expect(page.locator('#work-messages li.error')).toHaveCount(1);
  await expect(page.locator('#work-messages li.error')).toContainText('roto.png');
  await page.locator('#share').click();
  await expect(page.locator('#editor-messages li')).toHaveCount(1);
  await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
}

/** A DDS file whose header has the right size but a pixel format of size 0: the reader says why it refuses it. */
async function bringBrokenDDS(page: Page): Promise<void> {
  const dds = Buffer.alloc(200);
  dds.write('DDS ', 0, 'latin1');
  dds.writeUInt32LE(124, 4);
  await page.setInputFiles('#map-file', { name: 'roto.dds', mimeType: 'image/vnd-ms.dds', buffer: dds });
  await expect(page.locator('#work-messages li.error')).toHaveCount(1);
  await expect(page.locator('#work-messages li.error')).toContainText('roto.dds');
}

async function loseContext(page: Page): Promise<void> {
  await page.evaluate(() => {
    const lose = window.normalMapLab!.renderer.gl.getExtension('WEBGL_lose_context')!;
    (window as unknown as { lose: WEBGL_lose_context }).lose = lose;
    lose.loseContext();
  });
  await expect(page.locator('#status li.warning').first()).toBeVisible();
  await expect(page.locator('#compile-status')).toHaveClass(/warning/);
}

async function restoreContext(page: Page): Promise<void> {
  await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.restoreContext());
  await expect(page.locator('#compile-status')).not.toHaveClass(/warning/);
  await settle(page);
}

test.describe('the page in the lesson’s language', () => {
  test('with ?lang=es no English text of the page is on screen or in an accessible name', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=es&yaw=abc');
    await showMessages(page);
    await expect(page.locator('html')).toHaveAttribute('lang', 'es');
    await expect(page.locator('#status')).toContainText('Se ha ignorado yaw: no es un número.');
    await expect(page.locator('#work-messages')).toContainText('roto.png no se ha podido usar: Este archivo no es una imagen');
    await expect(page.locator('#legend-ticks')).toContainText('0,5°');
    expect(otherLanguage(await pageTexts(page), 'es')).toEqual([]);
    await bringBrokenDDS(page);
    await expect(page.locator('#work-messages')).toContainText(
      'roto.dds no se ha podido usar: Cabecera DDS rota: el tamaño del formato de píxel es 0, no 32.',
    );
    expect(otherLanguage(await pageTexts(page), 'es')).toEqual([]);
    await loseContext(page);
    await expect(page.locator('#status')).toContainText('Se ha perdido el contexto de la GPU');
    await expect(page.locator('#compile-status')).toHaveText('esperando a la GPU: se compila cuando vuelva el contexto');
    expect(otherLanguage(await pageTexts(page), 'es')).toEqual([]);
    await restoreContext(page);
    expect(new URL(page.url()).searchParams.get('lang')).toBe('es');
  });

  test('the check finds English: the same page with ?lang=en is full of it', async ({ page }) => {
    // The check is not vacuous: on the English page it finds the table's English texts and the common words.
    await openLesson(page, '?step=workbench&lang=en');
    const found = otherLanguage(await pageTexts(page), 'es');
    expect(found.length).toBeGreaterThan(50);
    expect(found.some((problem) => problem.includes('(controls.fx.normalMap)'))).toBe(true);
    expect(found.some((problem) => problem.includes('the word "the"'))).toBe(true);
  });

  test('the Language select switches every panel at once, without a reload, and the link keeps the language', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en');
    await showMessages(page);
    await page.evaluate(() => ((window as unknown as { samePage: boolean }).samePage = true));
    expect(otherLanguage(await pageTexts(page), 'en')).toEqual([]);
    await page.locator('#language').selectOption('es');
    await expect(page.locator('html')).toHaveAttribute('lang', 'es');
    await expect(page.locator('#workbench-title')).toHaveText('Banco de compresión');
    // The messages written in English before the switch are said again in Spanish.
    await expect(page.locator('#work-messages')).toContainText('roto.png no se ha podido usar');
    expect(otherLanguage(await pageTexts(page), 'es')).toEqual([]);
    await expect.poll(() => new URL(page.url()).searchParams.get('lang')).toBe('es');
    await page.locator('#language').selectOption('en');
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    await expect(page.locator('#work-messages')).toContainText('roto.png could not be used');
    expect(otherLanguage(await pageTexts(page), 'en')).toEqual([]);
    await expect.poll(() => new URL(page.url()).searchParams.get('lang')).toBe('en');
    expect(await page.evaluate(() => (window as unknown as { samePage?: boolean }).samePage)).toBe(true);
  });

  test('with ?lang=en no Spanish is left over, the lost context included', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en&yaw=abc');
    await showMessages(page);
    await page.getByLabel('Right', { exact: true }).selectOption('rgba8'); // encoded here: the work line and a third side label
    await expect(page.locator('#label-right')).toContainText('RGBA8 (uncompressed)');
    expect(otherLanguage(await pageTexts(page), 'en')).toEqual([]);
    await loseContext(page);
    expect(otherLanguage(await pageTexts(page), 'en')).toEqual([]);
    await restoreContext(page);
  });

  test('without WebGL2 the page says so in Spanish', async ({ page }) => {
    await page.addInitScript(() => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
        if (kind === 'webgl2') return null;
        return (getContext as (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) => RenderingContext | null).call(
          this,
          kind,
          ...rest,
        );
      } as typeof getContext;
    });
    await page.goto('./?step=workbench&lang=es');
    await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
    await expect(page.locator('#status')).toContainText('Este navegador no puede darle a la página un contexto WebGL2');
    await expect(page.locator('#compile-status')).toHaveText('sin WebGL2: aquí no se puede compilar nada');
    expect(otherLanguage(await pageTexts(page), 'es')).toEqual([]);
  });
});

test('a map someone brings is read, encoded and shown with Spanish messages', async ({ page }) => {
  // On a phone, as the Device select has it: the status line and the formats menus say it in Spanish too.
  await openLesson(page, '?step=workbench&lang=es&dev=android');
  await expect(page.locator('#status')).toContainText('Un móvil Android no puede muestrear DXT1 (BC1)');
  await page.setInputFiles('#map-file', { name: 'bumps.png', mimeType: 'image/png', buffer: normalMapPng(64) });
  await expect(page.locator('#work-messages')).toContainText('Ahora se muestra bumps.png (64×64).', { timeout: 60_000 });
  await expect(page.locator('#green-guess')).toContainText('Parece de la convención OpenGL (verde hacia arriba)');
  await expect(page.locator('#green-switch')).toBeVisible();
  expect(otherLanguage(await pageTexts(page), 'es')).toEqual([]);
});

/**
 * Every view fits a phone. At 360 × 640 and 390 × 844, on every step, in both languages, in the
 * exercise mode, with the workbench's panels open and with a map brought (a long file name, every
 * format measured): the page never scrolls sideways, no element's right edge passes the viewport
 * (content inside an element that scrolls on its own is that element's business), and the side
 * labels over the cube cover at most LABEL_SHARE of the canvas.
 *
 * LABEL_SHARE is 12 %: two one-line labels in the top corners (about 45 % of the width each, a
 * tenth of the height) cover about 9 %; a second line on each would pass 12 %. At this size the
 * cube fills most of the canvas, so the bound keeps the labels to the corners' strip.
 *
 * One page per size: the steps, the mode and the language are changed in place.
 */
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { normalMapPng, openEditor, openLesson, settle } from './helpers';

const LABEL_SHARE = 0.12;
const SIZES = [
  { width: 360, height: 640 },
  { width: 390, height: 844 },
];
/** Every step, and the side labels it opens with: one per map drawn through TBN (steps 1 and 2 draw none). */
const LABELS: Record<string, number> = { colour: 0, diffuse: 0, 'no-tbn': 1, tbn: 1, normalize: 1, 'z-stripped': 2, workbench: 2 };
const STEP_IDS = Object.keys(LABELS);
/** The steps with an exercise: all but the free lab. */
const EXERCISE_STEPS = STEP_IDS.filter((id) => id !== 'workbench');
/** A name as a sculpting tool exports it: one long word, no place to break. */
const LONG_NAME = 'rock_cliff_face_01_normal_opengl_4k_export_from_sculpt_final_v3.png';

interface Fit {
  scrollWidth: number;
  clientWidth: number;
  /** Elements whose box passes the viewport's left or right edge, as `tag#id.class right=…`. */
  outside: string[];
  /** Side labels shown, and the share of the canvas they cover together. */
  labels: number;
  labelShare: number;
}

/** How the page fits its viewport, as it is now. */
function measureFit(page: Page): Promise<Fit> {
  return page.evaluate(() => {
    const root = document.documentElement;
    const width = root.clientWidth;
    const scrollsItself = (element: Element) => ['auto', 'scroll'].includes(getComputedStyle(element).overflowX);
    const outside: string[] = [];
    const walk = (element: Element) => {
      for (const child of element.children) {
        const box = child.getBoundingClientRect();
        if (child.getClientRects().length > 0 && (box.right > width + 0.5 || box.left < -0.5)) {
          const name = `${child.tagName.toLowerCase()}${child.id ? `#${child.id}` : ''}${typeof child.className === 'string' && child.className ? `.${child.className.trim().split(/\s+/).join('.')}` : ''}`;
          outside.push(`${name} left=${Math.round(box.left)} right=${Math.round(box.right)}`);
        }
        if (!scrollsItself(child)) walk(child);
      }
    };
    walk(document.body);
    const canvas = document.getElementById('view')!.getBoundingClientRect();
    let covered = 0;
    let labels = 0;
    for (const label of document.querySelectorAll('.side-label')) {
      const box = label.getBoundingClientRect();
      if (label.getClientRects().length === 0 || box.width * box.height === 0) continue;
      labels++;
      const w = Math.max(0, Math.min(box.right, canvas.right) - Math.max(box.left, canvas.left));
      const h = Math.max(0, Math.min(box.bottom, canvas.bottom) - Math.max(box.top, canvas.top));
      covered += w * h;
    }
    return { scrollWidth: root.scrollWidth, clientWidth: width, outside, labels, labelShare: covered / (canvas.width * canvas.height) };
  });
}

/** Every figure of the map set drawn is in (no side says "measuring…"), and no frame is drawn for a while. */
async function quiet(page: Page): Promise<void> {
  await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().busy), { timeout: 60_000 }).toBe(false);
  await settle(page);
}

async function openStep(page: Page, id: string): Promise<void> {
  const button = page.locator(`#steps button[data-step="${id}"]`);
  await button.click();
  await expect(button).toHaveAttribute('aria-current', 'step');
  await quiet(page);
}

/** What did not fit in the view `name`, one line per finding (none when it fits). */
async function misfits(page: Page, name: string, labelsAtLeast: number): Promise<string[]> {
  const fit = await measureFit(page);
  const found: string[] = [];
  if (fit.scrollWidth > fit.clientWidth) found.push(`${name}: the page is ${fit.scrollWidth} px wide in a ${fit.clientWidth} px viewport`);
  for (const element of fit.outside.slice(0, 6)) found.push(`${name}: ${element}`);
  if (fit.labels < labelsAtLeast) found.push(`${name}: ${fit.labels} side labels shown, ${labelsAtLeast} expected`);
  if (fit.labelShare > LABEL_SHARE) found.push(`${name}: the side labels cover ${(fit.labelShare * 100).toFixed(1)} % of the canvas`);
  return found;
}

for (const size of SIZES) {
  test.describe(`at ${size.width} × ${size.height}`, () => {
    test.use({ viewport: size });

    test("every step, in both languages and both modes, the workbench open and a map brought: nothing passes the screen's edge", async ({
      page,
    }) => {
      test.setTimeout(300_000);
      await openEditor(page, '?step=colour&lang=es');
      await expect(page.locator('#steps button')).toHaveCount(STEP_IDS.length);
      expect(await page.locator('#steps button').evaluateAll((buttons) => buttons.map((b) => (b as HTMLElement).dataset.step))).toEqual(
        STEP_IDS,
      );
      const found: string[] = [];
      for (const lang of ['es', 'en'] as const) {
        if (lang === 'en') {
          await page.locator('#language').selectOption('en');
          await expect(page.locator('html')).toHaveAttribute('lang', 'en');
        }
        for (const id of STEP_IDS) {
          await openStep(page, id);
          found.push(...(await misfits(page, `${id} (${lang})`, LABELS[id])));
        }
        for (const id of EXERCISE_STEPS) {
          await openStep(page, id);
          if (id === EXERCISE_STEPS[0]) {
            await page.locator('#exercise-mode-exercise').check(); // here: the free lab has no switch
            await quiet(page);
          }
          await expect(page.locator('#exercise-mode-exercise')).toBeChecked();
          found.push(...(await misfits(page, `${id}, exercise (${lang})`, LABELS[id])));
        }
        await page.locator('#exercise-mode-solution').check();
        await quiet(page);
      }
      // The free lab with every panel of the workbench open: the profile table, the cost panel.
      await openStep(page, 'workbench');
      await page.evaluate(() => document.querySelectorAll('details').forEach((d) => (d.open = true)));
      await expect(page.locator('#profiles-table tbody tr')).not.toHaveCount(0);
      await quiet(page);
      found.push(...(await misfits(page, 'workbench, panels open (en)', 2)));
      // A map brought, under a long name, and every format measured: the longest rows there are.
      await page.setInputFiles('#map-file', { name: LONG_NAME, mimeType: 'image/png', buffer: normalMapPng(64) });
      await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().name), { timeout: 60_000 }).toBe(LONG_NAME);
      await page.locator('#measure-all').click();
      await expect(page.locator('#numbers tbody tr').first()).toBeVisible();
      await quiet(page);
      expect(await page.locator('#numbers tbody tr').count()).toBeGreaterThan(5);
      found.push(...(await misfits(page, 'a map brought, every format measured (en)', 2)));
      await page.locator('#language').selectOption('es');
      await expect(page.locator('html')).toHaveAttribute('lang', 'es');
      await settle(page);
      found.push(...(await misfits(page, 'a map brought, every format measured (es)', 2)));
      // A glTF model brought: its progress row, its messages, its tangents and the doctor's findings,
      // the page's width watched at every frame while it comes (a moment too wide resizes the canvas for good).
      await page.evaluate(() => {
        const watch = window as unknown as { widest: number };
        watch.widest = 0;
        const look = () => {
          watch.widest = Math.max(watch.widest, document.documentElement.scrollWidth);
          if (!document.querySelector('#doctor li[data-finding]')) requestAnimationFrame(look);
        };
        look();
      });
      await page.setInputFiles('#model-file', 'tests/fixtures/models/normal-tangent-test.glb');
      await expect(page.locator('#doctor li[data-finding]').first()).toBeVisible({ timeout: 60_000 });
      await quiet(page);
      const widest = await page.evaluate(() => (window as unknown as { widest: number }).widest);
      if (widest > size.width) found.push(`a model being brought: the page was ${widest} px wide at some frame`);
      found.push(...(await misfits(page, 'a model brought, the doctor (es)', 2)));
      expect(found).toEqual([]);
    });
  });
}

/** Mean of blue − red over the box's rightmost 3 px column, from a screenshot: the shade is blue, the page's ground and the text are grey. */
async function blueAtRightEdge(page: Page, selector: string): Promise<number> {
  const shot = PNG.sync.read(await page.locator(selector).screenshot());
  let sum = 0;
  let n = 0;
  for (let y = 0; y < shot.height; y++) {
    for (let x = shot.width - 3; x < shot.width; x++) {
      const i = (y * shot.width + x) * 4;
      sum += shot.data[i + 2] - shot.data[i];
      n++;
    }
  }
  return sum / n;
}

test.describe('at 360 × 640, what stands in for the wide parts', () => {
  test.use({ viewport: SIZES[0] });

  test('a side label is a button with the format and the mean, and shows the rest when tapped, in both languages', async ({ page }) => {
    await openEditor(page, '?step=z-stripped&lang=es');
    const left = page.locator('#label-left');
    const button = left.locator('.side-short');
    await expect(left.getByRole('button', { name: 'Izquierda: DXT1 (BC1) · media 1,16°' })).toBeVisible();
    await expect(button).toHaveAttribute('aria-expanded', 'false');
    await expect(left.locator('.side-full')).toBeHidden();
    await expect(left.locator('.side-rest')).toBeHidden();
    await button.click();
    await expect(button).toHaveAttribute('aria-expanded', 'true');
    await expect(left.locator('.side-rest')).toBeVisible();
    await expect(left.locator('.side-rest')).toHaveText('4 bits/texel · 170,7 KiB · máx. 43,00°');
    // It stays open while the page draws again, and says itself in the other language.
    await page.locator('#language').selectOption('en');
    await expect(page.locator('#label-right').getByRole('button', { name: 'Right: Z-stripped DXT1 · mean 1.18°' })).toBeVisible();
    await expect(left.locator('.side-rest')).toHaveText('4 bits/texel · 170.7 KiB · max 43.00°');
    await button.click();
    await expect(button).toHaveAttribute('aria-expanded', 'false');
    await expect(left.locator('.side-rest')).toBeHidden();
  });

  test('a wide table scrolls in its own box: named by its caption, reached by Tab, moved by the arrow keys, with a shade where more is', async ({
    page,
  }) => {
    await openLesson(page, '?step=z-stripped&lang=en');
    await expect(page.locator('#numbers tbody tr')).toHaveCount(2);
    const box = page.getByRole('region', { name: /^Angular error against the source, level 0/ });
    await expect(box).toHaveClass(/table-scroll/);
    const scroll = () => box.evaluate((element) => ({ left: element.scrollLeft, max: element.scrollWidth - element.clientWidth }));
    expect((await scroll()).max).toBeGreaterThan(100);
    await box.scrollIntoViewIfNeeded();
    const more = await blueAtRightEdge(page, '.table-scroll:has(#numbers)');
    // Tab from the control before it (on a built-in map, "Use basisu's file"; the Save after it is
    // hidden until a file is made) reaches the box, and an arrow key scrolls it.
    await expect(page.locator('#basis-save')).toBeHidden();
    await page.locator('#basis-shipped').focus();
    await page.keyboard.press('Tab');
    await expect(box).toBeFocused();
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await scroll()).left).toBeGreaterThan(0);
    await box.evaluate((element) => (element.scrollLeft = element.scrollWidth));
    await expect
      .poll(async () => {
        const { left, max } = await scroll();
        return max - left;
      })
      .toBeLessThan(1);
    const end = await blueAtRightEdge(page, '.table-scroll:has(#numbers)');
    // Measured: 52 with the shade, 6 without (the ground, #111317, is itself a little blue).
    expect(more).toBeGreaterThan(end + 15);
    // The format of each row stays in view, and so does the caption.
    const first = await page.locator('#numbers tbody tr:first-child > th').boundingBox();
    const outer = await box.boundingBox();
    expect(first!.x).toBeGreaterThanOrEqual(outer!.x - 0.5);
    await expect(page.locator('#numbers-caption')).toBeInViewport({ ratio: 1 });
  });
});

test.describe('at 1100 × 800 nothing of the phone’s forms shows', () => {
  test('the side labels are the whole line, with no button; the tables do not scroll', async ({ page }) => {
    await openLesson(page, '?step=z-stripped&lang=en');
    await expect(page.locator('#label-left')).toBeVisible();
    expect(await page.locator('#label-left').innerText()).toMatch(
      /^DXT1 \(BC1\) · 4 bits\/texel · 170\.7 KiB · mean 1\.16° · max 43\.00°$/,
    );
    await expect(page.locator('.side-short')).toHaveCount(2);
    await expect(page.locator('.side-short').first()).toBeHidden();
    const scrolls = await page
      .locator('.table-scroll:has(#numbers), .table-scroll:has(#tilt)')
      .evaluateAll((boxes) => boxes.map((b) => b.scrollWidth - b.clientWidth));
    expect(scrolls).toEqual([0, 0]);
  });
});

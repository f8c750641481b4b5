import { afterAll, describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { closeBrowser, getBrowser, open, ready, url } from './helpers';
import { parseLesson } from '../../src/app/lessons/slides';
import { READABLE_FIT } from '../../src/app/lessons/fit';

afterAll(closeBrowser);

const lessons = ['en', 'ru'].flatMap((lang) =>
  readdirSync(`lessons/${lang}`).filter((f) => f.endsWith('.md')).sort().map((file) => {
    const id = file.replace(/\.md$/, '');
    return parseLesson(lang, id, readFileSync(`lessons/${lang}/${file}`, 'utf8'));
  }));

/** Waits until the slide at `hash` is shown, its widgets have drawn and the deck has fitted it (data-fit). */
async function slideReady(page: Page, n: number): Promise<void> {
  await page.waitForFunction((k) => document.querySelector('[data-testid="slide-number"]')?.textContent?.startsWith(`${k} /`)
    && document.querySelector('[data-testid="slide"]')?.hasAttribute('data-fit'), n);
  await ready(page);
}

/** How far the document and the slide scroll, down and sideways (0 everywhere when the slide fits). */
function scrolls(page: Page) {
  return page.evaluate(() => {
    const doc = document.scrollingElement!, slide = document.querySelector<HTMLElement>('[data-testid="slide"]')!;
    return {
      docDown: doc.scrollHeight - doc.clientHeight, docSideways: doc.scrollWidth - doc.clientWidth,
      slideDown: slide.scrollHeight - slide.clientHeight, slideSideways: slide.scrollWidth - slide.clientWidth,
    };
  });
}

describe('the lesson deck', () => {
  for (const lang of ['en', 'ru']) {
    it(`${lang}: every slide of every lesson renders, runs its widgets and fits a 1280x720 projector`, async () => {
      const { page, errors } = await open(`#/lessons/${lang}/00-applications/1`, { width: 1280, height: 720 });
      for (const lesson of lessons.filter((l) => l.lang === lang)) {
        for (let n = 1; n <= lesson.slides.length; n++) {
          const where = `${lang}/${lesson.id}/${n}`;
          await page.evaluate((hash) => { window.location.hash = hash; }, `#/lessons/${where}`);
          await slideReady(page, n);
          expect(await page.locator('.slide .widget').count(), where).toBe(lesson.slides[n - 1].widgets.length);
          expect(await page.locator('.slide .notice-inline.error').count(), where).toBe(0);
          expect(await page.locator('.slide .katex-error').count(), where).toBe(0);
          // The notes are never on the projected window.
          expect(await page.locator('[data-testid="speaker-notes"]').count(), where).toBe(0);
          expect(await scrolls(page), where).toEqual({ docDown: 0, docSideways: 0, slideDown: 0, slideSideways: 0 });
          // It fits without shrinking the text below what the back row reads, and a picture beside
          // its exercise (the `side` layout) keeps at least 60 % of the slide's height.
          const { fit, sidePictures } = await page.evaluate(() => {
            const slide = document.querySelector<HTMLElement>('[data-testid="slide"]')!;
            const pictures = [...slide.querySelectorAll<HTMLElement>('.widget-slot.side .canvas-wrap')];
            return {
              fit: Number(slide.style.getPropertyValue('--fit') || 1),
              sidePictures: pictures.map((wrap) => wrap.getBoundingClientRect().height / slide.clientHeight),
            };
          });
          expect(fit, where).toBeGreaterThanOrEqual(READABLE_FIT);
          for (const share of sidePictures) expect(share, where).toBeGreaterThanOrEqual(0.6);
        }
      }
      expect(errors).toEqual([]);
      await page.close();
    }, 240_000);
  }

  it('navigates by keys and switches language on the same slide, remembering the choice', async () => {
    const { page, errors } = await open('#/lessons/en/08-zorder/1');
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => window.location.hash === '#/lessons/en/08-zorder/2');
    await page.getByTestId('lang-ru').click();
    await page.waitForFunction(() => window.location.hash === '#/lessons/ru/08-zorder/2');
    await expect(page.locator('.slide h2').first().innerText()).resolves.toMatch(/[а-яА-Я]/);
    await page.goto(page.url().replace(/#.*/, '#/'));
    await page.waitForSelector('.home');
    await expect(page.locator('.hero h1').innerText()).resolves.toMatch(/[а-яА-Я]/);
    await page.getByTestId('lang-en').click();
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a click anywhere in a widget gives it the arrows and jump letters, with a ring; Esc gives them back; S N C stay the deck\'s', async () => {
    const { page } = await open('#/lessons/en/08-zorder/2', { width: 1280, height: 720 });
    await slideReady(page, 2);
    const widget = page.locator('.slide .widget[data-widget="zorder-riddle"]');
    await widget.getByTestId('riddle-bits').click();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await expect(widget.getByTestId('step-position').innerText()).resolves.toBe('2 / 12');
    expect(page.url()).toMatch(/08-zorder\/2$/);
    const ring = await widget.evaluate((w) => ({ has: w.matches(':focus-within'), outline: getComputedStyle(w).outlineStyle, label: w.dataset.keysLabel }));
    expect(ring).toEqual({ has: true, outline: 'solid', label: expect.stringContaining('Esc') });
    await page.keyboard.press('End');
    await expect(widget.getByTestId('riddle-result').innerText()).resolves.toBe('= 13');
    await page.keyboard.press('Escape');
    expect(await widget.evaluate((w) => w.matches(':focus-within'))).toBe(false);
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => window.location.hash === '#/lessons/en/08-zorder/3');

    // While a widget has the keys, S, N and C stay the deck's: in a deck the grid's "next cell" is G, as its button says.
    await page.evaluate(() => { window.location.hash = '#/lessons/en/06-grid/3'; });
    await slideReady(page, 3);
    const grid = page.locator('.slide .widget[data-widget="grid-dda"]');
    await expect(grid.getByTestId('step-next-cell').getAttribute('title')).resolves.toBe('Next cell (G)');
    await grid.getByTestId('step-caption').click();
    await page.keyboard.press('g');
    await ready(page);
    const atCell = await grid.getByTestId('step-position').innerText();
    expect(atCell).not.toMatch(/^0 \//);
    await page.keyboard.press('c');
    await expect(page.getByTestId('class-toggle').getAttribute('aria-pressed')).resolves.toBe('true');
    await expect(grid.getByTestId('step-position').innerText()).resolves.toBe(atCell);
    expect(await grid.evaluate((w) => w.matches(':focus-within'))).toBe(true);
    await page.close();
  });

  it('class mode hides the riddle\'s answer until revealed, and keeps the flag from slide to slide', async () => {
    const { page } = await open('#/lessons/ru/08-zorder/2?class=1', { width: 1280, height: 720 });
    await slideReady(page, 2);
    const slot = page.locator('.slide .widget-slot.spoiler');
    const shown = () => slot.locator('[data-widget="zorder-riddle"]').evaluate((w) => getComputedStyle(w).visibility);
    expect(await shown()).toBe('hidden');
    await expect(slot.getByTestId('reveal').innerText()).resolves.toBe('Показать ответ');
    await slot.getByTestId('reveal').click();
    expect(await shown()).toBe('visible');
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => window.location.hash === '#/lessons/ru/08-zorder/3?class=1');
    // Slide 3 drawn and fitted before the next key (a key while it still loads was lost once on a slow CI machine).
    await slideReady(page, 3);
    // C toggles class mode off again; the answer is then shown at once.
    await page.keyboard.press('ArrowLeft');
    await slideReady(page, 2);
    expect(await shown()).toBe('hidden');
    await page.keyboard.press('c');
    expect(await shown()).toBe('visible');
    expect(page.url()).toMatch(/08-zorder\/2$/);
    await page.close();
  });

  it('the presenter window (S) shows notes, next slide and timer, and follows slides, steps, reveals and the ray both ways', async () => {
    const browser = await getBrowser();
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    try {
      const projector = await context.newPage();
      await projector.goto(url('#/lessons/en/08-zorder/2'));
      await slideReady(projector, 2);
      const [presenter] = await Promise.all([context.waitForEvent('page'), projector.keyboard.press('s')]);
      await presenter.waitForLoadState();
      await slideReady(presenter, 2);
      expect(presenter.url()).toMatch(/08-zorder\/2\?presenter=1$/);
      await expect(presenter.getByTestId('speaker-notes').innerText()).resolves.toContain('interleaves the bits');
      await expect(presenter.locator('.presenter-side h3').last().innerText()).resolves.toBe('Next: The operator: interleave the bits');
      await expect(presenter.getByTestId('presenter-timer').innerText()).resolves.toMatch(/^\d\d:\d\d$/);
      // N on the projected window points to the presenter window; the notes stay off it.
      await projector.keyboard.press('n');
      await expect(projector.getByTestId('deck-hint').innerText()).resolves.toContain('presenter window');
      expect(await projector.locator('[data-testid="speaker-notes"]').count()).toBe(0);

      const position = (page: Page) => page.locator('.slide .widget[data-widget="zorder-riddle"]').getByTestId('step-position').innerText();
      await projector.locator('.slide .widget[data-widget="zorder-riddle"]').getByTestId('step-forward').click();
      await presenter.waitForFunction(() => document.querySelector('.slide [data-testid="step-position"]')?.textContent === '1 / 12');
      await presenter.locator('.slide .widget[data-widget="zorder-riddle"]').getByTestId('riddle-bits').click();
      await presenter.keyboard.press('ArrowRight');
      await presenter.keyboard.press('ArrowRight');
      await projector.waitForFunction(() => document.querySelector('.slide [data-testid="step-position"]')?.textContent === '3 / 12');
      await expect(position(presenter)).resolves.toBe('3 / 12');

      // Turning the slide in the presenter window turns the projected one, and back.
      await presenter.keyboard.press('Escape');
      await presenter.keyboard.press('ArrowRight');
      await projector.waitForFunction(() => window.location.hash === '#/lessons/en/08-zorder/3');
      await slideReady(projector, 3);
      await projector.keyboard.press('ArrowLeft');
      await presenter.waitForFunction(() => window.location.hash === '#/lessons/en/08-zorder/2?presenter=1');
      await slideReady(presenter, 2);

      // Class mode on the projected window: the presenter's window (which shows the answer) offers
      // "Reveal to the class", and revealing it there shows it on the projected window.
      await slideReady(projector, 2);
      await projector.keyboard.press('c');
      const hidden = (page: Page) => page.locator('.slide .widget[data-widget="zorder-riddle"]').evaluate((w) => getComputedStyle(w).visibility);
      expect(await hidden(projector)).toBe('hidden');
      expect(await hidden(presenter)).toBe('visible');
      const toClass = presenter.locator('.slide .widget-slot.spoiler').getByTestId('reveal');
      await toClass.waitFor({ state: 'visible' });
      await expect(toClass.innerText()).resolves.toBe('Reveal to the class');
      await toClass.click();
      await projector.waitForFunction(() => document.querySelector('.slide .widget-slot.spoiler')?.classList.contains('revealed'));
      expect(await hidden(projector)).toBe('visible');
      expect(await toClass.count()).toBe(0);

      // The ray: moved by the keys on the projected window's picture, the presenter's widget gets the same ray.
      await projector.keyboard.press('c');
      await projector.evaluate(() => { window.location.hash = '#/lessons/en/06-grid/3'; });
      await slideReady(projector, 3);
      await presenter.waitForFunction(() => window.location.hash === '#/lessons/en/06-grid/3?presenter=1');
      await slideReady(presenter, 3);
      const rayOf = (page: Page) => page.locator('.slide .widget[data-widget="grid-dda"]').evaluate((w) =>
        ['ox', 'oy', 'dx', 'dy'].map((name) => w.querySelector<HTMLInputElement>(`[data-testid="ray-${name}"]`)!.value).join(' '));
      const before = await rayOf(projector);
      await projector.locator('.slide canvas.view2d').focus();
      await projector.keyboard.press('ArrowRight');
      await projector.keyboard.press('Shift+ArrowUp');
      await ready(projector);
      const moved = await rayOf(projector);
      expect(moved).not.toBe(before);
      await presenter.waitForFunction((ray) => ['ox', 'oy', 'dx', 'dy']
        .map((name) => document.querySelector<HTMLInputElement>(`.slide [data-testid="ray-${name}"]`)!.value).join(' ') === ray, moved);
      await ready(presenter);
    } finally {
      await context.close();
    }
  });
});

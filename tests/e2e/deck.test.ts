import { afterAll, describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { closeBrowser, getBrowser, open, ready, url } from './helpers';
import { parseLesson } from '../../src/app/lessons/slides';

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

  it('a click anywhere in a widget gives it the arrows, with a ring; Esc gives them back to the deck', async () => {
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
    // C toggles class mode off again; the answer is then shown at once.
    await page.keyboard.press('ArrowLeft');
    await slideReady(page, 2);
    expect(await shown()).toBe('hidden');
    await page.keyboard.press('c');
    expect(await shown()).toBe('visible');
    expect(page.url()).toMatch(/08-zorder\/2$/);
    await page.close();
  });

  it('the presenter window (S) shows notes, next slide and timer, and follows slides and steps both ways', async () => {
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
    } finally {
      await context.close();
    }
  });
});

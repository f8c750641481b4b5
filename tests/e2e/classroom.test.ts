/**
 * Ready for the classroom (issue 14): the structure pages on a projector, in Russian,
 * and with links a lecturer may get wrong. One browser page walks every structure page by
 * changing the hash (no reloads), so the whole file stays well under a minute.
 *   - at 1280x720 the picture, the stepper, its caption and the lit code line are on screen together;
 *   - at 800 px wide no page scrolls sideways;
 *   - in RU mode no visible string is only in English (tests/helpers/latin-words.ts says what is kept);
 *   - step=99999 and ox=NaN say what they do; the 10^9-test comparison shows progress and can be cancelled;
 *   - a 2D page downloads no three.js; its 3D view loads it, keeps the link's step and draws.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page, Response as ChunkResponse } from 'playwright-core';
import { closeBrowser, litPixels, open, ready } from './helpers';
import { englishWords } from '../helpers/latin-words';

/** The structure pages at their first part: each has a stepped picture with a code panel. */
const PAGES = ['bsp', 'kdtree', 'bvh', 'bih', 'grid', 'octree', 'zorder', 'layouts'];

let page: Page;
let errors: string[];

beforeAll(async () => {
  ({ page, errors } = await open('#/', { width: 1280, height: 720 }));
});
afterAll(async () => {
  await page.close();
  await closeBrowser();
});

/** Goes to `hash` in the same page and waits until the new page (not the old one) is mounted and drawn. */
async function go(hash: string): Promise<void> {
  // The page before must have mounted (not still loading its chunk, as after a reload), or the
  // mark would go on the "Loading…" line and that page, mounting late, would pass for the new one.
  await ready(page);
  if (await page.evaluate((h) => window.location.hash === h, hash)) return;
  await page.evaluate(() => document.querySelector<HTMLElement>('#app > *')?.setAttribute('data-old', ''));
  await page.evaluate((h) => { window.location.hash = h; }, hash);
  await page.waitForFunction(() => document.querySelector('#app > :not([data-old]):not(.page-loading)') !== null);
  await ready(page);
}

/** The rectangle of the first element matching `selector`, or null. */
async function rect(selector: string): Promise<{ top: number; bottom: number; left: number; right: number } | null> {
  return page.evaluate((sel) => {
    const r = document.querySelector(sel)?.getBoundingClientRect();
    return r ? { top: r.top, bottom: r.bottom, left: r.left, right: r.right } : null;
  }, selector);
}

// First, while this page has loaded nothing but the home page: the kd-tree in 2D must not download
// three.js (kit/stepped-widget.ts loads the 3D half only for the 3D view, views/widget.ts the widgets
// that always need it). A chunk holds three.js when its text has three's __THREE__ mark.
describe('three.js only where 3D is shown', () => {
  it('the kd-tree in 2D requests no chunk with three.js; its 3D view loads it, keeps the step and draws', async () => {
    const chunks: Promise<{ url: string; three: boolean }>[] = [];
    const listen = (response: ChunkResponse) => {
      if (response.url().endsWith('.js')) chunks.push(response.text().then((text) => ({ url: response.url(), three: text.includes('__THREE__') })));
    };
    page.on('response', listen);
    try {
      await go('#/kdtree');
      expect(await page.locator('.widget[data-widget="kd-traversal"] canvas').count()).toBeGreaterThan(0);
      const in2d = await Promise.all(chunks);
      expect(in2d.filter((c) => c.three).map((c) => c.url)).toEqual([]);
      await go('#/kdtree?view=3d&step=4');
      expect((await Promise.all(chunks)).filter((c) => c.three).length).toBeGreaterThan(0);
      // Ready only once the 3D picture has rendered: it is there, not blank, at the link's step.
      expect(await litPixels(page, '.widget[data-widget="kd-traversal"] canvas.view3d')).toBeGreaterThan(0);
      expect(await page.evaluate(() => window.location.hash)).toContain('step=4');
      expect(await page.locator('.loading-3d').count()).toBe(0);
    } finally {
      page.off('response', listen);
    }
  });
});

describe('the projector layout', () => {
  it('at 1280x720 every structure page shows the picture, the stepper, the caption and the lit code line without scrolling', async () => {
    const off: string[] = [];
    for (const id of PAGES) {
      await go(`#/${id}`);
      for (let i = 0; i < 3; i++) await page.getByTestId('step-forward').first().click();
      await ready(page);
      // The code panel scrolls its lit line into view on the next frame.
      await page.waitForFunction(() => {
        const line = document.querySelector('.code-line.current');
        const body = line?.closest('.code-body');
        if (!line || !body) return false;
        const l = line.getBoundingClientRect(), b = body.getBoundingClientRect();
        return l.top >= b.top && l.bottom <= b.bottom;
      }, null, { timeout: 5000 }).catch(() => off.push(`${id}: no lit code line in view of its panel`));
      for (const selector of ['.widget .canvas-wrap', '.widget .stepper', '.widget .step-caption', '.code-line.current']) {
        const r = await rect(selector);
        if (!r) off.push(`${id}: ${selector} missing`);
        else if (r.top < 0 || r.bottom > 720 || r.left < 0 || r.right > 1280) off.push(`${id}: ${selector} at ${Math.round(r.top)}..${Math.round(r.bottom)}`);
      }
      expect(await page.evaluate(() => window.scrollY)).toBe(0);
    }
    expect(off).toEqual([]);
  });

  it('at 1920x1080 the picture grows with the screen', async () => {
    await page.setViewportSize({ width: 1920, height: 1080 });
    await go('#/kdtree');
    const r = (await rect('.widget .canvas-wrap'))!;
    expect(r.bottom - r.top).toBeGreaterThan(600);
    expect(r.right - r.left).toBeGreaterThan(600);
  });

  it('at 800 px wide no page scrolls sideways', async () => {
    await page.setViewportSize({ width: 800, height: 720 });
    const wide: string[] = [];
    for (const hash of ['#/', ...PAGES.map((id) => `#/${id}`), '#/kdtree?part=build', '#/bvh?part=spheres', '#/lab']) {
      await go(hash);
      const width = await page.evaluate(() => document.documentElement.scrollWidth);
      if (width > 800) wide.push(`${hash}: ${width} px`);
    }
    expect(wide).toEqual([]);
    await page.setViewportSize({ width: 1280, height: 720 });
  });

  it('the skip link is the first tab stop and moves the focus to the page', async () => {
    await go('#/kdtree');
    await page.reload();
    await ready(page);
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.getAttribute('data-testid'))).toBe('skip-link');
    await page.keyboard.press('Enter');
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('app');
    // The skip link is no route: the page stays.
    expect(await page.evaluate(() => window.location.hash)).toMatch(/^#\/kdtree/);
  });
});

describe('in Russian', () => {
  it('no string on any page is only in English', async () => {
    await page.evaluate(() => localStorage.setItem('spl.lang', 'ru'));
    await page.reload();
    const english: string[] = [];
    try {
    for (const hash of ['#/', '#/lessons', ...PAGES.map((id) => `#/${id}`), '#/kdtree?part=build', '#/bsp?part=painter', '#/layouts?part=image']) {
      await go(hash);
      if (await page.getByTestId('step-forward').count()) await page.getByTestId('step-forward').first().click();
      await ready(page);
      // Visible text nodes and labels, except code, formulas and the app's name.
      const texts = await page.evaluate(() => {
        const skip = '.code-panel, .katex, code, kbd, pre, script, style, .brand';
        const out: string[] = [];
        const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
        for (let n = walker.nextNode(); n; n = walker.nextNode()) {
          const parent = n.parentElement;
          if (!parent || parent.closest(skip) || (parent.tagName !== 'OPTION' && !parent.checkVisibility())) continue;
          if (n.textContent!.trim()) out.push(n.textContent!.trim());
        }
        for (const e of document.querySelectorAll('[aria-label], [title]')) {
          if (!e.closest(skip)) out.push(e.getAttribute('aria-label') ?? e.getAttribute('title')!);
        }
        return out;
      });
      for (const text of texts) for (const word of englishWords(text)) english.push(`${hash}: "${word}" in «${text.slice(0, 80)}»`);
    }
    } finally {
      await page.evaluate(() => localStorage.setItem('spl.lang', 'en'));
      await page.reload();
    }
    expect([...new Set(english)]).toEqual([]);
  });
});

describe('links a lecturer may get wrong', () => {
  it('step=99999 shows the last step and says so; ox=NaN says it is not a number and what is used', async () => {
    await go('#/kdtree?step=99999&ox=NaN');
    const notes = (await page.getByTestId('notice').allInnerTexts()).join(' ');
    const last = await page.getByTestId('step-position').first().innerText();
    const [shown, total] = last.split('/').map((s) => Number(s.trim()));
    expect(shown).toBe(total);
    expect(notes).toContain(`step=99999 is past the last step; showing the last step, ${total}.`);
    expect(notes).toContain('ox="NaN" is not a number; using the default ray\'s ox instead.');
    expect(notes).not.toMatch(/using NaN/);
  });

  it('a comparison of 2000 primitives and 100 000 rays shows progress, keeps the page alive and can be cancelled', async () => {
    await page.evaluate(() => { window.location.hash = '#/kdtree?part=compare&count=2000&rays=100000'; });
    // The worker says which build it is on; meanwhile the page answers (this script runs) and is not ready.
    await page.getByTestId('kd-compare-progress-text').filter({ hasText: /^Building centre \(1 of 5\)… 0 of 500000 ray walks done$/ }).waitFor();
    expect(await page.locator('.kd-compare').getAttribute('data-ready')).toBe('false');
    expect(await page.getByTestId('kd-compare-progress').isVisible()).toBe(true);
    await page.getByTestId('kd-compare-cancel').click();
    await ready(page);
    expect(await page.getByTestId('kd-compare-progress-text').innerText()).toMatch(/^Cancelled after \d+ of 500000 ray walks/);
    const rows = await page.getByTestId('kd-compare-row').allInnerTexts();
    expect(rows).toHaveLength(5);
    // A row built counts the rays it traced, and those agree with brute force; the rest say they were not built.
    for (const row of rows) expect(row).toMatch(/all agree( \(\d+ of 100000 rays\))?$|no rays traced$|not built \(cancelled\)$/);
    expect(rows.at(-1)).toMatch(/not built \(cancelled\)$/);
    expect(errors).toEqual([]);
  });

  it('a smaller comparison runs to the end in the worker, every build agreeing with brute force', async () => {
    await go('#/kdtree?part=compare&count=400&rays=20000');
    expect(await page.getByTestId('kd-compare-progress').isHidden()).toBe(true);
    const rows = await page.getByTestId('kd-compare-row').allInnerTexts();
    expect(rows).toHaveLength(5);
    for (const row of rows) expect(row).toMatch(/all agree$/);
  });
});

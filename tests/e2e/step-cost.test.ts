/**
 * What one step asks of the browser, counted (never timed): how many elements
 * have their style recalculated, read from Chromium's own trace. A page of
 * about 1,000 to 3,000 elements should restyle a few dozen on a step: the
 * caption, the position, the state rows, the lit code line.
 *
 * It guards against two slips that made every step restyle the whole widget
 * (10-60 ms a step in software Chromium): a `:has()` rule with a universal
 * subject (`.widget:has(> .panels) > *`, styles.css), and panels made again
 * every step instead of written in place (src/views/panels).
 */
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { closeBrowser, getBrowser, open, ready } from './helpers';

afterAll(closeBrowser);

interface TraceEvent { name: string; ph: string; pid: number; tid: number; args?: { name?: string; elementCount?: number } }

/** Presses ArrowRight once and returns how many elements the renderer restyled until the widget was ready again. */
async function restyledByStep(page: Page): Promise<number> {
  const browser = await getBrowser();
  await browser.startTracing(page, { categories: ['devtools.timeline'] });
  await page.keyboard.press('ArrowRight');
  await ready(page);
  // One more frame, so that what the step left for the next frame is counted too.
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  const { traceEvents } = JSON.parse((await browser.stopTracing()).toString()) as { traceEvents: TraceEvent[] };
  const mainThreads = new Set(traceEvents.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain').map((e) => `${e.pid}:${e.tid}`));
  return traceEvents
    .filter((e) => e.name === 'UpdateLayoutTree' && e.ph === 'X' && mainThreads.has(`${e.pid}:${e.tid}`))
    .reduce((sum, e) => sum + (e.args?.elementCount ?? 0), 0);
}

describe('the cost of a step, in elements', () => {
  it('a step restyles a few dozen elements, not the widget; the state rows and the caption are written in place', async () => {
    for (const hash of ['#/kdtree?part=traversal', '#/bvh?part=traversal', '#/bsp?part=build']) {
      const { page, errors } = await open(hash, { width: 1280, height: 720 });
      await page.waitForSelector('.widget[data-widget] .stepper');
      await ready(page);
      const elements = await page.evaluate(() => document.querySelectorAll('.widget *').length);
      expect(elements, hash).toBeGreaterThan(500);
      // The first step after the load may still meet the code's late colouring; count the second.
      await page.keyboard.press('ArrowRight');
      await ready(page);
      // Tag the first state row and the caption's text: a step that made them again would drop the tags.
      await page.evaluate(() => {
        (document.querySelector('.state-table tr') as HTMLElement & { tagged?: boolean }).tagged = true;
        (document.querySelector('[data-testid="step-caption"]')!.firstChild as Text & { tagged?: boolean }).tagged = true;
      });
      const before = await page.getByTestId('step-caption').first().textContent();
      const restyled = await restyledByStep(page);
      expect(await page.getByTestId('step-caption').first().textContent(), hash).not.toBe(before);
      expect(restyled, `${hash}: elements restyled by one step, of ${elements} in the widget`).toBeLessThan(150);
      const kept = await page.evaluate(() => [
        (document.querySelector('.state-table tr') as HTMLElement & { tagged?: boolean }).tagged === true,
        (document.querySelector('[data-testid="step-caption"]')!.firstChild as Text & { tagged?: boolean }).tagged === true,
      ]);
      expect(kept, hash).toEqual([true, true]);
      expect(errors, hash).toEqual([]);
      await page.close();
    }
  });
});

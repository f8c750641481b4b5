import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { KdScene2, emptyKdHit, type KdLeafTest } from '../../src/core/kdtree';
import { CacheSimulator, KdLayoutScratch, buildLayout, traverseKdLayout } from '../../src/core/layout';
import { prepareRay, slabEntry } from '../../src/core/geometry/ray';
import { randomBoxes2 } from '../../src/core/scenes/scenes2d';
import { canvasSignature, closeBrowser, litPixels, open, ready } from './helpers';

afterAll(closeBrowser);

/** The state panel as label -> value. */
async function state(page: Page): Promise<Record<string, string>> {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll('.state-table tr')].map((tr) => [tr.querySelector('th')!.textContent!, tr.querySelector('td')!.textContent!])));
}

async function total(page: Page): Promise<number> {
  return Number((await page.getByTestId('step-position').innerText()).split('/')[1]);
}

/** The misses of a walk computed by the core alone: the widget's default 2D kd scene (12 seeded boxes, median build, one box a leaf). */
function coreMisses(layoutName: 'breadth-first' | 'pointer' | 'treelet', ray: { origin: [number, number, number]; direction: [number, number, number] }, lines: number): { misses: number; lines: number } {
  const boxes = randomBoxes2(12, 3);
  const scene = new KdScene2({ boxes }, { strategy: 'median', leafSize: 1 });
  const b = scene.primitives.bounds;
  const test: KdLeafTest = (i, r, tMin, tMax, out) => {
    const t = slabEntry(r, b[6 * i], b[6 * i + 1], -1, b[6 * i + 3], b[6 * i + 4], 1, tMin, tMax);
    if (t === Infinity) return false;
    out.t = t; out.u = 0; out.v = 0;
    return true;
  };
  const layout = buildLayout(scene.tree, layoutName);
  const cache = new CacheSimulator([{ sizeBytes: 64 * lines, lineBytes: 64, ways: lines }]);
  traverseKdLayout(layout, prepareRay(ray), test, false, emptyKdHit(), new KdLayoutScratch(layout), cache);
  return { misses: cache.stats()[0].misses, lines: cache.stats()[0].accesses };
}

describe('the layouts page', () => {
  for (const hash of ['#/layouts', '#/layouts?view=3d', '#/layouts?part=bvh', '#/layouts?part=bvh&view=3d', '#/layouts?part=search', '#/layouts?part=image', '#/layouts?part=matrix']) {
    it(`${hash} loads without console errors`, async () => {
      const { page, errors } = await open(hash);
      await page.waitForSelector('[data-widget]');
      await ready(page);
      expect(errors).toEqual([]);
      await page.close();
    });
  }

  it('a kd walk: its misses, counted on the page, are the ones the core counts for the same tree, ray and cache', async () => {
    const ray = { origin: [0.02, 0.1, 0] as [number, number, number], direction: [1, 0.7, 0] as [number, number, number] };
    const { page, errors } = await open('#/layouts?ox=0.02&oy=0.1&oz=0&dx=1&dy=0.7&dz=0');
    const steps = await total(page);
    expect(steps).toBeGreaterThan(5);
    const seen = { miss: false, hit: false };
    for (let i = 0; i < steps; i++) {
      await page.keyboard.press('ArrowRight');
      if (await page.locator('.mem-line.miss').count()) seen.miss = true;
      if (await page.locator('.mem-line.hit').count()) seen.hit = true;
    }
    const expected = coreMisses('breadth-first', ray, 4);
    expect((await state(page))['misses / lines read so far']).toBe(`${expected.misses} / ${expected.lines}`);
    // The table's row for this layout says the same for "this ray".
    const row = page.locator('[data-testid="layout-table"] tr[data-layout="breadth-first"] td');
    expect(Number(await row.nth(4).innerText())).toBe(expected.misses);
    expect(seen).toEqual({ miss: true, hit: true });
    await expect(page.locator('.code-line.current').innerText()).resolves.toMatch(/@step (hit|miss)/);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the layout picker lays the same tree out again: other colours, other misses, as the core says', async () => {
    const ray = { origin: [0.02, 0.1, 0] as [number, number, number], direction: [1, 0.7, 0] as [number, number, number] };
    const { page, errors } = await open('#/layouts?ox=0.02&oy=0.1&oz=0&dx=1&dy=0.7&dz=0&lines=2');
    const before = await page.locator('.line-tree').innerHTML();
    await page.getByTestId('memory-layout').selectOption('pointer');
    await ready(page);
    expect(await page.locator('.line-tree').innerHTML()).not.toBe(before);
    expect(page.url()).toMatch(/layout=pointer/);
    await page.keyboard.press('End');
    const expected = coreMisses('pointer', ray, 2);
    expect((await state(page))['misses / lines read so far']).toBe(`${expected.misses} / ${expected.lines}`);
    await expect(page.locator('[data-testid="layout-table"] tr.current').getAttribute('data-layout')).resolves.toBe('pointer');
    // The heap: allocator headers and other objects' chunks are drawn in the strip.
    expect(await page.locator('.mem-cell.header').count()).toBeGreaterThan(0);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a search in the search tree reads one node a level and ends at a leaf', async () => {
    const { page, errors } = await open('#/layouts?part=search');
    const steps = await total(page);
    await page.keyboard.press('End');
    expect((await state(page)).step).toBe('leaf');
    await expect(page.getByTestId('step-caption').innerText()).resolves.toMatch(/found|not in the tree/);
    // 32 keys, balanced by the median: 5 levels of separators, then the leaf.
    expect(steps).toBe(6);
    await expect(page.locator('.code-line.current').innerText()).resolves.toContain('@step leaf');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the 3D view draws the mesh and the visited boxes', async () => {
    const { page, errors } = await open('#/layouts?view=3d&step=6');
    await ready(page);
    expect(await litPixels(page, 'canvas.view3d')).toBeGreaterThan(2000);
    expect(await page.locator('.mem-line').count()).toBeGreaterThan(0);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('class Image: reading by columns misses on every read row by row and once a 4 x 4 block in Z-order', async () => {
    const { page, errors } = await open('#/layouts?part=image');
    // 16 x 16 float32 pixels, 4 lines of 16 pixels: a column touches 16 lines (all miss, row-major); in Z-order a column
    // of blocks is 4 lines, reused by the next three columns: 16 blocks, 16 misses.
    const cell = (layout: string, col: number) => page.locator(`[data-testid="zorder-table"] tr[data-layout="${layout}"] td`).nth(col).innerText();
    await expect(cell('row-major', 2)).resolves.toBe('256 / 256');
    await expect(cell('z-order', 2)).resolves.toBe('16 / 256');
    await expect(cell('row-major', 1)).resolves.toBe('16 / 256');
    const before = await canvasSignature(page, 'canvas.view2d');
    await page.keyboard.press('End');
    await ready(page);
    expect((await state(page))['misses / reads so far']).toBe('256 / 256');
    expect(await canvasSignature(page, 'canvas.view2d')).not.toBe(before);
    await page.getByTestId('zorder-layout').selectOption('z-order');
    await page.keyboard.press('End');
    expect((await state(page))['misses / reads so far']).toBe('16 / 256');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('class Matrix: stepping C = A * B lights the multiply-add line', async () => {
    const { page, errors } = await open('#/layouts?part=matrix&size=4');
    await page.keyboard.press('ArrowRight');
    await expect(page.locator('.code-line.current').innerText()).resolves.toContain('@step multiply-add');
    await expect(page.getByTestId('step-caption').innerText()).resolves.toContain('C[0][0] += A[0][0] * B[0][0]');
    // 4 x 4 x 4 multiply-adds.
    expect(await total(page)).toBe(64);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('is linked from the home page and from the kd-tree and BVH pages', async () => {
    const { page } = await open('#/');
    await expect(page.getByTestId('card-layouts').getAttribute('href')).resolves.toBe('#/layouts');
    for (const from of ['kdtree', 'bvh']) {
      await page.goto(page.url().replace(/#.*$/, `#/${from}`));
      await page.waitForSelector('[data-widget]');
      await expect(page.getByTestId('related-layouts').getAttribute('href')).resolves.toBe('#/layouts');
    }
    await page.close();
  });

  for (const lang of ['en', 'ru']) {
    it(`lesson 09 (${lang}): every slide opens, its widgets run, no console errors; its exercise is graded by the cache`, async () => {
      const { page, errors } = await open(`#/lessons/${lang}/09-layouts/1`);
      await page.waitForFunction(() => document.querySelector('[data-testid="slide-number"]')?.textContent?.startsWith('1 /'));
      const count = Number((await page.getByTestId('slide-number').innerText()).split('/')[1]);
      const widgets = new Set<string>();
      let exercises = 0;
      for (let slide = 1; slide <= count; slide++) {
        // The slide the last PageDown turned to, mounted and drawn.
        await page.waitForFunction((n) => document.querySelector('[data-testid="slide-number"]')?.textContent?.startsWith(`${n} /`), slide);
        await ready(page);
        for (const w of await page.locator('[data-widget]').evaluateAll((els) => els.map((e) => e.getAttribute('data-widget')!))) widgets.add(w);
        if (await page.locator('.slide [data-testid="exercise"]').count()) {
          await hitOrMiss(page, lang);
          exercises++;
        }
        await page.keyboard.press('PageDown');
      }
      expect([...widgets].sort()).toEqual(['layout-memory', 'layout-zorder']);
      expect(exercises).toBe(1);
      expect(errors).toEqual([]);
      await page.close();
    });
  }
});

/**
 * The lesson's "hit or miss?" exercise: one answer right, one wrong. The truth is read off the
 * memory strip after the step (a line drawn as a miss), not from the exercise; the explanation
 * must be that step's caption.
 */
async function hitOrMiss(page: Page, lang: string): Promise<void> {
  const widget = page.locator('.slide .widget[data-widget="layout-memory"]');
  const exercise = widget.getByTestId('exercise');
  const next = async () => {
    await widget.getByTestId('step-forward').click();
    await ready(page);
    const seen = { answer: await widget.locator('.mem-line.miss').count() > 0 ? 'miss' : 'hit', caption: await widget.getByTestId('step-caption').innerText() };
    await widget.getByTestId('step-back').click();
    await ready(page);
    return seen;
  };
  await expect(exercise.getByTestId('exercise-prompt').innerText()).resolves.toMatch(lang === 'en' ? /reads node \d+/ : /читает узел \d+/);
  const first = await next();
  await exercise.getByTestId(`exercise-choice-${first.answer}`).click();
  const verdict = exercise.getByTestId('exercise-verdict');
  await expect(verdict.getAttribute('data-grade')).resolves.toBe('right');
  await expect(verdict.innerText()).resolves.toContain(first.caption);
  await exercise.getByTestId('exercise-next').click();
  await ready(page);
  const second = await next();
  await exercise.getByTestId(`exercise-choice-${second.answer === 'hit' ? 'miss' : 'hit'}`).click();
  await expect(verdict.getAttribute('data-grade')).resolves.toBe('wrong');
  await expect(verdict.innerText()).resolves.toMatch(lang === 'en' ? /^Not this one/ : /^Не так/);
  await expect(verdict.innerText()).resolves.toContain(second.caption);
  await expect(exercise.getByTestId('exercise-tally').innerText()).resolves.toContain(lang === 'en' ? '1 right of 2' : 'верно 1 из 2');
  // Esc gives the keys back to the deck, so that PageDown turns the slide again.
  await page.keyboard.press('Escape');
}

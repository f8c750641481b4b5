import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { canvasSignature, closeBrowser, litPixels, open, rayOriginHandle, ready } from './helpers';

afterAll(closeBrowser);

/** The state panel as label -> value. */
async function state(page: Page): Promise<Record<string, string>> {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll('.state-table tr')].map((tr) => [tr.querySelector('th')!.textContent!, tr.querySelector('td')!.textContent!])));
}

describe('the regular-grid page', () => {
  for (const hash of ['#/grid?part=dda', '#/grid?part=dda&view=3d', '#/grid?part=precision', '#/grid?part=stadium']) {
    it(`${hash} loads without console errors`, async () => {
      const { page, errors } = await open(hash);
      await page.waitForSelector('[data-widget]');
      await ready(page);
      expect(errors).toEqual([]);
      await page.close();
    });
  }

  it('stepping the DDA changes the picture, the lit line and tMax; the walk meets the mailbox and stops at a hit', async () => {
    const { page, errors } = await open('#/grid');
    await ready(page);
    const before = await canvasSignature(page, 'canvas.view2d');
    const steps: string[] = [];
    const total = Number((await page.getByTestId('step-position').innerText()).split('/')[1]);
    expect(total).toBeGreaterThan(10);
    const tMax = new Set<string>();
    for (let i = 0; i < total; i++) {
      await page.keyboard.press('ArrowRight');
      const s = await state(page);
      steps.push(s.step);
      tMax.add(s.tMax);
    }
    await ready(page);
    expect(await canvasSignature(page, 'canvas.view2d')).not.toBe(before);
    expect(steps[0]).toBe('enter-grid');
    expect(steps).toContain('step');
    expect(steps).toContain('mailbox-skip');
    expect(steps[steps.length - 1]).toBe('stop');
    // tMax changes as the walk goes (one axis grows by tDelta each step).
    expect(tMax.size).toBeGreaterThan(4);
    const s = await state(page);
    expect(Number(s['mailbox skips'].split(' ')[0])).toBeGreaterThan(0);
    await expect(page.locator('.code-panel').first().locator('.code-line.current').innerText()).resolves.toContain('@step stop');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a step of the walk lights the axis branch of ddaStep in dda.ts', async () => {
    const { page } = await open('#/grid');
    for (let i = 0; i < 40; i++) {
      await page.keyboard.press('ArrowRight');
      if ((await state(page)).step === 'step') break;
    }
    const axis = (await state(page))['axis stepped'];
    await expect(page.locator('.grid-side .code-line.current').innerText()).resolves.toContain(`@step dda-step-${axis}`);
    await page.close();
  });

  it('dragging the ray origin re-records the walk', async () => {
    const { page } = await open('#/grid');
    await page.keyboard.press('End');
    const before = JSON.stringify(await state(page));
    const signature = await canvasSignature(page, 'canvas.view2d');
    const box = (await page.locator('canvas.view2d').boundingBox())!;
    const origin = await rayOriginHandle(page);
    expect(origin).not.toBeNull();
    await page.mouse.move(box.x + origin![0], box.y + origin![1]);
    await page.mouse.down();
    await page.mouse.move(box.x + origin![0], box.y + origin![1] - 150, { steps: 5 });
    await page.mouse.up();
    await ready(page);
    expect(await canvasSignature(page, 'canvas.view2d')).not.toBe(signature);
    expect(page.url()).toMatch(/oy=/);
    await page.keyboard.press('End');
    expect(JSON.stringify(await state(page))).not.toBe(before);
    await page.close();
  });

  it('the resolution field rebuilds the grid, and bad input says why and keeps the last grid', async () => {
    const { page, errors } = await open('#/grid');
    const before = await page.getByTestId('step-position').innerText();
    await page.getByTestId('grid-resolution').fill('16');
    await page.getByTestId('grid-resolution').dispatchEvent('change');
    await ready(page);
    expect(page.url()).toMatch(/resolution=16/);
    expect(await page.getByTestId('step-position').innerText()).not.toBe(before);
    await page.getByTestId('grid-resolution').fill('0');
    await page.getByTestId('grid-resolution').dispatchEvent('change');
    await expect(page.getByTestId('grid-error').innerText()).resolves.toMatch(/from 1 to 64/);
    expect(page.url()).toMatch(/resolution=16/);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the 3D view draws the mesh and the voxels, and a click re-aims the ray', async () => {
    const { page, errors } = await open('#/grid?view=3d');
    await ready(page);
    for (let i = 0; i < 8; i++) await page.keyboard.press('ArrowRight');
    await ready(page);
    expect(await litPixels(page, 'canvas.view3d')).toBeGreaterThan(2000);
    const before = await page.getByTestId('step-position').innerText();
    const box = (await page.locator('canvas.view3d').boundingBox())!;
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await ready(page);
    expect(await page.getByTestId('step-position').innerText()).not.toBe(before);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('float32 leaves the exact path, float64 and the integer walk do not; the table comes from the core', async () => {
    const { page, errors } = await open('#/grid?part=precision');
    const f32 = Number(await page.getByTestId('precision-f32').getAttribute('data-divergence'));
    const f64 = Number(await page.getByTestId('precision-f64').getAttribute('data-divergence'));
    expect(f32).toBeGreaterThan(0);
    expect(f32).toBeLessThan(5000);
    expect(f64).toBe(-1);
    await page.waitForSelector('[data-testid="precision-row"]');
    const rows = await page.getByTestId('precision-row').allInnerTexts();
    expect(rows.length).toBe(5);
    expect(rows[0]).toMatch(/float32/);
    // Fewer cells than the divergence: float32 stays on the path.
    await page.getByTestId('precision-cells').fill(String(Math.max(10, f32 - 5)));
    await page.getByTestId('precision-cells').dispatchEvent('change');
    expect(Number(await page.getByTestId('precision-f32').getAttribute('data-divergence'))).toBe(-1);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the teapot in a stadium: measured rows for grid, octree and kd-tree; the grid does by far the most work', async () => {
    const { page, errors } = await open('#/grid?part=stadium');
    await page.waitForFunction(() => document.querySelectorAll('[data-testid="stadium-row"]').length === 3, undefined, { timeout: 30000 });
    // Counters, not milliseconds: triangle tests a ray, counted by each structure.
    // Each cell keeps its number in data-value (the text is in the interface's number format).
    const tests = async (name: string) => Number(await page.locator(`[data-structure="${name}"] [data-testid="stadium-tests"]`).getAttribute('data-value'));
    const hits = async (name: string) => page.locator(`[data-structure="${name}"] [data-testid="stadium-hits"]`).innerText();
    const [grid, octree, kd] = [await tests('grid'), await tests('octree'), await tests('kdtree')];
    expect(grid).toBeGreaterThan(20 * octree);
    expect(grid).toBeGreaterThan(20 * kd);
    expect(await hits('octree')).toBe(await hits('grid'));
    expect(await hits('kdtree')).toBe(await hits('grid'));
    expect(errors).toEqual([]);
    await page.close();
  }, 40000);

  it('a bad link parameter falls back with a note', async () => {
    const { page, errors } = await open('#/grid?resolution=999');
    const notes = (await page.getByTestId('notice').allInnerTexts()).join(' ');
    expect(notes).toMatch(/resolution="999" is outside/);
    expect(errors).toEqual([]);
    await page.close();
  });
});

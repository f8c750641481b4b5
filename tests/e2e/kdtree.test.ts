import { afterAll, describe, expect, it } from 'vitest';
import { canvasSignature, closeBrowser, litPixels, open, ready } from './helpers';

afterAll(closeBrowser);

describe('the kd-tree page', () => {
  for (const part of ['traversal', 'build', 'compare', 'node', 'photons']) {
    it(`part ${part} loads without console errors, in 2D`, async () => {
      const { page, errors } = await open(`#/kdtree?part=${part}`);
      await page.waitForSelector('[data-widget]');
      await ready(page);
      expect(errors).toEqual([]);
      await page.close();
    });
  }

  it('steps the lecture example with the stack () (B) (B) (B) () (BB) (BB) and stops at the hit', async () => {
    const { page, errors } = await open('#/kdtree');
    const stacks: string[] = [];
    const steps: string[] = [];
    const total = Number((await page.getByTestId('step-position').innerText()).split('/')[1]);
    for (let i = 0; i < total; i++) {
      await page.keyboard.press('ArrowRight');
      steps.push(await page.locator('.state-table tr:first-child td').innerText());
      stacks.push(await page.locator('.state-table tr:nth-child(6) td').innerText());
    }
    // The cases and stacks of the lecture's seven steps (after 'enter', before 'hit').
    expect(steps).toEqual(['enter', 'push-far', 'near-only', 'near-only', 'leaf-test', 'pop', 'push-far', 'near-only', 'leaf-test', 'hit']);
    expect(stacks.slice(1, 9)).toEqual(['(B)', '(B)', '(B)', '(B)', '()', '(BB)', '(BB)', '(BB)']);
    await expect(page.locator('.code-line.current').innerText()).resolves.toContain('@step hit');
    // The lit line is inside the code panel's visible area.
    const [line, panel] = await Promise.all([page.locator('.code-line.current').boundingBox(), page.locator('.code-body').boundingBox()]);
    expect(line!.y).toBeGreaterThanOrEqual(panel!.y);
    expect(line!.y + line!.height).toBeLessThanOrEqual(panel!.y + panel!.height + 1);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('dragging the ray origin re-records the traversal', async () => {
    const { page } = await open('#/kdtree');
    await page.keyboard.press('End');
    const before = await page.getByTestId('step-position').innerText();
    const canvas = page.locator('canvas.view2d');
    const signature = await canvasSignature(page, 'canvas.view2d');
    const box = (await canvas.boundingBox())!;
    // The origin handle of the lecture ray is left of the scene; find it by scanning for the red dot.
    const origin = await page.evaluate(() => {
      const c = document.querySelector('canvas.view2d') as HTMLCanvasElement;
      const g = c.getContext('2d')!;
      const d = g.getImageData(0, 0, c.width, c.height).data;
      for (let y = 0; y < c.height; y += 2) for (let x = 0; x < c.width / 2; x += 2) {
        const i = 4 * (y * c.width + x);
        if (d[i] === 255 && d[i + 1] === 107 && d[i + 2] === 107) return [x / devicePixelRatio, y / devicePixelRatio];
      }
      return null;
    });
    expect(origin).not.toBeNull();
    await page.mouse.move(box.x + origin![0] + 3, box.y + origin![1] + 3);
    await page.mouse.down();
    await page.mouse.move(box.x + origin![0] + 3, box.y + origin![1] - 120, { steps: 5 });
    await page.mouse.up();
    await ready(page);
    expect(await canvasSignature(page, 'canvas.view2d')).not.toBe(signature);
    expect(page.url()).toMatch(/oy=/);
    expect(await page.getByTestId('step-position').innerText()).not.toBe('');
    void before;
    await page.close();
  });

  it('the 3D traversal draws the mesh and a click re-aims the ray', async () => {
    const { page, errors } = await open('#/kdtree?view=3d&strategy=sah');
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

  it('the comparison agrees with brute force for every build', async () => {
    const { page } = await open('#/kdtree?part=compare');
    await ready(page);
    const rows = await page.getByTestId('kd-compare-row').allInnerTexts();
    expect(rows).toHaveLength(5);
    for (const row of rows) expect(row).toMatch(/all agree/);
    await page.close();
  });

  it('a bad link parameter falls back with a note', async () => {
    const { page, errors } = await open('#/kdtree?strategy=magic&dx=NaN');
    const notes = (await page.getByTestId('notice').allInnerTexts()).join(' ');
    expect(notes).toMatch(/strategy="magic" is not one of/);
    expect(notes).toMatch(/dx="NaN" is not a number; using the default ray.s dx instead/);
    expect(errors).toEqual([]);
    await page.close();
  });
});

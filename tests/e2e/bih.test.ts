import { afterAll, describe, expect, it } from 'vitest';
import { Bih2 } from '../../src/core/bih';
import { randomBoxes2 } from '../../src/core/scenes/scenes2d';
import { canvasSignature, closeBrowser, litPixels, open, ready } from './helpers';

afterAll(closeBrowser);

describe('the BIH page', () => {
  for (const [part, view] of [['traversal', '2d'], ['traversal', '3d'], ['bart', '2d']] as const) {
    it(`part ${part} loads without console errors (${view})`, async () => {
      const { page, errors } = await open(`#/bih?part=${part}&view=${view}`);
      await page.waitForSelector('[data-widget]');
      await ready(page);
      expect(errors).toEqual([]);
      await page.close();
    });
  }

  it("shows the root's two planes as the core stores them", async () => {
    // The widget's default scene: 10 seeded boxes (seed 1, at most 0.16 a side), one a leaf.
    const tree = new Bih2({ boxes: randomBoxes2(10, 1, 0.16) }, { maxLeafSize: 1 }).tree;
    const { page, errors } = await open('#/bih');
    await page.keyboard.press('ArrowRight');
    await ready(page);
    const widget = page.locator('[data-widget="bih-traversal"]');
    expect(await widget.getAttribute('data-node')).toBe('0');
    expect(Number(await widget.getAttribute('data-clip-l'))).toBe(tree.clipL(0));
    expect(Number(await widget.getAttribute('data-clip-r'))).toBe(tree.clipR(0));
    const state = await page.getByTestId('state-panel').innerText();
    expect(state).toContain(tree.clipL(0).toFixed(4));
    expect(state).toContain(tree.clipR(0).toFixed(4));
    await expect(page.locator('.code-line.current').innerText()).resolves.toContain('@step visit');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('stepping changes the picture and the lit line; the 3D view is not blank', async () => {
    const { page, errors } = await open('#/bih');
    await page.keyboard.press('ArrowRight');
    await ready(page);
    const one = await canvasSignature(page, 'canvas.view2d');
    const lines = new Set<string>();
    const total = Number((await page.getByTestId('step-position').innerText()).split('/')[1]);
    for (let i = 1; i < total; i++) {
      lines.add(await page.locator('.code-line.current').innerText());
      await page.keyboard.press('ArrowRight');
    }
    lines.add(await page.locator('.code-line.current').innerText());
    await ready(page);
    expect(await canvasSignature(page, 'canvas.view2d')).not.toBe(one);
    // The default ray meets both planes' cases, pushes, pops and a hit: every step's line is lit on the way.
    expect(lines.size).toBe(5);
    expect(await page.getByTestId('step-caption').innerText()).toMatch(/hit|Pop|Снимаем/);
    const three = await open('#/bih?view=3d&step=4');
    await ready(three.page);
    expect(await litPixels(three.page, 'canvas.view3d')).toBeGreaterThan(2000);
    expect(three.errors).toEqual([]);
    await three.page.close();
    expect(errors).toEqual([]);
    await page.close();
  });

  it('bih-bart measures nothing on load, then runs one small frame on Run and fills the table', async () => {
    const { page, errors } = await open('#/bih?part=bart&frames=1&width=12&triangles=8000');
    await page.waitForTimeout(200);
    expect(await page.getByTestId('bart-primary-fps-kd').innerText()).toBe('—');
    await page.getByTestId('bart-run').click();
    await page.waitForSelector('[data-widget="bih-bart"][data-done="true"]', { timeout: 60_000 });
    for (const id of ['primary-fps-kd', 'primary-fps-bih', 'full-fps-kd', 'full-fps-bih', 'primary-ms-kd', 'full-ms-bih']) {
      const text = await page.getByTestId(`bart-${id}`).innerText();
      expect(Number(text.replace(/,/g, ''))).toBeGreaterThan(0);
    }
    expect(await page.getByTestId('bart-notes').innerText()).toMatch(/Same primary hits: yes/);
    expect(errors).toEqual([]);
    await page.close();
  }, 90_000);
});

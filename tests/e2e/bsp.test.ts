import { afterAll, describe, expect, it } from 'vitest';
import { buildBsp, lectureFloorPlan, traverseFromEye, BSP_BUILD_STEPS } from '../../src/core/bsp';
import { record } from '../../src/core/trace';
import type { BspBuildEvent } from '../../src/core/bsp';
import { canvasSignature, closeBrowser, litPixels, open, ready } from './helpers';

afterAll(closeBrowser);

/** The default painter's eye of the widget (src/views/bsp/painter.ts, DEFAULT_EYE). */
const EYE: [number, number, number] = [0.42, 0.38, 0];

describe('the classic BSP page', () => {
  for (const [part, view] of [['build', '2d'], ['build', '3d'], ['painter', '2d'], ['cull', '2d'], ['3d', '2d']] as const) {
    it(`part ${part} loads without console errors (${view})`, async () => {
      const { page, errors } = await open(`#/bsp?part=${part}&view=${view}`);
      await page.waitForSelector('[data-widget]');
      await ready(page);
      expect(errors).toEqual([]);
      await page.close();
    });
  }

  it('stepping the build changes the picture, the caption and the lit code line', async () => {
    const { page, errors } = await open('#/bsp?part=build');
    await ready(page);
    const before = await canvasSignature(page, 'canvas.view2d');
    await page.keyboard.press('ArrowRight');
    await ready(page);
    expect(await canvasSignature(page, 'canvas.view2d')).not.toBe(before);
    await expect(page.locator('.code-line.current').innerText()).resolves.toContain('@step choose-splitter');
    await page.keyboard.press('ArrowRight');
    await expect(page.locator('.code-line.current').innerText()).resolves.toContain('@step classify');
    expect(await page.getByTestId('step-caption').innerText()).toMatch(/FRONT|BEHIND|ON|SPANS/);
    expect(page.url()).toMatch(/step=2/);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('shows a spanning segment cut into two fragments at the split step', async () => {
    const { events } = record<BspBuildEvent, unknown>((trace) => buildBsp(lectureFloorPlan(), { splitter: 'first' }, trace));
    const split = events.findIndex((e) => e.step === 'split');
    expect(split).toBeGreaterThan(0);
    const e = events[split] as Extract<BspBuildEvent, { step: 'split' }>;
    const { page, errors } = await open(`#/bsp?part=build&scene=floor&splitter=first&step=${split}`);
    await ready(page);
    const widget = page.locator('[data-widget="bsp-build"]');
    // Before the cut: the whole segment; after: its two pieces, named <n>f and <n>b.
    const name = String(e.polygon);
    expect((await widget.getAttribute('data-alive'))!.split(' ')).toContain(name);
    const before = await canvasSignature(page, 'canvas.view2d');
    await page.keyboard.press('ArrowRight');
    await ready(page);
    await expect(page.locator('.code-line.current').innerText()).resolves.toContain('@step split');
    const alive = (await widget.getAttribute('data-alive'))!.split(' ');
    expect(alive).toContain(`${name}f`);
    expect(alive).toContain(`${name}b`);
    expect(alive).not.toContain(name);
    expect(await page.getByTestId('step-caption').innerText()).toContain(`${name}f`);
    expect(await canvasSignature(page, 'canvas.view2d')).not.toBe(before);
    expect(BSP_BUILD_STEPS).toContain('split');
    expect(errors).toEqual([]);
    await page.close();
  });

  it("numbers the painter's order as the core's far-to-near walk from the default eye", async () => {
    const tree = buildBsp(lectureFloorPlan(), { splitter: 'first', seed: 1 });
    const order = traverseFromEye(tree, EYE, 'far-to-near');
    const { page, errors } = await open('#/bsp?part=painter&scene=floor');
    await page.keyboard.press('End');
    await ready(page);
    const shown = await page.locator('[data-testid="bsp-order"] li').evaluateAll((items) => items.map((li) => Number(li.getAttribute('data-fragment'))));
    expect(shown).toEqual(order);
    // near-to-far is the same walk with the two calls swapped.
    await page.getByTestId('bsp-order-select').selectOption('near-to-far');
    await ready(page);
    const reversed = await page.locator('[data-testid="bsp-order"] li').evaluateAll((items) => items.map((li) => Number(li.getAttribute('data-fragment'))));
    expect(reversed).toEqual(traverseFromEye(tree, EYE, 'near-to-far'));
    expect(errors).toEqual([]);
    await page.close();
  });

  it('dragging the eye re-records the painter\'s walk', async () => {
    const { page, errors } = await open('#/bsp?part=painter');
    await page.keyboard.press('End');
    await ready(page);
    const order = await page.locator('[data-widget="bsp-painter"]').getAttribute('data-order');
    const box = (await page.locator('canvas.view2d').boundingBox())!;
    // The eye is the largest patch of its red; find its centre.
    const eye = await page.evaluate(() => {
      const c = document.querySelector('canvas.view2d') as HTMLCanvasElement;
      const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      let sx = 0, sy = 0, n = 0;
      for (let y = 0; y < c.height; y++) for (let x = 0; x < c.width; x++) {
        const i = 4 * (y * c.width + x);
        if (d[i] === 255 && d[i + 1] === 107 && d[i + 2] === 107) { sx += x; sy += y; n++; }
      }
      return n ? [sx / n / devicePixelRatio, sy / n / devicePixelRatio] : null;
    });
    expect(eye).not.toBeNull();
    await page.mouse.move(box.x + eye![0], box.y + eye![1] + 2);
    await page.mouse.down();
    await page.mouse.move(box.x + eye![0] + 160, box.y + eye![1] - 150, { steps: 6 });
    await page.mouse.up();
    await ready(page);
    expect(await page.locator('[data-widget="bsp-painter"]').getAttribute('data-order')).not.toBe(order);
    expect(page.url()).toMatch(/ex=/);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the cull walk colours boxes and counts culled subtrees', async () => {
    const { page, errors } = await open('#/bsp?part=cull');
    await page.keyboard.press('End');
    await ready(page);
    const counts = await page.getByTestId('bsp-cull-counts').innerText();
    expect(counts).toMatch(/culled [1-9]/);
    expect(Number(await page.locator('[data-widget="bsp-cull"]').getAttribute('data-culled'))).toBeGreaterThan(0);
    expect(await litPixels(page, 'canvas.view2d')).toBeGreaterThan(1000);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the 3D room in BSP order differs from the same polygons in arbitrary order', async () => {
    const { page, errors } = await open('#/bsp?part=3d');
    await ready(page);
    expect(await litPixels(page, 'canvas.view3d')).toBeGreaterThan(5000);
    const bsp = await canvasSignature(page, 'canvas.view3d');
    await page.getByTestId('bsp-3d-order').selectOption('arbitrary');
    await ready(page);
    const arbitrary = await canvasSignature(page, 'canvas.view3d');
    expect(arbitrary).not.toBe(bsp);
    expect(page.url()).toMatch(/order=arbitrary/);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the 3D build draws the room and the splitter plane', async () => {
    const { page, errors } = await open('#/bsp?part=build&view=3d&step=3');
    await ready(page);
    expect(await litPixels(page, 'canvas.view3d')).toBeGreaterThan(5000);
    expect(errors).toEqual([]);
    await page.close();
  });
});

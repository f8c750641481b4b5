import { afterAll, describe, expect, it } from 'vitest';
import { canvasSignature, closeBrowser, litPixels, open, rayOriginHandle, ready } from './helpers';

afterAll(closeBrowser);

describe('the BVH page', () => {
  for (const part of ['traversal', 'spheres', 'frustum', 'fps']) {
    it(`part ${part} loads without console errors`, async () => {
      const { page, errors } = await open(`#/bvh?part=${part}`);
      await page.waitForSelector('[data-widget]');
      await ready(page);
      expect(errors).toEqual([]);
      await page.close();
    });
  }

  it('stack and skip traversals end at the same hit, and skip follows links along the node array', async () => {
    const { page, errors } = await open('#/bvh?part=traversal&mode=skip');
    await page.keyboard.press('End');
    const skipEnd = await page.getByTestId('step-caption').innerText();
    expect(skipEnd).toMatch(/Done: the closest hit is wall \d+ at t = [\d.]+/);
    // Step back to a miss: the strip lights the skip link that was followed.
    await page.keyboard.press('Home');
    let sawMiss = false;
    for (let i = 0; i < 40 && !sawMiss; i++) {
      await page.keyboard.press('ArrowRight');
      sawMiss = /skip its whole subtree by its skip link/.test(await page.getByTestId('step-caption').innerText());
    }
    expect(sawMiss).toBe(true);
    expect(await page.locator('.strip-arc.followed').count()).toBe(1);
    await page.getByTestId('bvh-mode').selectOption('stack');
    await page.keyboard.press('End');
    expect(await page.getByTestId('step-caption').innerText()).toBe(skipEnd);
    await expect(page.locator('.code-panel code').first().innerText()).resolves.toContain('traverseStack.ts');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('side by side (mode=both, the default): one stepper drives both walks, each lights its own code line', async () => {
    const { page, errors } = await open('#/bvh?part=traversal');
    await page.waitForSelector('[data-testid="bvh-col-skip"]');
    expect(await page.locator('[data-testid="bvh-col-stack"]').count()).toBe(1);
    expect(await page.locator('canvas.view2d').count()).toBe(2);
    const skipCode = page.locator('[data-testid="bvh-col-skip"] .code-panel');
    const stackCode = page.locator('[data-testid="bvh-col-stack"] .code-panel');
    await expect(skipCode.locator('header').innerText()).resolves.toContain('traverseSkip.ts');
    await expect(stackCode.locator('header').innerText()).resolves.toContain('traverseStack.ts');
    const skipSignature = await canvasSignature(page, '[data-testid="bvh-col-skip"] canvas.view2d');
    const stackSignature = await canvasSignature(page, '[data-testid="bvh-col-stack"] canvas.view2d');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await ready(page);
    // Both walks moved: each lights one line of its own source, a `// @step` line.
    for (const code of [skipCode, stackCode]) {
      expect(await code.locator('.code-line.current').count()).toBe(1);
      expect(await code.locator('.code-line.current').innerText()).toMatch(/@step [\w-]+/);
    }
    expect(await skipCode.locator('.code-line.current').innerText()).toMatch(/@step box-(hit|miss)/);
    expect(await stackCode.locator('.code-line.current').innerText()).toMatch(/@step (visit|push|leaf-test)/);
    expect(await canvasSignature(page, '[data-testid="bvh-col-skip"] canvas.view2d')).not.toBe(skipSignature);
    expect(await canvasSignature(page, '[data-testid="bvh-col-stack"] canvas.view2d')).not.toBe(stackSignature);
    // The strip marks where each walk is.
    expect(await page.locator('.strip-cell.current').count()).toBe(1);
    expect(await page.locator('.strip-cell.bvh-stack-at').count()).toBe(1);
    // At some step the stack panel under the stack walk holds entries (the farther children pushed).
    let stacked = 0;
    for (let i = 0; i < 40 && stacked === 0; i++) {
      stacked = await page.locator('[data-testid="bvh-state-stack"] [data-testid="stack"] .stack-item:not(.popped)').count();
      if (stacked === 0) await page.keyboard.press('ArrowRight');
    }
    expect(stacked).toBeGreaterThan(0);
    expect(await page.getByTestId('bvh-caption-stack').innerText()).toMatch(/push the farther \d+|Pop \d+|test both children/);
    expect(await page.locator('.tree-node.bvh-on-stack').count()).toBe(stacked);
    // The drop-down still gives one walk alone, and back.
    await page.getByTestId('bvh-mode').selectOption('stack');
    expect(await page.locator('.code-panel').count()).toBe(1);
    expect(await page.locator('canvas.view2d').count()).toBe(1);
    await page.getByTestId('bvh-mode').selectOption('both');
    expect(await page.locator('.code-panel').count()).toBe(2);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('side by side, End shows both walks done with the same hit and their work counted from the events', async () => {
    const { page, errors } = await open('#/bvh?part=traversal&mode=both');
    await page.keyboard.press('End');
    const skipDone = await page.getByTestId('bvh-caption-skip').innerText();
    const stackDone = await page.getByTestId('bvh-caption-stack').innerText();
    expect(skipDone).toMatch(/^Done: the closest hit is wall \d+ at t = [\d.]+\.$/);
    expect(stackDone).toBe(skipDone);
    const line = await page.getByTestId('step-caption').innerText();
    const m = line.match(/^Both done, the same hit: wall (\d+) at t = ([\d.]+)\. Skip links: (\d+) nodes? visited, (\d+) box tests?, (\d+) triangle tests?; stack: (\d+) nodes? visited, (\d+) box tests?, (\d+) triangle tests?\.$/);
    expect(m, line).not.toBeNull();
    expect(skipDone).toContain(`wall ${m![1]} at t = ${m![2]}`);
    // The one-line comparison agrees with each walk's state panel.
    const row = async (kind: string, label: string) => page.locator(`[data-testid="bvh-state-${kind}"] [data-testid="state-panel"] tr`, { hasText: label }).locator('td').innerText();
    expect([await row('skip', 'nodes visited'), await row('skip', 'boxes tested'), await row('skip', 'triangles tested')]).toEqual([m![3], m![4], m![5]]);
    expect([await row('stack', 'nodes visited'), await row('stack', 'boxes tested'), await row('stack', 'triangles tested')]).toEqual([m![6], m![7], m![8]]);
    expect(await row('skip', 'closest hit')).toBe(await row('stack', 'closest hit'));
    // Lockstep: the timeline is as long as the longer walk; the shorter one rests on its 'done'.
    const [at, length] = (await page.getByTestId('step-position').innerText()).split('/').map((x) => Number(x.trim()));
    expect(at).toBe(length);
    const statuses = await page.locator('.bvh-status').allInnerTexts();
    expect(statuses.some((x) => x === `event ${length} / ${length}`)).toBe(true);
    expect(statuses.some((x) => /^done at step \d+$/.test(x)) || statuses.every((x) => x === `event ${length} / ${length}`)).toBe(true);
    expect(await page.locator('[data-testid="bvh-state-stack"] [data-testid="stack"] .stack-item:not(.popped)').count()).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('side by side, dragging the ray in 2D re-records both walks', async () => {
    const { page, errors } = await open('#/bvh?part=traversal');
    await page.keyboard.press('End');
    const before = [await page.getByTestId('step-caption').innerText(), await page.getByTestId('step-position').innerText()].join(' | ');
    const stackSignature = await canvasSignature(page, '[data-testid="bvh-col-stack"] canvas.view2d');
    const selector = '[data-testid="bvh-col-skip"] canvas.view2d';
    const box = (await page.locator(selector).boundingBox())!;
    const origin = await rayOriginHandle(page, selector);
    expect(origin).not.toBeNull();
    await page.mouse.move(box.x + origin![0] + 3, box.y + origin![1] + 3);
    await page.mouse.down();
    await page.mouse.move(box.x + origin![0] + 3, box.y + origin![1] + 140, { steps: 6 });
    await page.mouse.up();
    await ready(page);
    expect(page.url()).toMatch(/oy=/);
    // The other picture follows: the stack walk was re-recorded for the new ray too.
    expect(await canvasSignature(page, '[data-testid="bvh-col-stack"] canvas.view2d')).not.toBe(stackSignature);
    await page.keyboard.press('End');
    const after = [await page.getByTestId('step-caption').innerText(), await page.getByTestId('step-position').innerText()].join(' | ');
    expect(after).not.toBe(before);
    expect(after).toMatch(/^Both done/);
    expect(await page.getByTestId('bvh-caption-stack').innerText()).toBe(await page.getByTestId('bvh-caption-skip').innerText());
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the 3D traversal (both walks, and one alone) and the 3D frustum draw their canvases', async () => {
    for (const part of ['traversal', 'traversal&mode=stack', 'frustum']) {
      const { page, errors } = await open(`#/bvh?part=${part}&view=3d`);
      await ready(page);
      expect(await litPixels(page, 'canvas.view3d')).toBeGreaterThan(2000);
      const before = await canvasSignature(page, 'canvas.view3d');
      await page.keyboard.press('End');
      await ready(page);
      expect(await canvasSignature(page, 'canvas.view3d')).not.toBe(before);
      expect(errors).toEqual([]);
      await page.close();
    }
  });

  it('frustum culling ends with culled and accepted counts', async () => {
    const { page } = await open('#/bvh?part=frustum');
    await page.keyboard.press('End');
    await expect(page.getByTestId('step-caption').innerText()).resolves.toMatch(/Done: \d+ primitives to draw; \d+ nodes tested, \d+ culled/);
    await page.close();
  });

  it('the fps widget traces a small image and reports its rate', async () => {
    const { page, errors } = await open('#/bvh?part=fps&width=64&height=48&triangles=2000&frames=1');
    await page.getByTestId('bvh-fps-run').click();
    await page.waitForFunction(() => /fps/.test(document.querySelector('[data-testid="bvh-fps-result"]')?.textContent ?? '') && /M rays\/s/.test(document.querySelector('[data-testid="bvh-fps-result"]')?.textContent ?? ''), undefined, { timeout: 30_000 });
    const ours = await page.getByTestId('bvh-fps-ours').innerText();
    expect(ours).toMatch(/64x48\s+[\d.]+\s+[\d.]+/);
    expect(await litPixels(page, 'canvas.fps-canvas')).toBeGreaterThan(100);
    expect(errors).toEqual([]);
    await page.close();
  });
});

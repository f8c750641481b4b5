/**
 * The trade-offs lab in Chromium: a run on a small scene fills both tables,
 * the three Pareto plots, the answer and the three pictures, row by row from
 * the worker, with no console error and no CSP violation; a good file is
 * imported (by the file field and by drag and drop) and measured; a broken one
 * gives its error, as text, and the old scene stays; the link keeps the run;
 * Cancel stops a run; the page speaks Russian without measuring again.
 * While the lab measures and traces, no task on the page's own thread runs
 * over 100 ms (a PerformanceObserver of 'longtask' entries); the page is
 * cross-origin isolated, so its tile workers share memory, and says so.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { closeBrowser, getBrowser, litPixels, url } from './helpers';

afterAll(closeBrowser);

async function openLab(hash: string, shown = '[data-testid="lab"]'): Promise<{ page: Page; errors: string[] }> {
  const browser = await getBrowser();
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  await page.addInitScript(() => {
    const w = window as unknown as { __violations: string[]; __longTasks: { start: number; duration: number }[] };
    w.__violations = [];
    document.addEventListener('securitypolicyviolation', (e) => w.__violations.push(`${e.violatedDirective}: ${e.blockedURI}`));
    w.__longTasks = [];
    new PerformanceObserver((list) => { for (const e of list.getEntries()) w.__longTasks.push({ start: e.startTime, duration: e.duration }); }).observe({ type: 'longtask', buffered: true });
  });
  const errors: string[] = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') errors.push(`${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.goto(url(hash));
  await page.waitForSelector(shown);
  return { page, errors };
}

const done = (page: Page) => page.waitForSelector('[data-testid="lab"][data-done="true"]', { timeout: 120_000 });
const picturesDone = (page: Page) => page.waitForSelector('.lab-pictures[data-done="true"]', { timeout: 60_000 });
/** The text of a test id once it is not empty (loads and runs end in their own time). */
async function textOf(page: Page, testId: string): Promise<string> {
  await page.waitForFunction((id) => (document.querySelector(`[data-testid="${id}"]`)?.textContent ?? '').trim().length > 0, testId, { timeout: 60_000 });
  return page.getByTestId(testId).innerText();
}

const violations = (page: Page) => page.evaluate(() => (window as unknown as { __violations: string[] }).__violations);
/** The page's clock now, and the tasks on its main thread over 100 ms that started since `from` (the page's clock). */
const pageNow = (page: Page) => page.evaluate(() => performance.now());
const longTasksSince = (page: Page, from: number) => page.evaluate((t0) => (window as unknown as { __longTasks: { start: number; duration: number }[] }).__longTasks
  .filter((e) => e.start >= t0 && e.duration > 100).map((e) => `${e.duration.toFixed(0)} ms at ${e.start.toFixed(0)}`), from);

describe('the trade-offs lab', () => {
  it('runs on a small scene: the tables row by row, the plots, the answer and the three pictures', async () => {
    const { page, errors } = await openLab('#/lab?scene=torus-1k&size=48&preset=on-demand');
    // The page may share memory with its workers (the COOP and COEP headers of the preview server).
    expect(await page.evaluate(() => window.crossOriginIsolated)).toBe(true);
    const started = await pageNow(page);
    await page.getByTestId('lab-run').click();
    // Rows arrive one by one while the worker measures: the first is there before the run is done.
    await page.waitForSelector('[data-testid="lab-row-cost"]', { timeout: 120_000 });
    await done(page);
    expect(await page.getByTestId('lab-row-cost').count()).toBe(3);
    expect(await page.getByTestId('lab-row-accuracy').count()).toBe(3);
    const configs = await page.getByTestId('lab-row-cost').evaluateAll((rows) => rows.map((r) => r.getAttribute('data-config')));
    expect(configs).toEqual(['bvh-lazy', 'bvh-lazy*eager-true', 'bvh']);
    // Every configuration here is watertight: no wrong answer on this scene.
    expect(await page.getByTestId('lab-row-accuracy').evaluateAll((rows) => rows.map((r) => r.getAttribute('data-wrong')))).toEqual(['0', '0', '0']);
    // The on-demand row says how much of the tree the view built.
    await expect(page.locator('[data-testid="lab-row-cost"][data-config="bvh-lazy"]').innerText()).resolves.toMatch(/\d+ \/ \d+ \(\d+(\.\d+)?%\)/);
    for (const id of ['lab-plot-build', 'lab-plot-memory', 'lab-plot-error']) {
      expect(await page.getByTestId(id).getAttribute('data-points')).toBe('3');
      expect((await page.getByTestId(id).getAttribute('data-front'))!.length).toBeGreaterThan(0);
      expect(await litPixels(page, `[data-testid="${id}"] canvas`)).toBeGreaterThan(100);
    }
    await expect(page.getByTestId('lab-answer').locator('li').count()).resolves.toBe(5);
    await expect(page.getByTestId('lab-answer').innerText()).resolves.toMatch(/Exact answers required\. .*every one of/);
    await picturesDone(page);
    for (const id of ['lab-shaded', 'lab-cost', 'lab-errors']) expect(await litPixels(page, `[data-testid="${id}"]`), id).toBeGreaterThan(200);
    expect(await page.getByTestId('lab-errors').getAttribute('data-wrong')).toBe('0');
    // Measured and traced in workers: nothing on the page's thread took over 100 ms meanwhile.
    expect(await longTasksSince(page, started)).toEqual([]);
    expect(await page.getByTestId('lab-pictures-status').getAttribute('data-shared')).toBe('true');
    await expect(page.getByTestId('lab-pictures-status').innerText()).resolves.toMatch(/in \d+ ms on \d+ worker\(s\) \(shared memory\)/);
    await expect(page.getByTestId('lab-cost-legend').innerText()).resolves.toMatch(/triangles a ray/);
    // The link now holds the camera and the configurations.
    const hash = await page.evaluate(() => window.location.hash);
    expect(hash).toMatch(/cam=[-\d.e_]+/);
    expect(hash).toContain('c=bvh-lazy*eager-true');
    expect(await violations(page)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  }, 180_000);

  it('a click on a plot point opens that configuration\'s pictures', async () => {
    const { page, errors } = await openLab('#/lab?scene=torus-1k&size=48&preset=on-demand&run=1');
    await done(page);
    await picturesDone(page);
    // The plot says where it drew each point (CSS pixels of its plotting area); click the one for "bvh".
    const plot = page.getByTestId('lab-plot-memory');
    await plot.scrollIntoViewIfNeeded();
    const positions = JSON.parse((await plot.getAttribute('data-positions'))!) as Record<string, [number, number]>;
    const over = (await plot.locator('.u-over').boundingBox())!;
    await page.mouse.move(over.x + positions.bvh[0], over.y + positions.bvh[1]);
    await page.mouse.click(over.x + positions.bvh[0], over.y + positions.bvh[1]);
    await page.waitForFunction(() => window.location.hash.includes('pick=bvh&') || window.location.hash.endsWith('pick=bvh'));
    const picked = new URLSearchParams((await page.evaluate(() => window.location.hash)).split('?')[1]).get('pick');
    expect(picked).toBe('bvh');
    await picturesDone(page);
    await page.waitForFunction(() => document.querySelector('[data-testid="lab-pictures-title"]')?.textContent === 'bvh');
    await picturesDone(page);
    expect(await page.locator('[data-testid="lab-row-cost"].picked').getAttribute('data-config')).toBe('bvh');
    expect(errors).toEqual([]);
    await page.close();
  }, 180_000);

  it('imports a good OBJ and measures it; a broken one says what is wrong, as text, and the scene stays', async () => {
    const { page, errors } = await openLab('#/lab?scene=torus-1k&size=48&preset=on-demand');
    const before = await page.getByTestId('lab-scene-info').innerText();
    // A broken file whose name is HTML: the message shows the name as text and nothing is parsed as markup.
    await page.getByTestId('lab-file').setInputFiles({ name: '<img src=x onerror="window.__pwned=1">.obj', mimeType: 'text/plain', buffer: readFileSync('tests/fixtures/meshes/nan.obj') });
    expect(await textOf(page, 'lab-load-error')).toMatch(/Not loaded: <img src=x onerror="window.__pwned=1">\.obj: line 8: vertex 6 "v 1 nan 1" needs three finite numbers x y z\. The previous scene is kept\./);
    expect(await page.locator('img[src="x"]').count()).toBe(0);
    expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
    expect(await page.getByTestId('lab-scene').inputValue()).toBe('torus-1k');
    expect(await page.getByTestId('lab-scene-info').innerText()).toBe(before);
    // A good one: the scene becomes the file, and a run measures it.
    await page.getByTestId('lab-file').setInputFiles('tests/fixtures/meshes/cube.obj');
    expect(await textOf(page, 'lab-load-notes')).toMatch(/Loaded cube\.obj: 12 triangles on 8 vertices \(OBJ\)/);
    expect(await page.getByTestId('lab-load-error').innerText()).toBe('');
    expect(await page.getByTestId('lab-scene').inputValue()).toBe('file');
    await page.getByTestId('lab-run').click();
    await done(page);
    expect(await page.getByTestId('lab-row-cost').count()).toBe(3);
    await expect(page.getByTestId('lab-scene-info').innerText()).resolves.toMatch(/cube\.obj: 12 triangles, .* closed/);
    // Another broken one now: the cube stays.
    await page.getByTestId('lab-file').setInputFiles('tests/fixtures/meshes/truncated.stl');
    await page.waitForFunction(() => /truncated/.test(document.querySelector('[data-testid="lab-load-error"]')!.textContent!));
    expect(await textOf(page, 'lab-load-error')).toMatch(/truncated\.stl: the binary STL header announces 4 triangles .* cut short after triangle 2/);
    expect(await page.getByTestId('lab-scene').inputValue()).toBe('file');
    await expect(page.getByTestId('lab-scene-info').innerText()).resolves.toMatch(/cube\.obj/);
    expect(await violations(page)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  }, 180_000);

  it('takes a file dropped on the page', async () => {
    const { page, errors } = await openLab('#/lab?scene=torus-1k&size=48&preset=on-demand');
    const bytes = [...readFileSync('tests/fixtures/meshes/cube-binary.ply')];
    const transfer = await page.evaluateHandle((data) => {
      const dt = new DataTransfer();
      dt.items.add(new File([new Uint8Array(data)], 'cube-binary.ply'));
      return dt;
    }, bytes);
    await page.getByTestId('lab-drop').dispatchEvent('drop', { dataTransfer: transfer });
    expect(await textOf(page, 'lab-load-notes')).toMatch(/Loaded cube-binary\.ply: 12 triangles on 8 vertices \(PLY\)/);
    expect(await page.getByTestId('lab-scene').inputValue()).toBe('file');
    expect(errors).toEqual([]);
    await page.close();
  }, 60_000);

  it('Cancel stops a run and keeps the rows measured so far', async () => {
    const { page, errors } = await openLab('#/lab?scene=torus-10k&size=96&preset=all&run=1');
    await page.waitForSelector('[data-testid="lab-row-cost"]', { timeout: 120_000 });
    await page.getByTestId('lab-cancel').click();
    await page.waitForFunction(() => /^Cancelled/.test(document.querySelector('[data-testid="lab-status"]')!.textContent!));
    await expect(page.getByTestId('lab-status').innerText()).resolves.toMatch(/^Cancelled\. The table shows the \d+ configuration\(s\) measured so far\.$/);
    const rows = await page.getByTestId('lab-row-cost').count();
    expect(rows).toBeGreaterThan(0);
    expect(rows).toBeLessThan(7);
    expect(await page.getByTestId('lab-run').isDisabled()).toBe(false);
    expect(errors).toEqual([]);
    await page.close();
  }, 180_000);

  it('speaks Russian without measuring again, and a bad link part falls back with a note', async () => {
    const { page, errors } = await openLab('#/lab?scene=torus-1k&size=48&preset=on-demand&run=1');
    await done(page);
    await page.getByTestId('lang-ru').click();
    await page.waitForSelector('[data-testid="lab"]');
    // The session keeps the rows: the Russian page shows them at once.
    expect(await page.getByTestId('lab-row-cost').count()).toBe(3);
    await expect(page.locator('[data-testid="lab-table-cost"] thead').innerText()).resolves.toMatch(/построение, мс/);
    await expect(page.getByTestId('lab-answer').innerText()).resolves.toMatch(/Нужны точные ответы/);
    // The option tooltips speak Russian too (the schema's docRu).
    await expect(page.locator('.lab-field[data-option="builder"]').getAttribute('title')).resolves.toMatch(/^как делятся надвое треугольники узла/);
    await expect(page.locator('.lab-field[data-option="leafSize"]').getAttribute('title')).resolves.toMatch(/узел не более чем из стольких треугольников.* \[1 \.\. 16\]$/);
    await page.getByTestId('lang-en').click();
    await page.goto(url('#/lab?scene=nowhere&c=bvh*leafsize-2&size=7'));
    await page.waitForSelector('[data-testid="lab"]');
    const notes = (await page.getByTestId('notice').allInnerTexts()).join(' ');
    expect(notes).toMatch(/scene="nowhere" is not a scene of the lab/);
    expect(notes).toMatch(/c="bvh\*leafsize-2" left out: .*Did you mean leafSize\?/);
    expect(notes).toMatch(/size="7" is not one of/);
    expect(errors).toEqual([]);
    await page.close();
  }, 180_000);
  it('the "20 fps" widget traces with one worker, then with all, in shared memory, and says what it timed', async () => {
    const { page, errors } = await openLab('#/bvh?part=fps&width=64&height=48&triangles=2000&frames=1', '[data-testid="bvh-fps-run"]');
    expect(await page.getByTestId('bvh-fps-memory').getAttribute('data-shared')).toBe('true');
    // The page has finished loading (its code panels colour their lines once, after the first paint).
    await page.waitForFunction(() => [...document.querySelectorAll('.code-panel')].every((p) => p.getAttribute('data-highlighted') === 'true'));
    // ...and its main thread has been quiet for half a second: what is checked is the run, not the load.
    await page.waitForFunction(() => {
      const tasks = (window as unknown as { __longTasks: { start: number; duration: number }[] }).__longTasks;
      const last = tasks.length ? tasks[tasks.length - 1].start + tasks[tasks.length - 1].duration : 0;
      return performance.now() - last > 500;
    }, undefined, { polling: 100 });
    const started = await pageNow(page);
    await page.getByTestId('bvh-fps-run').click();
    await page.waitForSelector('.bvh-fps[data-done="true"]', { timeout: 60_000 });
    const workers = await page.evaluate(() => Math.max(1, Math.min(8, navigator.hardwareConcurrency || 2)));
    await expect(page.getByTestId('bvh-fps-one').innerText()).resolves.toMatch(/64x48\s+[\d.,]+\s+[\d.,]+\s+1\.00×/);
    await expect(page.getByTestId('bvh-fps-ours').innerText()).resolves.toMatch(/64x48\s+[\d.,]+\s+[\d.,]+\s+[\d.,]+×/);
    const result = await page.getByTestId('bvh-fps-result').innerText();
    expect(result).toMatch(new RegExp(`Cores reported by the browser: \\d+; workers started: ${workers}\\.`));
    expect(result).toMatch(/Tracing only \(first hits\).*Shading the picture on the page took [\d.]+ ms more, not counted above/);
    expect(result).toMatch(/shared by every worker/);
    expect(await litPixels(page, 'canvas.fps-canvas')).toBeGreaterThan(100);
    expect(await longTasksSince(page, started)).toEqual([]);
    expect(await violations(page)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  }, 90_000);
});

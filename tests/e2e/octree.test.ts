import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { canvasSignature, closeBrowser, litPixels, open, rayOriginHandle, ready } from './helpers';

afterAll(closeBrowser);

/** The lecture's exit table (section 7), written out here as the golden copy the UI must agree with. */
const LECTURE_TABLE = [
  ['4', '2', '1'],
  ['5', '3', 'End'],
  ['6', 'End', '3'],
  ['7', 'End', 'End'],
  ['End', '6', '5'],
  ['End', '7', 'End'],
  ['End', 'End', '7'],
  ['End', 'End', 'End'],
];
const LECTURE_COLUMNS = ['YZ', 'XZ', 'XY'];
const QUAD_TABLE = [['2', '1'], ['3', 'End'], ['End', '3'], ['End', 'End']];

async function state(page: Page): Promise<Record<string, string>> {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll('.state-table tr')].map((tr) => [tr.querySelector('th')!.textContent!, tr.querySelector('td')!.textContent!])));
}

async function litCell(page: Page): Promise<{ row: number; col: number; text: string } | null> {
  return page.evaluate(() => {
    const td = document.querySelector('[data-testid="exit-cell"].lit') as HTMLElement | null;
    return td ? { row: Number(td.dataset.row), col: Number(td.dataset.col), text: td.textContent! } : null;
  });
}

/** Steps through the whole traversal, collecting the state after every step and the lit exit-table cell. */
async function walk(page: Page): Promise<{ s: Record<string, string>; lit: { row: number; col: number; text: string } | null }[]> {
  const total = Number((await page.getByTestId('step-position').innerText()).split('/')[1]);
  const out = [];
  for (let i = 0; i < total; i++) {
    await page.keyboard.press('ArrowRight');
    out.push({ s: await state(page), lit: await litCell(page) });
  }
  return out;
}

describe('the octree page', () => {
  for (const hash of ['#/octree?part=traversal', '#/octree?part=traversal&view=3d', '#/octree?part=figures', '#/octree?part=hiz', '#/octree?part=hiz&mode=average']) {
    it(`${hash} loads without console errors`, async () => {
      const { page, errors } = await open(hash);
      await page.waitForSelector('[data-widget]');
      await ready(page);
      expect(errors).toEqual([]);
      await page.close();
    });
  }

  for (const view of ['2d', '3d'] as const) {
    it(`${view}: children are visited in the order of their entry parameters, and every lit exit-table cell is the table's`, async () => {
      const { page, errors } = await open(`#/octree?view=${view}`);
      await ready(page);
      const steps = await walk(page);
      const entries = new Map<string, number[]>();
      let exits = 0;
      for (const { s, lit } of steps) {
        if (s.step === 'enter-child') {
          const list = entries.get(s['parent node']) ?? [];
          list.push(Number(s['child entry t']));
          entries.set(s['parent node'], list);
        }
        if (s.step === 'exit-table') {
          exits++;
          expect(lit).not.toBeNull();
          const table = view === '3d' ? LECTURE_TABLE : QUAD_TABLE;
          expect(lit!.text).toBe(table[lit!.row][lit!.col]);
          // The state panel names the same entry: [row][column] = next.
          const col = view === '3d' ? LECTURE_COLUMNS[lit!.col] : ['x', 'y'][lit!.col];
          expect(s['exit table']).toBe(`[${lit!.row}][${col}] = ${table[lit!.row][lit!.col]}`);
        } else {
          expect(lit).toBeNull();
        }
      }
      expect(exits).toBeGreaterThan(2);
      // Some node has more than one child visited, and each node's children come in increasing entry t.
      expect([...entries.values()].some((l) => l.length > 1)).toBe(true);
      for (const list of entries.values()) for (let i = 1; i < list.length; i++) expect(list[i]).toBeGreaterThanOrEqual(list[i - 1]);
      expect(errors).toEqual([]);
      await page.close();
    });
  }

  it('the 3D view is not blank, shows the mirroring bits, and a click re-aims the ray', async () => {
    const { page, errors } = await open('#/octree?view=3d');
    await ready(page);
    for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowRight');
    await ready(page);
    expect(await litPixels(page, 'canvas.view3d')).toBeGreaterThan(2000);
    // The default ray goes down and into the screen: y and z are mirrored, a = 011.
    expect((await state(page)).a).toBe('011 (3)');
    expect(await page.locator('.octree-abit.on').count()).toBe(2);
    const before = await page.getByTestId('step-position').innerText();
    const box = (await page.locator('canvas.view3d').boundingBox())!;
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await ready(page);
    expect(await page.getByTestId('step-position').innerText()).not.toBe(before);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('hiz in 3D draws the scene, the camera frustum and the nodes', async () => {
    const { page, errors } = await open('#/octree?part=hiz&view=3d&mode=average');
    await ready(page);
    const before = await litPixels(page, 'canvas.view3d');
    expect(before).toBeGreaterThan(2000);
    await page.keyboard.press('End');
    await ready(page);
    expect(await canvasSignature(page, 'canvas.view3d')).not.toBe('');
    expect(await litPixels(page, 'canvas.view3d')).not.toBe(before);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('dragging the 2D ray origin re-records the traversal', async () => {
    const { page } = await open('#/octree');
    await page.keyboard.press('End');
    const before = JSON.stringify(await state(page));
    const origin = await rayOriginHandle(page);
    expect(origin).not.toBeNull();
    const box = (await page.locator('canvas.view2d').boundingBox())!;
    await page.mouse.move(box.x + origin![0], box.y + origin![1]);
    await page.mouse.down();
    await page.mouse.move(box.x + origin![0] + 40, box.y + origin![1] - 120, { steps: 5 });
    await page.mouse.up();
    await ready(page);
    await page.keyboard.press('End');
    expect(JSON.stringify(await state(page))).not.toBe(before);
    expect(page.url()).toMatch(/ox=/);
    await page.close();
  });

  it('stepping the 2D traversal changes the picture and the lit source line', async () => {
    const { page } = await open('#/octree');
    await ready(page);
    const before = await canvasSignature(page, 'canvas.view2d');
    const lines = new Set<string>();
    for (let i = 0; i < 6; i++) {
      await page.keyboard.press('ArrowRight');
      lines.add(await page.locator('.code-line.current').innerText());
    }
    await ready(page);
    expect(await canvasSignature(page, 'canvas.view2d')).not.toBe(before);
    expect(lines.size).toBeGreaterThan(2);
    for (const line of lines) expect(line).toMatch(/@step /);
    await page.close();
  });

  it('figures 2 and 3: the first sub-node and the sub-nodes crossed', async () => {
    const { page, errors } = await open('#/octree?part=figures');
    let s = await state(page);
    expect(s.case).toMatch(/t_x0 > t_y0/);
    expect(s['sub-nodes crossed']).toBe('0 → 1 → 3');
    await page.getByTestId('figure-3').click();
    s = await state(page);
    expect(s.case).toMatch(/t_y0 > t_x0/);
    expect(s['sub-nodes crossed']).toBe('0 → 2 → 3');
    expect(page.url()).toMatch(/figure=3/);
    expect(errors).toEqual([]);
    await page.close();
  });

  it("hiz: 'average' culls visible nodes on the default scene (marked red), 'farthest' culls none wrongly", async () => {
    const { page, errors } = await open('#/octree?part=hiz&mode=average');
    const wrong = Number(await page.getByTestId('hiz-wrong').getAttribute('data-count'));
    expect(wrong).toBeGreaterThan(0);
    await page.keyboard.press('End');
    await ready(page);
    expect(Number((await state(page))['culled wrongly (red)'])).toBe(wrong);
    // Red outlines are on the canvas.
    const red = await page.evaluate(() => {
      const c = document.querySelector('canvas.view2d') as HTMLCanvasElement;
      const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] === 255 && d[i + 1] === 107 && d[i + 2] === 107) n++;
      return n;
    });
    expect(red).toBeGreaterThan(20);
    await page.getByTestId('hiz-mode-farthest').click();
    expect(Number(await page.getByTestId('hiz-wrong').getAttribute('data-count'))).toBe(0);
    expect(page.url()).not.toMatch(/mode=average/);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('hiz: stepping fills the tiles and counts culled nodes', async () => {
    const { page } = await open('#/octree?part=hiz');
    await ready(page);
    const before = await canvasSignature(page, 'canvas.view2d');
    await page.keyboard.press('End');
    await ready(page);
    expect(await canvasSignature(page, 'canvas.view2d')).not.toBe(before);
    const s = await state(page);
    expect(Number(s['subtrees culled by tiles'])).toBeGreaterThan(0);
    expect(Number(s['tile writes'])).toBeGreaterThan(0);
    await expect(page.locator('.code-line.current').innerText()).resolves.toMatch(/@step /);
    await page.close();
  });
});

describe('octree voxels', () => {
  it('draws the occupied leaves as voxels, in 3D even from a 2D link, and refines with the depth limit', async () => {
    const { page, errors } = await open('#/octree?part=voxels');
    await ready(page);
    await expect(page.getByTestId('view-3d').getAttribute('class')).resolves.toBe('active');
    expect(await litPixels(page, 'canvas.view3d')).toBeGreaterThan(2000);
    const before = await canvasSignature(page, 'canvas.view3d');
    const leavesBefore = await page.locator('.state-table tr:nth-child(2) td').innerText();
    await page.getByTestId('voxels-depth').fill('7');
    await ready(page);
    expect(await canvasSignature(page, 'canvas.view3d')).not.toBe(before);
    expect(Number(await page.locator('.state-table tr:nth-child(2) td').innerText())).toBeGreaterThan(Number(leavesBefore));
    expect(errors).toEqual([]);
    await page.close();
  });
});

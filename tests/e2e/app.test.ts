import { afterAll, describe, expect, it } from 'vitest';
import { canvasSignature, closeBrowser, litPixels, open, ready } from './helpers';

afterAll(closeBrowser);

const ROUTES = [
  '#/',
  '#/lessons',
  '#/zorder',
  '#/zorder?view=3d',
  '#/zorder?part=curves',
  '#/zorder?part=curves&view=3d',
  '#/zorder?part=regions',
  '#/zorder?part=range',
  '#/zorder?part=pitfall',
];

describe('every route', () => {
  for (const route of ROUTES) {
    it(`${route} loads without console errors`, async () => {
      const { page, errors } = await open(route);
      await ready(page);
      expect(errors).toEqual([]);
      expect(await page.locator('main').innerText()).not.toBe('');
      await page.close();
    });
  }

  it('every structure card is either a working link or marked as coming, never a broken link', async () => {
    const { page, errors } = await open('#/');
    const cards = page.locator('.cards > li');
    const count = await cards.count();
    expect(count).toBe(8);
    for (let i = 0; i < count; i++) {
      const card = cards.nth(i);
      const cls = (await card.getAttribute('class')) ?? '';
      if (cls.includes('coming')) {
        expect(await card.locator('a').count()).toBe(0);
        await expect(card.locator('.badge').innerText()).resolves.toMatch(/coming/i);
      } else {
        const href = await card.locator('a.card-link').getAttribute('href');
        const target = await open(href!);
        await target.page.waitForSelector('[data-widget]');
        expect(target.errors).toEqual([]);
        await target.page.close();
      }
    }
    expect(errors).toEqual([]);
    await page.close();
  });

  it('an unknown route or a bad parameter falls back with a visible note', async () => {
    const { page, errors } = await open('#/nowhere');
    await expect(page.getByTestId('notice').first().innerText()).resolves.toMatch(/no page "nowhere"/);
    await page.goto(page.url().replace(/#.*/, '#/zorder?part=curves&order=99&step=abc'));
    await page.waitForSelector('[data-widget="zorder-curve"]');
    const notes = await page.getByTestId('notice').allInnerTexts();
    expect(notes.join(' ')).toMatch(/order="99" is outside 1..6; using 3/);
    expect(notes.join(' ')).toMatch(/step="abc" is not a whole number/);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('the Z-order riddle', () => {
  it('stepping moves the highlighted source line and changes the canvas, and back undoes it', async () => {
    const { page, errors } = await open('#/zorder?part=riddle');
    const canvas = '.riddle canvas';
    const before = await canvasSignature(page, canvas);
    await page.keyboard.press('ArrowRight');
    await ready(page);
    const line1 = await page.locator('.code-line.current').innerText();
    expect(line1).toContain('@step take-x-bit');
    await page.keyboard.press('ArrowRight');
    await ready(page);
    expect(await page.locator('.code-line.current').innerText()).toContain('@step take-y-bit');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await ready(page);
    expect(await canvasSignature(page, canvas)).not.toBe(before);
    await expect(page.getByTestId('step-position').innerText()).resolves.toBe('4 / 12');
    await page.keyboard.press('ArrowLeft');
    await expect(page.getByTestId('step-position').innerText()).resolves.toBe('3 / 12');
    await page.keyboard.press('End');
    await expect(page.getByTestId('riddle-result').innerText()).resolves.toBe('= 13');
    expect(await page.locator('.code-line.current').innerText()).toContain('@step combine');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a deep link restores its step, and stepping keeps the link current', async () => {
    const { page } = await open('#/zorder?part=riddle&a=5&b=6&step=4');
    await expect(page.getByTestId('step-position').innerText()).resolves.toBe('4 / 12');
    await expect(page.getByTestId('operand-a').inputValue()).resolves.toBe('5');
    await page.keyboard.press('ArrowRight');
    await ready(page);
    expect(page.url()).toMatch(/step=5/);
    expect(page.url()).toMatch(/a=5/);
    await page.reload();
    await page.waitForSelector('[data-widget="zorder-riddle"]');
    await expect(page.getByTestId('step-position').innerText()).resolves.toBe('5 / 12');
    await page.close();
  });

  it('refuses a bad operand with a message and keeps the last good state', async () => {
    const { page, errors } = await open('#/zorder?part=riddle');
    await page.keyboard.press('End');
    await page.getByTestId('operand-a').fill('-5');
    await expect(page.getByTestId('operand-a-error').innerText()).resolves.toMatch(/whole number from 0 to 65535; keeping 2/);
    await expect(page.getByTestId('riddle-result').innerText()).resolves.toBe('= 13');
    await page.getByTestId('operand-a').fill('3');
    await page.getByTestId('operand-b').fill('2');
    await expect(page.getByTestId('riddle-result').innerText()).resolves.toBe('= 14');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the 3D riddle interleaves three operands and its canvas is not blank', async () => {
    const { page, errors } = await open('#/zorder?view=3d');
    await page.keyboard.press('End');
    await ready(page);
    expect(await litPixels(page, 'canvas.view3d')).toBeGreaterThan(500);
    await expect(page.getByTestId('riddle-result').innerText()).resolves.toBe('= 29');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('the curves', () => {
  it('2D canvases are drawn and stepping changes them', async () => {
    const { page } = await open('#/zorder?part=curves');
    const first = 'figure:first-child canvas';
    expect(await litPixels(page, first)).toBeGreaterThan(1000);
    const before = await canvasSignature(page, first);
    await page.keyboard.press('End');
    await ready(page);
    expect(await canvasSignature(page, first)).not.toBe(before);
    await page.close();
  });

  it('the 3D canvas is not blank and changes as the curve grows', async () => {
    const { page, errors } = await open('#/zorder?part=curves&view=3d');
    await ready(page);
    expect(await litPixels(page, 'canvas.view3d')).toBeGreaterThan(500);
    const before = await canvasSignature(page, 'canvas.view3d');
    await page.keyboard.press('End');
    await ready(page);
    expect(await canvasSignature(page, 'canvas.view3d')).not.toBe(before);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('route changes free the WebGL contexts (no "too many contexts" warning after 24 visits)', async () => {
    const { page, errors } = await open('#/zorder?part=curves&view=3d');
    for (let i = 0; i < 12; i++) {
      await page.evaluate(() => { window.location.hash = '#/zorder?view=3d'; });
      await page.waitForTimeout(60);
      await page.evaluate(() => { window.location.hash = '#/zorder?part=curves&view=3d'; });
      await page.waitForTimeout(60);
    }
    // The last route's page loads its chunk and draws before the count.
    await ready(page);
    expect(await page.locator('canvas.view3d').count()).toBe(1);
    expect(errors.filter((e) => /WebGL|context/i.test(e))).toEqual([]);
    await page.close();
  });
});

describe('the range query', () => {
  it('steps to the end and reports the points in the rectangle', async () => {
    const { page, errors } = await open('#/zorder?part=range');
    await page.keyboard.press('End');
    await ready(page);
    await expect(page.getByTestId('step-caption').innerText()).resolves.toMatch(/done, \d+ points found/);
    expect(await page.locator('.code-line.current').innerText()).toContain('@step done');
    expect(errors).toEqual([]);
    await page.close();
  });
});

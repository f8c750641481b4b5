/**
 * The stepping machinery across widgets: event jumps and slider marks, the last
 * step stating the result, the "predict the next step" exercise graded against
 * the trace, the stepper's accessibility (named group, live caption, reduced
 * motion) and the keyboard's and the fields' way of moving the ray.
 */
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { closeBrowser, open, ready } from './helpers';

afterAll(closeBrowser);

/** The state panel's "step" row: the core's step name at the cursor. */
async function stepName(page: Page): Promise<string> {
  return page.evaluate(() => [...document.querySelectorAll('.state-table tr')]
    .find((tr) => /^(step|шаг)$/.test(tr.querySelector('th')!.textContent!))!.querySelector('td')!.textContent!);
}

async function position(page: Page): Promise<[number, number]> {
  const [at, of] = ((await page.getByTestId('step-position').first().textContent()) ?? '').split('/').map((x) => Number(x.trim()));
  return [at, of];
}

/** Waits for the page's widget to be made (pages load their widgets lazily) and to have drawn. */
async function loaded(page: Page): Promise<void> {
  await page.waitForSelector('.widget[data-widget] .stepper');
  await ready(page);
}

async function caption(page: Page): Promise<string> {
  return (await page.getByTestId('step-caption').first().textContent()) ?? '';
}

describe('stepping', () => {
  it('jumps land on the next and previous event of their kind, as many as the slider marks', async () => {
    const { page, errors } = await open('#/bsp?part=build');
    await loaded(page);
    const marks = await page.evaluate(() => (document.querySelector('.step-marks path[data-kind="split"]')!.getAttribute('d')!.match(/M/g) ?? []).length);
    expect(marks).toBeGreaterThan(1);
    // Walk the splits with the button: every stop is a 'split' event, each later than the last, and the
    // steps in between hold none (checked by stepping back one at a time from the second stop).
    const stops: number[] = [];
    for (;;) {
      const before = (await position(page))[0];
      await page.getByTestId('step-next-split').click();
      const [at] = await position(page);
      if (at === before) break;
      expect(await stepName(page)).toBe('split');
      stops.push(at);
    }
    expect(stops.length).toBe(marks);
    await page.getByTestId('step-start').click();
    await page.keyboard.press('s');
    await page.keyboard.press('s');
    expect((await position(page))[0]).toBe(stops[1]);
    for (let i = stops[1] - 1; i > stops[0]; i--) {
      await page.getByTestId('step-back').click();
      expect(await stepName(page)).not.toBe('split');
    }
    await page.getByTestId('step-end').click();
    await page.keyboard.press('Shift+S');
    expect((await position(page))[0]).toBe(stops[stops.length - 1]);
    await page.getByTestId('step-prev-split').click();
    expect((await position(page))[0]).toBe(stops[stops.length - 2]);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the last step states the result: the octree, BIH and Hi-Z walks', async () => {
    const { page, errors } = await open('#/octree');
    await loaded(page);
    await page.getByTestId('step-end').click();
    expect(await caption(page)).toMatch(/Result: the ray hits wall \d+ at t = [\d.]+, at the point \([\d.-]+, [\d.-]+\)\./);
    for (const [hash, pattern] of [
      ['#/bih?part=traversal', /Result: the stack is empty; the nearest hit is item \d+ at t = [\d.]+, at the point/],
      ['#/octree?part=hiz', /Done: \d+ nodes drawn, \d+ subtrees culled by the tiles, \d+ of \d+ triangles never drawn; no cull was wrong\./],
    ] as const) {
      await page.goto(page.url().replace(/#.*/, hash));
      await loaded(page);
      await page.getByTestId('step-end').click();
      expect(await caption(page)).toMatch(pattern);
      // One step before the end the result is not said yet: it belongs to the last step.
      await page.getByTestId('step-back').click();
      expect(await caption(page)).not.toMatch(/Result:|Done:/);
    }
    expect(errors).toEqual([]);
    await page.close();
  });

  it('an exercise is graded against the trace, right and wrong, and keeps its tally in this browser only', async () => {
    const { page, errors } = await open('#/grid?exercise=1');
    await loaded(page);
    // Nothing leaves the browser: no request but the app's own files (GET from its origin).
    const origin = new URL(page.url()).origin, sent: string[] = [];
    page.on('request', (r) => { if (r.method() !== 'GET' || new URL(r.url()).origin !== origin) sent.push(`${r.method()} ${r.url()}`); });
    // The first question is open; the real next cell is what the DDA's next step enters (read it, come back).
    const choices = page.locator('[data-testid="exercise-choices"] button');
    expect(await choices.count()).toBeGreaterThanOrEqual(2);
    const realNext = async () => {
      await page.getByTestId('step-forward').click();
      const cell = await page.evaluate(() => [...document.querySelectorAll('.state-table tr')]
        .find((tr) => tr.querySelector('th')!.textContent === 'cell')!.querySelector('td')!.textContent!);
      await page.getByTestId('step-back').click();
      return cell;
    };
    let cell = await realNext();
    await choices.filter({ hasText: cell }).click();
    expect(await page.getByTestId('exercise-verdict').getAttribute('data-grade')).toBe('right');
    expect(await page.getByTestId('exercise-verdict').innerText()).toContain(`cell ${cell}`);
    await page.getByTestId('exercise-next').click();
    cell = await realNext();
    await choices.filter({ hasNotText: cell }).first().click();
    expect(await page.getByTestId('exercise-verdict').getAttribute('data-grade')).toBe('wrong');
    expect(await page.getByTestId('exercise-tally').innerText()).toContain('1 right of 2');
    expect(await page.evaluate(() => localStorage.getItem('spl.exercise.grid-dda'))).toBe('{"right":1,"asked":2}');
    expect(sent).toEqual([]);
    // Class mode: a choice is only noted until Reveal.
    await page.goto(page.url().replace(/#.*/, '#/grid?exercise=1&class=1'));
    await loaded(page);
    cell = await realNext();
    await choices.filter({ hasText: cell }).click();
    expect(await page.getByTestId('exercise-verdict').getAttribute('data-grade')).toBe('hidden');
    await page.getByTestId('exercise-reveal').click();
    expect(await page.getByTestId('exercise-verdict').getAttribute('data-grade')).toBe('right');
    // The kd-tree asks which of the three cases comes: its choices are the core's step names, so the
    // trace's next step (read from the state panel one step on) is the right one.
    await page.goto(page.url().replace(/#.*/, '#/kdtree?exercise=1'));
    await loaded(page);
    await page.getByTestId('step-forward').click();
    const nextStep = await stepName(page);
    await page.getByTestId('step-back').click();
    await page.locator(`[data-testid="exercise-choices"] button[data-choice="${nextStep}"]`).click();
    expect(await page.getByTestId('exercise-verdict').getAttribute('data-grade')).toBe('right');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('the stepper is a named group with a live caption; the ray moves by keyboard and by typing, and the trace follows', async () => {
    const { page, errors } = await open('#/kdtree');
    await loaded(page);
    const stepper = page.locator('.stepper').first();
    expect(await stepper.getAttribute('role')).toBe('group');
    expect(await stepper.getAttribute('aria-label')).toBe('Steps of the trace');
    expect(await page.getByTestId('step-caption').getAttribute('aria-live')).toBe('polite');
    await page.getByTestId('step-end').click();
    const end0 = await caption(page);
    const oy0 = Number(await page.getByTestId('ray-oy').inputValue());
    // Arrows on the focused picture move the origin (and not the stepper); the walk is recorded again.
    await page.focus('canvas.view2d');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowUp');
    await ready(page);
    expect(Number(await page.getByTestId('ray-oy').inputValue())).toBeGreaterThan(oy0);
    const [at, of] = await position(page);
    expect(at).toBe(of);
    expect(await caption(page)).not.toBe(end0);
    // Shift+arrows turn the direction and keep its length.
    const dir = async () => [Number(await page.getByTestId('ray-dx').inputValue()), Number(await page.getByTestId('ray-dy').inputValue())];
    const [dx0, dy0] = await dir();
    await page.keyboard.press('Shift+ArrowLeft');
    await ready(page);
    const [dx1, dy1] = await dir();
    expect(Math.atan2(dy1, dx1) - Math.atan2(dy0, dx0)).toBeCloseTo((5 * Math.PI) / 180, 3);
    expect(Math.hypot(dx1, dy1)).toBeCloseTo(Math.hypot(dx0, dy0), 3);
    // Typed: the first ray's numbers typed back give the first walk again, to its last caption.
    const ray0 = { oy: oy0, dx: dx0, dy: dy0 };
    for (const [key, value] of Object.entries(ray0)) {
      await page.getByTestId(`ray-${key}`).fill(String(value));
      await page.getByTestId(`ray-${key}`).press('Enter');
      await ready(page);
    }
    expect(await caption(page)).toBe(end0);
    // Reduced motion: Play starts at one step a second.
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.reload();
    await loaded(page);
    expect(await page.locator('.stepper select').first().inputValue()).toBe('1');
    expect(errors).toEqual([]);
    await page.close();
  });
});

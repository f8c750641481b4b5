/**
 * The "20 fps" widget's numbers in the interface language: Russian writes the
 * decimal comma (12,5 fps; 0,25 млн лучей/с), English the point. The text is
 * made by fpsCells and fpsSummary (src/views/bvh/fps.ts), which the widget
 * shows as they are.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { setLang } from '../../../src/views/base/i18n';
import { fpsCells, fpsSummary, type FpsRun } from '../../../src/views/bvh/fps';
import type { Timing } from '../../../src/core/measure/stats';

const timing = (median: number): Timing => ({ median, min: median * 0.9, max: median * 1.2, runs: 3 });
const run: FpsRun = {
  one: timing(80.4), all: timing(45.2), rays: 512 * 384, triangles: 100_000, buildMs: 312.6, sharing: 'shared',
  hitShare: 0.414, shadeMs: 3.25, workers: 2, cores: 2, started: 2,
};

afterEach(() => setLang('en'));

describe('the fps widget writes numbers as its language does', () => {
  it('Russian: the decimal comma, never a point between digits', () => {
    setLang('ru');
    const cells = fpsCells(run.rays, run.all, 80.4 / 45.2);
    expect(cells).toEqual(['22,1', '4,35', '1,78×']);
    const text = fpsSummary(run);
    expect(text).toMatch(/22,1 fps/);
    expect(text).toMatch(/ускорение относительно одного потока: 1,78×/);
    expect(text).toMatch(/ещё 3,3 мс/);
    expect(text).not.toMatch(/\d\.\d/);
  });

  it('English: the decimal point', () => {
    setLang('en');
    expect(fpsCells(run.rays, run.one, 1)).toEqual(['12.4', '2.45', '1.00×']);
    const text = fpsSummary(run);
    expect(text).toMatch(/22\.1 fps, 4\.35 M rays\/s, 1\.78× one worker/);
    expect(text).toMatch(/100,000 triangles, shared by every worker/);
    expect(text).not.toMatch(/\d,\d(?!\d\d)/);
  });
});

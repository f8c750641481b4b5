/**
 * The app in a browser: how long a page takes to show its first picture, and
 * how much main-thread work one step costs, in 2D and in 3D, on Debian's
 * Chromium with software WebGL (SwiftShader) — the slowest machine a class is
 * likely to open it on.
 *
 * For every part of every structure page (read from the page's own tabs), in
 * a fresh browser context (no cache):
 * - first render: from the navigation's start to the moment every widget on
 *   the page says it has drawn (its data-ready flag, src/views/base/ready.ts);
 * - JS: the bytes of script the page loaded (one chunk a page is the aim);
 * - a step: the main thread's task time (Chrome's own TaskDuration metric,
 *   through the DevTools protocol) of one ArrowRight until the widget is
 *   ready again, the median of several steps, and its CPU time (ThreadTime).
 * The app is built into a temporary folder and served by `vite preview`, so
 * the numbers are those of the production bundle.
 *
 * Options (after the suite's name): `--only=kdtree,bsp/build` measures those
 * pages (all their parts) or page parts only; `--view=2d` one view only;
 * `--dist=<folder>` serves an app built already (`npx vite build --outDir <folder>`),
 * so two builds can be measured in turns: `npm run bench -- ui --only=kdtree/traversal --view=2d --dist=/tmp/a`.
 */
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build, preview } from 'vite';
import type { Browser, Page } from 'playwright-core';
import { launchChromium } from '../../tools/browser';
import { median } from '../../../src/core/measure/stats';
import type { BenchContext, BenchSuite, BenchTable } from '../harness';

const VIEWPORT = { width: 1280, height: 720 };
/** The structure pages, as the navigation lists them. */
const PAGES = ['bsp', 'kdtree', 'bvh', 'bih', 'grid', 'octree', 'zorder', 'layouts'];

/** `--name=value` from the command line (the harness passes every `--` argument through). */
function option(name: string): string | undefined {
  const prefix = `--${name}=`;
  return process.argv.find((a) => a.startsWith(prefix))?.slice(prefix.length);
}

/** The pages and parts `--only` asks for ("kdtree" every part of it, "kdtree/traversal" one part); all when it is absent. */
function wantedPart(only: string | undefined, page: string, part: string): boolean {
  if (!only) return true;
  return only.split(',').some((want) => want === page || want === `${page}/${part}`);
}

interface Load { firstRenderMs: number; scriptBytes: number }

/** Opens `url` in a fresh context and waits until every widget has drawn; returns when that was. */
async function load(browser: Browser, url: string): Promise<{ page: Page; close: () => Promise<void>; result: Load }> {
  const context = await browser.newContext({ viewport: VIEWPORT });
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForSelector('#app .page');
  const handle = await page.waitForFunction(() => {
    const widgets = [...document.querySelectorAll('.widget[data-widget]')];
    if (widgets.length === 0 || !widgets.every((w) => w.getAttribute('data-ready') === 'true')) return false;
    return performance.now();
  }, undefined, { polling: 'raf', timeout: 120_000 });
  const firstRenderMs = (await handle.jsonValue()) as number;
  const scriptBytes = await page.evaluate(() => (performance.getEntriesByType('resource') as PerformanceResourceTiming[])
    .filter((r) => r.name.endsWith('.js'))
    .reduce((sum, r) => sum + (r.decodedBodySize || r.encodedBodySize), 0));
  return { page, close: () => context.close(), result: { firstRenderMs, scriptBytes } };
}

/** What one step cost the main thread, in milliseconds: its tasks' time and its CPU time (medians). */
interface StepCost { taskMs: number; cpuMs: number }

/**
 * Main-thread milliseconds of one step (ArrowRight until ready), the median of `steps` steps:
 * Chrome's TaskDuration (the tasks' wall time) and ThreadTime (the main thread's CPU time).
 * On a shared machine the first also counts the time the thread waited for a core; the
 * second does not, so it is the one to compare while other work runs.
 */
async function stepCost(page: Page, steps: number): Promise<StepCost | null> {
  const session = await page.context().newCDPSession(page);
  await session.send('Performance.enable');
  const seconds = async () => {
    const { metrics } = await session.send('Performance.getMetrics');
    const metric = (name: string) => metrics.find((m) => m.name === name)?.value ?? 0;
    return { task: metric('TaskDuration'), cpu: metric('ThreadTime') };
  };
  const before = await page.evaluate(() => document.querySelector('[data-testid="step-position"]')?.textContent ?? '');
  const taskMs: number[] = [], cpuMs: number[] = [];
  for (let i = 0; i < steps; i++) {
    const t0 = await seconds();
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => [...document.querySelectorAll('.widget[data-widget]')].every((w) => w.getAttribute('data-ready') === 'true'),
      undefined, { polling: 'raf', timeout: 60_000 });
    const t1 = await seconds();
    taskMs.push((t1.task - t0.task) * 1000);
    cpuMs.push((t1.cpu - t0.cpu) * 1000);
  }
  const after = await page.evaluate(() => document.querySelector('[data-testid="step-position"]')?.textContent ?? '');
  // A part whose keys do not step (a table, a measurement) has no step cost.
  return before === '' || before === after ? null : { taskMs: median(taskMs), cpuMs: median(cpuMs) };
}

async function partsOf(browser: Browser, base: string, id: string): Promise<{ hash: string; part: string; has3d: boolean }[]> {
  const { page, close } = await load(browser, `${base}#/${id}`);
  const parts = await page.$$eval('[data-testid^="tab-"]', (tabs) => tabs.map((a) => ({
    hash: (a as HTMLAnchorElement).getAttribute('href') ?? '', part: (a.getAttribute('data-testid') ?? '').replace(/^tab-/, ''),
  })));
  const has3d = await page.$$eval('[data-testid="view-3d"]', (a) => a.map((x) => x.getAttribute('aria-disabled') !== 'true'));
  await close();
  return parts.map((p) => ({ ...p, has3d: has3d[0] ?? false }));
}

export const uiSuite: BenchSuite = {
  name: 'ui',
  description: 'the app in Chromium (software WebGL): first render of every page part, script loaded, main-thread time of a step, 2D and 3D',
  async run(ctx: BenchContext): Promise<BenchTable[]> {
    const only = option('only'), onlyView = option('view'), dist = option('dist');
    if (onlyView !== undefined && onlyView !== '2d' && onlyView !== '3d') throw new RangeError(`--view=${onlyView}: the view is 2d or 3d`);
    const unknown = (only ?? '').split(',').filter((want) => want && !PAGES.includes(want.split('/')[0]));
    if (unknown.length) throw new RangeError(`--only=${only}: no page ${unknown.join(', ')}; the pages are ${PAGES.join(', ')}`);
    const outDir = dist ?? mkdtempSync(join(tmpdir(), 'spl-ui-bench-'));
    if (dist) ctx.log(`serving the app built in ${outDir}`);
    else {
      ctx.log(`building the app into ${outDir}`);
      await build({ logLevel: 'warn', build: { outDir, emptyOutDir: true } });
    }
    const server = await preview({ build: { outDir }, preview: { port: 0, host: '127.0.0.1', strictPort: false }, logLevel: 'warn' });
    const address = server.httpServer.address();
    if (!address || typeof address === 'string') throw new Error('vite preview did not start');
    const base = `http://127.0.0.1:${address.port}/`;
    const browser = await launchChromium();
    const rows: (string | number)[][] = [];
    const steps = ctx.quick ? 2 : 5;
    try {
      for (const id of PAGES) {
        if (only && !only.split(',').some((want) => want.split('/')[0] === id)) continue;
        const parts = (await partsOf(browser, base, id)).filter(({ part }) => wantedPart(only, id, part));
        for (const { hash, has3d } of ctx.quick ? parts.slice(0, 1) : parts) {
          // Each part in 2D, and in 3D where it has a 3D view (the view toggle says so on its page).
          const views = ['2d', ...(has3d ? ['3d'] : [])].filter((v) => !onlyView || v === onlyView);
          for (const view of views) {
            const url = `${base}${hash.replace(/view=(2d|3d)/, '')}${hash.includes('?') ? '&' : '?'}view=${view}`.replace('?&', '?');
            ctx.log(`${url.slice(base.length)}`);
            const { page, close, result } = await load(browser, url);
            // A part without this view shows the other (the page notes it): measure what is shown.
            const shown = await page.$eval('[data-testid="view-3d"]', (a) => (a.classList.contains('active') ? '3d' : '2d')).catch(() => '2d');
            if (shown !== view) { await close(); continue; }
            const step = await stepCost(page, steps);
            rows.push([url.slice(base.length).replace(/^#\//, ''), view, Math.round(result.firstRenderMs), Math.round(result.scriptBytes / 1024),
              step === null ? '-' : step.taskMs.toFixed(0), step === null ? '-' : step.cpuMs.toFixed(0)]);
            await close();
          }
        }
      }
    } finally {
      await browser.close();
      await new Promise<void>((resolve) => server.httpServer.close(() => resolve()));
      if (!dist) rmSync(outDir, { recursive: true, force: true });
    }
    const firsts = rows.map((r) => r[2] as number);
    const stepsMs = rows.map((r) => r[4]).filter((v) => v !== '-').map(Number);
    return [{
      title: `Pages in Chromium at ${VIEWPORT.width}x${VIEWPORT.height}, software WebGL`,
      columns: ['page', 'view', 'first render ms', 'script KiB', 'step ms (main thread)', 'step CPU ms'],
      rows,
      notes: [
        `Aim: first render under 1500 ms and a step under 50 ms of main-thread work. Here: ${firsts.filter((x) => x < 1500).length} of ${firsts.length} first renders and ${stepsMs.filter((x) => x < 50).length} of ${stepsMs.length} steps meet it.`,
        'first render: navigation start to every widget\'s data-ready; script KiB: decoded JavaScript the page loaded; step: median main-thread task time of one ArrowRight (Chrome\'s TaskDuration), "-" where the keys do not step; step CPU: the main thread\'s CPU time over the same step (ThreadTime), which a busy machine inflates less.',
      ],
    }];
  },
};

/**
 * "The teapot in a stadium" (lecture section 6), measured live in this
 * browser: a teapot in the middle of a huge empty room. The grid spreads its
 * lambda * N cells evenly over the room, so the teapot falls into a handful
 * of cells; the octree and the kd-tree subdivide only where the triangles are.
 * Each structure comes from the core's accelerators registry; the numbers are
 * real measurements (build time, stats().bytes, ms per 1000 rays at the teapot),
 * timed by src/core/measure as the bench's grid suite is, in a Web Worker
 * (stadium-measure.ts).
 */
import { el } from '../base/dom';
import { formatNumber, t } from '../base/i18n';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { measureStadium, type StadiumMessage, type StadiumRow, type StadiumSceneInfo } from './stadium-measure';

export const gridStadiumWidget = defineWidget({
  name: 'grid-stadium',
  title: { en: 'The teapot in a stadium: grid vs octree vs kd-tree, measured here', ru: 'Чайник на стадионе: сетка, октодерево и kd-дерево, измерено здесь' },
  has3d: false,
  schema: {},
  create(values, ctx) {
    return new GridStadiumWidget(ctx);
  },
});

class GridStadiumWidget implements Widget {
  readonly element: HTMLElement;
  private readonly status = el('p', { class: 'muted', role: 'status', 'data-testid': 'stadium-status' });
  private readonly table = el('div', { class: 'table-scroll', 'data-testid': 'stadium-table' });
  private readonly charts = el('div', { class: 'grid-charts' });
  /** Ends the measurement under way: terminates its worker, or stops the fallback loop. */
  private stop: (() => void) | null = null;
  /** Which start() is current: a message of an earlier run (already on its way) is dropped. */
  private run = 0;

  constructor(ctx: WidgetContext) {
    const rerun = el('button', { type: 'button', class: 'button', 'data-testid': 'stadium-rerun' }, t('Measure again', 'Измерить снова'));
    rerun.addEventListener('click', () => this.start());
    this.element = el('div', { class: 'widget grid-stadium', 'data-widget': 'grid-stadium' },
      el('p', { class: 'widget-lead' }, t(
        'A teapot of 2256 triangles stands in the middle of a room 100 teapots wide. A grid of about 4 cells per triangle spreads them over the whole room: the teapot gets a few cells, each full of triangles. Measured now, in this browser, on 48 × 48 rays aimed at the teapot.',
        'Чайник из 2256 треугольников стоит посреди комнаты шириной в 100 чайников. Сетка примерно в 4 ячейки на треугольник распределяет их по всей комнате: чайнику достаётся несколько ячеек, и каждая полна треугольников. Измерено сейчас, в этом браузере, на 48 × 48 лучах, направленных на чайник.')),
      el('div', { class: 'operand-row' }, rerun, this.status),
      this.table,
      this.charts);
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.start();
  }

  dispose(): void {
    this.stop?.();
  }

  /**
   * Measures in a Web Worker, so the page answers clicks and keys while three
   * structures are built and timed (seconds in all), and the clock is not
   * shared with the page's drawing. Without workers the same code runs here,
   * one structure a task. The widget stays ready meanwhile (it has no picture to
   * wait for): the rows arrive one by one, and the status line says how far it is.
   */
  private start(): void {
    this.stop?.();
    this.status.textContent = t('measuring…', 'измеряю…');
    this.table.replaceChildren();
    this.charts.replaceChildren();
    const rows: StadiumRow[] = [];
    let info: StadiumSceneInfo | null = null;
    const run = ++this.run;
    const receive = (m: StadiumMessage) => {
      if (run !== this.run) return;
      if (m.type === 'scene') {
        info = m.info;
      } else if (m.type === 'row') {
        rows.push(m.row);
        this.status.textContent = t(`measured ${rows.map((r) => structureName(r.name)).join(', ')}…`, `измерено: ${rows.map((r) => structureName(r.name)).join(', ')}…`);
        this.render(rows);
      } else if (m.type === 'done') {
        if (info) this.status.textContent = t(`Done: ${info.triangles} triangles (${info.teapotTriangles} teapot, ${info.roomTriangles} room).`, `Готово: треугольников ${info.triangles} (чайник ${info.teapotTriangles}, комната ${info.roomTriangles}).`);
        this.stop?.(); // the worker has nothing more to do
        this.stop = null;
      } else {
        this.status.textContent = t(`The measurement failed: ${m.message}`, `Измерение не удалось: ${m.message}`);
        this.stop?.(); // the worker has nothing more to do
        this.stop = null;
      }
    };
    if (typeof Worker !== 'undefined') {
      const worker = new Worker(new URL('./stadium-worker.ts', import.meta.url), { type: 'module' });
      worker.onmessage = (event: MessageEvent<StadiumMessage>) => receive(event.data);
      worker.onerror = (event) => {
        event.preventDefault();
        receive({ type: 'error', message: event.message || t('the worker did not start', 'рабочий поток не запустился') });
      };
      worker.postMessage({ start: true });
      this.stop = () => worker.terminate();
    } else {
      let stopped = false;
      this.stop = () => { stopped = true; };
      measureStadium((m) => { if (!stopped) receive(m); }, () => stopped, () => new Promise((resolve) => setTimeout(resolve, 20)))
        .catch((error: unknown) => receive({ type: 'error', message: (error as Error).message }));
    }
  }

  private render(results: StadiumRow[]): void {
    const head = [t('structure', 'структура'), t('build, ms', 'построение, мс'), t('memory, KiB', 'память, КиБ'), t('cells / nodes', 'ячеек / узлов'), t('ms per 1000 rays', 'мс на 1000 лучей'), t('triangle tests a ray', 'тестов треугольников на луч'), t('hits', 'попаданий'), t('detail', 'подробности')];
    const detail = (r: StadiumRow) => r.name === 'grid'
      ? t(`${r.stats.nx} × ${r.stats.ny} × ${r.stats.nz} cells; up to ${r.stats.maxTrianglesPerCell} triangles in one cell`, `${r.stats.nx} × ${r.stats.ny} × ${r.stats.nz} ячеек; до ${r.stats.maxTrianglesPerCell} треугольников в ячейке`)
      : t(`depth ${r.stats.maxDepth}, ${r.stats.leaves} leaves`, `глубина ${r.stats.maxDepth}, листьев ${r.stats.leaves}`);
    // Each measured cell keeps its number in data-value, so a test reads the number and not its locale's form.
    const measured = (x: number, digits: number, testid?: string) => el('td', { 'data-value': String(x), ...(testid ? { 'data-testid': testid } : {}) }, formatNumber(x, digits));
    this.table.replaceChildren(el('table', { class: 'data-table' },
      el('thead', {}, el('tr', {}, ...head.map((h) => el('th', { scope: 'col' }, h)))),
      el('tbody', {}, ...results.map((r) => el('tr', { 'data-testid': 'stadium-row', 'data-structure': r.name },
        el('th', { scope: 'row' }, structureName(r.name)),
        measured(r.buildMs, 1),
        measured(r.stats.bytes / 1024, 1),
        measured(r.stats.nodes, 0),
        measured(r.msPer1000, 2, 'stadium-rate'),
        measured(r.testsPerRay, 1, 'stadium-tests'),
        el('td', { 'data-testid': 'stadium-hits' }, `${r.hits} / ${r.rays}`),
        el('td', { style: 'text-align: left; font-family: inherit' }, detail(r)))))));
    const chart = (title: string, value: (r: StadiumRow) => number, unit: string) => {
      const max = Math.max(...results.map(value), 1e-9);
      return el('div', { class: 'grid-chart' }, el('h3', {}, title), el('div', { class: 'grid-bars' }, ...results.map((r) => el('div', { class: 'grid-bar-row' },
        el('span', {}, structureName(r.name)),
        el('div', {}, el('div', { class: `grid-bar ${r.name}`, style: `width: ${(100 * value(r)) / max}%` })),
        el('span', { class: 'grid-bar-value' }, `${formatNumber(value(r), value(r) < 10 ? 2 : 0)} ${unit}`)))));
    };
    this.charts.replaceChildren(
      chart(t('ms per 1000 rays (shorter is faster)', 'мс на 1000 лучей (короче — быстрее)'), (r) => r.msPer1000, t('ms', 'мс')),
      chart(t('memory', 'память'), (r) => r.stats.bytes / 1024, t('KiB', 'КиБ')),
      chart(t('build time', 'время построения'), (r) => r.buildMs, t('ms', 'мс')));
  }
}

/** A structure's name in the table, in the interface's language. */
function structureName(name: string): string {
  return name === 'grid' ? t('grid', 'сетка') : name === 'octree' ? t('octree', 'октодерево') : name === 'kdtree' ? t('kd-tree', 'kd-дерево') : name;
}

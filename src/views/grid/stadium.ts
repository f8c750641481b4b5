/**
 * "The teapot in a stadium" (lecture section 6), measured live in this
 * browser: a teapot in the middle of a huge empty room. The grid spreads its
 * lambda * N cells evenly over the room, so the teapot falls into a handful
 * of cells; the octree and the kd-tree subdivide only where the triangles are.
 * Each structure comes from the core's accelerators registry; the numbers are
 * real measurements (build time, stats().bytes, ms per 1000 rays at the teapot),
 * timed by src/core/measure as the bench's grid suite is.
 */
import { accelerators } from '../../core/accelerators';
import { primaryRays, type RaySet } from '../../core/scenes/rays';
import { firstHitRate } from '../../core/measure/workloads';
import { timeOnce } from '../../core/measure/stats';
import type { RayAccelerator, StructureStats } from '../../core/types';
import { teapotInStadium, type StadiumScene } from '../../scenes/stadium';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { defineWidget, type Widget, type WidgetContext } from '../widget';

export const gridStadiumWidget = defineWidget({
  name: 'grid-stadium',
  title: { en: 'The teapot in a stadium: grid vs octree vs kd-tree, measured here', ru: 'Чайник на стадионе: сетка, октодерево и kd-дерево, измерено здесь' },
  has3d: false,
  schema: {},
  create(values, ctx) {
    return new GridStadiumWidget(ctx);
  },
});

const STRUCTURES = ['grid', 'octree', 'kdtree'] as const;
type Name = typeof STRUCTURES[number];

interface Measured { name: Name; buildMs: number; stats: StructureStats; msPer1000: number; hits: number; rays: number; testsPerRay: number }

class GridStadiumWidget implements Widget {
  readonly element: HTMLElement;
  private readonly status = el('p', { class: 'muted', 'data-testid': 'stadium-status' });
  private readonly table = el('div', { 'data-testid': 'stadium-table' });
  private readonly charts = el('div', { class: 'grid-charts' });
  private timer: ReturnType<typeof setTimeout> | null = null;
  private disposed = false;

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
    this.disposed = true;
    if (this.timer) clearTimeout(this.timer);
  }

  private start(): void {
    if (this.timer) clearTimeout(this.timer);
    this.status.textContent = t('measuring…', 'измеряю…');
    this.table.replaceChildren();
    this.charts.replaceChildren();
    const results: Measured[] = [];
    let scene: StadiumScene | null = null;
    let rays: RaySet | null = null;
    // One structure a tick, so the page stays responsive and shows progress.
    const next = (i: number) => {
      if (this.disposed) return;
      scene ??= teapotInStadium({ roomScale: 100, teapotSegments: 6 });
      rays ??= primaryRays(scene.teapotBounds, 48, 48);
      if (i === STRUCTURES.length) {
        this.status.textContent = t(`Done: ${scene.mesh.indices.length / 3} triangles (${scene.teapotTriangles} teapot, ${scene.roomTriangles} room).`, `Готово: треугольников ${scene.mesh.indices.length / 3} (чайник ${scene.teapotTriangles}, комната ${scene.roomTriangles}).`);
        this.render(results);
        return;
      }
      results.push(measure(STRUCTURES[i], scene, rays));
      this.status.textContent = t(`measured ${results.map((r) => r.name).join(', ')}…`, `измерено: ${results.map((r) => r.name).join(', ')}…`);
      this.render(results);
      this.timer = setTimeout(() => next(i + 1), 20);
    };
    this.timer = setTimeout(() => next(0), 20);
  }

  private render(results: Measured[]): void {
    const head = [t('structure', 'структура'), t('build, ms', 'построение, мс'), t('memory, KiB', 'память, КиБ'), t('cells / nodes', 'ячеек / узлов'), t('ms per 1000 rays', 'мс на 1000 лучей'), t('triangle tests a ray', 'тестов треугольников на луч'), t('hits', 'попаданий'), t('detail', 'подробности')];
    const detail = (r: Measured) => r.name === 'grid'
      ? t(`${r.stats.nx} × ${r.stats.ny} × ${r.stats.nz} cells; up to ${r.stats.maxTrianglesPerCell} triangles in one cell`, `${r.stats.nx} × ${r.stats.ny} × ${r.stats.nz} ячеек; до ${r.stats.maxTrianglesPerCell} треугольников в ячейке`)
      : t(`depth ${r.stats.maxDepth}, ${r.stats.leaves} leaves`, `глубина ${r.stats.maxDepth}, листьев ${r.stats.leaves}`);
    this.table.replaceChildren(el('table', { class: 'data-table' },
      el('thead', {}, el('tr', {}, ...head.map((h) => el('th', { scope: 'col' }, h)))),
      el('tbody', {}, ...results.map((r) => el('tr', { 'data-testid': 'stadium-row', 'data-structure': r.name },
        el('th', { scope: 'row' }, structureName(r.name)),
        el('td', {}, r.buildMs.toFixed(1)),
        el('td', {}, (r.stats.bytes / 1024).toFixed(1)),
        el('td', {}, String(r.stats.nodes)),
        el('td', { 'data-testid': 'stadium-rate' }, r.msPer1000.toFixed(2)),
        el('td', { 'data-testid': 'stadium-tests' }, r.testsPerRay.toFixed(1)),
        el('td', { 'data-testid': 'stadium-hits' }, `${r.hits} / ${r.rays}`),
        el('td', { style: 'text-align: left; font-family: inherit' }, detail(r)))))));
    const chart = (title: string, value: (r: Measured) => number, unit: string) => {
      const max = Math.max(...results.map(value), 1e-9);
      return el('div', { class: 'grid-chart' }, el('h3', {}, title), el('div', { class: 'grid-bars' }, ...results.map((r) => el('div', { class: 'grid-bar-row' },
        el('span', {}, r.name),
        el('div', {}, el('div', { class: `grid-bar ${r.name}`, style: `width: ${(100 * value(r)) / max}%` })),
        el('span', { class: 'grid-bar-value' }, `${value(r).toFixed(value(r) < 10 ? 2 : 0)} ${unit}`)))));
    };
    this.charts.replaceChildren(
      chart(t('ms per 1000 rays (shorter is faster)', 'мс на 1000 лучей (короче — быстрее)'), (r) => r.msPer1000, t('ms', 'мс')),
      chart(t('memory', 'память'), (r) => r.stats.bytes / 1024, t('KiB', 'КиБ')),
      chart(t('build time', 'время построения'), (r) => r.buildMs, t('ms', 'мс')));
  }
}

/**
 * One structure, measured as the bench's grid suite measures it (core/measure's
 * firstHitRate): the build timed once, then a warm-up pass and timed passes for
 * at least 120 ms, the median pass; triangle tests a ray from the counters of one
 * more pass (a count, not a clock).
 */
function measure(name: Name, scene: StadiumScene, rays: RaySet): Measured {
  const { value: acc, ms: buildMs } = timeOnce((): RayAccelerator => accelerators[name](scene.mesh));
  const rate = firstHitRate(acc, rays, { minMs: 120 });
  return { name, buildMs, stats: acc.stats(), msPer1000: (rate.passMs.median / rays.count) * 1000, hits: rate.hits, rays: rays.count, testsPerRay: rate.trianglesPerRay };
}

/** A structure's name in the table, in the interface's language. */
function structureName(name: string): string {
  return name === 'grid' ? t('grid', 'сетка') : name === 'octree' ? t('octree', 'октодерево') : name === 'kdtree' ? t('kd-tree', 'kd-дерево') : name;
}

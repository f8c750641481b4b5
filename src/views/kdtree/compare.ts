/**
 * The comparison widget: one scene, every build, side by side. The tree's SAH
 * cost (C_trav·p per inner node + C_isect·p·n per leaf, the same formula for
 * all), its size, and what the cost predicts: nodes visited and primitives
 * tested per ray, counted on the same seeded rays, each hit checked against
 * brute force.
 *
 * The work runs in a worker (compare-worker.ts): 2000 boxes and 100 000 rays
 * are seconds of building and 10^9 primitive tests, so the rows fill in as the
 * builds finish, a bar shows how far the rays are, and Cancel stops it; each
 * row then counts the rays it traced.
 */
import { Canvas2D } from '../base/canvas2d';
import { el } from '../base/dom';
import { formatNumber, t } from '../base/i18n';
import { markBusy } from '../base/ready';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { type CompareJob, type CompareMessage, type Counts } from './compare-work';
import { scene2, type Scene2Name } from './scenes';
import { drawPrimitives, drawRoot, drawSplits } from './draw2d';

export const kdCompareWidget = defineWidget({
  name: 'kd-compare',
  title: { en: 'Centre, median, SAH: one scene, every build', ru: 'Центр, медиана, SAH: одна сцена, все построения' },
  has3d: false,
  schema: {
    scene: { kind: 'enum', default: 'boxes', values: ['boxes', 'segments'] },
    count: { kind: 'int', default: 60, min: 2, max: 2000 },
    seed: { kind: 'int', default: 5, min: 0, max: 2 ** 31 - 1 },
    rays: { kind: 'int', default: 2000, min: 10, max: 100000 },
  },
  create(values, ctx) {
    return new KdCompareWidget(values, ctx);
  },
});

/** The builds' names, in the order of compare-work.ts's BUILD_OPTIONS. */
const BUILD_NAMES = [
  () => t('centre', 'центр'), () => t('median', 'медиана'), () => t('SAH (full formula)', 'SAH (полная формула)'),
  () => t('SAH (lecture formula)', 'SAH (формула лекции)'), () => t('binned SAH (32 bins)', 'SAH по корзинам (32 корзины)'),
];

/** One build's row: its cells, filled when the worker has built the tree and as its rays are counted. */
interface Row { tr: HTMLElement; cells: HTMLElement[]; counts: Counts | null; built: boolean }

class KdCompareWidget implements Widget {
  readonly element: HTMLElement;
  private readonly views: Canvas2D[] = [];
  private readonly captions: HTMLElement[] = [];
  private readonly rows: Row[];
  private readonly progress = el('progress', { max: 1, value: 0, 'data-testid': 'kd-compare-progress' });
  private readonly progressText = el('span', { 'data-testid': 'kd-compare-progress-text' });
  private readonly cancel = el('button', { type: 'button', 'data-testid': 'kd-compare-cancel' }, t('Cancel', 'Отменить'));
  private readonly progressRow = el('div', { class: 'kd-compare-progress', role: 'status' }, this.progress, this.progressText, this.cancel);
  private readonly scene;
  private worker: Worker | null = null;

  constructor(private readonly v: CompareJob, ctx: WidgetContext) {
    this.scene = scene2(v.scene as Scene2Name, v.count, v.seed, 'sah');
    this.rows = BUILD_NAMES.map((name) => {
      const cells = [0, 1, 2, 3, 4, 5, 6].map(() => el('td', {}, '…'));
      return { tr: el('tr', { 'data-testid': 'kd-compare-row' }, el('th', { scope: 'row' }, name()), ...cells), cells, counts: null, built: false };
    });
    const pictures = BUILD_NAMES.map((name) => {
      const view = new Canvas2D({ world: { minX: -0.02, minY: -0.02, maxX: 1.02, maxY: 1.02 }, yUp: true, navigable: false, label: name(), height: 220 });
      view.draw = (g, c) => drawPrimitives(g, c, this.scene, new Set(), -1);
      this.views.push(view);
      const caption = el('figcaption', {}, name());
      this.captions.push(caption);
      return el('figure', {}, view.element, caption);
    });
    const head = ['build', 'SAH cost', 'nodes', 'leaves', 'depth', 'nodes / ray', 'primitives / ray', 'vs brute force'];
    const headRu = ['построение', 'SAH-стоимость', 'узлов', 'листьев', 'глубина', 'узлов / луч', 'примитивов / луч', 'против полного перебора'];
    const sceneName = v.scene === 'boxes' ? t('boxes', 'прямоугольников') : t('segments', 'отрезков');
    this.element = el('div', { class: 'widget kd-compare', 'data-widget': 'kd-compare' },
      el('p', { class: 'widget-lead' }, t(
        `${v.count} ${sceneName}, ${v.rays} random rays through the scene, the same for every build. The SAH cost predicts the work a ray does; the last columns count it.`,
        `${v.count} ${sceneName}, ${v.rays} случайных лучей через сцену, одни и те же для всех построений. SAH-стоимость предсказывает работу луча; последние столбцы её считают.`)),
      this.progressRow,
      el('table', { class: 'data-table' }, el('thead', {}, el('tr', {}, ...head.map((h, i) => el('th', { scope: 'col' }, t(h, headRu[i]))))),
        el('tbody', {}, ...this.rows.map((row) => row.tr))),
      el('div', { class: 'pictures compare-pictures' }, ...pictures));
    this.cancel.addEventListener('click', () => this.stop(true));
    this.start();
    void ctx;
  }

  dispose(): void {
    this.worker?.terminate();
    this.worker = null;
    for (const v of this.views) v.dispose();
  }

  private start(): void {
    markBusy(this.element, true);
    this.say(0, t('Building the trees…', 'Строю деревья…'));
    const worker = new Worker(new URL('./compare-worker.ts', import.meta.url), { type: 'module' });
    this.worker = worker;
    worker.onmessage = (event: MessageEvent<CompareMessage>) => this.receive(event.data);
    worker.onerror = (event) => { event.preventDefault(); this.fail(event.message || t('the comparison worker failed', 'рабочий поток сравнения упал')); };
    worker.postMessage({ scene: this.v.scene, count: this.v.count, seed: this.v.seed, rays: this.v.rays } satisfies CompareJob);
  }

  private receive(m: CompareMessage): void {
    if (!this.worker) return;
    const total = BUILD_NAMES.length * this.v.rays;
    switch (m.type) {
      case 'building': {
        const done = m.build * this.v.rays;
        this.say(done / total, t(`Building ${BUILD_NAMES[m.build]()} (${m.build + 1} of ${BUILD_NAMES.length})… ${done} of ${total} ray walks done`,
          `Строю: ${BUILD_NAMES[m.build]()} (${m.build + 1} из ${BUILD_NAMES.length})… готово ${done} из ${total} проходов лучей`));
        break;
      }
      case 'built': {
        const row = this.rows[m.build];
        row.built = true;
        [formatNumber(m.sahCost, 1), formatNumber(m.nodes), formatNumber(m.leaves), String(m.maxDepth)].forEach((text, i) => { row.cells[i].textContent = text; });
        const view = this.views[m.build], tree = m.tree;
        if (tree) {
          view.draw = (g, c) => { drawRoot(g, c, tree[0]); drawSplits(g, c, tree); drawPrimitives(g, c, this.scene, new Set(), -1); };
          view.requestDraw();
        } else {
          this.captions[m.build].textContent = t(`${BUILD_NAMES[m.build]()} (${m.nodes} nodes: too many to draw)`, `${BUILD_NAMES[m.build]()} (узлов ${m.nodes}: слишком много, чтобы нарисовать)`);
        }
        break;
      }
      case 'counts': {
        this.rows[m.build].counts = m.counts;
        this.showCounts(this.rows[m.build], false);
        const done = m.build * this.v.rays + m.counts.rays;
        this.say(done / total, t(`Tracing: ${done} of ${total} ray walks (each checked by brute force)`, `Трассировка: ${done} из ${total} проходов лучей (каждый проверяется полным перебором)`));
        break;
      }
      case 'done': this.stop(false); break;
      case 'error': this.fail(m.message); break;
    }
  }

  /** Ends the work: done (the bar goes) or cancelled (the bar stays, saying how far it got, and each row how many rays it traced). */
  private stop(cancelled: boolean): void {
    this.worker?.terminate();
    this.worker = null;
    this.cancel.hidden = true;
    if (cancelled) {
      const done = this.rows.reduce((sum, row) => sum + (row.counts?.rays ?? 0), 0);
      this.progressText.textContent = t(`Cancelled after ${done} of ${BUILD_NAMES.length * this.v.rays} ray walks; each row counts the rays it traced.`,
        `Отменено после ${done} из ${BUILD_NAMES.length * this.v.rays} проходов лучей; каждая строка считает свои оттрассированные лучи.`);
      for (const row of this.rows) this.showCounts(row, true);
    } else {
      this.progressRow.hidden = true;
    }
    markBusy(this.element, false);
  }

  private fail(message: string): void {
    this.stop(true);
    this.progressText.textContent = message;
  }

  private say(fraction: number, text: string): void {
    this.progress.value = fraction;
    this.progressText.textContent = text;
  }

  /** A row's averages and verdict; `final` after a cancel, when a row short of the rays says how many it traced. */
  private showCounts(row: Row, final: boolean): void {
    const c = row.counts;
    if (!c || c.rays === 0) {
      if (final) row.cells.slice(row.built ? 4 : 0).forEach((cell) => { cell.textContent = '—'; });
      if (final) row.cells[6].textContent = row.built ? t('no rays traced', 'лучи не трассированы') : t('not built (cancelled)', 'не построено (отменено)');
      return;
    }
    row.cells[4].textContent = formatNumber(c.visited / c.rays, 2);
    row.cells[5].textContent = formatNumber(c.tested / c.rays, 2);
    const verdict = row.cells[6];
    verdict.className = c.wrong ? 'bad' : 'good';
    const agree = c.wrong ? t(`${c.wrong} differ!`, `расходятся: ${c.wrong}!`) : t('all agree', 'все совпали');
    verdict.textContent = c.rays < this.v.rays ? `${agree} (${t(`${c.rays} of ${this.v.rays} rays`, `${c.rays} из ${this.v.rays} лучей`)})` : agree;
  }
}

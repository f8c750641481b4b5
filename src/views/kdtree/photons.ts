/**
 * Photon-map queries: points in clusters, a query point (drag it), and the
 * k-nearest or radius search stepped through the point kd-tree. The build is
 * a choice: median, SAH or VVH (the voxel volume heuristic tunes the tree for
 * balls of radius R instead of rays).
 */
import knnText from '../../core/kdtree/knn.ts?raw';
import radiusText from '../../core/kdtree/radius.ts?raw';
import { buildKdPointTree, kdKnnSource, kdRadiusSource, kNearest, radiusSearch, type KdKnnEvent, type KdPointTree, type KdRadiusEvent, type KdStrategy } from '../../core/kdtree';
import { clusteredPoints2 } from '../../core/scenes/scenes2d';
import { record } from '../../core/trace';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { StackPanel } from '../panels/stack-panel';
import { kindsOfSteps } from '../kit/events';
import { Stepper } from '../panels/stepper';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { decodeKdTree, type KdViewNode } from './model';
import { drawRoot, drawSplits, fillCell } from './draw2d';

export const kdPhotonsWidget = defineWidget({
  name: 'kd-photons',
  title: { en: 'Photon maps: k nearest and radius search', ru: 'Фотонные карты: k ближайших и поиск в радиусе' },
  has3d: false,
  schema: {
    mode: { kind: 'enum', default: 'knn', values: ['knn', 'radius'] },
    k: { kind: 'int', default: 8, min: 1, max: 200 },
    r: { kind: 'number', default: 0.08, min: 0.001, max: 1 },
    strategy: { kind: 'enum', default: 'vvh', values: ['median', 'sah', 'vvh'] },
    count: { kind: 'int', default: 300, min: 1, max: 5000 },
    seed: { kind: 'int', default: 2, min: 0, max: 2 ** 31 - 1 },
    qx: { kind: 'number', default: 0.5, min: 0, max: 1 },
    qy: { kind: 'number', default: 0.5, min: 0, max: 1 },
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new KdPhotonsWidget(values, ctx);
  },
});

interface Values { mode: string; k: number; r: number; strategy: string; count: number; seed: number; qx: number; qy: number; step: number }
type Ev = KdKnnEvent | KdRadiusEvent;

class KdPhotonsWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code: CodePanel;
  private readonly state = new StatePanel(t('Query', 'Запрос'));
  private readonly stack = new StackPanel(t('Stack (top first)', 'Стек (вершина сверху)'), t('empty: ()', 'пуст: ()'));
  private readonly view: Canvas2D;
  private readonly points: [number, number][];
  private readonly tree: KdPointTree;
  private readonly nodes: KdViewNode[];
  private events: Ev[] = [];

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.points = clusteredPoints2(v.count, v.seed);
    const radius = v.mode === 'radius' ? v.r : undefined;
    this.tree = buildKdPointTree(this.points, { strategy: v.strategy as KdStrategy, ...(radius ? { radius } : {}) });
    this.nodes = decodeKdTree(this.tree.tree);
    this.code = v.mode === 'knn' ? new CodePanel(knnText, kdKnnSource) : new CodePanel(radiusText, kdRadiusSource);
    const root = this.nodes[0].cell;
    this.view = new Canvas2D({ world: { minX: root.min[0] - 0.02, minY: root.min[1] - 0.02, maxX: root.max[0] + 0.02, maxY: root.max[1] + 0.02 }, yUp: true, label: t('Photons, the tree and the query', 'Фотоны, дерево и запрос'), height: 440 });
    this.view.draw = (g, view) => this.draw(g, view);
    let dragging = false;
    this.view.drag = {
      start: (x, y) => (dragging = Math.hypot(x - this.v.qx, y - this.v.qy) < 0.04),
      move: (x, y) => { if (dragging) { this.v.qx = Math.min(1, Math.max(0, x)); this.v.qy = Math.min(1, Math.max(0, y)); this.rerecord(Number.MAX_SAFE_INTEGER); } },
      end: () => { dragging = false; },
    };
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    const stats = this.tree.tree.stats();
    this.element = el('div', { class: 'widget kd-photons', 'data-widget': 'kd-photons' },
      el('p', { class: 'widget-lead' }, t(
        `Drag the white query point. ${v.mode === 'knn' ? `The ${v.k} nearest photons` : `Every photon within r = ${v.r}`}; the tree was built by ${v.strategy} (${stats.nodes} nodes, depth ${stats.maxDepth}).`,
        `Тяните белую точку запроса. ${v.mode === 'knn' ? `${v.k} ближайших фотонов` : `Все фотоны в радиусе r = ${v.r}`}; дерево построено методом ${v.strategy} (узлов: ${stats.nodes}, глубина ${stats.maxDepth}).`)),
      el('div', { class: 'split-view' }, this.view.element, el('div', { class: 'side' }, this.stack.element, this.state.element)),
      this.stepper.element,
      el('div', { class: 'panels' }, this.code.element));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.cursor.onChange(() => this.show());
    this.rerecord(v.step);
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.view.dispose();
  }

  private rerecord(step: number): void {
    const q = [this.v.qx, this.v.qy];
    this.events = this.v.mode === 'knn'
      ? record<KdKnnEvent, unknown>((trace) => kNearest(this.tree, q, this.v.k, trace)).events
      : record<KdRadiusEvent, unknown>((trace) => radiusSearch(this.tree, q, this.v.r, trace)).events;
    this.stepper.events(kindsOfSteps(this.events));
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  private event(): Ev | null {
    return this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
  }

  private found(e: Ev | null): number[] {
    if (!e) return [];
    return 'best' in e ? e.best : e.found;
  }

  private show(): void {
    const e = this.event();
    this.code.show(e?.step ?? null);
    this.stack.show((e?.stack ?? []).map((label) => ({ label: label || 'root' })));
    const visitedLeaves = new Set(this.events.slice(0, this.cursor.index).filter((x) => x.step === 'leaf-scan').map((x) => x.node));
    this.state.show([
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('node', 'узел'), e ? e.path || 'root' : '—'],
      [t('found so far', 'найдено'), this.found(e).length],
      ...(e && 'worst2' in e ? [[t('search radius', 'радиус поиска'), Number.isFinite(e.worst2) ? Math.sqrt(e.worst2).toFixed(4) : '∞'] as [string, string]] : []),
      [t('leaves scanned', 'просмотрено листьев'), visitedLeaves.size],
      [t('points tested (of all)', 'проверено точек (из всех)'), `${[...visitedLeaves].reduce((s, n) => s + (this.nodes[n]?.primitives.length ?? 0), 0)} / ${this.points.length}`],
    ]);
    this.stepper.caption(this.caption(e));
    this.view.requestDraw();
    this.ctx.onState?.({ ...this.v, step: this.cursor.index });
  }

  private caption(e: Ev | null): string {
    if (!e) return t('Press → to start at the root.', 'Нажмите →, чтобы начать с корня.');
    const node = e.path || 'root';
    switch (e.step) {
      case 'pop': return t(`Take ${node} from the stack.`, `Берём ${node} со стека.`);
      case 'prune': return t(`${node} is farther than the k-th best photon: skip the whole subtree.`, `${node} дальше k-го лучшего фотона: всё поддерево пропускаем.`);
      case 'descend': return t(`At ${node}: go to the side of the plane the query is on; push the other side with its distance to the plane.`, `В ${node}: идём на сторону плоскости, где лежит запрос; другую сторону кладём в стек с расстоянием до плоскости.`);
      case 'descend-both': return t(`At ${node}: the ball crosses the plane, so both sides may hold photons.`, `В ${node}: шар пересекает плоскость, фотоны могут быть с обеих сторон.`);
      case 'descend-near': return t(`At ${node}: the ball lies on one side of the plane; the other side is skipped.`, `В ${node}: шар целиком по одну сторону плоскости; другую сторону пропускаем.`);
      case 'leaf-scan': return t(`Leaf ${node}: test its photons; ${this.found(e).length} kept so far.`, `Лист ${node}: проверяем его фотоны; отобрано: ${this.found(e).length}.`);
      case 'done': return t(`Done: ${this.found(e).length} photon(s).`, `Готово: фотонов ${this.found(e).length}.`);
    }
  }

  private draw(g: CanvasRenderingContext2D, view: Canvas2D): void {
    const e = this.event();
    drawRoot(g, view, this.nodes[0]);
    const scanned = new Set(this.events.slice(0, this.cursor.index).filter((x) => x.step === 'leaf-scan').map((x) => x.node));
    for (const n of scanned) fillCell(g, view, this.nodes[n], 'rgba(95, 179, 255, 0.12)');
    if (e && e.step !== 'done') fillCell(g, view, this.nodes[e.node], 'rgba(255, 180, 84, 0.2)', '#ffb454');
    drawSplits(g, view, this.nodes, undefined, 0.5);
    const found = new Set(this.found(e));
    this.points.forEach(([x, y], i) => {
      const [sx, sy] = view.toScreen(x, y);
      g.fillStyle = found.has(i) ? '#9be37a' : 'rgba(255, 203, 107, 0.7)';
      g.beginPath(); g.arc(sx, sy, found.has(i) ? 4 : 2.5, 0, Math.PI * 2); g.fill();
    });
    const [qx, qy] = view.toScreen(this.v.qx, this.v.qy);
    const r = e && 'worst2' in e ? Math.sqrt(e.worst2) : this.v.mode === 'radius' ? this.v.r : NaN;
    if (Number.isFinite(r)) {
      g.strokeStyle = 'rgba(255,255,255,0.7)'; g.lineWidth = 1.5; g.setLineDash([5, 4]);
      g.beginPath(); g.arc(qx, qy, r * view.scale, 0, Math.PI * 2); g.stroke(); g.setLineDash([]);
    }
    g.fillStyle = '#ffffff';
    g.beginPath(); g.arc(qx, qy, 6, 0, Math.PI * 2); g.fill();
  }
}

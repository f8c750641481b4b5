/**
 * The sphere tree beside the AABB tree: the same partition (the same nodes),
 * bounded by spheres instead of boxes. The ray is stepped through the sphere
 * tree; the table compares how tight each bound is and how many nodes and
 * primitives each traversal visits on the same ray.
 */
import sphereText from '../../core/bvh/sphereTree.ts?raw';
import { buildSphereTree, sphereTreeSource, sphereTreeTightness, traverseBvhStack, traverseSphereTree, type BvhSphereEvent, type BvhTraversalCounters, type SphereTree } from '../../core/bvh';
import { record } from '../../core/trace';
import type { Ray } from '../../core/types';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { drawRay, rayDrag } from '../base/ray2d';
import { el } from '../base/dom';
import { formatNumber, t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { kindsOfSteps } from '../kit/events';
import { Stepper } from '../panels/stepper';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { decodeBvh, depthColor, type BvhViewNode } from './model';
import { wallScene, type WallScene } from './scenes';

export const bvhSpheresWidget = defineWidget({
  name: 'bvh-spheres',
  title: { en: 'Sphere tree or AABB tree', ru: 'Дерево сфер или дерево AABB' },
  has3d: false,
  schema: {
    count: { kind: 'int', default: 14, min: 1, max: 300 },
    seed: { kind: 'int', default: 4, min: 0, max: 2 ** 31 - 1 },
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new BvhSpheresWidget(values, ctx);
  },
});

class BvhSpheresWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code = new CodePanel(sphereText, sphereTreeSource);
  private readonly state = new StatePanel(t('Sphere tree vs AABB tree, this ray', 'Дерево сфер и дерево AABB, этот луч'));
  private readonly boxesView: Canvas2D;
  private readonly spheresView: Canvas2D;
  private readonly scene: WallScene;
  private readonly spheres: SphereTree;
  private readonly nodes: BvhViewNode[];
  private events: BvhSphereEvent[] = [];
  private boxCounters: BvhTraversalCounters = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };
  private sphereCounters: BvhTraversalCounters = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };
  private ray: Ray = { origin: [-0.05, 0.18, 0], direction: [1, 0.55, 0] };

  constructor(private readonly v: { count: number; seed: number; step: number }, private readonly ctx: WidgetContext) {
    this.scene = wallScene(v.count, v.seed, 'binned');
    this.spheres = buildSphereTree(this.scene.bvh);
    this.nodes = decodeBvh(this.scene.bvh.nodes);
    const make = (label: string, draw: (g: CanvasRenderingContext2D, view: Canvas2D) => void) => {
      const view = new Canvas2D({ world: { minX: -0.15, minY: -0.15, maxX: 1.15, maxY: 1.15 }, yUp: true, label, height: 380 });
      view.draw = draw;
      view.drag = rayDrag(view, () => this.ray, (ray) => { this.ray = ray; this.rerecord(Number.MAX_SAFE_INTEGER); });
      return view;
    };
    this.boxesView = make(t('AABB tree', 'Дерево AABB'), (g, view) => this.draw(g, view, 'boxes'));
    this.spheresView = make(t('Sphere tree', 'Дерево сфер'), (g, view) => this.draw(g, view, 'spheres'));
    const tight = sphereTreeTightness(this.spheres);
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget bvh-spheres', 'data-widget': 'bvh-spheres' },
      el('p', { class: 'widget-lead' }, t(
        `The same nodes bounded two ways. Summed over all nodes, the spheres' surface is ${(tight.sphereArea / tight.boxArea).toFixed(1)}x the boxes': a looser bound, so a ray meets more of them.`,
        `Одни и те же узлы в двух оболочках. Суммарная площадь сфер в ${formatNumber(tight.sphereArea / tight.boxArea, 1)} раза больше, чем у боксов: оболочка свободнее, и луч задевает их чаще.`)),
      el('div', { class: 'pictures' },
        el('figure', {}, this.boxesView.element, el('figcaption', {}, t('boxes (AABB tree)', 'боксы (дерево AABB)'))),
        el('figure', {}, this.spheresView.element, el('figcaption', {}, t('spheres on the same partition (stepped)', 'сферы на том же разбиении (по шагам)')))),
      this.stepper.element,
      el('div', { class: 'panels' }, this.code.element, this.state.element));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.cursor.onChange(() => this.show());
    this.rerecord(v.step);
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.boxesView.dispose();
    this.spheresView.dispose();
  }

  private rerecord(step: number): void {
    this.boxCounters = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };
    this.sphereCounters = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };
    traverseBvhStack(this.scene.bvh, this.ray, false, undefined, this.boxCounters);
    this.events = record<BvhSphereEvent, unknown>((trace) => traverseSphereTree(this.spheres, this.scene.bvh, this.ray, false, trace, this.sphereCounters)).events;
    this.stepper.events(kindsOfSteps(this.events));
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  private show(): void {
    const e = this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
    this.code.show(e?.step ?? null);
    this.state.show([
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('node', 'узел'), e && 'node' in e ? e.node : '—'],
      [t('nodes visited: spheres / boxes', 'посещено узлов: сферы / боксы'), `${this.sphereCounters.nodesVisited} / ${this.boxCounters.nodesVisited}`],
      [t('primitives tested: spheres / boxes', 'проверено примитивов: сферы / боксы'), `${this.sphereCounters.trianglesTested} / ${this.boxCounters.trianglesTested}`],
    ]);
    // The last step ('done') says the result: the hit and the work of both trees.
    if (e?.step === 'done') {
      const sc = this.sphereCounters, bc = this.boxCounters;
      this.stepper.caption((e.triangle >= 0
        ? t(`Done: the ray hits wall ${e.triangle >> 1} at t = ${e.t.toFixed(3)}.`, `Готово: луч попадает в стену ${e.triangle >> 1} при t = ${e.t.toFixed(3)}.`)
        : t('Done: the ray hits nothing.', 'Готово: луч ни во что не попал.'))
        + t(` Spheres: ${sc.nodesVisited} nodes visited, boxes: ${bc.nodesVisited}.`, ` Сферы: посещено узлов ${sc.nodesVisited}, боксы: ${bc.nodesVisited}.`));
    } else this.stepper.caption(e ? t(`Sphere tree: ${e.step}${'node' in e ? ` at node ${e.node}` : ''}.`, `Дерево сфер: ${SPHERE_STEP_RU[e.step] ?? e.step}${'node' in e ? `, узел ${e.node}` : ''}.`) : t('Press → to step the ray through the sphere tree.', 'Нажмите →, чтобы провести луч через дерево сфер.'));
    this.boxesView.requestDraw();
    this.spheresView.requestDraw();
    this.ctx.onState?.({ ...this.v, step: this.cursor.index });
  }

  private draw(g: CanvasRenderingContext2D, view: Canvas2D, kind: 'boxes' | 'spheres'): void {
    const current = this.cursor.index === 0 ? -1 : (this.events[this.cursor.index - 1] as { node?: number }).node ?? -1;
    const visited = new Set(this.events.slice(0, this.cursor.index).map((x) => ('node' in x ? x.node : -1)));
    for (const n of this.nodes) {
      g.strokeStyle = depthColor(n.depth);
      g.globalAlpha = kind === 'spheres' ? (n.index === current ? 1 : visited.has(n.index) ? 0.85 : 0.3) : 0.7;
      g.lineWidth = kind === 'spheres' && n.index === current ? 3 : 1.5;
      if (kind === 'boxes') {
        const [ax, ay] = view.toScreen(n.box.min[0], n.box.min[1]), [bx, by] = view.toScreen(n.box.max[0], n.box.max[1]);
        g.strokeRect(ax, by, bx - ax, ay - by);
      } else {
        const s = this.spheres.spheres;
        const [cx, cy] = view.toScreen(s[4 * n.index], s[4 * n.index + 1]);
        g.beginPath(); g.arc(cx, cy, s[4 * n.index + 3] * view.scale, 0, Math.PI * 2); g.stroke();
      }
      g.globalAlpha = 1;
    }
    for (const w of this.scene.walls) {
      const [ax, ay] = view.toScreen(w.a[0], w.a[1]), [bx, by] = view.toScreen(w.b[0], w.b[1]);
      g.strokeStyle = '#c9d1dc'; g.lineWidth = 2.5;
      g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
    }
    const len = Math.hypot(this.ray.direction[0], this.ray.direction[1]) || 1;
    drawRay(g, view, this.ray, 3 / len, []);
  }
}

/** The sphere tree's events (core's SPHERE_STEPS) as a Russian caption names them. */
const SPHERE_STEP_RU: Record<string, string> = {
  root: 'корень', visit: 'обход узла', push: 'push (в стек)', pop: 'pop (из стека)', 'leaf-test': 'проверка листа', hit: 'попадание', done: 'готово',
};

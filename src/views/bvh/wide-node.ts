/**
 * One collapsed node of the 4-wide BVH (core wide.ts): on the left the binary
 * tree's top, a node with its children and grandchildren (depth 2); on the
 * right the four boxes the wide root keeps instead, tested together in one
 * step. Drag the ray: the table counts the steps (nodes entered) and the box
 * tests of the binary walk and of the wide walk on the whole tree.
 */
import { collapseToWide, traverseBvhStack, traverseWide, WIDE_EMPTY, type BvhTraversalCounters, type WideMeshData } from '../../core/bvh';
import type { Ray } from '../../core/types';
import { Canvas2D } from '../base/canvas2d';
import { drawRay, rayDrag } from '../base/ray2d';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { StatePanel } from '../panels/state-panel';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { decodeBvh, depthColor, type BvhViewNode } from './model';
import { wallScene, type WallScene } from './scenes';

export const bvhWideWidget = defineWidget({
  name: 'bvh-wide',
  title: { en: 'One node of the 4-wide BVH', ru: 'Один узел 4-арного BVH' },
  has3d: false,
  schema: {
    count: { kind: 'int', default: 24, min: 4, max: 300 },
    seed: { kind: 'int', default: 3, min: 0, max: 2 ** 31 - 1 },
  },
  create(values, ctx) {
    return new BvhWideWidget(values, ctx);
  },
});

/** A box to draw: its corners in the plane and its depth in the binary tree (for the colour). */
interface Box2 { minX: number; minY: number; maxX: number; maxY: number; depth: number }

class BvhWideWidget implements Widget {
  readonly element: HTMLElement;
  private readonly state = new StatePanel(t('Steps of this ray through the whole tree', 'Шаги этого луча по всему дереву'));
  private readonly binaryView: Canvas2D;
  private readonly wideView: Canvas2D;
  private readonly scene: WallScene;
  private readonly data: WideMeshData;
  /** The binary tree's top: the root, its two children and their children. */
  private readonly top: BvhViewNode[];
  /** The four boxes the wide root stores (fewer when the tree is small). */
  private readonly four: Box2[] = [];
  private ray: Ray = { origin: [-0.1, 0.12, 0], direction: [1, 0.62, 0] };

  constructor(private readonly v: { count: number; seed: number }, private readonly ctx: WidgetContext) {
    this.scene = wallScene(v.count, v.seed, 'binned', 1);
    const bvh = this.scene.bvh;
    const wide = collapseToWide(bvh.nodes);
    this.data = { wide, positions: bvh.positions, leafIndices: bvh.leafIndices, triangles: bvh.nodes.triangles };
    this.top = decodeBvh(bvh.nodes).filter((n) => n.depth <= 2);
    // The wide root's slots, read from its structure-of-arrays boxes: minX of the four, then minY, ... (wide.ts).
    if (wide.nodeCount > 0) {
      const b = wide.bounds, w = wide.words, f = 0;
      for (let slot = 0; slot < 4; slot++) {
        if (w[wide.wordOffset + slot] === WIDE_EMPTY) continue;
        this.four.push({ minX: b[f + slot], minY: b[f + 4 + slot], maxX: b[f + 12 + slot], maxY: b[f + 16 + slot], depth: 2 });
      }
    }
    const make = (label: string, draw: (g: CanvasRenderingContext2D, view: Canvas2D) => void) => {
      const view = new Canvas2D({ world: { minX: -0.15, minY: -0.15, maxX: 1.15, maxY: 1.15 }, yUp: true, label, height: 260 });
      view.draw = draw;
      view.drag = rayDrag(view, () => this.ray, (ray) => { this.ray = ray; this.show(); });
      return view;
    };
    this.binaryView = make(t('Binary tree: a node, its children and grandchildren', 'Двоичное дерево: узел, его потомки и их потомки'),
      (g, view) => this.draw(g, view, this.top.map((n) => ({ minX: n.box.min[0], minY: n.box.min[1], maxX: n.box.max[0], maxY: n.box.max[1], depth: n.depth }))));
    this.wideView = make(t('4-wide node: the four boxes it keeps', '4-арный узел: четыре бокса, которые он хранит'),
      (g, view) => this.draw(g, view, this.four));
    this.element = el('div', { class: 'widget bvh-wide', 'data-widget': 'bvh-wide' },
      el('p', { class: 'widget-lead' }, t(
        'Collapsing: the wide node takes the binary node\'s two children, then opens the child of largest area until it holds four. A ray tests all four boxes in one step, where the binary walk takes two steps of two boxes.',
        'Свёртка: широкий узел берёт двух потомков двоичного узла и раскрывает потомка наибольшей площади, пока их не станет четыре. Луч проверяет все четыре бокса за один шаг, а двоичный обход делает два шага по два бокса.')),
      el('div', { class: 'pictures' },
        el('figure', {}, this.binaryView.element, el('figcaption', {}, t('binary: depth 0 (root), 1 and 2', 'двоичное: глубина 0 (корень), 1 и 2'))),
        el('figure', {}, this.wideView.element, el('figcaption', {}, t('wide: one node, four child boxes', 'широкое: один узел, четыре бокса потомков')))),
      el('div', { class: 'panels' }, this.state.element));
    this.show();
  }

  dispose(): void {
    this.binaryView.dispose();
    this.wideView.dispose();
  }

  private show(): void {
    const binary: BvhTraversalCounters = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };
    const wide: BvhTraversalCounters = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };
    const hit = traverseBvhStack(this.scene.bvh, this.ray, false, undefined, binary);
    traverseWide(this.data, this.ray, false, undefined, wide);
    this.state.show([
      [t('nodes entered (steps): binary / wide', 'пройдено узлов (шагов): двоичное / широкое'), `${binary.nodesVisited} / ${wide.nodesVisited}`],
      [t('boxes tested: binary / wide', 'проверено боксов: двоичное / широкое'), `${binary.boxesTested} / ${wide.boxesTested}`],
      [t('walls tested (the same leaves)', 'проверено стен (те же листья)'), `${binary.trianglesTested} / ${wide.trianglesTested}`],
      [t('hit', 'попадание'), hit ? t(`wall ${hit.triangle >> 1} at t = ${hit.t.toFixed(3)}`, `стена ${hit.triangle >> 1} при t = ${hit.t.toFixed(3)}`) : t('none', 'нет')],
    ]);
    this.binaryView.requestDraw();
    this.wideView.requestDraw();
    this.ctx.onState?.({ ...this.v });
  }

  private draw(g: CanvasRenderingContext2D, view: Canvas2D, boxes: Box2[]): void {
    for (const box of boxes) {
      const [ax, ay] = view.toScreen(box.minX, box.minY), [bx, by] = view.toScreen(box.maxX, box.maxY);
      // Nested boxes drawn a little apart, the outer ones larger, so the levels stay readable.
      const pad = (2 - box.depth) * 3;
      g.strokeStyle = depthColor(box.depth);
      g.lineWidth = box.depth === 2 ? 3 : 2;
      g.strokeRect(ax - pad, by - pad, bx - ax + 2 * pad, ay - by + 2 * pad);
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

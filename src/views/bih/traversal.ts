/**
 * The BIH traversal widget: a ray stepped through a Bounding Interval
 * Hierarchy. At each inner node its TWO planes are drawn on its axis (clipL,
 * the left child's max; clipR, the right child's min) and the slab between
 * them shaded: a gap (empty space a ray can fall through, visiting neither
 * child) or an overlap (a ray may visit both). The ray carries tNear / tFar and
 * the children's clipped intervals; the interval stack is drawn beside the tree.
 * 3D: a mesh, the current node's box and its two planes as translucent quads.
 */
import * as THREE from 'three';
import traverseSource from '../../core/bih/traverse.ts?raw';
import { Bih, Bih2, type BihStackEntry, type BihTraverseEvent, type BihTree } from '../../core/bih';
import { randomBoxes2, type Box2 } from '../../core/scenes/scenes2d';
import { record } from '../../core/trace';
import type { Ray } from '../../core/types';
import { RAY_LINK_PARAMS, rayAcross, rayFromLink } from '../base/ray-link';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { ThreeView } from '../base/three-view';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { StackPanel } from '../panels/stack-panel';
import { Stepper } from '../panels/stepper';
import { TreeDiagram, type DiagramNode, type NodeMark } from '../panels/tree-diagram';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { drawRay, rayDrag } from '../base/ray2d';
import { mesh, type MeshName } from '../base/meshes';
import { boxEdges, meshObject } from '../base/three-parts';

export const bihTraversalWidget = defineWidget({
  name: 'bih-traversal',
  title: { en: 'Traversal: two planes a node, gaps and overlaps', ru: 'Обход: две плоскости в узле, зазоры и перекрытия' },
  has3d: true,
  schema: {
    count: { kind: 'int', default: 10, min: 1, max: 300 },
    seed: { kind: 'int', default: 1, min: 0, max: 2 ** 31 - 1 },
    leaf: { kind: 'int', default: 1, min: 1, max: 16 },
    mesh: { kind: 'enum', default: 'torus', values: ['torus', 'teapot', 'bunny'] },
    ...RAY_LINK_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new BihTraversalWidget(values, ctx);
  },
});

interface Values {
  count: number; seed: number; leaf: number; mesh: string;
  ox: number; oy: number; oz: number; dx: number; dy: number; dz: number; step: number;
}

/** The 2D scene of the widget: seeded boxes (the same as the e2e test builds). */
export function bihBoxes(count: number, seed: number): Box2[] {
  return randomBoxes2(count, seed, 0.16);
}

export const DEFAULT_BIH_RAY: Ray = { origin: [-0.05, 0.12, 0], direction: [1, 0.62, 0] };

const LEFT_COLOUR = '#5fb3ff', RIGHT_COLOUR = '#f07178', GAP_FILL = 'rgba(155, 227, 122, 0.16)', OVERLAP_FILL = 'rgba(199, 146, 234, 0.28)';

/** Paths (L / R from the root) and parents of every node, read from the tree's child offsets. */
function decode(tree: BihTree): { parent: Int32Array; path: string[] } {
  const parent = new Int32Array(tree.nodeCount).fill(-1), path: string[] = new Array(tree.nodeCount).fill('');
  for (let n = 0; n < tree.nodeCount; n++) {
    if (tree.isLeaf(n)) continue;
    const l = tree.leftChild(n);
    parent[l] = parent[l + 1] = n;
    path[l] = path[n] + 'L';
    path[l + 1] = path[n] + 'R';
  }
  return { parent, path };
}

class BihTraversalWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code = new CodePanel(traverseSource, 'src/core/bih/traverse.ts');
  private readonly state = new StatePanel(t('State', 'Состояние'));
  private readonly stack = new StackPanel(t('Interval stack (top first)', 'Стек интервалов (вершина сверху)'), t('empty', 'пуст'));
  private readonly diagram = new TreeDiagram(t('The tree (L = left, R = right)', 'Дерево (L — левый, R — правый)'));
  private readonly error = el('p', { class: 'field-error', role: 'alert', 'data-testid': 'bih-error' });
  private view2d: Canvas2D | null = null;
  private view3d: ThreeView | null = null;
  private readonly group = new THREE.Group();
  private readonly dynamic = new THREE.Group();
  private boxes: Box2[] = [];
  private bih2: Bih2 | null = null;
  private bih3: Bih | null = null;
  private tree!: BihTree;
  private nodeBoxes: Float64Array = new Float64Array(0);
  private parent: Int32Array = new Int32Array(0);
  private path: string[] = [];
  private events: BihTraverseEvent[] = [];
  private ray: Ray = DEFAULT_BIH_RAY;
  private readonly is3d: boolean;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.is3d = ctx.view === '3d';
    const number = (key: 'count' | 'seed', label: string, max: number) => {
      const input = el('input', { type: 'number', min: key === 'count' ? 1 : 0, max, value: this.v[key], 'aria-label': label, 'data-testid': `bih-${key}`, style: 'width: 5em' });
      input.addEventListener('change', () => {
        const x = Number(input.value);
        if (!Number.isInteger(x) || x < (key === 'count' ? 1 : 0) || x > max) { this.error.textContent = t(`${label}: a whole number up to ${max}`, `${label}: целое число до ${max}`); return; }
        this.v[key] = x;
        this.rebuild(true);
      });
      return el('label', { class: 'operand' }, el('span', {}, label), input);
    };
    const meshSelect = el('select', { 'aria-label': t('mesh', 'модель'), 'data-testid': 'bih-mesh' }, ...['torus', 'teapot', 'bunny'].map((x) => el('option', { value: x, selected: x === v.mesh }, x)));
    meshSelect.addEventListener('change', () => { this.v.mesh = meshSelect.value; this.rebuild(true); });
    const controls = el('div', { class: 'operand-row' },
      ...(this.is3d ? [el('label', { class: 'operand' }, el('span', {}, t('mesh', 'модель')), meshSelect)] : [number('count', t('boxes', 'коробок'), 300), number('seed', 'seed', 2 ** 31 - 1)]),
      this.error);
    let picture: HTMLElement;
    if (this.is3d) {
      this.view3d = new ThreeView(t('The mesh, the current node and its two planes', 'Модель, текущий узел и две его плоскости'), 460);
      this.view3d.scene.add(this.group, this.dynamic);
      this.view3d.renderer.domElement.addEventListener('click', (e) => this.aim(e));
      picture = this.view3d.element;
    } else {
      this.view2d = new Canvas2D({ world: { minX: -0.1, minY: -0.05, maxX: 1.05, maxY: 1.05 }, yUp: true, label: t('The boxes, the two planes and the ray', 'Коробки, две плоскости и луч'), height: 460 });
      this.view2d.draw = (g, view) => this.draw2d(g, view);
      this.view2d.drag = rayDrag(this.view2d, () => this.ray, (ray) => { this.ray = ray; this.rerecord(Number.MAX_SAFE_INTEGER); });
      picture = this.view2d.element;
    }
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    const swatch = (colour: string, text: string) => el('span', {}, el('i', { style: `background: ${colour}` }), text);
    this.element = el('div', { class: 'widget bih-traversal', 'data-widget': 'bih-traversal' },
      el('p', { class: 'widget-lead' }, this.is3d
        ? t('Click the model to shoot a ray from the eye through that point; drag to orbit. Blue: the left child\'s max (clipL); red: the right child\'s min (clipR).', 'Щёлкните по модели, чтобы пустить луч из глаза; тяните — вращение. Синяя: максимум левого потомка (clipL); красная: минимум правого (clipR).')
        : t('Drag the red dot (the origin) or the ring (the direction). Blue line: clipL, the left child\'s max; red line: clipR, the right child\'s min.', 'Тяните красную точку (начало луча) или кольцо (направление). Синяя линия: clipL, максимум левого потомка; красная: clipR, минимум правого.')),
      controls,
      el('div', { class: 'split-view' },
        el('div', {}, picture, el('p', { class: 'bsp-legend' },
          swatch(LEFT_COLOUR, t('clipL (left child ends)', 'clipL (конец левого)')), swatch(RIGHT_COLOUR, t('clipR (right child starts)', 'clipR (начало правого)')),
          swatch('rgba(155, 227, 122, 0.7)', t('gap: empty space', 'зазор: пустота')), swatch('rgba(199, 146, 234, 0.8)', t('overlap', 'перекрытие')))),
        el('div', { class: 'side' }, this.stack.element, this.diagram.element)),
      this.stepper.element,
      el('div', { class: 'panels' }, this.code.element, this.state.element));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.cursor.onChange(() => this.show());
    this.rebuild(false);
    this.cursor.seek(v.step);
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.view2d?.dispose();
    this.view3d?.dispose();
  }

  private rebuild(sceneChanged: boolean): void {
    try {
      if (this.is3d) {
        this.bih3 = new Bih(mesh(this.v.mesh as MeshName), { maxLeafSize: 4 });
        this.tree = this.bih3.tree;
        this.ray = sceneChanged ? this.defaultRay3() : this.linkRay(this.defaultRay3());
        this.build3d();
      } else {
        this.boxes = bihBoxes(this.v.count, this.v.seed);
        this.bih2 = new Bih2({ boxes: this.boxes }, { maxLeafSize: this.v.leaf });
        this.tree = this.bih2.tree;
        this.ray = sceneChanged ? this.ray : this.linkRay(DEFAULT_BIH_RAY);
      }
      this.error.textContent = '';
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.nodeBoxes = this.tree.nodeBoxes();
    ({ parent: this.parent, path: this.path } = decode(this.tree));
    const nodes: DiagramNode[] = [];
    for (let n = 0; n < this.tree.nodeCount; n++) {
      const leaf = this.tree.isLeaf(n);
      nodes.push({ id: n, parent: this.parent[n], label: n === 0 ? 'root' : leaf && this.tree.leafCount(n) === 0 ? '∅' : this.path[n].length <= 3 ? this.path[n] : `…${this.path[n].slice(-2)}`, leaf });
    }
    this.diagram.setTree(nodes);
    this.rerecord(0);
  }

  private linkRay(fallback: Ray): Ray {
    return rayFromLink(this.v, this.is3d, fallback);
  }

  private defaultRay3(): Ray {
    const b = this.tree.bounds;
    return rayAcross({ min: [b[0], b[1], b[2]], max: [b[3], b[4], b[5]] }, [-1.1, 0.35, 0.8], [0.05, 0.02, 0]);
  }

  private rerecord(step: number): void {
    try {
      const run = (trace: (e: BihTraverseEvent) => void) => (this.is3d ? this.bih3!.intersectTraced(this.ray, trace) : this.bih2!.intersect(this.ray, trace));
      this.events = record<BihTraverseEvent, unknown>(run).events;
      this.error.textContent = '';
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  private event(): BihTraverseEvent | null {
    return this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
  }

  /** The last visit, stack and best hit up to the current position. */
  private context(): { visit: Extract<BihTraverseEvent, { step: 'visit' }> | null; stack: BihStackEntry[]; hit: { item: number; t: number } | null; interval: [number, number] | null } {
    let visit: Extract<BihTraverseEvent, { step: 'visit' }> | null = null, stack: BihStackEntry[] = [], hit: { item: number; t: number } | null = null;
    let interval: [number, number] | null = null;
    for (const e of this.events.slice(0, this.cursor.index)) {
      if (e.step === 'visit') { visit = e; stack = e.stack; interval = [e.tNear, e.tFar]; }
      else if (e.step === 'push' || e.step === 'pop') stack = e.stack;
      else if (e.step === 'hit') hit = { item: e.item, t: e.t };
      if (e.step === 'leaf-test' || (e.step === 'pop' && !e.skipped)) interval = [e.tNear, e.tFar];
    }
    return { visit, stack, hit, interval };
  }

  private label(node: number): string {
    return this.path[node] || 'root';
  }

  private show(): void {
    const e = this.event();
    const c = this.context();
    this.code.show(e?.step ?? null);
    this.stepper.caption(this.caption(e));
    const fmt = (x: number) => (Number.isFinite(x) ? x.toFixed(4) : String(x));
    const popped = e?.step === 'pop' ? this.label(e.node) : null;
    this.stack.show(c.stack.map((s) => ({ label: this.label(s.node), detail: `[${fmt(s.tNear)}, ${fmt(s.tFar)}]` })), popped);
    const marks = new Map<number, NodeMark>();
    for (const past of this.events.slice(0, this.cursor.index)) if (past.step === 'visit' || past.step === 'leaf-test') marks.set(past.node, 'visited');
    for (const s of c.stack) marks.set(s.node, 'stack');
    if (e) marks.set(e.node, e.step === 'hit' ? 'hit' : 'current');
    this.diagram.mark(marks);
    const v = e?.step === 'visit' ? e : null;
    const gap = v ? v.clipR - v.clipL : NaN;
    this.state.show([
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('node', 'узел'), e ? this.label(e.node) : '—'],
      [t('axis', 'ось'), v ? 'xyz'[v.axis] : '—'],
      ['clipL', v ? fmt(v.clipL) : '—'],
      ['clipR', v ? fmt(v.clipR) : '—'],
      [t('between them', 'между ними'), v ? (!Number.isFinite(gap) ? t('empty-space cut', 'отсечение пустоты') : gap > 0 ? t(`gap ${fmt(gap)}`, `зазор ${fmt(gap)}`) : gap < 0 ? t(`overlap ${fmt(-gap)}`, `перекрытие ${fmt(-gap)}`) : t('touching (a kd split)', 'касаются (как в kd)')) : '—'],
      ['[tNear, tFar]', c.interval ? `[${fmt(c.interval[0])}, ${fmt(c.interval[1])}]` : '—'],
      [t('best hit', 'лучшее попадание'), c.hit ? `t = ${fmt(c.hit.t)} (#${c.hit.item})` : '—'],
    ]);
    if (v) { this.element.dataset.clipL = String(v.clipL); this.element.dataset.clipR = String(v.clipR); this.element.dataset.node = String(v.node); }
    else { delete this.element.dataset.clipL; delete this.element.dataset.clipR; delete this.element.dataset.node; }
    this.view2d?.requestDraw();
    this.update3d();
    const [ox, oy, oz] = this.ray.origin, [dx, dy, dz] = this.ray.direction;
    this.ctx.onState?.({ ...this.v, ox, oy, oz, dx, dy, dz, step: this.cursor.index });
  }

  private caption(e: BihTraverseEvent | null): string {
    const fmt = (x: number) => (Number.isFinite(x) ? x.toFixed(3) : String(x));
    if (!e) return t('Press → to clip the ray to the scene box and visit the root.', 'Нажмите →, чтобы обрезать луч по коробке сцены и зайти в корень.');
    switch (e.step) {
      case 'visit': {
        const axis = 'xyz'[e.axis];
        const between = !Number.isFinite(e.gap)
          ? t('One child is empty: this node cuts off empty space.', 'Один потомок пуст: узел отсекает пустое пространство.')
          : e.gap > 0 ? t(`A gap of ${fmt(e.gap)} between them holds nothing: a ray there visits neither child.`, `Зазор ${fmt(e.gap)} между ними пуст: луч там не заходит ни в одного потомка.`)
            : e.gap < 0 ? t(`They overlap by ${fmt(-e.gap)}: a ray there may visit both children.`, `Они перекрываются на ${fmt(-e.gap)}: луч там может зайти в обоих потомков.`)
              : t('They coincide: an ordinary kd split.', 'Они совпадают: обычное kd-разбиение.');
        return t(`Node ${this.label(e.node)}, axis ${axis}: the left child ends at clipL = ${fmt(e.clipL)}, the right child starts at clipR = ${fmt(e.clipR)}. ${between} Interval [${fmt(e.tNear)}, ${fmt(e.tFar)}].`,
          `Узел ${this.label(e.node)}, ось ${axis}: левый потомок кончается на clipL = ${fmt(e.clipL)}, правый начинается на clipR = ${fmt(e.clipR)}. ${between} Интервал [${fmt(e.tNear)}, ${fmt(e.tFar)}].`);
      }
      case 'push': return t(`Both children are live: push the far one, ${this.label(e.node)}, with its interval [${fmt(e.tNear)}, ${fmt(e.tFar)}]; go on into the near one.`, `Оба потомка живы: кладём дальнего, ${this.label(e.node)}, с интервалом [${fmt(e.tNear)}, ${fmt(e.tFar)}]; идём в ближнего.`);
      case 'pop': return e.skipped
        ? t(`Pop ${this.label(e.node)}: its interval starts at ${fmt(e.tNear)}, past the best hit. Skip it.`, `Снимаем ${this.label(e.node)}: его интервал начинается с ${fmt(e.tNear)}, дальше лучшего попадания. Пропускаем.`)
        : t(`Pop ${this.label(e.node)} and continue there on [${fmt(e.tNear)}, ${fmt(e.tFar)}].`, `Снимаем ${this.label(e.node)} и продолжаем там на [${fmt(e.tNear)}, ${fmt(e.tFar)}].`);
      case 'leaf-test': return t(`Leaf ${this.label(e.node)}: test its ${e.items.length} item(s) on [${fmt(e.tNear)}, ${fmt(e.tFar)}].`, `Лист ${this.label(e.node)}: проверяем элементов: ${e.items.length} на [${fmt(e.tNear)}, ${fmt(e.tFar)}].`);
      case 'hit': return t(`A nearer hit: item ${e.item} at t = ${fmt(e.t)}. Intervals starting beyond it will be skipped.`, `Более близкое попадание: элемент ${e.item} при t = ${fmt(e.t)}. Интервалы дальше него будут пропущены.`);
    }
  }

  private draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    if (!this.bih2) return;
    const e = this.event();
    const c = this.context();
    const nb = this.nodeBoxes;
    const rect = (n: number) => {
      const [ax, ay] = view.toScreen(nb[6 * n], nb[6 * n + 1]), [bx, by] = view.toScreen(nb[6 * n + 3], nb[6 * n + 4]);
      return { x: ax, y: by, w: bx - ax, h: ay - by };
    };
    const root = rect(0);
    g.strokeStyle = '#56627a'; g.lineWidth = 1.5; g.strokeRect(root.x, root.y, root.w, root.h);
    const current = e ? e.node : -1;
    const tested = new Set<number>(e?.step === 'leaf-test' ? e.items : []);
    // The boxes (the scene's items).
    this.boxes.forEach((b, i) => {
      const [ax, ay] = view.toScreen(b.min[0], b.min[1]), [bx, by] = view.toScreen(b.max[0], b.max[1]);
      const hit = c.hit?.item === i;
      g.fillStyle = hit ? 'rgba(155, 227, 122, 0.6)' : tested.has(i) ? 'rgba(255, 203, 107, 0.45)' : 'rgba(201, 209, 220, 0.2)';
      g.strokeStyle = hit ? '#9be37a' : tested.has(i) ? '#ffcb6b' : '#c9d1dc';
      g.lineWidth = 1.5;
      g.fillRect(ax, by, bx - ax, ay - by);
      g.strokeRect(ax, by, bx - ax, ay - by);
      g.fillStyle = '#8b95a7'; g.font = '10px ui-monospace, monospace';
      g.fillText(String(i), ax + 2, by + 10);
    });
    // The current node: its box, and for an inner node the two planes and what lies between them.
    if (current >= 0 && nb[6 * current] <= nb[6 * current + 3]) {
      const r = rect(current);
      g.save();
      g.strokeStyle = '#ffb454'; g.lineWidth = 2.5; g.setLineDash([7, 5]);
      g.strokeRect(r.x, r.y, r.w, r.h);
      g.restore();
      if (!this.tree.isLeaf(current)) this.drawPlanes(g, view, current);
    }
    for (const s of c.stack) {
      const r = rect(s.node);
      if (r.w < 0 || r.h < 0) continue;
      g.strokeStyle = 'rgba(255, 180, 84, 0.5)'; g.lineWidth = 1; g.strokeRect(r.x, r.y, r.w, r.h);
    }
    const marks = c.interval ? [
      { t: c.interval[0], label: 'tNear', color: '#89ddff' },
      { t: c.interval[1], label: 'tFar', color: '#c792ea' },
    ] : [];
    const len = Math.hypot(this.ray.direction[0], this.ray.direction[1]) || 1;
    if (e?.step === 'visit') this.drawChildIntervals(g, view, e);
    drawRay(g, view, this.ray, 3 / len, marks);
    if (c.hit) {
      const [x, y] = view.toScreen(this.ray.origin[0] + this.ray.direction[0] * c.hit.t, this.ray.origin[1] + this.ray.direction[1] * c.hit.t);
      g.fillStyle = '#9be37a'; g.beginPath(); g.arc(x, y, 6, 0, Math.PI * 2); g.fill();
    }
  }

  private drawPlanes(g: CanvasRenderingContext2D, view: Canvas2D, node: number): void {
    const nb = this.nodeBoxes, axis = this.tree.axis(node);
    const lo = nb[6 * node + axis], hi = nb[6 * node + 3 + axis];
    const clamp = (x: number) => Math.min(hi, Math.max(lo, x));
    const clipL = this.tree.clipL(node), clipR = this.tree.clipR(node);
    const at = (value: number, which: 0 | 1): [number, number] => {
      const p = [nb[6 * node], nb[6 * node + 1]];
      const q = [nb[6 * node + 3], nb[6 * node + 4]];
      const point = which === 0 ? p : q;
      point[axis] = value;
      return view.toScreen(point[0], point[1]);
    };
    // The slab between the planes.
    if (Number.isFinite(clipL) && Number.isFinite(clipR) && clipL !== clipR) {
      const [a0, a1] = [clamp(Math.min(clipL, clipR)), clamp(Math.max(clipL, clipR))];
      const [x0, y0] = at(a0, 0), [x1, y1] = at(a1, 1);
      g.fillStyle = clipL < clipR ? GAP_FILL : OVERLAP_FILL;
      g.fillRect(Math.min(x0, x1), Math.min(y0, y1), Math.abs(x1 - x0), Math.abs(y1 - y0));
      const [mx, my] = [(x0 + x1) / 2, (y0 + y1) / 2];
      g.fillStyle = clipL < clipR ? '#9be37a' : '#c792ea';
      g.font = 'bold 12px ui-monospace, monospace';
      g.textAlign = 'center';
      g.fillText(clipL < clipR ? t('gap', 'зазор') : t('overlap', 'перекрытие'), mx, axis === 0 ? Math.min(y0, y1) + 14 : my + 4);
      g.textAlign = 'left';
    }
    const line = (value: number, colour: string, label: string) => {
      if (!Number.isFinite(value)) return;
      const [x0, y0] = at(clamp(value), 0), [x1, y1] = at(clamp(value), 1);
      g.strokeStyle = colour; g.lineWidth = 3;
      g.beginPath(); g.moveTo(x0, y0); g.lineTo(x1, y1); g.stroke();
      g.fillStyle = colour; g.font = 'bold 12px ui-monospace, monospace';
      g.fillText(label, axis === 0 ? x1 + (label === 'clipL' ? -44 : 4) : x1 + 4, axis === 0 ? y1 - 6 : y1 + (label === 'clipL' ? 14 : -4));
    };
    line(clipL, LEFT_COLOUR, 'clipL');
    line(clipR, RIGHT_COLOUR, 'clipR');
  }

  /** The ray's interval cut for each child: [tNear, t(clipL)] for the left, [t(clipR), tFar] for the right (for d > 0). */
  private drawChildIntervals(g: CanvasRenderingContext2D, view: Canvas2D, e: Extract<BihTraverseEvent, { step: 'visit' }>): void {
    const o = this.ray.origin[e.axis], d = this.ray.direction[e.axis];
    if (d === 0) return;
    const tL = (e.clipL - o) / d, tR = (e.clipR - o) / d;
    const left: [number, number] = d > 0 ? [e.tNear, Math.min(e.tFar, tL)] : [Math.max(e.tNear, tL), e.tFar];
    const right: [number, number] = d > 0 ? [Math.max(e.tNear, tR), e.tFar] : [e.tNear, Math.min(e.tFar, tR)];
    const len = Math.hypot(this.ray.direction[0], this.ray.direction[1]) || 1;
    const nx = -this.ray.direction[1] / len, ny = this.ray.direction[0] / len;
    const bar = (range: [number, number], colour: string, offset: number) => {
      if (!(range[0] <= range[1]) || !Number.isFinite(range[0]) || !Number.isFinite(range[1])) return;
      const p = (tt: number) => view.toScreen(this.ray.origin[0] + this.ray.direction[0] * tt + nx * offset, this.ray.origin[1] + this.ray.direction[1] * tt + ny * offset);
      const [ax, ay] = p(range[0]), [bx, by] = p(range[1]);
      g.strokeStyle = colour; g.lineWidth = 5; g.lineCap = 'butt';
      g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
    };
    bar(left, LEFT_COLOUR, 0.018);
    bar(right, RIGHT_COLOUR, -0.018);
  }

  private build3d(): void {
    const view = this.view3d!;
    view.clearGroup(this.group);
    this.group.add(meshObject(mesh(this.v.mesh as MeshName)));
    const b = this.tree.bounds;
    this.group.add(boxEdges({ min: [b[0], b[1], b[2]], max: [b[3], b[4], b[5]] }, 0x56627a));
    view.frameBox(new THREE.Vector3(b[0], b[1], b[2]), new THREE.Vector3(b[3], b[4], b[5]));
  }

  private update3d(): void {
    const view = this.view3d;
    if (!view || !this.bih3) return;
    view.clearGroup(this.dynamic);
    const e = this.event(), c = this.context();
    const b = this.tree.bounds;
    const far = Math.max(b[3] - b[0], b[4] - b[1], b[5] - b[2]) * 4;
    const len = Math.hypot(...this.ray.direction);
    const end = c.hit ? c.hit.t : far / len;
    const o = new THREE.Vector3(...this.ray.origin), d = new THREE.Vector3(...this.ray.direction);
    this.dynamic.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints([o, o.clone().addScaledVector(d, end)]), new THREE.LineBasicMaterial({ color: 0xff6b6b })));
    if (e) {
      const nb = this.nodeBoxes, n = e.node;
      if (nb[6 * n] <= nb[6 * n + 3]) this.dynamic.add(boxEdges({ min: [nb[6 * n], nb[6 * n + 1], nb[6 * n + 2]], max: [nb[6 * n + 3], nb[6 * n + 4], nb[6 * n + 5]] }, 0xffb454));
      if (!this.tree.isLeaf(n)) {
        for (const [value, colour] of [[this.tree.clipL(n), LEFT_COLOUR], [this.tree.clipR(n), RIGHT_COLOUR]] as const) {
          if (Number.isFinite(value)) this.dynamic.add(this.planeQuad(n, value, colour));
        }
      }
    }
    if (c.hit) {
      const dot = new THREE.Mesh(new THREE.SphereGeometry(far / 300, 12, 8), new THREE.MeshBasicMaterial({ color: 0x9be37a }));
      dot.position.copy(o.clone().addScaledVector(d, c.hit.t));
      this.dynamic.add(dot);
    }
    view.requestRender();
  }

  /** A plane of node n at `value` on its axis, filling the node's box. */
  private planeQuad(n: number, value: number, colour: string): THREE.Mesh {
    const nb = this.nodeBoxes, axis = this.tree.axis(n);
    const min = [nb[6 * n], nb[6 * n + 1], nb[6 * n + 2]], max = [nb[6 * n + 3], nb[6 * n + 4], nb[6 * n + 5]];
    const size = [0, 1, 2].map((k) => Math.max(max[k] - min[k], 1e-6));
    const centre = [0, 1, 2].map((k) => (min[k] + max[k]) / 2);
    centre[axis] = Math.min(max[axis], Math.max(min[axis], value));
    // PlaneGeometry lies in XY; turned about Y its width runs along z, turned about X its height does.
    const geometry = axis === 0 ? new THREE.PlaneGeometry(size[2], size[1]) : axis === 1 ? new THREE.PlaneGeometry(size[0], size[2]) : new THREE.PlaneGeometry(size[0], size[1]);
    if (axis === 0) geometry.rotateY(Math.PI / 2);
    if (axis === 1) geometry.rotateX(Math.PI / 2);
    const quad = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.3, side: THREE.DoubleSide, depthWrite: false }));
    quad.position.set(centre[0], centre[1], centre[2]);
    return quad;
  }

  private aim(event: MouseEvent): void {
    this.ray = this.view3d!.rayThroughPixel(event);
    this.rerecord(Number.MAX_SAFE_INTEGER);
  }
}

/**
 * The painter's order widget: a draggable eye in the floor plan; the walk from
 * the eye (far subtree, the node's own polygons, near subtree) numbers the
 * segments in the order they are drawn. near-to-far swaps the two calls.
 */
import traverseText from '../../core/bsp/traverse.ts?raw';
import { bspTraverseSource, traverseFromEye, type BspOrder, type BspTraverseEvent } from '../../core/bsp';
import { record } from '../../core/trace';
import type { Vec3 } from '../../core/types';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { choiceName } from '../base/choices';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StackPanel } from '../panels/stack-panel';
import { StatePanel } from '../panels/state-panel';
import { kindsOfSteps } from '../kit/events';
import { Stepper } from '../panels/stepper';
import { TreeDiagram, type NodeMark } from '../panels/tree-diagram';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import {
  BSP_2D_SCENES, BSP_SPLITTERS, WORLD2, buildRecorded, diagramOfTree, drawChord, drawEye, drawSegment, fillPolygon, legend,
  nodePath, scene2d, textTag, type BspSplitter, type BuiltBsp,
} from './common';

/** The eye the widget starts from when the link names none: inside the floor plan, on no wall's line. */
export const DEFAULT_EYE: Vec3 = [0.42, 0.38, 0];

export const bspPainterWidget = defineWidget({
  name: 'bsp-painter',
  title: { en: 'The painter\'s order from the eye', ru: 'Порядок художника от глаза' },
  has3d: false,
  schema: {
    scene: { kind: 'enum', default: 'floor', values: BSP_2D_SCENES },
    splitter: { kind: 'enum', default: 'first', values: BSP_SPLITTERS },
    order: { kind: 'enum', default: 'far-to-near', values: ['far-to-near', 'near-to-far'] },
    seed: { kind: 'int', default: 1, min: 0, max: 2 ** 31 - 1 },
    count: { kind: 'int', default: 16, min: 2, max: 200 },
    ex: { kind: 'number', default: DEFAULT_EYE[0], min: -1, max: 2 },
    ey: { kind: 'number', default: DEFAULT_EYE[1], min: -1, max: 2 },
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new BspPainterWidget(values, ctx);
  },
});

interface Values { scene: string; splitter: string; order: string; seed: number; count: number; ex: number; ey: number; step: number }

/** A ramp from far (deep blue) to near (warm yellow): the later a segment is painted, the warmer. */
export function orderColour(k: number, total: number): string {
  const s = total <= 1 ? 1 : k / (total - 1);
  const hue = 220 - 175 * s, light = 55 + 10 * s;
  return `hsl(${hue.toFixed(0)}, 85%, ${light.toFixed(0)}%)`;
}

class BspPainterWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code = new CodePanel(traverseText, bspTraverseSource);
  private readonly state = new StatePanel(t('State', 'Состояние'));
  private readonly stack = new StackPanel(t('Stack (top first)', 'Стек (вершина сверху)'), t('empty', 'пуст'));
  private readonly diagram = new TreeDiagram(t('The tree', 'Дерево'), 240);
  private readonly orderList = el('ol', { class: 'bsp-order', 'data-testid': 'bsp-order' });
  private readonly error = el('p', { class: 'field-error', role: 'alert', 'data-testid': 'bsp-error' });
  private readonly view: Canvas2D;
  private built!: BuiltBsp;
  private events: BspTraverseEvent[] = [];
  private order: number[] = [];
  private eye: Vec3;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.eye = [v.ex, v.ey, 0];
    const orderSelect = el('select', { 'aria-label': t('order', 'порядок'), 'data-testid': 'bsp-order-select' },
      ...['far-to-near', 'near-to-far'].map((x) => el('option', { value: x, selected: x === v.order }, choiceName(x))));
    orderSelect.addEventListener('change', () => { this.v.order = orderSelect.value; this.rerecord(Number.MAX_SAFE_INTEGER); });
    const sceneSelect = el('select', { 'aria-label': t('scene', 'сцена'), 'data-testid': 'bsp-scene' },
      ...BSP_2D_SCENES.map((x) => el('option', { value: x, selected: x === v.scene }, choiceName(x))));
    sceneSelect.addEventListener('change', () => { this.v.scene = sceneSelect.value; this.rebuild(0); });
    this.view = new Canvas2D({ world: WORLD2, yUp: true, label: t('The floor plan, the eye and the painting order', 'План, глаз и порядок рисования'), height: 460 });
    this.view.draw = (g, c) => this.draw(g, c);
    let grabbed = false;
    this.view.drag = {
      start: (x, y) => {
        const [px, py] = this.view.toScreen(x, y), [sx, sy] = this.view.toScreen(this.eye[0], this.eye[1]);
        grabbed = Math.hypot(px - sx, py - sy) < 14;
        return grabbed;
      },
      move: (x, y) => {
        if (!grabbed) return;
        this.eye = [Math.min(1.05, Math.max(-0.05, x)), Math.min(1.05, Math.max(-0.05, y)), 0];
        this.rerecord(Number.MAX_SAFE_INTEGER);
      },
      end: () => { grabbed = false; },
    };
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget bsp-painter', 'data-widget': 'bsp-painter' },
      el('p', { class: 'widget-lead' }, t(
        'Drag the red eye. At each node the subtree on the far side of the line is painted first, then the node\'s own walls, then the near side: the numbers are the painting order.',
        'Тяните красный глаз. В каждом узле сначала рисуется поддерево по дальнюю сторону прямой, затем стены самого узла, затем ближняя сторона: числа — порядок рисования.')),
      el('div', { class: 'operand-row' },
        el('label', { class: 'operand' }, el('span', {}, t('scene', 'сцена')), sceneSelect),
        el('label', { class: 'operand' }, el('span', {}, t('order', 'порядок')), orderSelect),
        this.error),
      el('div', { class: 'split-view' },
        el('div', {}, this.view.element, legend([[orderColour(0, 2), t('painted first', 'нарисован первым')], [orderColour(1, 2), t('painted last', 'нарисован последним')], ['#8b95a7', t('not painted yet', 'ещё не нарисован')], ['#ff6b6b', t('the eye', 'глаз')]])),
        el('div', { class: 'side' }, this.stack.element, this.diagram.element,
          el('section', { class: 'stack-panel' }, el('header', { class: 'panel-title' }, t('Painted so far', 'Уже нарисовано')), this.orderList))),
      this.stepper.element,
      el('div', { class: 'panels' }, this.code.element, this.state.element));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.cursor.onChange(() => this.show());
    this.rebuild(v.step);
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.view.dispose();
  }

  private rebuild(step: number): void {
    try {
      this.built = buildRecorded(scene2d(this.v.scene, this.v.seed, this.v.count), this.v.splitter as BspSplitter, this.v.seed);
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.diagram.setTree(diagramOfTree(this.built.tree, this.built.names, this.built.parent));
    this.rerecord(step);
  }

  private rerecord(step: number): void {
    try {
      const run = record<BspTraverseEvent, number[]>((trace) => traverseFromEye(this.built.tree, this.eye, this.v.order as BspOrder, trace));
      this.events = run.events;
      this.order = run.result;
      this.error.textContent = '';
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.element.dataset.order = this.order.join(',');
    this.stepper.events(kindsOfSteps(this.events));
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  private event(): BspTraverseEvent | null {
    return this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
  }

  /** Fragments painted after the first `index` events, in order. */
  private paintedSoFar(): number[] {
    const out: number[] = [];
    for (const e of this.events.slice(0, this.cursor.index)) if (e.step === 'draw') out.push(e.polygon);
    return out;
  }

  private lastVisit(): Extract<BspTraverseEvent, { step: 'visit' }> | null {
    for (let i = this.cursor.index - 1; i >= 0; i--) {
      const e = this.events[i];
      if (e.step === 'visit') return e;
    }
    return null;
  }

  private show(): void {
    const e = this.event();
    const names = this.built.names, tree = this.built.tree;
    const painted = this.paintedSoFar();
    this.code.show(e?.step ?? null);
    const done = this.cursor.index === this.cursor.length && this.cursor.length > 0;
    // The last step says the result: every segment painted, in which order.
    this.stepper.caption(done ? `${this.caption(e)} ${this.v.order === 'near-to-far'
      ? t(`Done: all ${painted.length} segments painted, nearest first.`, `Готово: нарисованы все ${painted.length} отрезков, ближние первыми.`)
      : t(`Done: all ${painted.length} segments painted, farthest first: the nearer ones cover the farther.`, `Готово: нарисованы все ${painted.length} отрезков, дальние первыми: ближние закрывают дальние.`)}` : this.caption(e));
    const visit = this.lastVisit();
    this.stack.show((visit?.stack ?? []).map((s) => ({
      label: s.action === 'visit' ? t(`visit ${s.node}`, `обойти ${s.node}`) : t(`paint ${s.node}`, `рисовать ${s.node}`),
      detail: s.action === 'draw' ? tree.nodePolygons(s.node).map((f) => names[f]).join(' ') : nodePath(this.built.parent, this.built.isFront, s.node) || 'root',
    })));
    const marks = new Map<number, NodeMark>();
    for (const past of this.events.slice(0, this.cursor.index)) marks.set(past.node, 'visited');
    for (const s of visit?.stack ?? []) marks.set(s.node, 'stack');
    if (e) marks.set(e.node, e.step === 'draw' ? 'hit' : 'current');
    this.diagram.mark(marks);
    this.orderList.replaceChildren(...painted.map((f, k) => el('li', { 'data-fragment': f, style: `color: ${orderColour(k, this.order.length)}` }, el('code', {}, names[f]))));
    this.element.dataset.painted = painted.join(',');
    this.state.show([
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('node', 'узел'), e ? `${e.node} (${nodePath(this.built.parent, this.built.isFront, e.node) || 'root'})` : '—'],
      [t('eye', 'глаз'), `(${this.eye[0].toFixed(3)}, ${this.eye[1].toFixed(3)})`],
      [t('eye side', 'сторона глаза'), e?.step === 'eye-side' ? `${e.side} (d = ${e.distance.toFixed(3)})` : '—'],
      [t('painted', 'нарисовано'), `${painted.length} / ${this.order.length}`],
    ]);
    this.view.requestDraw();
    this.ctx.onState?.({ ...this.v, ex: this.eye[0], ey: this.eye[1], step: this.cursor.index });
  }

  private caption(e: BspTraverseEvent | null): string {
    const names = this.built.names, tree = this.built.tree;
    const far = this.v.order === 'far-to-near';
    if (!e) return t('Press → to start the walk at the root.', 'Нажмите →, чтобы начать обход с корня.');
    switch (e.step) {
      case 'visit': return t(`Visit node ${e.node} (splitter ${names[tree.polyIndex(e.node)]}).`, `Заходим в узел ${e.node} (разбивает ${names[tree.polyIndex(e.node)]}).`);
      case 'eye-side': {
        const sideEn = e.side === 'back' ? 'BEHIND' : e.side === 'on' ? 'ON (counted as front)' : 'in FRONT of';
        const sideRu = e.side === 'back' ? 'СЗАДИ' : e.side === 'on' ? 'НА прямой (считаем «спереди»)' : 'СПЕРЕДИ';
        const first = far ? e.far : e.near;
        return t(
          `The eye is ${sideEn} the line of ${names[tree.polyIndex(e.node)]}, so the ${e.side === 'back' ? 'front' : 'back'} side is far. ${far ? 'Far' : 'Near'} subtree first${first === -1 || tree.isEmpty(first) ? ' (empty here)' : ` (node ${first})`}, then the node's walls, then the ${far ? 'near' : 'far'} side.`,
          `Глаз ${sideRu} прямой ${names[tree.polyIndex(e.node)]}, значит дальняя сторона — ${e.side === 'back' ? 'передняя' : 'задняя'}. Сначала ${far ? 'дальнее' : 'ближнее'} поддерево${first === -1 || tree.isEmpty(first) ? ' (здесь пусто)' : ` (узел ${first})`}, затем стены узла, затем ${far ? 'ближняя' : 'дальняя'} сторона.`);
      }
      case 'draw': return t(`Paint ${names[e.polygon]}: number ${e.order + 1}.`, `Рисуем ${names[e.polygon]}: номер ${e.order + 1}.`);
    }
  }

  private draw(g: CanvasRenderingContext2D, view: Canvas2D): void {
    if (!this.built?.cells) return;
    const { cells, chords } = this.built.cells;
    const tree = this.built.tree;
    const e = this.event();
    fillPolygon(g, view, cells[0] ?? [], 'rgba(255,255,255,0.02)', '#56627a');
    for (let n = 0; n < tree.nodeCount; n++) drawChord(g, view, chords[n] ?? [], 'rgba(139, 149, 167, 0.35)', 1, true);
    if (e) {
      fillPolygon(g, view, cells[e.node] ?? [], 'rgba(255, 180, 84, 0.10)', 'rgba(255, 180, 84, 0.8)', 2);
      if (e.step === 'eye-side' && e.far !== -1 && !tree.isEmpty(e.far)) fillPolygon(g, view, cells[e.far] ?? [], 'rgba(95, 179, 255, 0.12)');
      drawChord(g, view, chords[e.node] ?? [], '#ffb454', 2, false);
    }
    const painted = this.paintedSoFar();
    const rank = new Map(painted.map((f, k) => [f, k]));
    for (let f = 0; f < tree.fragmentCount; f++) {
      if (tree.fragmentNode[f] === -1) continue;
      const k = rank.get(f);
      drawSegment(g, view, tree, f, k === undefined ? '#8b95a7' : orderColour(k, this.order.length), k === undefined ? 2.5 : 4.5);
    }
    // Numbers on the painted segments (the current one ringed).
    for (const [f, k] of rank) {
      const s = tree.fragmentStart[f], end = tree.fragmentStart[f + 1] - 1, w = tree.vertices;
      const [x, y] = view.toScreen((w[3 * s] + w[3 * end]) / 2, (w[3 * s + 1] + w[3 * end + 1]) / 2);
      textTag(g, String(k + 1), x, y, orderColour(k, this.order.length), 'bold 13px ui-monospace, monospace');
      if (e?.step === 'draw' && e.polygon === f) {
        g.strokeStyle = '#ffffff'; g.lineWidth = 2;
        g.beginPath(); g.arc(x, y, 13, 0, Math.PI * 2); g.stroke();
      }
    }
    drawEye(g, view, this.eye[0], this.eye[1], t('eye', 'глаз'));
  }
}

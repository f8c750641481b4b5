/**
 * The view-cone culling widget: the painter's walk from a draggable eye that
 * first tests each node's bounding box (the lecture's "extra bounding volume":
 * a BSP cell is a convex polygon of any shape, too costly to test) against the
 * cone. Outside one line: the subtree is culled whole; inside all: accepted
 * whole; otherwise the walk descends. Boxes are coloured by what happened.
 */
import cullText from '../../core/bsp/cull.ts?raw';
import { bspCullSource, cullBsp, viewCone2, type BspCullEvent, type BspCullResult } from '../../core/bsp';
import { record } from '../../core/trace';
import type { Vec3 } from '../../core/types';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { choiceName } from '../base/choices';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { kindsOfSteps } from '../kit/events';
import { Stepper } from '../panels/stepper';
import { TreeDiagram, type NodeMark } from '../panels/tree-diagram';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import {
  BSP_2D_SCENES, BSP_SPLITTERS, WORLD2, buildRecorded, diagramOfTree, drawEye, drawSegment, fillPolygon, legend, nodePath, scene2d,
  textTag, type BspSplitter, type BuiltBsp,
} from './common';
import { orderColour } from './painter';

export const bspCullWidget = defineWidget({
  name: 'bsp-cull',
  title: { en: 'Culling by the view cone with node boxes', ru: 'Отсечение конусом видимости по коробкам узлов' },
  has3d: false,
  schema: {
    scene: { kind: 'enum', default: 'floor', values: BSP_2D_SCENES },
    splitter: { kind: 'enum', default: 'first', values: BSP_SPLITTERS },
    seed: { kind: 'int', default: 1, min: 0, max: 2 ** 31 - 1 },
    count: { kind: 'int', default: 16, min: 2, max: 200 },
    ex: { kind: 'number', default: 0.12, min: -1, max: 2 },
    ey: { kind: 'number', default: 0.45, min: -1, max: 2 },
    angle: { kind: 'number', default: 10, min: -360, max: 360 },
    fov: { kind: 'number', default: 50, min: 5, max: 170 },
    far: { kind: 'number', default: 0.6, min: 0.05, max: 3 },
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new BspCullWidget(values, ctx);
  },
});

interface Values { scene: string; splitter: string; seed: number; count: number; ex: number; ey: number; angle: number; fov: number; far: number; step: number }

type Status = 'descended' | 'culled' | 'accepted';
const STATUS_COLOURS: Record<Status, string> = { descended: '#ffcb6b', culled: '#f07178', accepted: '#9be37a' };

class BspCullWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code = new CodePanel(cullText, bspCullSource);
  private readonly state = new StatePanel(t('State', 'Состояние'));
  private readonly diagram = new TreeDiagram(t('The tree', 'Дерево'), 260);
  private readonly counts = el('p', { class: 'bsp-stats', 'data-testid': 'bsp-cull-counts' });
  private readonly error = el('p', { class: 'field-error', role: 'alert', 'data-testid': 'bsp-error' });
  private readonly view: Canvas2D;
  private built!: BuiltBsp;
  private events: BspCullEvent[] = [];
  private result: BspCullResult | null = null;
  private eye: Vec3;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.eye = [v.ex, v.ey, 0];
    const sceneSelect = el('select', { 'aria-label': t('scene', 'сцена'), 'data-testid': 'bsp-scene' },
      ...BSP_2D_SCENES.map((x) => el('option', { value: x, selected: x === v.scene }, choiceName(x))));
    sceneSelect.addEventListener('change', () => { this.v.scene = sceneSelect.value; this.rebuild(0); });
    const number = (key: 'fov' | 'far', label: string, min: number, max: number, stepSize: number) => {
      const input = el('input', { type: 'number', min, max, step: stepSize, value: this.v[key], 'aria-label': label, 'data-testid': `bsp-${key}`, style: 'width: 5em' });
      input.addEventListener('change', () => {
        const x = Number(input.value);
        if (!Number.isFinite(x) || x < min || x > max) { this.error.textContent = t(`${label}: between ${min} and ${max}`, `${label}: от ${min} до ${max}`); return; }
        this.v[key] = x;
        this.rerecord(Number.MAX_SAFE_INTEGER);
      });
      return el('label', { class: 'operand' }, el('span', {}, label), input);
    };
    this.view = new Canvas2D({ world: WORLD2, yUp: true, label: t('The view cone and the node boxes', 'Конус видимости и коробки узлов'), height: 460 });
    this.view.draw = (g, c) => this.draw(g, c);
    let grabbed: 'eye' | 'aim' | null = null;
    this.view.drag = {
      start: (x, y) => {
        const [px, py] = this.view.toScreen(x, y), [sx, sy] = this.view.toScreen(this.eye[0], this.eye[1]);
        const [hx, hy] = this.aimHandle();
        grabbed = Math.hypot(px - sx, py - sy) < 14 ? 'eye' : Math.hypot(px - hx, py - hy) < 14 ? 'aim' : null;
        return grabbed !== null;
      },
      move: (x, y) => {
        if (grabbed === 'eye') this.eye = [Math.min(1.05, Math.max(-0.05, x)), Math.min(1.05, Math.max(-0.05, y)), 0];
        else if (grabbed === 'aim' && Math.hypot(x - this.eye[0], y - this.eye[1]) > 1e-3) this.v.angle = (Math.atan2(y - this.eye[1], x - this.eye[0]) * 180) / Math.PI;
        else return;
        this.rerecord(Number.MAX_SAFE_INTEGER);
      },
      end: () => { grabbed = null; },
    };
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget bsp-cull', 'data-widget': 'bsp-cull' },
      el('p', { class: 'widget-lead' }, t(
        'Drag the red eye, or the ring to aim it. A box outside one side of the cone: its whole subtree is skipped. Inside all sides: accepted with no more tests. Otherwise the walk goes down.',
        'Тяните красный глаз или кольцо, чтобы повернуть взгляд. Коробка вне одной стороны конуса — всё поддерево пропускается. Внутри всех сторон — принимается без дальнейших проверок. Иначе обход идёт вниз.')),
      el('div', { class: 'operand-row' },
        el('label', { class: 'operand' }, el('span', {}, t('scene', 'сцена')), sceneSelect),
        number('fov', t('field of view°', 'угол обзора°'), 5, 170, 5),
        number('far', t('far', 'дальность'), 0.05, 3, 0.05),
        this.error),
      el('div', { class: 'split-view' },
        el('div', {}, this.view.element, legend([
          [STATUS_COLOURS.culled, t('culled (with its subtree)', 'отсечён (с поддеревом)')], [STATUS_COLOURS.accepted, t('accepted whole', 'принят целиком')],
          [STATUS_COLOURS.descended, t('crosses the cone: descend', 'пересекает конус: спуск')], ['#56627a', t('not reached', 'не посещён')]])),
        el('div', { class: 'side' }, this.diagram.element, this.counts)),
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

  private direction(): Vec3 {
    const a = (this.v.angle * Math.PI) / 180;
    return [Math.cos(a), Math.sin(a), 0];
  }

  private aimHandle(): [number, number] {
    const d = this.direction();
    return this.view.toScreen(this.eye[0] + d[0] * 0.15, this.eye[1] + d[1] * 0.15);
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
      const cone = viewCone2(this.eye, this.direction(), (this.v.fov * Math.PI) / 180, 0, this.v.far);
      const run = record<BspCullEvent, BspCullResult>((trace) => cullBsp(this.built.tree, this.eye, cone, trace));
      this.events = run.events;
      this.result = run.result;
      this.error.textContent = '';
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.stepper.events(kindsOfSteps(this.events));
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  private event(): BspCullEvent | null {
    return this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
  }

  /** Each node reached so far: descended, culled or accepted (a node below an accepted one is accepted too). */
  private statuses(): { status: Map<number, Status>; painted: number[] } {
    const status = new Map<number, Status>(), painted: number[] = [];
    for (const e of this.events.slice(0, this.cursor.index)) {
      if (e.step === 'visit') status.set(e.node, status.get(this.built.parent[e.node]) === 'accepted' ? 'accepted' : 'descended');
      else if (e.step === 'cull') status.set(e.node, 'culled');
      else if (e.step === 'accept') status.set(e.node, 'accepted');
      else painted.push(e.polygon);
    }
    return { status, painted };
  }

  private show(): void {
    const e = this.event();
    const { status, painted } = this.statuses();
    this.code.show(e?.step ?? null);
    const r0 = this.result!, done = this.cursor.index === this.cursor.length && this.cursor.length > 0;
    // The last step says the walk's result, not only what its last node did.
    this.stepper.caption(done ? `${this.caption(e)} ${t(
      `Done: ${painted.length} of ${r0.fragments} segments drawn; ${r0.visited} nodes visited, ${r0.culledSubtrees} subtrees culled.`,
      `Готово: нарисовано ${painted.length} из ${r0.fragments} отрезков; посещено узлов ${r0.visited}, отсечено поддеревьев ${r0.culledSubtrees}.`)}` : this.caption(e));
    const marks = new Map<number, NodeMark>();
    for (const [node, s] of status) marks.set(node, s === 'culled' ? 'culled' : s === 'accepted' ? 'hit' : 'visited');
    if (e) marks.set(e.node, 'current');
    this.diagram.mark(marks);
    const count = (s: Status) => [...status.values()].filter((x) => x === s).length;
    const r = this.result!;
    this.counts.textContent = t(
      `So far: ${status.size} of ${r.nodes} nodes reached; culled ${count('culled')}, accepted ${count('accepted')}, descended ${count('descended')}; ${painted.length} of ${r.fragments} segments painted. The whole walk: ${r.visited} nodes, ${r.culledSubtrees} subtrees culled, ${r.planeTests} box–line tests.`,
      `Пока: посещено ${status.size} из ${r.nodes} узлов; отсечено ${count('culled')}, принято ${count('accepted')}, спуск ${count('descended')}; нарисовано ${painted.length} из ${r.fragments} отрезков. Весь обход: ${r.visited} узлов, отсечено поддеревьев ${r.culledSubtrees}, проверок коробка–прямая ${r.planeTests}.`);
    this.element.dataset.culled = String(count('culled'));
    this.element.dataset.accepted = String(count('accepted'));
    this.state.show([
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('node', 'узел'), e ? `${e.node} (${nodePath(this.built.parent, this.built.isFront, e.node) || 'root'})` : '—'],
      [t('stack', 'стек'), e?.step === 'visit' ? `(${e.stack.map((x) => (x.action === 'draw' ? t(`paint ${x.node}`, `рисовать ${x.node}`) : String(x.node))).join(', ')})` : '—'],
      [t('painted', 'нарисовано'), painted.map((f) => this.built.names[f]).join(' ') || '—'],
    ]);
    this.view.requestDraw();
    this.ctx.onState?.({ ...this.v, ex: this.eye[0], ey: this.eye[1], step: this.cursor.index });
  }

  private caption(e: BspCullEvent | null): string {
    const lines = [t('near', 'ближней'), t('far', 'дальней'), t('left', 'левой'), t('right', 'правой')];
    if (!e) return t('Press → to test the root\'s box against the cone.', 'Нажмите →, чтобы проверить коробку корня против конуса.');
    switch (e.step) {
      case 'visit': return t(`Node ${e.node}: test its box against the cone's lines (those it is already inside are skipped).`, `Узел ${e.node}: проверяем его коробку против сторон конуса (те, внутри которых она уже лежит, пропускаются).`);
      case 'cull': return t(`Node ${e.node}: its box lies wholly outside the ${lines[e.plane]} line. The whole subtree is culled: nothing below is visited.`, `Узел ${e.node}: коробка целиком вне ${lines[e.plane]} стороны. Всё поддерево отсечено: ниже не заходим.`);
      case 'accept': return t(`Node ${e.node}: its box is inside every line. The subtree is accepted: no more tests below.`, `Узел ${e.node}: коробка внутри всех сторон. Поддерево принято: ниже проверок нет.`);
      case 'draw': return t(`Paint ${this.built.names[e.polygon]} (number ${e.order + 1}, still far to near).`, `Рисуем ${this.built.names[e.polygon]} (номер ${e.order + 1}, по-прежнему от дальнего к ближнему).`);
    }
  }

  private draw(g: CanvasRenderingContext2D, view: Canvas2D): void {
    if (!this.built?.cells) return;
    const tree = this.built.tree, b = tree.nodeBounds;
    const e = this.event();
    const { status, painted } = this.statuses();
    fillPolygon(g, view, this.built.cells.cells[0] ?? [], 'rgba(255,255,255,0.02)', '#56627a');
    // The cone.
    const d = this.direction(), half = (this.v.fov * Math.PI) / 360;
    const cone: [number, number][] = [[this.eye[0], this.eye[1]]];
    for (let k = 0; k <= 16; k++) {
      const a = Math.atan2(d[1], d[0]) - half + (2 * half * k) / 16;
      cone.push([this.eye[0] + Math.cos(a) * this.v.far, this.eye[1] + Math.sin(a) * this.v.far]);
    }
    fillPolygon(g, view, cone, 'rgba(255, 107, 107, 0.10)', 'rgba(255, 107, 107, 0.7)', 1.5);
    // Node boxes: unvisited faint, then by status, the current one thick.
    const pad = 0.006;
    const rect = (node: number, colour: string, width: number, dashed: boolean, fill?: string) => {
      if (tree.isEmpty(node)) return;
      const [ax, ay] = view.toScreen(b[6 * node] - pad, b[6 * node + 1] - pad), [bx, by] = view.toScreen(b[6 * node + 3] + pad, b[6 * node + 4] + pad);
      g.save();
      if (dashed) g.setLineDash([6, 4]);
      if (fill) { g.fillStyle = fill; g.fillRect(ax, by, bx - ax, ay - by); }
      g.strokeStyle = colour; g.lineWidth = width;
      g.strokeRect(ax, by, bx - ax, ay - by);
      g.restore();
    };
    for (let n = 0; n < tree.nodeCount; n++) if (!status.has(n)) rect(n, 'rgba(86, 98, 122, 0.6)', 1, true);
    for (const [n, s] of status) rect(n, STATUS_COLOURS[s], 1.5, s === 'culled', s === 'culled' ? 'rgba(240, 113, 120, 0.06)' : undefined);
    if (e) rect(e.node, e.step === 'cull' ? STATUS_COLOURS.culled : e.step === 'accept' ? STATUS_COLOURS.accepted : '#ffffff', 3, false);
    const rank = new Map(painted.map((f, k) => [f, k]));
    for (let f = 0; f < tree.fragmentCount; f++) {
      if (tree.fragmentNode[f] === -1) continue;
      const k = rank.get(f);
      const culled = status.get(tree.fragmentNode[f]) === 'culled' || this.culledAbove(tree.fragmentNode[f], status);
      drawSegment(g, view, tree, f, k !== undefined ? orderColour(k, Math.max(2, this.result!.drawn.length)) : culled ? 'rgba(240, 113, 120, 0.5)' : '#8b95a7', k !== undefined ? 4.5 : 2.5);
    }
    if (e) {
      const [x, y] = view.toScreen(b[6 * e.node], b[6 * e.node + 4]);
      textTag(g, t(`node ${e.node}`, `узел ${e.node}`), x + 30, y - 12, '#ffffff');
    }
    drawEye(g, view, this.eye[0], this.eye[1], t('eye', 'глаз'));
    const [hx, hy] = this.aimHandle();
    g.strokeStyle = '#ff6b6b'; g.lineWidth = 2;
    g.beginPath(); g.arc(hx, hy, 7, 0, Math.PI * 2); g.stroke();
  }

  private culledAbove(node: number, status: Map<number, Status>): boolean {
    for (let x = this.built.parent[node]; x !== -1; x = this.built.parent[x]) if (status.get(x) === 'culled') return true;
    return false;
  }
}

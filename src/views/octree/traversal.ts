/**
 * The octree traversal widget: the parametric algorithm of Revelles, Ureña &
 * Lastra 2000 stepped. 2D: the quadtree version over segments (the plane where
 * the paper draws it), the ray with tx0, ty0, txm, tym, tx1, ty1 marked;
 * 3D: nested cubes of an octree over a small mesh. Both: the exit table drawn
 * from the core's constant with the row (current sub-node) and column (exit
 * plane) lit, and the mirroring bits a. Code: traverse.ts or quadtreeTraverse.ts.
 */
import * as THREE from 'three';
import octreeSource from '../../core/octree/traverse.ts?raw';
import quadSource from '../../core/octree/quadtreeTraverse.ts?raw';
import {
  Octree, buildQuadtree, octreeCells, quadtreeCells, traverseQuadtree, exitTable, quadExitTable, END, QUAD_END, EXIT_PLANES,
  type OctreeTraversalEvent, type QuadtreeTraversalEvent, type QuadtreeData, type QuadtreeCell, type Ray2,
} from '../../core/octree';
import { randomSegments2 } from '../../core/scenes/scenes2d';
import { record } from '../../core/trace';
import type { Ray, Vec3 } from '../../core/types';
import { RAY_LINK_PARAMS, rayFromLink } from '../base/ray-link';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { ThreeView } from '../base/three-view';
import { el, selectField } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { Stepper } from '../panels/stepper';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { drawRay, rayDrag } from '../base/ray2d';
import { meshObject, boxEdges, dot, rayLine, trianglesObject, voxel } from '../base/three-parts';
import { fillRect, fmt, label, line } from '../base/draw2d';
import { gridMesh, type GridMeshName } from '../base/meshes';
import { ExitTablePanel } from './exit-table';

export const octreeTraversalWidget = defineWidget({
  name: 'octree-traversal',
  title: { en: 'The parametric traversal and the exit table', ru: 'Параметрический обход и таблица выхода' },
  has3d: true,
  schema: {
    depth: { kind: 'int', default: 3, min: 1, max: 6 },
    mesh: { kind: 'enum', default: 'teapot', values: ['teapot', 'torus'] },
    ...RAY_LINK_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new OctreeTraversalWidget(values, ctx);
  },
});

interface Values { depth: number; mesh: string; ox: number; oy: number; oz: number; dx: number; dy: number; dz: number; step: number }

type AnyEvent = OctreeTraversalEvent | QuadtreeTraversalEvent;

/** The state after an event, folded from the recorded timeline (bookkeeping only). */
interface Fold {
  a: number;
  node: number;
  depth: number;
  t0: number[] | null;
  t1: number[] | null;
  tm: Map<number, number[]>;
  path: number[];
  leaves: number[];
  entered: number[];
  row: number;
  column: number;
  next: number;
  hit: { t: number; id: number } | null;
  /** For enter-child: the parent node and the child's entry parameter max(t0). */
  parent: number;
  childEntry: number;
}

const SEGMENTS = randomSegments2(14, 11, 0.28);
const RAY_2D: Ray2 = { origin: [-0.12, 0.08], direction: [1, 0.62] };

class OctreeTraversalWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code: CodePanel;
  private readonly state = new StatePanel(t('State', 'Состояние'));
  private readonly table: ExitTablePanel;
  private readonly aBits = el('div', { class: 'octree-abits', 'data-testid': 'octree-abits' });
  private readonly error = el('p', { class: 'field-error', role: 'alert', 'data-testid': 'octree-error' });
  private view2d: Canvas2D | null = null;
  private view3d: ThreeView | null = null;
  private readonly group = new THREE.Group();
  private readonly dynamic = new THREE.Group();
  private quad: QuadtreeData | null = null;
  private quadCells: QuadtreeCell[] = [];
  private octree: Octree | null = null;
  private boxes = new Map<number, { min: number[]; max: number[]; leaf: boolean; depth: number }>();
  private events: AnyEvent[] = [];
  private ray: Ray;
  private readonly is3d: boolean;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.is3d = ctx.view === '3d';
    this.code = this.is3d ? new CodePanel(octreeSource, 'src/core/octree/traverse.ts') : new CodePanel(quadSource, 'src/core/octree/quadtreeTraverse.ts');
    this.table = this.is3d
      ? new ExitTablePanel(t('Exit table (lecture): next sub-node', 'Таблица выхода (лекция): следующий подузел'), exitTable, EXIT_PLANES, END, 3,
        t('Row: the current sub-node (bits x 4, y 2, z 1, in mirrored space). Column: the exit plane, the smallest of tx1, ty1, tz1.', 'Строка — текущий подузел (биты x 4, y 2, z 1, в отражённом пространстве). Столбец — плоскость выхода, наименьшее из tx1, ty1, tz1.'))
      : new ExitTablePanel(t('Exit table (2D): next sub-node', 'Таблица выхода (2D): следующий подузел'), quadExitTable, ['x', 'y'], QUAD_END, 2,
        t('Row: the current sub-node (bits x 2, y 1, in mirrored space). Column: the exit line, the smaller of tx1, ty1.', 'Строка — текущий подузел (биты x 2, y 1, в отражённом пространстве). Столбец — линия выхода, меньшее из tx1, ty1.'));
    const depth = el('input', { type: 'number', min: 1, max: 6, step: 1, value: v.depth, 'aria-label': t('depth', 'глубина'), 'data-testid': 'octree-depth' });
    depth.addEventListener('change', () => {
      const n = Number(depth.value);
      if (!Number.isInteger(n) || n < 1 || n > 6) {
        this.error.textContent = t(`depth must be a whole number from 1 to 6, got "${depth.value}"`, `глубина — целое число от 1 до 6, а не «${depth.value}»`);
        return;
      }
      this.v.depth = n;
      this.rebuild(false);
    });
    const controls = el('div', { class: 'operand-row' }, el('label', { class: 'operand' }, el('span', {}, t('max depth', 'макс. глубина')), depth));
    if (this.is3d) {
      controls.append(selectField(t('mesh', 'модель'), ['teapot', 'torus'], v.mesh, (value) => { this.v.mesh = value; this.rebuild(true); }, 'octree-mesh'));
    }
    controls.append(this.error);
    let picture: HTMLElement;
    if (this.is3d) {
      this.view3d = new ThreeView(t('Nested cubes of the octree and the ray', 'Вложенные кубы октодерева и луч'), ctx.keyboard === 'focus' ? 400 : 460);
      this.view3d.scene.add(this.group, this.dynamic);
      this.view3d.renderer.domElement.addEventListener('click', (e) => this.aim(e));
      picture = this.view3d.element;
    } else {
      this.view2d = new Canvas2D({ world: { minX: -0.16, minY: -0.04, maxX: 1.06, maxY: 1.06 }, yUp: true, label: t('The quadtree, the segments and the ray', 'Квадродерево, отрезки и луч'), height: ctx.keyboard === 'focus' ? 400 : 460 });
      this.view2d.draw = (g, view) => this.draw2d(g, view);
      this.view2d.drag = rayDrag(this.view2d, () => this.ray, (ray) => { this.ray = ray; this.rerecord(Number.MAX_SAFE_INTEGER); });
      picture = this.view2d.element;
    }
    this.ray = { origin: [RAY_2D.origin[0], RAY_2D.origin[1], 0], direction: [RAY_2D.direction[0], RAY_2D.direction[1], 0] };
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget octree-traversal', 'data-widget': 'octree-traversal' },
      el('p', { class: 'widget-lead' }, this.is3d
        ? t('No box is intersected twice: a child\'s parameters are its parent\'s and the middle values tm = (t0 + t1) / 2. Click the model to aim a ray from the eye.',
          'Ни один куб не пересекается дважды: параметры потомка — это параметры родителя и средние tm = (t0 + t1) / 2. Щёлкните по модели, чтобы пустить луч из глаза.')
        : t('The paper\'s algorithm in the plane: a node is its t parameters, its children follow from tm = (t0 + t1) / 2 and the exit table. Drag the red dot or the ring.',
          'Алгоритм статьи на плоскости: узел — это его параметры t, потомки следуют из tm = (t0 + t1) / 2 и таблицы выхода. Тяните красную точку или кольцо.')),
      controls,
      el('div', { class: 'split-view' }, picture, el('div', { class: 'side' }, this.table.element, this.aBits)),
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
        this.octree = new Octree(gridMesh(this.v.mesh as GridMeshName), { maxDepth: this.v.depth, leafSize: 4 });
        const cells = octreeCells(this.octree.data, false);
        this.boxes.clear();
        for (let i = 0; i < cells.count; i++) {
          this.boxes.set(cells.nodes[i], { min: Array.from(cells.boxes.subarray(6 * i, 6 * i + 3)), max: Array.from(cells.boxes.subarray(6 * i + 3, 6 * i + 6)), leaf: cells.leaf[i] === 1, depth: cells.depths[i] });
        }
        this.ray = sceneChanged ? this.defaultRay3() : this.linkRay(this.defaultRay3());
        this.build3d();
      } else {
        this.quad = buildQuadtree(SEGMENTS, { maxDepth: this.v.depth, leafSize: 1 });
        this.quadCells = quadtreeCells(this.quad);
        this.ray = this.linkRay(this.ray);
      }
      this.error.textContent = '';
      this.rerecord(sceneChanged ? 0 : this.cursor.index);
    } catch (error) {
      this.error.textContent = (error as Error).message;
    }
  }

  private linkRay(fallback: Ray): Ray {
    return rayFromLink(this.v, this.is3d, fallback);
  }

  private defaultRay3(): Ray {
    const b = this.octree!.data.bounds;
    const c = [0, 1, 2].map((k) => (b.min[k] + b.max[k]) / 2);
    const size = b.max[0] - b.min[0];
    // From the upper left front, down and to the right: mirrored on y, so a shows a bit.
    const origin: Vec3 = [c[0] - size * 1.1, c[1] + size * 0.5, c[2] + size * 0.9];
    return { origin, direction: [c[0] + size * 0.08 - origin[0], c[1] - size * 0.04 - origin[1], c[2] - size * 0.02 - origin[2]] };
  }

  private rerecord(step: number): void {
    try {
      if (this.is3d) {
        this.events = record<OctreeTraversalEvent, unknown>((trace) => this.octree!.intersectTraced(this.ray, trace)).events;
      } else {
        const ray2: Ray2 = { origin: [this.ray.origin[0], this.ray.origin[1]], direction: [this.ray.direction[0], this.ray.direction[1]] };
        this.events = record<QuadtreeTraversalEvent, unknown>((trace) => traverseQuadtree(this.quad!, ray2, trace)).events;
      }
      this.error.textContent = '';
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  private event(): AnyEvent | null {
    return this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
  }

  private fold(): Fold {
    const f: Fold = { a: 0, node: -1, depth: 0, t0: null, t1: null, tm: new Map(), path: [], leaves: [], entered: [], row: -1, column: -1, next: -1, hit: null, parent: -1, childEntry: NaN };
    const depthOf = new Map<number, number>();
    const parentOf = new Map<number, number>();
    for (const e of this.events.slice(0, this.cursor.index)) {
      f.row = -1; f.column = -1; f.next = -1; f.parent = -1; f.childEntry = NaN;
      switch (e.step) {
        case 'mirror': f.a = e.a; break;
        case 'enter-node':
          f.node = e.node; f.depth = e.depth; f.t0 = e.t0; f.t1 = e.t1; depthOf.set(e.node, e.depth);
          f.entered.push(e.node);
          if (e.leaf) f.leaves.push(e.node);
          break;
        case 'first-node': f.tm.set(e.node, e.tm); f.node = e.node; break;
        case 'exit-table': f.row = e.row; f.column = e.column; f.next = e.next; f.node = e.node; break;
        case 'enter-child':
          f.parent = e.node; f.childEntry = Math.max(...e.t0); parentOf.set(e.childNode, e.node);
          f.node = e.childNode; f.t0 = e.t0; f.t1 = e.t1;
          break;
        case 'exit-node': f.node = e.node; break;
        case 'hit': f.hit = { t: e.t, id: 'segment' in e ? e.segment : e.triangle }; break;
        default: break;
      }
    }
    // The path from the root to the current node, for the nested cubes.
    for (let n = f.node; n >= 0; n = parentOf.get(n) ?? -1) {
      f.path.unshift(n);
      if (n === 0) break;
    }
    return f;
  }

  private show(): void {
    const e = this.event();
    const f = this.fold();
    this.code.show(e?.step ?? null);
    this.stepper.caption(this.caption(e, f));
    const dims = this.is3d ? 3 : 2;
    const names = ['x', 'y', 'z'].slice(0, dims);
    const tm = f.tm.get(f.parent >= 0 ? f.parent : f.node) ?? (e?.step === 'enter-child' && 'tm' in e ? e.tm : null);
    const rows: [string, string | number][] = [
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('current node', 'текущий узел'), f.node >= 0 ? `#${f.node}` : '—'],
      ...names.map((n, k) => [`t${n}0, t${n}1`, f.t0 && f.t1 ? `${fmt(f.t0[k])}, ${fmt(f.t1[k])}` : '—'] as [string, string]),
      ...names.map((n, k) => [`t${n}m`, tm ? fmt(tm[k]) : '—'] as [string, string]),
      ['a', `${f.a.toString(2).padStart(dims, '0')} (${f.a})`],
      [t('parent node', 'родитель'), f.parent >= 0 ? `#${f.parent}` : '—'],
      [t('child entry t', 'вход в потомка t'), Number.isNaN(f.childEntry) ? '—' : fmt(f.childEntry, 6)],
      [t('exit table', 'таблица выхода'), f.row >= 0 ? `[${f.row}][${this.is3d ? EXIT_PLANES[f.column] : names[f.column]}] = ${f.next === (this.is3d ? END : QUAD_END) ? 'End' : f.next}` : '—'],
      [t('hit', 'попадание'), f.hit ? `t = ${fmt(f.hit.t)} (#${f.hit.id})` : '—'],
    ];
    this.state.show(rows);
    this.table.light(f.row, f.column);
    this.showBits(f.a, dims);
    this.view2d?.requestDraw();
    this.update3d(f);
    const [ox, oy, oz] = this.ray.origin, [dx, dy, dz] = this.ray.direction;
    this.ctx.onState?.({ ...this.v, ox, oy, oz, dx, dy, dz, step: this.cursor.index });
  }

  private showBits(a: number, dims: number): void {
    const axes = ['x', 'y', 'z'].slice(0, dims);
    const weights = dims === 3 ? [4, 2, 1] : [2, 1];
    this.aBits.replaceChildren(
      el('header', { class: 'panel-title' }, t('Mirroring bits a', 'Биты отражения a')),
      el('div', { class: 'octree-abits-row' }, ...axes.map((n, k) => {
        const on = (a & weights[k]) !== 0;
        return el('span', { class: `octree-abit${on ? ' on' : ''}`, title: on ? t(`d${n} < 0: ${n} mirrored`, `d${n} < 0: ${n} отражён`) : t(`d${n} ≥ 0`, `d${n} ≥ 0`) },
          el('b', {}, on ? '1' : '0'), el('small', {}, `${n} (${weights[k]})`));
      })),
      el('p', { class: 'octree-exit-note' }, t('A negative direction component is mirrored about the root\'s centre; the real child is c XOR a.', 'Отрицательная компонента направления отражается относительно центра корня; настоящий потомок — c XOR a.')));
  }

  private caption(e: AnyEvent | null, f: Fold): string {
    const dims = this.is3d ? 3 : 2;
    const bin = (c: number) => c.toString(2).padStart(dims, '0');
    const end = this.is3d ? END : QUAD_END;
    if (!e) return t('Press → to mirror the ray into the positive octant and compute the root\'s parameters.', 'Нажмите →, чтобы отразить луч в положительный октант и вычислить параметры корня.');
    switch (e.step) {
      case 'mirror': return e.a
        ? t(`Negative direction components are mirrored: a = ${bin(e.a)}. The table then works as if every component were positive.`, `Отрицательные компоненты направления отражены: a = ${bin(e.a)}. Дальше таблица работает, как будто все компоненты положительны.`)
        : t('Every direction component is positive: no mirroring, a = 0.', 'Все компоненты направления положительны: отражения нет, a = 0.');
      case 'miss-root': return t('max(t0) > min(t1): the ray misses the root.', 'max(t0) > min(t1): луч проходит мимо корня.');
      case 'enter-node': return e.leaf
        ? t(`Enter leaf #${e.node} (depth ${e.depth}), entry t = ${fmt(Math.max(...e.t0))}.`, `Входим в лист #${e.node} (глубина ${e.depth}), вход при t = ${fmt(Math.max(...e.t0))}.`)
        : t(`Enter node #${e.node} (depth ${e.depth}): t0 = (${e.t0.map((x) => fmt(x)).join(', ')}), t1 = (${e.t1.map((x) => fmt(x)).join(', ')}).`, `Входим в узел #${e.node} (глубина ${e.depth}): t0 = (${e.t0.map((x) => fmt(x)).join(', ')}), t1 = (${e.t1.map((x) => fmt(x)).join(', ')}).`);
      case 'skip-node': return t(`Node #${e.node} lies before the ray's start: skip it.`, `Узел #${e.node} лежит до начала луча: пропускаем.`);
      case 'stop': return t(`Node #${e.node} starts at t = ${fmt(e.tEntry)}, beyond the hit t = ${fmt(e.t)}: every later node does too. Stop.`, `Узел #${e.node} начинается при t = ${fmt(e.tEntry)}, дальше попадания t = ${fmt(e.t)}: и все следующие тоже. Стоп.`);
      case 'leaf-test': return 'segments' in e
        ? t(`Leaf #${e.node}: test its ${e.segments.length} segment(s).`, `Лист #${e.node}: проверяем его отрезки (${e.segments.length}).`)
        : t(`Leaf #${e.node}: test its ${e.triangles.length} triangle(s).`, `Лист #${e.node}: проверяем его треугольники (${e.triangles.length}).`);
      case 'mailbox-skip': return t(`Triangle #${e.triangle} was tested in an earlier leaf: skipped by its mailbox.`, `Треугольник #${e.triangle} уже проверен в прежнем листе: пропущен по mailbox.`);
      case 'test-triangle': return e.hit ? t(`Triangle #${e.triangle}: hit at t = ${fmt(e.t)}.`, `Треугольник #${e.triangle}: попадание при t = ${fmt(e.t)}.`) : t(`Triangle #${e.triangle}: no hit.`, `Треугольник #${e.triangle}: мимо.`);
      case 'hit': return t(`The nearest hit so far: t = ${fmt(e.t)}.`, `Ближайшее пока попадание: t = ${fmt(e.t)}.`);
      case 'first-node': {
        const plane = 'entryPlane' in e ? e.entryPlane : e.entry === 'x' ? t('the line x = x0', 'линия x = x0') : t('the line y = y0', 'линия y = y0');
        return t(`first_node: the largest t0 says the ray enters through ${plane}; comparing the middle values with it gives sub-node ${e.child} (${bin(e.child)}), the real child ${e.realChild} = ${e.child} XOR a.`,
          `first_node: наибольшее t0 говорит, что луч входит через ${plane}; сравнение средних значений с ним даёт подузел ${e.child} (${bin(e.child)}), настоящий потомок ${e.realChild} = ${e.child} XOR a.`);
      }
      case 'exit-table': {
        const col = this.is3d ? EXIT_PLANES[e.column] : ['x', 'y'][e.column];
        const next = e.next === end ? 'End' : String(e.next);
        return t(`Sub-node ${e.row} is left through ${col} (its smallest t1): the table's row ${e.row}, column ${col} gives ${next}${e.next === end ? ': after this child the ray leaves the node' : ' as the next sub-node'}.`,
          `Подузел ${e.row} покидается через ${col} (наименьшее t1): строка ${e.row}, столбец ${col} таблицы дают ${next}${e.next === end ? ': после этого потомка луч выходит из узла' : ' как следующий подузел'}.`);
      }
      case 'enter-child': return t(`Descend into sub-node ${e.child} (real child ${e.realChild}, node #${e.childNode}), entered at t = ${fmt(Math.max(...e.t0))}.`,
        `Спускаемся в подузел ${e.child} (настоящий потомок ${e.realChild}, узел #${e.childNode}), вход при t = ${fmt(Math.max(...e.t0))}.`);
      case 'exit-node': return t(`The next sub-node is End: leave node #${e.node} and go back to its parent.`, `Следующий подузел — End: выходим из узла #${e.node} к родителю.`);
    }
    void f;
    return '';
  }

  private draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    if (!this.quad) return;
    const f = this.fold();
    const e = this.event();
    const cellOf = (n: number) => this.quadCells[n];
    for (const n of f.leaves) {
      const c = cellOf(n);
      if (c) fillRect(g, view, c.min[0], c.min[1], c.min[0] + c.size, c.min[1] + c.size, 'rgba(95, 179, 255, 0.12)');
    }
    for (const c of this.quadCells) {
      fillRect(g, view, c.min[0], c.min[1], c.min[0] + c.size, c.min[1] + c.size, null, c.depth === 0 ? '#56627a' : 'rgba(120, 135, 160, 0.55)', c.depth === 0 ? 2 : 1);
    }
    // The path of nested nodes to the current one, the current one brightest.
    f.path.forEach((n, i) => {
      const c = cellOf(n);
      if (!c) return;
      const last = i === f.path.length - 1;
      fillRect(g, view, c.min[0], c.min[1], c.min[0] + c.size, c.min[1] + c.size, last ? 'rgba(255, 180, 84, 0.18)' : null, last ? '#ffb454' : 'rgba(255, 180, 84, 0.45)', last ? 3 : 1.5);
    });
    // Sub-node numbers (real) of the current inner node's children.
    const cur = cellOf(f.node);
    if (cur && !cur.leaf) {
      const h = cur.size / 2;
      for (let c = 0; c < 4; c++) {
        const x = cur.min[0] + (c & 2 ? h : 0) + h / 2, y = cur.min[1] + (c & 1 ? h : 0) + h / 2;
        label(g, view, x, y, `${c}`, 'rgba(255, 203, 107, 0.9)', Math.min(22, Math.max(11, view.scale * h * 0.18)));
      }
    }
    const tested = new Set<number>(e?.step === 'leaf-test' && 'segments' in e ? e.segments : []);
    SEGMENTS.forEach((s, i) => {
      const hit = f.hit?.id === i;
      line(g, view, s.a[0], s.a[1], s.b[0], s.b[1], hit ? '#9be37a' : tested.has(i) ? '#ffcb6b' : '#c9d1dc', hit || tested.has(i) ? 4 : 2);
    });
    // The parameters of the current node on the ray.
    const marks: { t: number; label: string; color: string }[] = [];
    if (f.t0 && f.t1) {
      marks.push({ t: f.t0[0], label: 'tx0', color: '#f07178' }, { t: f.t0[1], label: 'ty0', color: '#5fb3ff' });
      marks.push({ t: f.t1[0], label: 'tx1', color: '#f07178' }, { t: f.t1[1], label: 'ty1', color: '#5fb3ff' });
    }
    const tm = f.tm.get(f.node);
    if (tm) marks.push({ t: tm[0], label: 'txm', color: '#ffcb6b' }, { t: tm[1], label: 'tym', color: '#c792ea' });
    if (f.hit) marks.push({ t: f.hit.t, label: 'hit', color: '#9be37a' });
    const len = Math.hypot(this.ray.direction[0], this.ray.direction[1]) || 1;
    drawRay(g, view, this.ray, 2.2 / len, marks);
    void dot;
  }

  private build3d(): void {
    const view = this.view3d!;
    view.clearGroup(this.group);
    this.group.add(meshObject(gridMesh(this.v.mesh as GridMeshName), 0.45));
    const b = this.octree!.data.bounds;
    this.group.add(boxEdges(b, 0x56627a));
    view.frameBox(new THREE.Vector3(...b.min), new THREE.Vector3(...b.max));
  }

  private update3d(f: Fold): void {
    const view = this.view3d;
    if (!view || !this.octree) return;
    view.clearGroup(this.dynamic);
    for (const n of f.leaves) {
      const b = this.boxes.get(n);
      if (b) this.dynamic.add(voxel(b.min, b.max, 0x5fb3ff, 0.08, false));
    }
    f.path.forEach((n, i) => {
      const b = this.boxes.get(n);
      if (!b) return;
      const last = i === f.path.length - 1;
      if (last) this.dynamic.add(voxel(b.min, b.max, 0xffb454, 0.14, true));
      else this.dynamic.add(boxEdges({ min: b.min as Vec3, max: b.max as Vec3 }, 0x8a6a3a));
    });
    // The current leaf's triangles while they are tested, and the hit.
    const e = this.event();
    const mesh = gridMesh(this.v.mesh as GridMeshName);
    if (e && (e.step === 'leaf-test') && 'triangles' in e && e.triangles.length) this.dynamic.add(trianglesObject(mesh, e.triangles, 0xffcb6b, 0.8));
    if (f.hit) this.dynamic.add(trianglesObject(mesh, [f.hit.id], 0x9be37a, 1));
    const b = this.octree.data.bounds;
    const size = b.max[0] - b.min[0];
    const len = Math.hypot(...this.ray.direction);
    this.dynamic.add(rayLine(this.ray.origin, this.ray.direction, f.hit ? f.hit.t : (size * 3) / len));
    if (f.hit) this.dynamic.add(dot([0, 1, 2].map((k) => this.ray.origin[k] + this.ray.direction[k] * f.hit!.t), size / 90, 0x9be37a));
    view.requestRender();
  }

  private aim(event: MouseEvent): void {
    this.ray = this.view3d!.rayThroughPixel(event);
    this.rerecord(Number.MAX_SAFE_INTEGER);
  }
}

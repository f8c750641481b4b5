/**
 * The kd-tree traversal widget: a ray stepped through the tree by the
 * lecture's three cases, with the stack drawn beside the tree and the source
 * line of traverse.ts lit. 2D: boxes or segments (the lecture's worked example
 * by default), drag the ray's origin or direction handle. 3D: a mesh, the
 * current cell and its split plane; click the model to shoot a ray from the eye.
 */
import * as THREE from 'three';
import traverseSource from '../../core/kdtree/traverse.ts?raw';
import { KD_STRATEGIES, type KdScene2, type KdStrategy, type KdTraversalEvent, type KdTreeAccelerator } from '../../core/kdtree';
import { record } from '../../core/trace';
import type { Ray } from '../../core/types';
import { RAY_LINK_PARAMS, rayAcross, rayFromLink } from '../base/ray-link';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { ThreeView } from '../base/three-view';
import { el, selectField } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { StackPanel } from '../panels/stack-panel';
import { Stepper } from '../panels/stepper';
import { TreeDiagram, type NodeMark } from '../panels/tree-diagram';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { decodeKdTree, depthColor, diagramNodes, type KdViewNode } from './model';
import { buildMesh, buildScene2, mesh, scene2, type MeshName, type Scene2, type Scene2Name } from './scenes';
import { drawPrimitives, drawRay, drawRoot, drawSplits, fillCell, rayDrag } from './draw2d';
import { meshObject, boxEdges } from '../base/three-parts';

const STRATEGIES = KD_STRATEGIES.filter((s) => s !== 'vvh');

export const kdTraversalWidget = defineWidget({
  name: 'kd-traversal',
  title: { en: 'Traversal: three cases and the stack', ru: 'Обход: три случая и стек' },
  has3d: true,
  schema: {
    scene: { kind: 'enum', default: 'lecture', values: ['lecture', 'boxes', 'segments'] },
    mesh: { kind: 'enum', default: 'torus', values: ['torus', 'teapot', 'bunny'] },
    // The lecture's worked example is an object-median tree, so median is the default build.
    strategy: { kind: 'enum', default: 'median', values: STRATEGIES },
    count: { kind: 'int', default: 24, min: 1, max: 400 },
    seed: { kind: 'int', default: 3, min: 0, max: 2 ** 31 - 1 },
    ...RAY_LINK_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new KdTraversalWidget(values, ctx);
  },
});

interface Values {
  scene: string; mesh: string; strategy: string; count: number; seed: number;
  ox: number; oy: number; oz: number; dx: number; dy: number; dz: number; step: number;
}

class KdTraversalWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code = new CodePanel(traverseSource, 'src/core/kdtree/traverse.ts');
  private readonly state = new StatePanel(t('State', 'Состояние'));
  private readonly stack = new StackPanel(t('Stack (top first)', 'Стек (вершина сверху)'), t('empty: ()', 'пуст: ()'));
  private readonly diagram = new TreeDiagram(t('The tree (nodes named by path)', 'Дерево (узлы названы по пути)'));
  private readonly error = el('p', { class: 'field-error', role: 'alert', 'data-testid': 'kd-error' });
  private view2d: Canvas2D | null = null;
  private view3d: ThreeView | null = null;
  private readonly group = new THREE.Group();
  private readonly dynamic = new THREE.Group();
  private scene: Scene2 | null = null;
  private kd2: KdScene2 | null = null;
  private kd3: KdTreeAccelerator | null = null;
  private nodes: KdViewNode[] = [];
  private events: KdTraversalEvent[] = [];
  private ray: Ray;
  private readonly is3d: boolean;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.is3d = ctx.view === '3d';
    const select = (key: 'scene' | 'mesh' | 'strategy', label: string, values: readonly string[]) =>
      selectField(label, values, this.v[key], (value) => { this.v[key] = value; this.rebuild(true); }, `kd-${key}`);
    const controls = el('div', { class: 'operand-row' },
      this.is3d ? select('mesh', t('mesh', 'модель'), ['torus', 'teapot', 'bunny']) : select('scene', t('scene', 'сцена'), ['lecture', 'boxes', 'segments']),
      select('strategy', t('build', 'построение'), STRATEGIES),
      this.error);
    let picture: HTMLElement;
    if (this.is3d) {
      this.view3d = new ThreeView(t('The mesh, the current cell and its split plane', 'Модель, текущая ячейка и её плоскость разбиения'), 440);
      this.view3d.scene.add(this.group, this.dynamic);
      this.view3d.renderer.domElement.addEventListener('click', (e) => this.aim(e));
      picture = this.view3d.element;
    } else {
      this.view2d = new Canvas2D({ world: { minX: -0.1, minY: -0.05, maxX: 1.05, maxY: 1.05 }, yUp: true, label: t('The scene, the splits and the ray', 'Сцена, разбиения и луч'), height: 440 });
      this.view2d.draw = (g, view) => this.draw2d(g, view);
      this.view2d.drag = rayDrag(this.view2d, () => this.ray, (ray) => { this.ray = ray; this.rerecord(Number.MAX_SAFE_INTEGER); });
      picture = this.view2d.element;
    }
    this.ray = { origin: [0, 0, 0], direction: [1, 0, 0] };
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget kd-traversal', 'data-widget': 'kd-traversal' },
      el('p', { class: 'widget-lead' }, this.is3d
        ? t('Click the model to shoot a ray from the eye through that point; drag to orbit.', 'Щёлкните по модели, чтобы пустить луч из глаза через эту точку; тяните — вращение.')
        : t('Drag the red dot (the origin) or the ring (the direction) and the traversal records again.', 'Тяните красную точку (начало луча) или кольцо (направление) — обход запишется заново.')),
      controls,
      el('div', { class: 'split-view' }, picture, el('div', { class: 'side' }, this.stack.element, this.diagram.element)),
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

  /** Builds the tree for the chosen scene and build; keeps the ray from the link unless the scene changed. */
  private rebuild(sceneChanged: boolean): void {
    try {
      if (this.is3d) {
        this.kd3 = buildMesh(this.v.mesh as MeshName, this.v.strategy as KdStrategy);
        this.nodes = decodeKdTree(this.kd3.tree);
        this.ray = sceneChanged ? this.defaultRay3() : this.linkRay(this.defaultRay3());
        this.build3d();
      } else {
        this.scene = scene2(this.v.scene as Scene2Name, this.v.count, this.v.seed, this.v.strategy as KdStrategy);
        // The lecture's example keeps its own options (one box a leaf) but takes the chosen build.
        this.kd2 = buildScene2(this.scene, { ...this.scene.options, strategy: this.v.strategy as KdStrategy });
        this.nodes = decodeKdTree(this.kd2.tree);
        this.ray = sceneChanged ? this.scene.ray : this.linkRay(this.scene.ray);
      }
      this.error.textContent = '';
      this.diagram.setTree(diagramNodes(this.nodes));
      this.rerecord(0);
    } catch (error) {
      this.error.textContent = (error as Error).message;
    }
  }

  private linkRay(fallback: Ray): Ray {
    return rayFromLink(this.v, this.is3d, fallback);
  }

  private defaultRay3(): Ray {
    return rayAcross(this.kd3!.tree.bounds, [-1.1, 0.35, 0.8], [0.05, 0.02, 0]);
  }

  private rerecord(step: number): void {
    try {
      const run = (trace: (e: KdTraversalEvent) => void) => (this.is3d ? this.kd3!.intersectTraced(this.ray, trace) : this.kd2!.intersect(this.ray, trace));
      this.events = record<KdTraversalEvent, unknown>(run).events;
      this.error.textContent = '';
    } catch (error) {
      // A bad ray (say, a zero direction from the link) keeps the last good timeline.
      this.error.textContent = (error as Error).message;
      return;
    }
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  private event(): KdTraversalEvent | null {
    return this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
  }

  private show(): void {
    const e = this.event();
    this.code.show(e?.step ?? null);
    this.stepper.caption(this.caption(e));
    const prev = this.cursor.index >= 2 ? this.events[this.cursor.index - 2] : null;
    const popped = e?.step === 'pop' && prev ? prev.stack[prev.stack.length - 1] ?? null : null;
    this.stack.show((e?.stack ?? []).map((label) => ({ label: label === '' ? 'root' : label })), popped);
    const marks = new Map<number, NodeMark>();
    for (const past of this.events.slice(0, this.cursor.index)) marks.set(past.node, 'visited');
    for (const n of e?.stackNodes ?? []) marks.set(n, 'stack');
    if (e) marks.set(e.node, e.step === 'hit' ? 'hit' : 'current');
    this.diagram.mark(marks);
    const fmt = (x: number) => (Number.isFinite(x) ? x.toFixed(3) : String(x));
    this.state.show([
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('node', 'узел'), e ? e.path || 'root' : '—'],
      ['tNear', e ? fmt(e.tNear) : '—'],
      ['tSplit', e && !Number.isNaN(e.tSplit) ? fmt(e.tSplit) : '—'],
      ['tFar', e ? fmt(e.tFar) : '—'],
      [t('stack', 'стек'), StackPanel.lectureNotation(e?.stack.map((s) => s || 'root') ?? [])],
      [t('best hit t', 'лучшее попадание t'), e && e.hitPrimitive >= 0 ? `${fmt(e.hitT)} (#${e.hitPrimitive})` : '—'],
    ]);
    this.view2d?.requestDraw();
    this.update3d();
    const [ox, oy, oz] = this.ray.origin, [dx, dy, dz] = this.ray.direction;
    this.ctx.onState?.({ ...this.v, ox, oy, oz, dx, dy, dz, step: this.cursor.index });
  }

  private caption(e: KdTraversalEvent | null): string {
    if (!e) return t('Press → to clip the ray to the root cell.', 'Нажмите →, чтобы обрезать луч по корневой ячейке.');
    const node = e.path || 'root';
    const n = this.nodes[e.node];
    const near = n && !n.leaf ? this.nearChild(n) : null;
    switch (e.step) {
      case 'enter': return t(`The ray enters the root cell at tNear = ${e.tNear.toFixed(3)} and leaves it at tFar = ${e.tFar.toFixed(3)}.`, `Луч входит в корневую ячейку при tNear = ${e.tNear.toFixed(3)} и выходит при tFar = ${e.tFar.toFixed(3)}.`);
      case 'push-far': return t(`At ${node}: tNear < tSplit < tFar, the ray crosses the plane inside the cell. Go to the near child ${near?.path}, push the far one: stack ${StackPanel.lectureNotation(e.stack)}.`, `В ${node}: tNear < tSplit < tFar, луч пересекает плоскость внутри ячейки. Идём в ближнего потомка ${near?.path}, дальнего кладём в стек: ${StackPanel.lectureNotation(e.stack)}.`);
      case 'near-only': return t(`At ${node}: tNear < tFar < tSplit, the ray leaves the cell before the plane. Near child ${near?.path} only; the far child is skipped.`, `В ${node}: tNear < tFar < tSplit, луч выходит из ячейки раньше плоскости. Только ближний потомок ${near?.path}; дальний пропускаем.`);
      case 'far-only': return t(`At ${node}: tSplit < tNear, the ray is already past the plane. Far child only.`, `В ${node}: tSplit < tNear, луч уже за плоскостью. Только дальний потомок.`);
      case 'leaf-test': return e.hitPrimitive >= 0 && e.hitT <= e.tFar
        ? t(`Leaf ${node}: ${e.primitives?.length ?? 0} primitive(s) tested; a hit at t = ${e.hitT.toFixed(3)}, inside this cell.`, `Лист ${node}: проверено примитивов: ${e.primitives?.length ?? 0}; попадание при t = ${e.hitT.toFixed(3)} внутри этой ячейки.`)
        : t(`Leaf ${node}: ${e.primitives?.length ?? 0} primitive(s) tested, no hit inside this cell.`, `Лист ${node}: проверено примитивов: ${e.primitives?.length ?? 0}, попаданий в этой ячейке нет.`);
      case 'pop': return t(`Pop ${node} from the stack and continue there, on [${e.tNear.toFixed(3)}, ${e.tFar.toFixed(3)}]. Stack ${StackPanel.lectureNotation(e.stack)}.`, `Снимаем ${node} со стека и продолжаем там, на [${e.tNear.toFixed(3)}, ${e.tFar.toFixed(3)}]. Стек ${StackPanel.lectureNotation(e.stack)}.`);
      case 'hit': return t(`The hit lies in the current cell, so nothing on the stack can be nearer: stop. t = ${e.hitT.toFixed(3)}, primitive ${e.hitPrimitive}.`, `Попадание лежит в текущей ячейке, ничто в стеке не может быть ближе: стоп. t = ${e.hitT.toFixed(3)}, примитив ${e.hitPrimitive}.`);
      case 'miss': return t('The stack is empty: the ray hits nothing.', 'Стек пуст: луч ни во что не попал.');
    }
  }

  private nearChild(n: KdViewNode): KdViewNode | undefined {
    const children = this.nodes.filter((c) => c && c.parent === n.index);
    const positive = 1 / this.ray.direction[n.axis] > 0;
    return children.find((c) => c.path.endsWith(positive ? 'A' : 'B'));
  }

  private draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    if (!this.scene || this.nodes.length === 0) return;
    const e = this.event();
    drawRoot(g, view, this.nodes[0]);
    const visited = new Set(this.events.slice(0, this.cursor.index).map((x) => x.node));
    for (const id of visited) if (this.nodes[id]?.leaf) fillCell(g, view, this.nodes[id], 'rgba(95, 179, 255, 0.10)');
    for (const id of e?.stackNodes ?? []) fillCell(g, view, this.nodes[id], 'rgba(255, 180, 84, 0.10)', 'rgba(255, 180, 84, 0.6)');
    if (e) fillCell(g, view, this.nodes[e.node], 'rgba(255, 180, 84, 0.22)', '#ffb454');
    drawSplits(g, view, this.nodes, undefined, 0.35);
    drawSplits(g, view, this.nodes, visited, 1);
    const tested = new Set<number>(e?.step === 'leaf-test' ? e.primitives ?? [] : []);
    drawPrimitives(g, view, this.scene, tested, e && (e.step === 'hit' || e.step === 'leaf-test') ? e.hitPrimitive : -1);
    const marks = e ? [
      { t: e.tNear, label: 'tNear', color: '#89ddff' },
      { t: e.tSplit, label: 'tSplit', color: '#ffb454' },
      { t: e.tFar, label: 'tFar', color: '#c792ea' },
    ] : [];
    const len = Math.hypot(this.ray.direction[0], this.ray.direction[1]) || 1;
    drawRay(g, view, this.ray, 3 / len, marks);
  }

  private build3d(): void {
    const view = this.view3d!;
    view.clearGroup(this.group);
    const m = mesh(this.v.mesh as MeshName);
    this.group.add(meshObject(m));
    const b = this.kd3!.tree.bounds;
    this.group.add(boxEdges(b, 0x56627a));
    view.frameBox(new THREE.Vector3(...b.min), new THREE.Vector3(...b.max));
  }

  private update3d(): void {
    const view = this.view3d;
    if (!view || !this.kd3) return;
    view.clearGroup(this.dynamic);
    const e = this.event();
    const far = Math.max(...[0, 1, 2].map((k) => this.kd3!.tree.bounds.max[k] - this.kd3!.tree.bounds.min[k])) * 4;
    const len = Math.hypot(...this.ray.direction);
    const end = e && e.hitPrimitive >= 0 && e.step === 'hit' ? e.hitT : far / len;
    const o = new THREE.Vector3(...this.ray.origin), d = new THREE.Vector3(...this.ray.direction);
    this.dynamic.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints([o, o.clone().addScaledVector(d, end)]), new THREE.LineBasicMaterial({ color: 0xff6b6b })));
    if (e) {
      const node = this.nodes[e.node];
      this.dynamic.add(boxEdges(node.cell, 0xffb454));
      for (const id of e.stackNodes) this.dynamic.add(boxEdges(this.nodes[id].cell, 0x8a6a3a));
      if (!node.leaf) this.dynamic.add(splitQuad(node));
      if (e.hitPrimitive >= 0) {
        const p = o.clone().addScaledVector(d, e.hitT);
        const dot = new THREE.Mesh(new THREE.SphereGeometry(far / 300, 12, 8), new THREE.MeshBasicMaterial({ color: 0x9be37a }));
        dot.position.copy(p);
        this.dynamic.add(dot);
      }
    }
    view.requestRender();
  }

  /** Shoots a ray from the camera through the clicked pixel (a click, not the end of an orbit drag). */
  private aim(event: MouseEvent): void {
    this.ray = this.view3d!.rayThroughPixel(event);
    this.rerecord(Number.MAX_SAFE_INTEGER);
  }
}

/** The split plane of an inner node as a translucent quad filling its cell. */
function splitQuad(node: KdViewNode): THREE.Mesh {
  const { min, max } = node.cell;
  const size = [max[0] - min[0], max[1] - min[1], max[2] - min[2]];
  const centre = [0, 1, 2].map((k) => (min[k] + max[k]) / 2);
  centre[node.axis] = node.split;
  const dims = [0, 1, 2].filter((k) => k !== node.axis);
  const geometry = new THREE.PlaneGeometry(size[dims[0]], size[dims[1]]);
  // PlaneGeometry lies in XY: turn it so that its normal is the split axis.
  if (node.axis === 0) geometry.rotateY(Math.PI / 2);
  if (node.axis === 1) geometry.rotateX(Math.PI / 2);
  const quad = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: depthColor(node.depth), transparent: true, opacity: 0.28, side: THREE.DoubleSide, depthWrite: false }));
  quad.position.set(centre[0], centre[1], centre[2]);
  return quad;
}

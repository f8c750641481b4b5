/**
 * The BVH traversal widget: the same tree walked two ways. 'stack': ordered
 * by entry distance, the far child pushed (Kay & Kajiya 1986). 'skip': no stack
 * at all, strictly left to right through the depth-first node array, following
 * a node's skip link on a miss (Smits 1998). 'both' (the default): the two
 * walks side by side on the same tree and the same ray, one stepper driving
 * both recordings in lockstep (step k shows event min(k, length) of each, the
 * shorter one resting on its 'done'), each with its own picture, code, state,
 * and the stack under the stack walk; the node strip and the tree mark where
 * each walk is. 2D: walls and their nested boxes; 3D: a mesh with its boxes.
 */
import * as THREE from 'three';
import stackSource from '../../core/bvh/traverseStack.ts?raw';
import skipSource from '../../core/bvh/traverseSkip.ts?raw';
import { traverseBvhSkip, traverseBvhStack, type BVH, type BvhBuilder, type BvhSkipEvent, type BvhStackEvent } from '../../core/bvh';
import { record } from '../../core/trace';
import type { Ray } from '../../core/types';
import { RAY_LINK_PARAMS, rayAcross, rayFromLink } from '../base/ray-link';
import { Cursor } from '../base/cursor';
import { Canvas2D, type WorldRect } from '../base/canvas2d';
import { ThreeView } from '../base/three-view';
import { drawRay, rayDrag } from '../base/ray2d';
import { el, selectField } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { StackPanel } from '../panels/stack-panel';
import { Stepper } from '../panels/stepper';
import { TreeDiagram, type NodeMark } from '../panels/tree-diagram';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { decodeBvh, depthColor, diagramNodes, type BvhViewNode } from './model';
import { NodeStrip } from './strip';
import { meshBvh, mesh, wallScene, type MeshName, type WallScene } from './scenes';
import { comparisonLine, eventCaption, fmt, trackState, type TrackKind, type TrackState, type TraversalEvent } from './tracks';
import { boxEdges, meshObject } from '../base/three-parts';

const MODES = ['both', 'stack', 'skip'];
/** The colour of each walk in the dual layout (the skip walk keeps the single mode's orange). */
const COLOR: Record<TrackKind, { css: string; fill: string; hex: number }> = {
  skip: { css: '#ffb454', fill: 'rgba(255, 180, 84, 0.22)', hex: 0xffb454 },
  stack: { css: '#5fb3ff', fill: 'rgba(95, 179, 255, 0.22)', hex: 0x5fb3ff },
};

export const bvhTraversalWidget = defineWidget({
  name: 'bvh-traversal',
  title: { en: 'Traversal: with a stack, or by skip links', ru: 'Обход: со стеком или по skip-ссылкам' },
  has3d: true,
  schema: {
    mode: { kind: 'enum', default: 'both', values: MODES },
    builder: { kind: 'enum', default: 'binned', values: ['median', 'binned', 'sweep', 'lbvh'] },
    count: { kind: 'int', default: 14, min: 1, max: 300 },
    seed: { kind: 'int', default: 4, min: 0, max: 2 ** 31 - 1 },
    mesh: { kind: 'enum', default: 'bunny', values: ['torus', 'teapot', 'bunny'] },
    depth: { kind: 'int', default: 3, min: 0, max: 30 },
    ...RAY_LINK_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new BvhTraversalWidget(values, ctx);
  },
});

interface Values {
  mode: string; builder: string; count: number; seed: number; mesh: string; depth: number;
  ox: number; oy: number; oz: number; dx: number; dy: number; dz: number; step: number;
}

/** One walk on screen: its recording, its code, its state, its picture (2D) and its caption (dual). */
interface Track {
  kind: TrackKind;
  events: TraversalEvent[];
  code: CodePanel;
  state: StatePanel;
  stack: StackPanel | null;
  view: Canvas2D | null;
  caption: HTMLElement | null;
  status: HTMLElement | null;
}

class BvhTraversalWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly strip = new NodeStrip(t('The node array, depth first, with skip links', 'Массив узлов в глубину со skip-ссылками'));
  private readonly diagram = new TreeDiagram(t('The tree (skip links dashed)', 'Дерево (skip-ссылки пунктиром)'));
  private readonly error = el('p', { class: 'field-error', role: 'alert' });
  private readonly lead = el('p', { class: 'widget-lead' });
  private readonly body = el('div', { class: 'bvh-body' });
  private view3d: ThreeView | null = null;
  private readonly group = new THREE.Group();
  private readonly dynamic = new THREE.Group();
  private scene: WallScene | null = null;
  private bvh: BVH | null = null;
  private nodes: BvhViewNode[] = [];
  private tracks: Track[] = [];
  private ray: Ray = { origin: [0, 0, 0], direction: [1, 0, 0] };
  private readonly is3d: boolean;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.is3d = ctx.view === '3d';
    const select = (key: 'mode' | 'builder' | 'mesh', label: string, values: string[]) =>
      selectField(label, values, this.v[key], (value) => {
        this.v[key] = value;
        if (key === 'mode') { this.layout(); this.rerecord(0); }
        else this.rebuild(key === 'mesh');
      }, `bvh-${key}`);
    const controls = el('div', { class: 'operand-row' },
      select('mode', t('traversal', 'обход'), MODES),
      select('builder', t('build', 'построение'), ['median', 'binned', 'sweep', 'lbvh']),
      this.is3d ? select('mesh', t('mesh', 'модель'), ['torus', 'teapot', 'bunny']) : null,
      this.is3d ? this.depthSlider() : null,
      this.error);
    if (this.is3d) {
      this.view3d = new ThreeView(t('The mesh, its boxes and the ray', 'Модель, её боксы и луч'), 440);
      this.view3d.scene.add(this.group, this.dynamic);
      this.view3d.renderer.domElement.addEventListener('click', (e) => this.aim(e));
    }
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget bvh-traversal', 'data-widget': 'bvh-traversal' }, this.lead, controls, this.body);
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.layout();
    this.cursor.onChange(() => this.show());
    this.rebuild(false);
    this.cursor.seek(v.step);
  }

  private get dual(): boolean {
    return this.v.mode === 'both';
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    for (const track of this.tracks) track.view?.dispose();
    this.view3d?.dispose();
  }

  /** Builds the page for the mode: one walk (picture, tree, strip, stepper, code, state) or two side by side. */
  private layout(): void {
    for (const track of this.tracks) track.view?.dispose();
    const kinds: TrackKind[] = this.dual ? ['skip', 'stack'] : [this.v.mode as TrackKind];
    const old = new Map(this.tracks.map((x) => [x.kind, x.events]));
    this.tracks = kinds.map((kind) => this.track(kind, old.get(kind) ?? []));
    this.lead.textContent = this.is3d
      ? (this.dual ? t('Both walks in step, the skip-link walk\'s box orange, the stack walk\'s blue. ', 'Оба обхода в ногу: бокс обхода по skip-ссылкам оранжевый, обхода со стеком — синий. ') : '')
        + t('Click the model to shoot a ray from the eye; the depth slider shows the boxes down to that level.', 'Щёлкните по модели, чтобы пустить луч из глаза; ползунок глубины показывает боксы до этого уровня.')
      : this.dual
        ? t('The same tree, the same ray, both walks in step: each → is one event of each. Drag the red dot (origin) or the ring (direction) in either picture.', 'Одно дерево, один луч, оба обхода в ногу: каждое → — одно событие каждого. Тяните красную точку (начало) или кольцо (направление) на любой картинке.')
        : t('Drag the red dot (origin) or the ring (direction). Switch between the stack and the skip links: the hits are the same.', 'Тяните красную точку (начало) или кольцо (направление). Переключайте стек и skip-ссылки: попадания одни и те же.');
    this.strip.setLegend(this.dual ? el('span', {},
      el('span', { class: 'bvh-key skip' }, t('▲ skip-link walk', '▲ обход по skip-ссылкам')),
      el('span', { class: 'bvh-key stack' }, t('▲ stack walk', '▲ обход со стеком')),
      el('span', { class: 'bvh-key-note' }, t('bars: boxes tested (solid: hit, hollow: miss)', 'полоски: проверенные боксы (сплошная — задет, контур — мимо)'))) : null);
    if (this.nodes.length) this.setStructure();
    this.body.replaceChildren(...(this.dual ? this.dualLayout() : this.singleLayout()));
  }

  private track(kind: TrackKind, events: TraversalEvent[]): Track {
    const code = kind === 'stack' ? new CodePanel(stackSource, 'src/core/bvh/traverseStack.ts') : new CodePanel(skipSource, 'src/core/bvh/traverseSkip.ts');
    const state = new StatePanel(this.dual ? (kind === 'stack' ? t('State of the stack walk', 'Состояние обхода со стеком') : t('State of the skip-link walk', 'Состояние обхода по skip-ссылкам')) : t('State', 'Состояние'));
    const stack = kind === 'stack' ? new StackPanel(t('Stack (top first)', 'Стек (вершина сверху)'), t('empty', 'пуст')) : null;
    let view: Canvas2D | null = null;
    if (!this.is3d) {
      view = new Canvas2D({
        world: this.nodes.length ? this.world() : { minX: -0.1, minY: -0.05, maxX: 1.05, maxY: 1.05 }, yUp: true, height: this.dual ? 290 : 440,
        label: kind === 'stack' ? t('Walls, nested boxes and the ray: the stack walk', 'Стены, вложенные боксы и луч: обход со стеком') : t('Walls, nested boxes and the ray: the skip-link walk', 'Стены, вложенные боксы и луч: обход по skip-ссылкам'),
      });
      const v = view;
      v.draw = (g) => this.draw2d(g, v, this.tracks.find((x) => x.view === v));
      v.drag = rayDrag(v, () => this.ray, (ray) => { this.ray = ray; this.rerecord(Number.MAX_SAFE_INTEGER); });
    }
    const dual = this.dual;
    return {
      kind, events, code, state, stack, view,
      caption: dual ? el('p', { class: 'bvh-caption', 'data-testid': `bvh-caption-${kind}` }) : null,
      status: dual ? el('span', { class: 'bvh-status' }) : null,
    };
  }

  private singleLayout(): HTMLElement[] {
    const [track] = this.tracks;
    const picture = this.is3d ? this.view3d!.element : track.view!.element;
    const side = el('div', { class: 'side' }, track.stack?.element ?? null, this.diagram.element);
    return [
      el('div', { class: 'split-view' }, picture, side),
      this.strip.element,
      this.stepper.element,
      el('div', { class: 'panels' }, track.code.element, track.state.element),
    ];
  }

  private dualLayout(): HTMLElement[] {
    const column = (track: Track) => el('div', { class: `bvh-col bvh-col-${track.kind}`, 'data-testid': `bvh-col-${track.kind}` },
      el('h3', { class: 'bvh-col-title' },
        el('span', {}, track.kind === 'stack' ? t('With a stack: the nearer child first', 'Со стеком: сначала ближний потомок') : t('No stack: along the array by skip links', 'Без стека: по массиву и skip-ссылкам')),
        track.status),
      el('div', { class: this.is3d ? 'bvh-col-body code-only' : 'bvh-col-body' }, track.view?.element ?? null, track.code.element),
      track.caption);
    const bottom = (track: Track) => el('div', { class: `bvh-col-bottom bvh-col-${track.kind}`, 'data-testid': `bvh-state-${track.kind}` }, track.state.element, track.stack?.element ?? null);
    return [
      ...(this.is3d ? [this.view3d!.element] : []),
      el('div', { class: 'bvh-duo' }, ...this.tracks.map(column)),
      this.stepper.element,
      el('div', { class: 'bvh-duo-mid' }, this.strip.element, this.diagram.element),
      el('div', { class: 'bvh-duo' }, ...this.tracks.map(bottom)),
    ];
  }

  private depthSlider(): HTMLElement {
    const input = el('input', { type: 'range', min: 0, max: 12, value: this.v.depth, 'aria-label': t('box depth', 'глубина боксов') });
    const label = el('span', {}, `${t('boxes to depth', 'боксы до глубины')} ${this.v.depth}`);
    input.addEventListener('input', () => { this.v.depth = Number(input.value); label.textContent = `${t('boxes to depth', 'боксы до глубины')} ${this.v.depth}`; this.build3d(); this.show(); });
    return el('label', { class: 'operand' }, label, input);
  }

  private rebuild(sceneChanged: boolean): void {
    try {
      if (this.is3d) {
        this.bvh = meshBvh(this.v.mesh as MeshName, this.v.builder as BvhBuilder);
        this.nodes = decodeBvh(this.bvh.nodes);
        this.ray = sceneChanged ? this.defaultRay3() : this.linkRay(this.defaultRay3());
      } else {
        this.scene = wallScene(this.v.count, this.v.seed, this.v.builder as BvhBuilder);
        this.bvh = this.scene.bvh;
        this.nodes = decodeBvh(this.bvh.nodes);
        // Side by side, the default ray is one where the two walks do different work (the stack culls, the skip links
        // walk the far side first); alone, the lessons' ray.
        this.ray = this.linkRay(this.dual ? { origin: [-0.05, 0.9, 0], direction: [1, -0.6, 0] } : { origin: [-0.05, 0.18, 0], direction: [1, 0.55, 0] });
      }
      this.setStructure();
      this.error.textContent = '';
      if (this.is3d) this.build3d();
      this.rerecord(0);
    } catch (error) {
      this.error.textContent = (error as Error).message;
    }
  }

  /** The tree diagram and the node strip of the current BVH (the strip with both walks' marks in the dual mode). */
  private setStructure(): void {
    this.diagram.setTree(diagramNodes(this.nodes), this.nodes.map((n) => [n.index, n.skip] as [number, number]).filter(([, s]) => s < this.nodes.length));
    this.strip.setNodes(this.nodes.length <= 400 ? this.nodes : [], this.dual);
    this.strip.element.hidden = this.nodes.length > 400;
    if (!this.is3d) for (const track of this.tracks) track.view?.setWorld(this.world());
  }

  /** The 2D view's world: the root box and the ray's origin, with a margin (a tighter picture than the unit square). */
  private world(): WorldRect {
    const box = this.nodes[0].box, [ox, oy] = this.ray.origin, m = 0.05;
    return { minX: Math.min(box.min[0], ox) - m, minY: Math.min(box.min[1], oy) - m, maxX: Math.max(box.max[0], ox) + m, maxY: Math.max(box.max[1], oy) + m };
  }

  private linkRay(fallback: Ray): Ray {
    return rayFromLink(this.v, this.is3d, fallback);
  }

  private defaultRay3(): Ray {
    return rayAcross(this.nodes[0].box, [-1.2, 0.3, 0.9]);
  }

  private rerecord(step: number): void {
    try {
      const bvh = this.bvh!;
      for (const track of this.tracks) {
        track.events = track.kind === 'stack'
          ? record<BvhStackEvent, unknown>((trace) => traverseBvhStack(bvh, this.ray, false, trace)).events
          : record<BvhSkipEvent, unknown>((trace) => traverseBvhSkip(bvh, this.ray, false, trace)).events;
      }
      this.error.textContent = '';
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.cursor.reset(Math.max(0, ...this.tracks.map((x) => x.events.length)), step);
    this.show();
  }

  private states(): TrackState[] {
    return this.tracks.map((track) => trackState(track.events, this.cursor.index));
  }

  private show(): void {
    const states = this.states();
    this.tracks.forEach((track, i) => this.showTrack(track, states[i]));
    if (this.dual) {
      const [skip, stack] = states;
      this.markDual(skip, stack);
      this.stepper.caption(comparisonLine(skip, stack, this.is3d));
    } else {
      const [s] = states;
      this.markSingle(s);
      this.stepper.caption(eventCaption(s.event, this.nodes.length, this.is3d));
    }
    for (const track of this.tracks) track.view?.requestDraw();
    this.update3d(states);
    const [ox, oy, oz] = this.ray.origin, [dx, dy, dz] = this.ray.direction;
    this.ctx.onState?.({ ...this.v, ox, oy, oz, dx, dy, dz, step: this.cursor.index });
  }

  private showTrack(track: Track, s: TrackState): void {
    const e = s.event;
    track.code.show(e?.step ?? null);
    track.stack?.show(s.stack.map((n) => ({ label: String(n), detail: s.stackT.has(n) ? `t = ${fmt(s.stackT.get(n)!)}` : undefined })), s.popped === null ? null : String(s.popped));
    track.state.show([
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('node', 'узел'), s.current >= 0 ? s.current : '—'],
      ...(e?.step === 'box-hit' || e?.step === 'box-miss' ? [[t('next node', 'следующий узел'), e.next === this.nodes.length ? t('end', 'конец') : e.next] as [string, string | number]] : []),
      ...(e?.step === 'visit' ? [[t('entry t left / right', 'вход t слева / справа'), `${fmt(e.tLeft)} / ${fmt(e.tRight)}`] as [string, string]] : []),
      [t('nodes visited', 'посещено узлов'), s.entered.size],
      [t('boxes tested', 'проверено боксов'), s.boxTests],
      [t('triangles tested', 'проверено треугольников'), s.triangleTests],
      [t('closest hit', 'ближайшее попадание'), s.best ? `t = ${s.best.t.toFixed(3)} (#${s.best.triangle})` : '—'],
    ]);
    if (track.caption) track.caption.textContent = eventCaption(e, this.nodes.length, this.is3d);
    if (track.status) {
      track.status.textContent = s.done && s.index < this.cursor.index
        ? t(`done at step ${s.length}`, `закончил на шаге ${s.length}`)
        : t(`event ${s.index} / ${s.length}`, `событие ${s.index} / ${s.length}`);
      track.status.classList.toggle('done', s.done);
    }
  }

  private markSingle(s: TrackState): void {
    const visited = new Set([...s.entered, ...s.tested.keys()]);
    const marks = new Map<number, NodeMark>();
    for (const n of visited) marks.set(n, s.tested.get(n) === false || s.culled.has(n) ? 'culled' : 'visited');
    for (const n of s.stack) marks.set(n, 'stack');
    if (s.current >= 0) marks.set(s.current, s.event?.step === 'hit' ? 'hit' : 'current');
    this.diagram.mark(marks);
    this.strip.mark(s.current, visited, s.followed);
  }

  /** Dual marks: the skip walk's node lit orange, the stack walk's blue, the stack's entries ringed blue. */
  private markDual(skip: TrackState, stack: TrackState): void {
    const marks = new Map<number, NodeMark>();
    if (skip.current >= 0) marks.set(skip.current, 'current');
    this.diagram.mark(marks);
    const node = (n: number) => this.diagram.element.querySelector(`[data-node="${n}"]`);
    for (const n of stack.stack) node(n)?.classList.add('bvh-on-stack');
    if (stack.current >= 0) node(stack.current)?.classList.add('bvh-stack-at');
    for (const path of this.diagram.element.querySelectorAll('.tree-links path')) path.classList.toggle('bvh-followed', Number(path.getAttribute('data-from')) === skip.followed);
    this.strip.markDual(skip, stack, skip.followed);
  }

  private draw2d(g: CanvasRenderingContext2D, view: Canvas2D, track: Track | undefined): void {
    if (!this.scene || !track) return;
    const s = trackState(track.events, this.cursor.index);
    const color = this.dual ? COLOR[track.kind] : COLOR.skip;
    const onStack = new Set(s.stack);
    for (const n of this.nodes) {
      const [ax, ay] = view.toScreen(n.box.min[0], n.box.min[1]), [bx, by] = view.toScreen(n.box.max[0], n.box.max[1]);
      const pad = Math.max(0, 4 - n.depth) * 1.5;
      const current = n.index === s.current;
      const tested = s.tested.get(n.index);
      const missed = tested === false || s.culled.has(n.index);
      if (current) { g.fillStyle = color.fill; g.fillRect(ax - pad, by - pad, bx - ax + 2 * pad, ay - by + 2 * pad); }
      g.strokeStyle = current ? color.css : onStack.has(n.index) ? COLOR.stack.css : depthColor(n.depth);
      g.globalAlpha = current ? 1 : onStack.has(n.index) ? 0.95 : missed ? 0.35 : tested || s.entered.has(n.index) ? 0.9 : 0.3;
      g.lineWidth = current ? 3 : onStack.has(n.index) ? 2 : 1.5;
      if (missed || onStack.has(n.index)) g.setLineDash(onStack.has(n.index) ? [7, 4] : [4, 4]);
      g.strokeRect(ax - pad, by - pad, bx - ax + 2 * pad, ay - by + 2 * pad);
      g.setLineDash([]);
      g.globalAlpha = 1;
    }
    const tested = new Set([...s.trianglesTested].map((tri) => tri >> 1));
    this.scene.walls.forEach((w, i) => {
      const [ax, ay] = view.toScreen(w.a[0], w.a[1]), [bx, by] = view.toScreen(w.b[0], w.b[1]);
      const best = s.best !== null && s.best.triangle >> 1 === i;
      g.strokeStyle = best ? '#9be37a' : tested.has(i) ? '#ffcb6b' : '#c9d1dc';
      g.lineWidth = best ? 4 : 2.5;
      g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
    });
    const len = Math.hypot(this.ray.direction[0], this.ray.direction[1]) || 1;
    drawRay(g, view, this.ray, 3 / len, s.best ? [{ t: s.best.t, label: t('hit', 'попадание'), color: '#9be37a' }] : []);
  }

  private build3d(): void {
    const view = this.view3d;
    if (!view || !this.bvh) return;
    view.clearGroup(this.group);
    this.group.add(meshObject(mesh(this.v.mesh as MeshName), 0.6));
    for (const n of this.nodes) if (n.depth <= this.v.depth) {
      const box = boxEdges(n.box, new THREE.Color(depthColor(n.depth)).getHex());
      (box.material as THREE.LineBasicMaterial).transparent = true;
      (box.material as THREE.LineBasicMaterial).opacity = 0.35;
      this.group.add(box);
    }
    const root = this.nodes[0].box;
    view.frameBox(new THREE.Vector3(...root.min), new THREE.Vector3(...root.max));
  }

  private update3d(states: TrackState[]): void {
    const view = this.view3d;
    if (!view || !this.bvh) return;
    view.clearGroup(this.dynamic);
    const root = this.nodes[0].box;
    const far = Math.max(...[0, 1, 2].map((k) => root.max[k] - root.min[k])) * 4;
    const bests = states.map((s) => s.best).filter((b) => b !== null);
    const nearest = bests.length ? Math.min(...bests.map((b) => b.t)) : null;
    const len = Math.hypot(...this.ray.direction);
    const o = new THREE.Vector3(...this.ray.origin), d = new THREE.Vector3(...this.ray.direction);
    this.dynamic.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints([o, o.clone().addScaledVector(d, nearest ?? far / len)]), new THREE.LineBasicMaterial({ color: 0xff6b6b })));
    states.forEach((s, i) => {
      const kind = this.tracks[i].kind;
      // The boxes this walk has gone into so far: the ray's path down the tree.
      for (const n of s.entered) {
        if (n === s.current) continue;
        const edges = boxEdges(this.nodes[n].box, this.dual ? COLOR[kind].hex : 0xffcb6b);
        (edges.material as THREE.LineBasicMaterial).transparent = true;
        (edges.material as THREE.LineBasicMaterial).opacity = 0.9;
        this.dynamic.add(edges);
      }
      if (s.current >= 0) {
        const box = this.nodes[s.current].box;
        this.dynamic.add(boxEdges(box, this.dual ? COLOR[kind].hex : 0xffffff));
        if (this.dual) {
          // A translucent fill: the walks' colours are also two of the depth colours, so the edges alone do not stand out.
          const size = [0, 1, 2].map((k) => Math.max(box.max[k] - box.min[k], 1e-6)) as [number, number, number];
          const fill = new THREE.Mesh(new THREE.BoxGeometry(...size), new THREE.MeshBasicMaterial({ color: COLOR[kind].hex, transparent: true, opacity: 0.28, depthWrite: false }));
          fill.position.set(...([0, 1, 2].map((k) => (box.min[k] + box.max[k]) / 2) as [number, number, number]));
          this.dynamic.add(fill);
        }
      }
      if (s.best) {
        const dot = new THREE.Mesh(new THREE.SphereGeometry(far / (this.dual && kind === 'stack' ? 220 : 300), 12, 8), new THREE.MeshBasicMaterial({ color: this.dual ? COLOR[kind].hex : 0x9be37a, wireframe: this.dual && kind === 'stack' }));
        dot.position.copy(o.clone().addScaledVector(d, s.best.t));
        this.dynamic.add(dot);
      }
    });
    view.requestRender();
  }

  private aim(event: MouseEvent): void {
    this.ray = this.view3d!.rayThroughPixel(event);
    this.rerecord(Number.MAX_SAFE_INTEGER);
  }
}

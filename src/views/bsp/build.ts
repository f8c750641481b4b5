/**
 * The BSP build widget: the construction stepped as the lecture's slides step
 * it. The splitter is lit and its line drawn across its region; every other
 * polygon of the node is classified front / back / coplanar / spanning in
 * colour; a spanning one is cut and both pieces shown; the tree grows beside
 * the plan. 3D: the room's polygons built the same way, the splitter's plane
 * a translucent quad.
 */
import buildText from '../../core/bsp/build.ts?raw';
import { bspBuildSource, type BspBuildEvent } from '../../core/bsp';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { lazy3d, type Lazy3d } from '../base/lazy-3d';
import { choiceName } from '../base/choices';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { kindsOfSteps } from '../kit/events';
import { EXERCISE_PARAMS, Exercise, type ExerciseValues, type Question } from '../kit/exercise';
import { Stepper } from '../panels/stepper';
import { TreeDiagram, type DiagramNode, type NodeMark } from '../panels/tree-diagram';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import {
  BSP_2D_SCENES, BSP_SPLITTERS, SIDE_COLOURS, SPLITTER_COLOUR, WORLD2, buildRecorded, drawChord, drawNormal, drawSegment,
  fillPolygon, legend, nodePath, scene2d, scene3d, type BspSplitter, type BuiltBsp,
} from './common';
import type { BuildRoom3d, Fragment3d } from './build3d';

export const bspBuildWidget = defineWidget({
  name: 'bsp-build',
  title: { en: 'Building the BSP: splitter, sides, cuts, the tree', ru: 'Построение BSP: разбивающий полигон, стороны, разрезы, дерево' },
  has3d: true,
  schema: {
    scene: { kind: 'enum', default: 'floor', values: BSP_2D_SCENES },
    splitter: { kind: 'enum', default: 'first', values: BSP_SPLITTERS },
    seed: { kind: 'int', default: 1, min: 0, max: 2 ** 31 - 1 },
    count: { kind: 'int', default: 16, min: 2, max: 200 },
    ...EXERCISE_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new BspBuildWidget(values, ctx);
  },
});

interface Values extends ExerciseValues { scene: string; splitter: string; seed: number; count: number; step: number }

type NodeStatus = 'pending' | 'current' | 'built' | 'empty';

/** The build as it stands after the first `index` events (replayed from the start: the timelines are short). */
interface BuildState {
  alive: Set<number>;
  /** Fragment -> the node that keeps it (once its node is made). */
  placed: Map<number, number>;
  status: Map<number, NodeStatus>;
  current: number;
  list: number[];
  splitter: number;
  sides: Map<number, string>;
  /** The pieces of the last cut, if the current event is a split. */
  pieces: [number, number] | null;
  splits: number;
}

function replay(built: BuiltBsp, index: number): BuildState {
  const n = built.scene.polygons.length;
  const alive = new Set<number>(Array.from({ length: n }, (_, i) => i));
  const state: BuildState = {
    alive, placed: new Map(), status: new Map([[0, n > 0 ? 'pending' : 'empty']]), current: n > 0 ? 0 : -1,
    list: [...alive], splitter: -1, sides: new Map(), pieces: null, splits: 0,
  };
  for (let i = 0; i < index; i++) {
    const e = built.events[i];
    state.pieces = null;
    switch (e.step) {
      case 'recurse-front': case 'recurse-back':
        state.current = e.node; state.list = e.polygons.slice(); state.splitter = -1; state.sides = new Map();
        break;
      case 'choose-splitter':
        state.current = e.node; state.splitter = e.polygon; state.sides = new Map([[e.polygon, 'splitter']]);
        state.status.set(e.node, 'current');
        break;
      case 'classify':
        state.sides.set(e.polygon, e.side);
        break;
      case 'split':
        alive.delete(e.polygon); alive.add(e.front); alive.add(e.back);
        state.sides.set(e.front, 'front'); state.sides.set(e.back, 'back');
        state.list = state.list.flatMap((f) => (f === e.polygon ? [e.front, e.back] : [f]));
        state.pieces = [e.front, e.back];
        state.splits++;
        break;
      case 'make-node':
        for (const f of e.coplanar) state.placed.set(f, e.node);
        state.status.set(e.node, 'built');
        if (e.front !== -1) {
          state.status.set(e.front, e.frontCount > 0 ? 'pending' : 'empty');
          state.status.set(e.back, e.backCount > 0 ? 'pending' : 'empty');
        }
        break;
    }
  }
  return state;
}

class BspBuildWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code = new CodePanel(buildText, bspBuildSource);
  private readonly state = new StatePanel(t('State', 'Состояние'));
  private readonly diagram = new TreeDiagram(t('The tree (nodes named by their splitter)', 'Дерево (узлы названы по разбивающему полигону)'), 300);
  private readonly error = el('p', { class: 'field-error', role: 'alert', 'data-testid': 'bsp-error' });
  private readonly stats = el('p', { class: 'bsp-stats', 'data-testid': 'bsp-stats' });
  private view2d: Canvas2D | null = null;
  /** In 3D: the room, once three.js has loaded (until then "Loading 3D…" holds its place). */
  private readonly loading3d: Lazy3d | null = null;
  private room: BuildRoom3d | null = null;
  private built!: BuiltBsp;
  private current: BuildState | null = null;
  private diagramKey = '';
  /** With exercise=1: before each polygon is classified, which side of the splitter's line it lies on. */
  private readonly exercise: Exercise | null = null;
  private readonly is3d: boolean;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.is3d = ctx.view === '3d';
    const select = (key: 'scene' | 'splitter', label: string, values: readonly string[]) => {
      const s = el('select', { 'aria-label': label, 'data-testid': `bsp-${key}` }, ...values.map((x) => el('option', { value: x, selected: x === this.v[key] }, choiceName(x))));
      s.addEventListener('change', () => { this.v[key] = s.value; this.rebuild(0); });
      return el('label', { class: 'operand' }, el('span', {}, label), s);
    };
    const seed = el('input', { type: 'number', min: 0, value: v.seed, 'aria-label': t('seed', 'зерно'), 'data-testid': 'bsp-seed', style: 'width: 6em' });
    seed.addEventListener('change', () => {
      const x = Number(seed.value);
      if (!Number.isInteger(x) || x < 0) { this.error.textContent = t('seed: a whole number ≥ 0', 'seed: целое число ≥ 0'); return; }
      this.v.seed = x;
      this.rebuild(0);
    });
    const controls = el('div', { class: 'operand-row' },
      this.is3d ? null : select('scene', t('scene', 'сцена'), BSP_2D_SCENES),
      select('splitter', t('splitter', 'выбор разбиения'), BSP_SPLITTERS),
      el('label', { class: 'operand' }, el('span', {}, t('seed', 'зерно')), seed),
      this.error);
    let picture: HTMLElement;
    if (this.is3d) {
      const label = t('The room, the polygons classified and the splitter\'s plane', 'Комната, классификация полигонов и плоскость разбиения');
      this.loading3d = lazy3d(460, () => import('./build3d'), ({ BuildRoom3d: Room }) => this.open3d(new Room(label, 460)));
      picture = this.loading3d.place;
    } else {
      this.view2d = new Canvas2D({ world: WORLD2, yUp: true, label: t('The floor plan, the splitter and its line', 'План, разбивающий отрезок и его прямая'), height: 460 });
      this.view2d.draw = (g, view) => this.draw2d(g, view);
      picture = this.view2d.element;
    }
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget bsp-build', 'data-widget': 'bsp-build' },
      el('p', { class: 'widget-lead' }, t(
        'Each node takes a splitter; every other polygon of its list goes to the front or the back list, and a polygon that spans the line is cut in two. Step with → and watch the tree grow.',
        'Каждый узел берёт разбивающий полигон; остальные полигоны его списка идут в список «спереди» или «сзади», а пересекающий прямую режется надвое. Шагайте → и смотрите, как растёт дерево.')),
      controls,
      el('div', { class: 'split-view' },
        el('div', {}, picture, legend([
          [SPLITTER_COLOUR, t('splitter', 'разбивающий')], [SIDE_COLOURS.front, t('front', 'спереди')], [SIDE_COLOURS.back, t('back', 'сзади')],
          [SIDE_COLOURS.coplanar, t('coplanar', 'в той же плоскости')], [SIDE_COLOURS.spanning, t('spanning (cut)', 'пересекает (режется)')],
          ['#56627a', t('already in a node', 'уже в узле')]])),
        el('div', { class: 'side' }, this.diagram.element, this.stats)),
      this.stepper.element,
      el('div', { class: 'panels' }, this.code.element, this.state.element));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    if (v.exercise) {
      this.exercise = new Exercise('bsp-build', this.cursor, {
        ask: (index) => this.question(index),
        explain: (index) => this.caption(this.built.events[index] ?? null, replay(this.built, index + 1)),
      }, v.class);
      this.stepper.element.after(this.exercise.element);
    }
    this.cursor.onChange(() => this.show());
    this.rebuild(v.step);
    if (this.exercise && v.step === 0) this.exercise.toFirstQuestion();
    this.exercise?.show();
  }

  /** The exercise's question before event `index`: the side of the splitter a polygon is about to be put on. */
  private question(index: number): Question | null {
    const e = this.built.events[index];
    if (e?.step !== 'classify') return null;
    const names = this.built.names;
    return {
      prompt: t(`Where does ${names[e.polygon]} lie against the line of the splitter ${names[e.splitter]} (its normal points to the front)?`,
        `Где лежит ${names[e.polygon]} относительно прямой разбивающего ${names[e.splitter]} (нормаль смотрит вперёд)?`),
      choices: [
        { id: 'front', label: t('in front', 'спереди') }, { id: 'back', label: t('behind', 'сзади') },
        { id: 'coplanar', label: t('on the line', 'на прямой') }, { id: 'spanning', label: t('across it: cut in two', 'пересекает: режется надвое') },
      ],
      answer: e.side,
    };
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.exercise?.dispose();
    this.view2d?.dispose();
    this.loading3d?.cancel();
    this.room?.dispose();
  }

  private rebuild(step: number): void {
    try {
      const scene = this.is3d ? scene3d(this.v.seed) : scene2d(this.v.scene, this.v.seed, this.v.count);
      this.built = buildRecorded(scene, this.v.splitter as BspSplitter, this.v.seed);
      this.error.textContent = '';
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.diagramKey = '';
    this.room?.frame(this.built.tree);
    this.stepper.events(kindsOfSteps(this.built.events));
    this.cursor.reset(this.built.events.length, step);
    this.show();
  }

  private event(): BspBuildEvent | null {
    return this.cursor.index === 0 ? null : this.built.events[this.cursor.index - 1];
  }

  private show(): void {
    const e = this.event();
    const s = replay(this.built, this.cursor.index);
    this.current = s;
    this.code.show(e?.step ?? null);
    const done = this.cursor.index === this.cursor.length && this.cursor.length > 0;
    this.stepper.caption(done ? `${this.caption(e, s)} ${this.result()}` : this.caption(e, s));
    this.updateDiagram(s);
    const names = this.built.names;
    const counts = { front: 0, back: 0, coplanar: 0, spanning: 0 };
    for (const side of s.sides.values()) if (side in counts) counts[side as keyof typeof counts]++;
    const nodesSoFar = [...s.status.values()].length;
    const total = this.built.tree.stats();
    this.state.show([
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('node', 'узел'), s.current >= 0 ? `${s.current} (${nodePath(this.built.parent, this.built.isFront, s.current) || 'root'})` : '—'],
      [t('its list', 'его список'), s.list.map((f) => names[f]).join(' ') || '—'],
      [t('splitter', 'разбивающий'), s.splitter >= 0 ? names[s.splitter] : '—'],
      [t('front / back / coplanar / cut', 'спереди / сзади / в плоскости / разрезано'), `${counts.front} / ${counts.back} / ${counts.coplanar} / ${counts.spanning}`],
    ]);
    this.stats.textContent = t(
      `Nodes so far: ${nodesSoFar} (finished tree: ${total.nodes}, ${total.emptyNodes} empty). Splits so far: ${s.splits} (in all: ${total.splits}). Polygons: ${total.polygons} → fragments: ${total.fragments}.`,
      `Узлов сейчас: ${nodesSoFar} (в готовом дереве: ${total.nodes}, пустых ${total.emptyNodes}). Разрезов сейчас: ${s.splits} (всего: ${total.splits}). Полигонов: ${total.polygons} → фрагментов: ${total.fragments}.`);
    this.element.dataset.alive = [...s.alive].sort((a, b) => a - b).map((f) => names[f]).join(' ');
    this.view2d?.requestDraw();
    this.update3d(s);
    this.ctx.onState?.({ ...this.v, step: this.cursor.index });
  }

  /** Said at the last step: the finished tree. */
  private result(): string {
    const total = this.built.tree.stats();
    return t(`Done: the tree has ${total.nodes} nodes (${total.emptyNodes} empty); ${total.splits} cut(s) made ${total.polygons} polygons into ${total.fragments} fragments.`,
      `Готово: в дереве ${total.nodes} узлов (пустых ${total.emptyNodes}); разрезов ${total.splits}, из ${total.polygons} полигонов получилось ${total.fragments} фрагментов.`);
  }

  private caption(e: BspBuildEvent | null, s: BuildState): string {
    const names = this.built.names;
    const rule = this.v.splitter === 'first'
      ? t('the first polygon of the list', 'первый полигон списка')
      : this.v.splitter === 'random' ? t('a random polygon of the list', 'случайный полигон списка') : t('the candidate with the fewest cuts and the best balance', 'кандидат с наименьшим числом разрезов и лучшим балансом');
    if (!e) return t(`${this.built.scene.polygons.length} polygons, one list at the root. Press → to pick the root's splitter.`, `${this.built.scene.polygons.length} полигонов, один список в корне. Нажмите →, чтобы выбрать разбивающий полигон корня.`);
    switch (e.step) {
      case 'recurse-front': return t(`Recurse into the FRONT list of node ${e.parent}: node ${e.node} gets ${e.polygons.map((f) => names[f]).join(', ')}.`, `Рекурсия в список «спереди» узла ${e.parent}: узлу ${e.node} достаются ${e.polygons.map((f) => names[f]).join(', ')}.`);
      case 'recurse-back': return t(`Recurse into the BACK list of node ${e.parent}: node ${e.node} gets ${e.polygons.map((f) => names[f]).join(', ')}.`, `Рекурсия в список «сзади» узла ${e.parent}: узлу ${e.node} достаются ${e.polygons.map((f) => names[f]).join(', ')}.`);
      case 'choose-splitter': return t(`Node ${e.node}: the splitter is ${names[e.polygon]} (${rule}${e.score !== null ? `, score ${e.score}` : ''}). Its line cuts the node's region in two.`, `Узел ${e.node}: разбивает ${names[e.polygon]} (${rule}${e.score !== null ? `, оценка ${e.score}` : ''}). Его прямая режет область узла надвое.`);
      case 'classify': {
        // The splitter's name goes right after "the line", so that every case reads as a sentence.
        const p = names[e.polygon], q = names[e.splitter];
        const en = { front: `lies in FRONT of the line of ${q}`, back: `lies BEHIND the line of ${q}`, coplanar: `lies ON the line of ${q}: it stays in this node`, spanning: `SPANS the line of ${q}: it will be cut` }[e.side];
        const ru = { front: `лежит СПЕРЕДИ прямой ${q}`, back: `лежит СЗАДИ прямой ${q}`, coplanar: `лежит НА прямой ${q}: остаётся в этом узле`, spanning: `ПЕРЕСЕКАЕТ прямую ${q}: будет разрезан` }[e.side];
        return t(`${p} ${en}.`, `${p} ${ru}.`);
      }
      case 'split': return t(`Cut ${names[e.polygon]} at the line: ${names[e.front]} goes to the front list, ${names[e.back]} to the back list.`, `Режем ${names[e.polygon]} по прямой: ${names[e.front]} идёт в список «спереди», ${names[e.back]} — в список «сзади».`);
      case 'make-node': return t(
        `Node ${e.node} keeps ${e.coplanar.map((f) => names[f]).join(', ')}; front list: ${e.frontCount}, back list: ${e.backCount}${e.front === -1 ? ' (a leaf)' : ''}. Splits so far: ${s.splits}.`,
        `Узел ${e.node} хранит ${e.coplanar.map((f) => names[f]).join(', ')}; спереди: ${e.frontCount}, сзади: ${e.backCount}${e.front === -1 ? ' (лист)' : ''}. Разрезов пока: ${s.splits}.`);
    }
  }

  /** The nodes that exist at this step, laid out again only when that set changes. */
  private updateDiagram(s: BuildState): void {
    const tree = this.built.tree, names = this.built.names;
    const ids = [...s.status.keys()].sort((a, b) => a - b);
    const label = (id: number) => {
      const st = s.status.get(id);
      if (st === 'empty') return '∅';
      if (st === 'pending') return '…';
      return names[tree.polyIndex(id)];
    };
    const key = ids.map((id) => `${id}:${label(id)}`).join(',');
    if (key !== this.diagramKey) {
      const nodes: DiagramNode[] = ids.map((id) => ({ id, parent: this.built.parent[id], label: label(id), leaf: s.status.get(id) !== 'built' || tree.isLeaf(id) }));
      this.diagram.setTree(nodes);
      this.diagramKey = key;
    }
    const marks = new Map<number, NodeMark>();
    for (const [id, st] of s.status) marks.set(id, st === 'built' ? 'built' : st === 'pending' ? 'stack' : st === 'empty' ? 'culled' : 'current');
    if (s.current >= 0) marks.set(s.current, 'current');
    this.diagram.mark(marks);
  }

  private colourOf(s: BuildState, f: number): { colour: string; width: number } {
    const side = s.sides.get(f);
    if (f === s.splitter) return { colour: SPLITTER_COLOUR, width: 6 };
    if (side && side !== 'splitter') return { colour: SIDE_COLOURS[side as keyof typeof SIDE_COLOURS], width: 4.5 };
    if (s.placed.has(f)) return { colour: '#56627a', width: 3 };
    if (s.list.includes(f)) return { colour: '#e6edf3', width: 3.5 };
    return { colour: '#8b95a7', width: 2.5 };
  }

  private draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    const s = this.current;
    const cells = this.built.cells;
    if (!s || !cells) return;
    const tree = this.built.tree;
    // The root region, the regions of finished nodes (their lines), the current node's region.
    fillPolygon(g, view, cells.cells[0] ?? [], 'rgba(255,255,255,0.02)', '#56627a');
    for (const [node, st] of s.status) {
      if (st === 'built' && node !== s.current) drawChord(g, view, cells.chords[node] ?? [], 'rgba(255, 180, 84, 0.45)', 1.5, false);
    }
    if (s.current >= 0) fillPolygon(g, view, cells.cells[s.current] ?? [], 'rgba(255, 180, 84, 0.08)', 'rgba(255, 180, 84, 0.7)', 2);
    // Once the splitter is chosen, its line cuts the region: the front half tinted blue, the back half red.
    if (s.splitter >= 0 && s.current >= 0 && !tree.isLeaf(s.current)) {
      const f = tree.frontIndex(s.current);
      fillPolygon(g, view, cells.cells[f] ?? [], 'rgba(95, 179, 255, 0.10)');
      fillPolygon(g, view, cells.cells[f + 1] ?? [], 'rgba(240, 113, 120, 0.10)');
    }
    if (s.splitter >= 0 && s.current >= 0) drawChord(g, view, cells.chords[s.current] ?? [], SPLITTER_COLOUR, 2, true);
    const order = [...s.alive].sort((a, b) => Number(s.sides.has(a)) - Number(s.sides.has(b)));
    for (const f of order) {
      const { colour, width } = this.colourOf(s, f);
      drawSegment(g, view, tree, f, colour, width, this.built.names[f], colour === '#56627a' ? '#8b95a7' : colour);
    }
    if (s.pieces) {
      // The two pieces of the cut: a white tick where they meet.
      const f = s.pieces[0], e = tree.fragmentStart[f + 1] - 1;
      const [x, y] = view.toScreen(tree.vertices[3 * e], tree.vertices[3 * e + 1]);
      g.strokeStyle = '#ffffff'; g.lineWidth = 2;
      g.beginPath(); g.arc(x, y, 7, 0, Math.PI * 2); g.stroke();
    }
    if (s.splitter >= 0) drawNormal(g, view, tree, s.splitter, SPLITTER_COLOUR);
  }

  /** The 3D picture loaded (bsp/build3d.ts): the room of the current tree, at the cursor's step. */
  private open3d(room: BuildRoom3d): HTMLElement {
    this.room = room;
    if (this.built) { room.frame(this.built.tree); this.show(); }
    return room.view.element;
  }

  private update3d(s: BuildState): void {
    if (!this.room) return;
    const fragments: Fragment3d[] = [];
    for (const f of s.alive) {
      const side = s.sides.get(f);
      const colour = f === s.splitter ? SPLITTER_COLOUR : side && side !== 'splitter' ? SIDE_COLOURS[side as keyof typeof SIDE_COLOURS] : s.placed.has(f) ? '#56627a' : s.list.includes(f) ? '#d7dde6' : '#8b95a7';
      const opacity = f === s.splitter ? 0.9 : side && side !== 'splitter' ? 0.6 : s.list.includes(f) ? 0.35 : 0.15;
      fragments.push({ f, colour, opacity });
    }
    this.room.draw(this.built.tree, fragments, s.splitter, SPLITTER_COLOUR);
  }
}

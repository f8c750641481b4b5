/**
 * The memory widget: a tree, the same tree as memory (a strip of 64-byte
 * cache lines, each node in the colour of its line), and a walk stepped node
 * by node: the lines it reads light up, green when the cache has them, red
 * when they miss. Pick the layout and the cache size and watch the misses
 * change; the table under it runs every layout on the same tree and cache.
 * With `exercise=1` it asks, before each read, whether the read will hit the
 * cache or miss, graded by the cache's replay of the walk (kit/exercise.ts).
 * 2D: a kd-tree over boxes, a BVH over walls, a search tree over keys.
 * 3D: the kd-tree or BVH of a mesh, the visited boxes coloured by line.
 */
import * as THREE from 'three';
import kdSource from '../../core/layout/traverseKd.ts?raw';
import bvhSource from '../../core/layout/traverseBvh.ts?raw';
import bstSource from '../../core/layout/searchBst.ts?raw';
import { LAYOUT_NAMES, buildLayout, type LayoutName, type SearchTree, type TreeLayout } from '../../core/layout';
import { bvhNodeBounds, type BVH } from '../../core/bvh';
import type { KdScene2, KdTreeAccelerator } from '../../core/kdtree';
import type { Ray } from '../../core/types';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { ThreeView } from '../base/three-view';
import { RAY_LINK_PARAMS, rayFromLink } from '../base/ray-link';
import { drawRay, rayDrag } from '../base/ray2d';
import { boxEdges, meshObject, rayLine } from '../base/three-parts';
import { el, selectField } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { Stepper } from '../panels/stepper';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { EXERCISE_PARAMS, Exercise, type Question } from '../kit/exercise';
import type { MeshName } from '../base/meshes';
import { drawBoxes2, drawSplit, drawWalls, fillBox, kdCells, type KdCell } from './scene2d';
import { MemoryStrip, lineColor } from './memory-strip';
import { LineTree } from './line-tree';
import {
  compareLayouts, lineOf, memoryScene, randomQueries, recordWalk, replay, stripSlots, widgetCache,
  type LayoutRow, type MemoryScene, type ReplayStep, type TreeChoice, type WalkStep,
} from './model';

const LINE_CHOICES = [1, 2, 4, 8, 16, 32, 64];

export const memoryWidget = defineWidget({
  name: 'layout-memory',
  title: { en: 'A tree in memory: layouts and the cache', ru: 'Дерево в памяти: раскладки и кэш' },
  has3d: true,
  schema: {
    tree: { kind: 'enum', default: 'kd', values: ['kd', 'bvh', 'bst'] },
    layout: { kind: 'enum', default: 'breadth-first', values: LAYOUT_NAMES },
    lines: { kind: 'int', default: 4, min: 1, max: 64 },
    // 0: fully associative (one set); otherwise lines a set (it must divide `lines`).
    ways: { kind: 'int', default: 0, min: 0, max: 64 },
    count: { kind: 'int', default: 12, min: 1, max: 200 },
    seed: { kind: 'int', default: 3, min: 0, max: 2 ** 31 - 1 },
    mesh: { kind: 'enum', default: 'torus', values: ['torus', 'teapot', 'bunny'] },
    key: { kind: 'int', default: -1, min: -1, max: 99 },
    ...RAY_LINK_PARAMS,
    ...EXERCISE_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new MemoryWidget(values, ctx);
  },
});

interface Values {
  tree: string; layout: string; lines: number; ways: number; count: number; seed: number; mesh: string; key: number;
  ox: number; oy: number; oz: number; dx: number; dy: number; dz: number; step: number;
  exercise: boolean; class: boolean;
}

const SOURCES: Record<TreeChoice, [string, string]> = {
  kd: [kdSource, 'src/core/layout/traverseKd.ts'],
  bvh: [bvhSource, 'src/core/layout/traverseBvh.ts'],
  bst: [bstSource, 'src/core/layout/searchBst.ts'],
};

class MemoryWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private code: CodePanel;
  private readonly codeSlot = el('div', { class: 'code-slot' });
  private readonly state = new StatePanel(t('Memory', 'Память'));
  private readonly strip = new MemoryStrip(t('Memory: 64-byte cache lines in address order', 'Память: строки кэша по 64 байта, по порядку адресов'));
  private readonly tree = new LineTree(t('The tree, each node in the colour of its cache line', 'Дерево: каждый узел цвета своей строки кэша'));
  private readonly table = el('table', { class: 'layout-table', 'data-testid': 'layout-table' });
  private readonly tableNote = el('p', { class: 'muted layout-table-note' });
  private readonly error = el('p', { class: 'field-error', role: 'alert' });
  /** With exercise=1: "hit or miss?" before each read of the walk. */
  private readonly exercise: Exercise | null = null;
  private view2d: Canvas2D | null = null;
  private view3d: ThreeView | null = null;
  private readonly group = new THREE.Group();
  private readonly dynamic = new THREE.Group();
  private readonly is3d: boolean;
  private split!: HTMLElement;
  private scene!: MemoryScene;
  private layout!: TreeLayout;
  private steps: WalkStep[] = [];
  private replayed: ReplayStep[] = [];
  private ray: Ray = { origin: [0, 0, 0], direction: [1, 0, 0] };
  private key = 0;
  private kdNodes: KdCell[] = [];
  private bstRange: [number, number][] = [];

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.is3d = ctx.view === '3d' && v.tree !== 'bst';
    if (ctx.view === '3d' && v.tree === 'bst') this.error.textContent = t('The search tree has no 3D view; showing 2D.', 'У дерева поиска нет 3D-вида; показываю 2D.');
    this.code = new CodePanel(...SOURCES[v.tree as TreeChoice]);
    this.codeSlot.append(this.code.element);
    const pick = (key: 'tree' | 'layout' | 'mesh', label: string, values: readonly string[], rebuild: boolean) =>
      selectField(label, values, this.v[key], (value) => { this.v[key] = value; if (rebuild) this.rebuild(true); else this.relayout(); }, `memory-${key}`);
    const cacheLines = selectField(t('cache lines', 'строк в кэше'), LINE_CHOICES.map(String), String(this.v.lines), (value) => { this.v.lines = Number(value); this.relayout(); }, 'memory-lines');
    const ways = selectField(t('ways', 'ассоциативность'), ['full', '1', '2', '4', '8'], this.v.ways === 0 ? 'full' : String(this.v.ways), (value) => { this.v.ways = value === 'full' ? 0 : Number(value); this.relayout(); }, 'memory-ways');
    const controls = el('div', { class: 'operand-row' },
      pick('tree', t('tree', 'дерево'), this.is3d ? ['kd', 'bvh'] : ['kd', 'bvh', 'bst'], true),
      pick('layout', t('layout', 'раскладка'), LAYOUT_NAMES, false),
      cacheLines, ways,
      this.is3d ? pick('mesh', t('mesh', 'модель'), ['torus', 'teapot', 'bunny'], true) : null,
      this.error);
    let picture: HTMLElement;
    if (this.is3d) {
      this.view3d = new ThreeView(t('The mesh and the boxes the walk visited, coloured by cache line', 'Модель и пройденные боксы, окрашенные по строкам кэша'), 340);
      this.view3d.scene.add(this.group, this.dynamic);
      this.view3d.renderer.domElement.addEventListener('click', (e) => { this.ray = this.view3d!.rayThroughPixel(e); this.rerecord(0); });
      picture = this.view3d.element;
    } else {
      this.view2d = new Canvas2D({ world: { minX: -0.1, minY: -0.05, maxX: 1.05, maxY: 1.05 }, yUp: true, label: t('The scene and the walk', 'Сцена и обход'), height: 300 });
      this.view2d.draw = (g, view) => this.draw2d(g, view);
      picture = this.view2d.element;
    }
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    if (v.exercise) {
      this.exercise = new Exercise('layout-memory', this.cursor, {
        ask: (index) => this.question(index), explain: (index) => this.captionAt(index + 1),
      }, v.class);
    }
    this.element = el('div', { class: 'widget layout-memory', 'data-widget': 'layout-memory' },
      el('p', { class: 'widget-lead' }, this.is3d
        ? t('Click the model to shoot a ray. Each node is drawn in the colour of its cache line; step the walk and watch which lines it reads, and which of them miss.', 'Щёлкните по модели, чтобы пустить луч. Каждый узел окрашен в цвет своей строки кэша; шагайте по обходу и смотрите, какие строки он читает и какие из них промахиваются.')
        : t('Each node is drawn in the colour of its cache line. Step the walk: a line it reads turns green when the cache has it and red when it misses. Change the layout or the cache and compare.', 'Каждый узел окрашен в цвет своей строки кэша. Шагайте по обходу: прочитанная строка зеленеет, если она уже в кэше, и краснеет при промахе. Меняйте раскладку и размер кэша и сравнивайте.')),
      controls,
      this.split = el('div', { class: 'split-view layout-split' }, picture, el('div', { class: 'side' }, this.tree.element)),
      this.strip.element,
      this.stepper.element,
      this.exercise?.element ?? null,
      el('div', { class: 'panels' }, this.codeSlot, this.state.element),
      el('section', { class: 'layout-compare' }, el('header', { class: 'panel-title' }, t('Every layout of this tree, with this cache', 'Все раскладки этого дерева при этом кэше')), this.table, this.tableNote));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.cursor.onChange(() => this.show());
    this.rebuild(false);
    this.cursor.seek(v.step);
    if (this.exercise && v.step === 0) this.exercise.toFirstQuestion();
    this.exercise?.show();
  }

  dispose(): void {
    this.exercise?.dispose();
    this.cursor.dispose();
    this.stepper.dispose();
    this.view2d?.dispose();
    this.view3d?.dispose();
  }

  /** A new tree (kind, scene or mesh changed): the query from the link unless the scene changed. */
  private rebuild(changed: boolean): void {
    try {
      this.scene = memoryScene(this.v.tree as TreeChoice, this.is3d, this.v.count, this.v.seed, this.v.mesh as MeshName);
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    const [source, file] = SOURCES[this.scene.kind];
    this.code = new CodePanel(source, file);
    this.codeSlot.replaceChildren(this.code.element);
    this.ray = changed ? this.scene.defaultRay : rayFromLink(this.v, this.is3d, this.scene.defaultRay);
    this.key = !changed && this.v.key >= 0 ? this.v.key : this.scene.defaultKey;
    this.kdNodes = this.scene.kind === 'kd' ? kdCells((this.scene.source as KdScene2 | KdTreeAccelerator).tree) : [];
    this.bstRange = this.scene.kind === 'bst' ? keyRanges(this.scene.source as SearchTree) : [];
    if (this.view2d) {
      this.view2d.drag = this.scene.kind === 'bst' ? this.keyDrag() : rayDrag(this.view2d, () => this.ray, (ray) => { this.ray = ray; this.rerecord(Number.MAX_SAFE_INTEGER); });
    }
    if (this.view3d && this.scene.mesh) {
      this.view3d.clearGroup(this.group);
      this.group.add(meshObject(this.scene.mesh, 0.35));
      const b = this.scene.bounds;
      this.view3d.frameBox(new THREE.Vector3(...b.min), new THREE.Vector3(...b.max));
    }
    this.relayout(changed ? 0 : this.v.step);
  }

  /** A new layout or cache on the same tree. */
  private relayout(step = this.cursor.index): void {
    this.layout = buildLayout(this.scene.source, this.v.layout as LayoutName);
    const label = (n: number) => String(n);
    const drawn = this.tree.setTree(Array.from({ length: this.layout.nodeCount }, (_, n) => ({ id: n, parent: this.scene.parent[n], label: label(n), leaf: this.scene.leaf(n), line: lineOf(this.layout, n) })));
    // A tree too big to draw leaves the picture the whole width (the strip says what it shows).
    this.split.classList.toggle('single', !drawn);
    this.rerecord(step, label);
  }

  /** Records the walk for the current query and replays its reads through the cache. */
  private rerecord(step: number, label: (n: number) => string = (n) => String(n)): void {
    try {
      this.steps = recordWalk(this.scene, this.layout, this.scene.kind === 'bst' ? this.key : this.ray);
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.replayed = replay(this.steps, widgetCache(this.v.lines, this.v.ways));
    const touched = new Set(this.replayed.flatMap((r) => r.lines.map((l) => l.line)));
    const nodeLines = Math.ceil(this.layout.spanBytes / 64);
    const compact = nodeLines > 40;
    const only = compact ? touched : new Set([...Array(nodeLines).keys(), ...touched]);
    this.strip.setSlots(stripSlots(this.layout, label), only, compact
      ? t(`${this.layout.nodeCount} nodes span ${nodeLines} lines; only the ${touched.size} lines this walk reads are drawn.`, `${this.layout.nodeCount} узлов занимают строк: ${nodeLines}; нарисованы только ${touched.size}, которые читает этот обход.`)
      : undefined);
    this.fillTable();
    this.cursor.reset(this.steps.length, step);
    this.show();
  }

  private fillTable(): void {
    const cache = widgetCache(this.v.lines, this.v.ways);
    const batch = randomQueries(this.scene, 200, 11);
    let rows: LayoutRow[];
    try {
      rows = compareLayouts(this.scene, this.scene.kind === 'bst' ? this.key : this.ray, cache, batch);
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    const what = this.scene.kind === 'bst' ? t('key', 'ключ') : t('ray', 'луч');
    this.table.replaceChildren(
      el('tr', {}, ...[t('layout', 'раскладка'), t('bytes a node', 'байт на узел'), t('bytes', 'байт'), t('lines', 'строк'),
        t(`misses, this ${what}`, what === 'ключ' ? 'промахов, этот ключ' : 'промахов, этот луч'), t(`misses a ${what}, 200 random`, what === 'ключ' ? 'промахов на ключ, 200 случайных' : 'промахов на луч, 200 случайных')].map((h) => el('th', {}, h))),
      ...rows.map((r) => el('tr', { class: r.name === this.v.layout ? 'current' : '', 'data-layout': r.name },
        el('td', {}, el('code', {}, r.name)), el('td', {}, String(r.nodeBytes)), el('td', {}, String(r.bytes)), el('td', {}, String(r.lines)),
        el('td', {}, String(r.missesThis)), el('td', {}, r.missesAverage.toFixed(2)))));
    this.tableNote.textContent = t(
      `A cache of ${this.v.lines} line${this.v.lines === 1 ? '' : 's'} of 64 bytes (${this.v.lines * 64} bytes), ${this.waysText()}, LRU. "This ${what}": from an empty cache. The random ones: the cache kept from one to the next, after one pass to warm it.`,
      `Кэш из ${this.v.lines} строк по 64 байта (${this.v.lines * 64} байт), ${this.waysText()}, вытеснение LRU. «Этот ${what}» — с пустого кэша. Случайные — кэш сохраняется от одного к другому, после одного прохода для разогрева.`);
  }

  private waysText(): string {
    const w = this.v.ways > 0 && this.v.lines % this.v.ways === 0 ? this.v.ways : 0;
    return w === 0 || w === this.v.lines ? t('fully associative', 'полностью ассоциативный') : t(`${w}-way set-associative`, `${w}-канальный наборно-ассоциативный`);
  }

  /** The search tree's query: press or drag on the number line to pick the key. */
  private keyDrag() {
    const set = (x: number) => {
      const key = Math.max(0, Math.min(99, Math.round(x * 100)));
      if (key !== this.key) { this.key = key; this.rerecord(Number.MAX_SAFE_INTEGER); }
    };
    return { start: (x: number) => { set(x); return true; }, move: (x: number) => set(x) };
  }

  private current(): { step: WalkStep; replay: ReplayStep } | null {
    const i = this.cursor.index;
    return i === 0 ? null : { step: this.steps[i - 1], replay: this.replayed[i - 1] };
  }

  private show(): void {
    const now = this.current();
    const visited = new Set(this.steps.slice(0, this.cursor.index).map((s) => s.event.node).filter((n) => n >= 0));
    const currentNode = now ? now.step.event.node : -1;
    this.code.show(now?.step.event.step ?? null);
    this.tree.mark(currentNode, visited);
    this.strip.mark({
      cached: now?.replay.cached ?? new Set(),
      touched: new Map((now?.replay.lines ?? []).map((l) => [l.line, l.level])),
      current: currentNode, visited,
    });
    const r = now?.replay;
    const stepLines = r?.lines ?? [];
    this.state.show([
      [t('step', 'шаг'), now?.step.event.step ?? t('(start)', '(начало)')],
      [t('node', 'узел'), now && currentNode >= 0 ? this.nodeName(currentNode) : '—'],
      [t('address, line', 'адрес, строка'), now && currentNode >= 0 ? `${this.layout.address[currentNode]}, #${lineOf(this.layout, currentNode)}` : '—'],
      [t('lines read this step', 'строк прочитано на шаге'), stepLines.length === 0 ? '—' : uniqueLines(stepLines).map((l) => `#${l.line} ${l.level === 0 ? t('hit', 'попадание') : t('miss', 'промах')}`).join(', ')],
      [t('misses / lines read so far', 'промахов / строк прочитано'), r ? `${r.misses} / ${r.accesses}` : '0 / 0'],
      [t('cache', 'кэш'), `${r?.cached.size ?? 0} / ${this.v.lines} ${t('lines', 'строк')}`],
      [t('layout', 'раскладка'), `${this.layout.name}: ${this.layout.nodeBytes} ${t('bytes a node', 'байт на узел')}, ${this.layout.bytes} ${t('bytes', 'байт')}`],
    ]);
    // The last step says the walk's result in the lesson's measure: misses of all the lines read.
    const last = r && this.cursor.index === this.cursor.length && this.cursor.length > 0;
    this.stepper.caption(last ? `${this.captionAt(this.cursor.index)} ${t(`Done: ${r.misses} miss(es) in ${r.accesses} line read(s) with the ${this.layout.name} layout.`,
      `Готово: промахов ${r.misses} на ${r.accesses} чтений строк в раскладке ${this.layout.name}.`)}` : this.captionAt(this.cursor.index));
    this.view2d?.requestDraw();
    this.update3d(visited, currentNode);
    const [ox, oy, oz] = this.ray.origin, [dx, dy, dz] = this.ray.direction;
    this.ctx.onState?.({ ...this.v, key: this.scene.kind === 'bst' ? this.key : this.v.key, ox, oy, oz, dx, dy, dz, step: this.cursor.index });
  }

  private nodeName(node: number): string {
    if (this.scene.kind === 'kd') {
      const path = (this.scene.source as KdScene2 | KdTreeAccelerator).tree.pathOf(node);
      return `${node} (${path === '' ? 'root' : path.length > 12 ? `…${path.slice(-12)}` : path})`;
    }
    if (this.scene.kind === 'bst') {
      const tree = this.scene.source as SearchTree;
      return `${node} (${tree.left[node] < 0 ? t('key', 'ключ') : t('separator', 'разделитель')} ${tree.key[node]})`;
    }
    return String(node);
  }

  /**
   * The exercise's question before step `index` of the walk: the node it reads next, and whether
   * that read will find its lines in the cache. The answer is the cache's own replay of the walk.
   * Not asked before the first read (the cache is still empty: it can only miss) nor at a step that reads nothing.
   */
  private question(index: number): Question | null {
    const step = this.steps[index], replayed = this.replayed[index];
    if (!step || !replayed || step.event.node < 0 || index === 0 || this.replayed[index - 1].accesses === 0) return null;
    const lines = uniqueLines(replayed.lines);
    if (lines.length === 0) return null;
    const node = step.event.node;
    return {
      prompt: lines.length > 1
        ? t(`Next the walk reads node ${node} and what it points to (${lines.length} lines). Find them by their colour: are they all in the cache already?`,
          `Дальше обход читает узел ${node} и то, на что он ссылается (строк: ${lines.length}). Найдите их по цвету: все ли они уже в кэше?`)
        : t(`Next the walk reads node ${node}. Find its line by its colour: is that line in the cache already?`,
          `Дальше обход читает узел ${node}. Найдите его строку по цвету: она уже в кэше?`),
      choices: [
        { id: 'hit', label: t('in the cache: a hit', 'в кэше: попадание') },
        { id: 'miss', label: t('not in the cache: a miss, the line is loaded', 'не в кэше: промах, строка загружается') },
      ],
      answer: lines.some((l) => l.level > 0) ? 'miss' : 'hit',
    };
  }

  /** The caption at a position of the timeline (0: before the walk; p: after step p - 1). */
  private captionAt(position: number): string {
    const now = position === 0 || position > this.steps.length ? null : { step: this.steps[position - 1], replay: this.replayed[position - 1] };
    if (!now) {
      return this.scene.kind === 'bst'
        ? t(`Look up key ${this.key}. Press → to read the root.`, `Ищем ключ ${this.key}. Нажмите →, чтобы прочитать корень.`)
        : t('Press → to start the walk; the cache starts empty.', 'Нажмите →, чтобы начать обход; кэш пока пуст.');
    }
    const e = now.step.event;
    const action = this.actionText(e);
    const lines = uniqueLines(now.replay.lines);
    if (lines.length === 0) return `${action} ${t('No memory read in this step.', 'На этом шаге память не читается.')}`;
    const i = position - 1;
    const before = i > 0 ? this.replayed[i - 1].cached : new Set<number>();
    const evicted = [...before].filter((l) => !now.replay.cached.has(l));
    const parts = lines.map((l) => (l.level === 0 ? t(`line #${l.line} was in the cache`, `строка #${l.line} уже в кэше`) : t(`line #${l.line} missed and was loaded`, `строка #${l.line} — промах, загружена`)));
    const evict = evicted.length ? t(` (out went #${evicted.join(', #')})`, ` (вытеснена #${evicted.join(', #')})`) : '';
    return `${action} ${t('Read:', 'Чтение:')} ${parts.join('; ')}${evict}.`;
  }

  private actionText(e: WalkStep['event']): string {
    const n = e.node;
    switch (e.step) {
      case 'enter': return t('The ray enters the root cell.', 'Луч входит в корневую ячейку.');
      case 'push-far': return t(`Node ${n}: the ray crosses the plane; near child next, far child pushed.`, `Узел ${n}: луч пересекает плоскость; дальше ближний потомок, дальний — в стек.`);
      case 'near-only': return t(`Node ${n}: near child only.`, `Узел ${n}: только ближний потомок.`);
      case 'far-only': return t(`Node ${n}: far child only.`, `Узел ${n}: только дальний потомок.`);
      case 'leaf-test': return t(`Leaf ${n}: its primitives tested.`, `Лист ${n}: проверяем его примитивы.`);
      case 'pop': return e.culled ? t(`Node ${n} off the stack: it starts beyond the hit, dropped.`, `Узел ${n} снят со стека: начинается дальше попадания, отброшен.`) : t(`Node ${n} off the stack.`, `Узел ${n} снят со стека.`);
      case 'hit': return t('The hit is in this cell: stop.', 'Попадание в этой ячейке: стоп.');
      case 'miss': return t('The stack is empty: no hit.', 'Стек пуст: попаданий нет.');
      case 'root': return t('The root\'s box is tested.', 'Проверяем бокс корня.');
      case 'visit': return t(`Node ${n}: both children's boxes tested.`, `Узел ${n}: проверяем боксы обоих потомков.`);
      case 'push': return t(`Both boxes hit: on to the nearer, node ${n}; the other one pushed.`, `Оба бокса задеты: идём в ближний, узел ${n}; другой — в стек.`);
      case 'leaf': return this.scene.kind === 'bst'
        ? (e.found ? t(`Leaf ${n} holds key ${e.key}: found.`, `В листе ${n} ключ ${e.key}: найден.`) : t(`Leaf ${n} holds key ${e.key}, not ${this.key}: not in the tree.`, `В листе ${n} ключ ${e.key}, а не ${this.key}: ключа в дереве нет.`))
        : t(`Leaf ${n}: its triangles tested.`, `Лист ${n}: проверяем его треугольники.`);
      case 'done': return t('The stack is empty: done.', 'Стек пуст: обход окончен.');
      case 'compare': return e.goesLeft ? t(`Node ${n}: ${this.key} < ${e.key}, go left.`, `Узел ${n}: ${this.key} < ${e.key}, налево.`) : t(`Node ${n}: ${this.key} ≥ ${e.key}, go right.`, `Узел ${n}: ${this.key} ≥ ${e.key}, направо.`);
      default: return e.step;
    }
  }

  private visitedUpTo(): Set<number> {
    return new Set(this.steps.slice(0, this.cursor.index).map((s) => s.event.node).filter((n) => n >= 0));
  }

  private draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    if (!this.scene || !this.layout) return;
    const visited = this.visitedUpTo();
    const now = this.current();
    const current = now ? now.step.event.node : -1;
    const alpha = (hex: string, a: number) => `${hex}${Math.round(a * 255).toString(16).padStart(2, '0')}`;
    if (this.scene.kind === 'kd') {
      fillBox(g, view, this.kdNodes[0].cell, 'rgba(255,255,255,0.02)', '#56627a');
      for (const id of visited) {
        const n = this.kdNodes[id];
        if (n?.leaf) fillBox(g, view, n.cell, alpha(lineColor(lineOf(this.layout, id)), 0.25));
      }
      drawBoxes2(g, view, this.scene.boxes ?? []);
      this.kdNodes.forEach((n, id) => { if (!n.leaf) drawSplit(g, view, n, visited.has(id) ? lineColor(lineOf(this.layout, id)) : 'rgba(152, 163, 181, 0.35)', visited.has(id) ? 2.5 : 1); });
      if (current >= 0) fillBox(g, view, this.kdNodes[current].cell, alpha(lineColor(lineOf(this.layout, current)), 0.18), '#ffffff', 2.5);
      drawRay(g, view, this.ray, 3 / (Math.hypot(this.ray.direction[0], this.ray.direction[1]) || 1), []);
    } else if (this.scene.kind === 'bvh') {
      const bvh = this.scene.source as BVH;
      drawWalls(g, view, this.scene.walls ?? []);
      for (const id of [...visited, ...(current >= 0 ? [current] : [])]) {
        const b = bvhNodeBounds(bvh.nodes, id);
        const [ax, ay] = view.toScreen(b.min[0], b.min[1]), [bx, by] = view.toScreen(b.max[0], b.max[1]);
        const color = lineColor(lineOf(this.layout, id));
        g.fillStyle = alpha(color, id === current ? 0.28 : 0.1);
        g.fillRect(ax, by, bx - ax, ay - by);
        g.strokeStyle = id === current ? '#ffffff' : color;
        g.lineWidth = id === current ? 2.5 : 1.5;
        g.strokeRect(ax, by, bx - ax, ay - by);
      }
      drawRay(g, view, this.ray, 3 / (Math.hypot(this.ray.direction[0], this.ray.direction[1]) || 1), []);
    } else {
      this.drawKeys(g, view, visited, current);
    }
  }

  /** The search tree over the number line: each node a band over its keys' range, one row a level. */
  private drawKeys(g: CanvasRenderingContext2D, view: Canvas2D, visited: Set<number>, current: number): void {
    const tree = this.scene.source as SearchTree;
    const depth = new Int32Array(tree.nodeCount);
    for (let n = 1; n < tree.nodeCount; n++) depth[n] = depth[this.scene.parent[n]] + 1;
    const rows = Math.max(...depth) + 1;
    const rowH = 0.9 / rows;
    const x = (k: number) => k / 100;
    for (let n = 0; n < tree.nodeCount; n++) {
      const [lo, hi] = this.bstRange[n];
      const y1 = 1 - depth[n] * rowH, y0 = y1 - rowH * 0.8;
      const [ax, ay] = view.toScreen(x(lo) - 0.004, y0), [bx, by] = view.toScreen(x(hi + 1) - 0.006, y1);
      const color = lineColor(lineOf(this.layout, n));
      g.fillStyle = n === current ? color : visited.has(n) ? `${color}88` : `${color}26`;
      g.fillRect(ax, by, bx - ax, ay - by);
      if (n === current) { g.strokeStyle = '#ffffff'; g.lineWidth = 2; g.strokeRect(ax, by, bx - ax, ay - by); }
    }
    g.fillStyle = '#c9d1dc';
    g.font = '14px ui-monospace, monospace';
    for (const k of this.scene.keys ?? []) {
      const [sx, sy] = view.toScreen(x(k), 0.04);
      g.beginPath(); g.arc(sx, sy, 2.5, 0, Math.PI * 2); g.fill();
    }
    const [qx, qy0] = view.toScreen(x(this.key), 0.0), [, qy1] = view.toScreen(x(this.key), 1.0);
    g.strokeStyle = '#ff6b6b';
    g.lineWidth = 2;
    g.beginPath(); g.moveTo(qx, qy0); g.lineTo(qx, qy1); g.stroke();
    g.fillStyle = '#ff6b6b';
    g.fillText(t(`key ${this.key} (drag)`, `ключ ${this.key} (тяните)`), qx + 6, qy1 + 14);
  }

  private update3d(visited: Set<number>, current: number): void {
    const view = this.view3d;
    if (!view || !this.scene) return;
    view.clearGroup(this.dynamic);
    const box = (id: number) => (this.scene.kind === 'kd' ? this.kdNodes[id].cell : bvhNodeBounds((this.scene.source as BVH).nodes, id));
    for (const id of visited) {
      if (id === current) continue;
      this.dynamic.add(boxEdges(box(id), new THREE.Color(lineColor(lineOf(this.layout, id))).getHex()));
    }
    if (current >= 0) this.dynamic.add(boxEdges(box(current), 0xffffff));
    const b = this.scene.bounds;
    const size = Math.max(...[0, 1, 2].map((k) => b.max[k] - b.min[k]));
    this.dynamic.add(rayLine(this.ray.origin, this.ray.direction, (4 * size) / (Math.hypot(...this.ray.direction) || 1)));
    view.requestRender();
  }
}

/** Each line once, as a miss if any read of it missed in this step (later reads of it then hit). */
function uniqueLines(lines: { line: number; level: number }[]): { line: number; level: number }[] {
  const out = new Map<number, number>();
  for (const l of lines) out.set(l.line, Math.max(out.get(l.line) ?? 0, l.level));
  return [...out].map(([line, level]) => ({ line, level }));
}

/** The keys under each node of a search tree, as [first, last] key values. */
function keyRanges(tree: SearchTree): [number, number][] {
  const out: [number, number][] = new Array(tree.nodeCount);
  for (let n = tree.nodeCount - 1; n >= 0; n--) {
    out[n] = tree.left[n] < 0 ? [tree.key[n], tree.key[n]] : [out[tree.left[n]][0], out[tree.right[n]][1]];
  }
  return out;
}

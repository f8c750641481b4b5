/**
 * The kd-tree build widget: the tree grows split by split. For the current
 * node it draws the cell, the candidate planes the strategy evaluated and,
 * beside the scene, the cost of each candidate (the SAH curve for 'sah' and
 * 'binned') with the leaf cost as a line and the minimum marked: a split is
 * made only where the curve dips below the line.
 */
import centreText from '../../core/kdtree/buildCentre.ts?raw';
import medianText from '../../core/kdtree/buildMedian.ts?raw';
import sahText from '../../core/kdtree/buildSah.ts?raw';
import binnedText from '../../core/kdtree/buildBinned.ts?raw';
import { KdScene2, kdBuildBinnedSource, kdBuildCentreSource, kdBuildMedianSource, kdBuildSahSource, type KdBuildEvent, type KdStrategy } from '../../core/kdtree';
import { record } from '../../core/trace';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { el, selectField } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { kindsOfSteps } from '../kit/events';
import { Stepper } from '../panels/stepper';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { depthColor } from './model';
import { scene2, type Scene2, type Scene2Name } from './scenes';
import { drawPrimitives } from './draw2d';

const SOURCES: Record<string, [string, string]> = {
  centre: [centreText, kdBuildCentreSource],
  median: [medianText, kdBuildMedianSource],
  sah: [sahText, kdBuildSahSource],
  binned: [binnedText, kdBuildBinnedSource],
};

export const kdBuildWidget = defineWidget({
  name: 'kd-build',
  title: { en: 'Building: split by split, with the cost curve', ru: 'Построение: разбиение за разбиением, с кривой стоимости' },
  has3d: false,
  schema: {
    scene: { kind: 'enum', default: 'boxes', values: ['boxes', 'segments', 'lecture'] },
    strategy: { kind: 'enum', default: 'sah', values: ['centre', 'median', 'sah', 'binned'] },
    cost: { kind: 'enum', default: 'full', values: ['full', 'lecture'] },
    count: { kind: 'int', default: 30, min: 1, max: 400 },
    seed: { kind: 'int', default: 5, min: 0, max: 2 ** 31 - 1 },
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new KdBuildWidget(values, ctx);
  },
});

interface Values { scene: string; strategy: string; cost: string; count: number; seed: number; step: number }
type Split = Extract<KdBuildEvent, { step: 'split' }>;
type Candidates = Extract<KdBuildEvent, { step: 'candidates' }>;
type NodeEvent = Extract<KdBuildEvent, { step: 'node' }>;

class KdBuildWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private code: CodePanel;
  private readonly codeSlot = el('div', { class: 'code-slot' });
  private readonly state = new StatePanel(t('Build', 'Построение'));
  private readonly view: Canvas2D;
  private readonly plot: Canvas2D;
  private readonly error = el('p', { class: 'field-error', role: 'alert' });
  private scene: Scene2 | null = null;
  private events: KdBuildEvent[] = [];
  private cells = new Map<number, { cell: NodeEvent['cell']; depth: number }>();

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    const select = (key: 'scene' | 'strategy' | 'cost', label: string, values: string[]) =>
      selectField(label, values, this.v[key], (value) => { this.v[key] = value; this.rerecord(0); }, `kd-build-${key}`);
    this.code = new CodePanel(...SOURCES[v.strategy]);
    this.codeSlot.append(this.code.element);
    this.view = new Canvas2D({ world: { minX: -0.02, minY: -0.02, maxX: 1.02, maxY: 1.02 }, yUp: true, label: t('The scene and the splits made so far', 'Сцена и уже сделанные разбиения'), height: 420 });
    this.view.draw = (g, view) => this.drawScene(g, view);
    this.plot = new Canvas2D({ world: { minX: 0, minY: 0, maxX: 1, maxY: 1 }, yUp: true, navigable: false, label: t('Cost of each candidate plane', 'Стоимость каждой плоскости-кандидата'), height: 420 });
    this.plot.draw = (g, view) => this.drawPlot(g, view);
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget kd-build', 'data-widget': 'kd-build' },
      el('div', { class: 'operand-row' },
        select('scene', t('scene', 'сцена'), ['boxes', 'segments', 'lecture']),
        select('strategy', t('build', 'построение'), ['centre', 'median', 'sah', 'binned']),
        select('cost', t('cost formula', 'формула стоимости'), ['full', 'lecture']),
        this.error),
      el('div', { class: 'pictures' },
        el('figure', {}, this.view.element, el('figcaption', {}, t('the current cell (orange) and the candidate planes', 'текущая ячейка (оранжевая) и плоскости-кандидаты'))),
        el('figure', {}, this.plot.element, el('figcaption', {}, t('cost against plane position; dashed: the cost of a leaf', 'стоимость в зависимости от положения плоскости; пунктир — стоимость листа')))),
      this.stepper.element,
      el('div', { class: 'panels' }, this.codeSlot, this.state.element));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.cursor.onChange(() => this.show());
    this.rerecord(v.step);
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.view.dispose();
    this.plot.dispose();
  }

  private rerecord(step: number): void {
    try {
      this.scene = scene2(this.v.scene as Scene2Name, this.v.count, this.v.seed, this.v.strategy as KdStrategy);
      const options = { ...this.scene.options, strategy: this.v.strategy as KdStrategy, costModel: this.v.cost as 'full' | 'lecture' };
      const input = this.scene.boxes ? { boxes: this.scene.boxes } : { segments: this.scene.segments! };
      this.events = record<KdBuildEvent, KdScene2>((trace) => new KdScene2(input, options, trace)).events;
      this.error.textContent = '';
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.cells.clear();
    for (const e of this.events) if (e.step === 'node') this.cells.set(e.node, { cell: e.cell, depth: e.depth });
    const fresh = new CodePanel(...SOURCES[this.v.strategy]);
    this.codeSlot.replaceChildren(fresh.element);
    this.code = fresh;
    this.stepper.events(kindsOfSteps(this.events));
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  private current(): KdBuildEvent | null {
    return this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
  }

  /** The node being built at this step, and the candidate lists evaluated for it so far. */
  private focus(): { node: NodeEvent | null; candidates: Candidates[]; split: Split | null } {
    let node: NodeEvent | null = null;
    let candidates: Candidates[] = [];
    let split: Split | null = null;
    for (let i = 0; i < this.cursor.index; i++) {
      const e = this.events[i];
      if (e.step === 'node') { node = e; candidates = []; split = null; }
      else if (e.step === 'candidates') candidates.push(e);
      else if (e.step === 'split') split = e;
    }
    return { node, candidates, split };
  }

  private show(): void {
    const e = this.current();
    this.code.show(e?.step ?? null);
    const done = this.events.slice(0, this.cursor.index);
    const splits = done.filter((x) => x.step === 'split').length;
    const leaves = done.filter((x) => x.step === 'leaf').length;
    const { node } = this.focus();
    this.state.show([
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('node', 'узел'), node ? node.path || t('root', 'корень') : '—'],
      [t('primitives in the cell', 'примитивов в ячейке'), node?.count ?? '—'],
      ...(e?.step === 'split' ? [
        [t('chosen plane', 'выбранная плоскость'), `${'xyz'[e.axis]} = ${e.position.toFixed(4)}`] as [string, string],
        [t('split cost / leaf cost', 'стоимость разбиения / листа'), `${e.cost.toFixed(2)} / ${e.leafCost.toFixed(2)}`] as [string, string],
        [t('left / right', 'слева / справа'), `${e.countLeft} / ${e.countRight}`] as [string, string],
      ] : []),
      ...(e?.step === 'leaf' ? [[t('leaf because', 'лист, потому что'), e.reason] as [string, string]] : []),
      [t('splits / leaves so far', 'разбиений / листьев'), `${splits} / ${leaves}`],
    ]);
    // The last step says what was built, not only what its last node became.
    const last = this.cursor.index === this.cursor.length && this.cursor.length > 0;
    const depth = Math.max(0, ...done.filter((x) => x.step === 'node').map((x) => (x.step === 'node' ? x.depth : 0)));
    this.stepper.caption(last ? `${this.caption(e)} ${t(`Done: the tree has ${splits} split(s) and ${leaves} leaves, depth ${depth}.`,
      `Готово: в дереве разбиений ${splits}, листьев ${leaves}, глубина ${depth}.`)}` : this.caption(e));
    this.view.requestDraw();
    this.plot.requestDraw();
    this.ctx.onState?.({ ...this.v, step: this.cursor.index });
  }

  private caption(e: KdBuildEvent | null): string {
    if (!e) return t('Press → to take up the root cell.', 'Нажмите →, чтобы взять корневую ячейку.');
    const node = e.path || t('root', 'корень');
    switch (e.step) {
      case 'node': return t(`Node ${node}: a cell with ${e.count} primitive(s) at depth ${e.depth}.`, `Узел ${node}: ячейка с примитивами (${e.count}) на глубине ${e.depth}.`);
      case 'candidates': return t(`Node ${node}: ${e.positions.length} candidate plane(s) on ${'xyz'[e.axis]}, each with its cost (right).`, `Узел ${node}: плоскостей-кандидатов на оси ${'xyz'[e.axis]}: ${e.positions.length}, у каждой своя стоимость (справа).`);
      case 'split': return t(`Split ${node} at ${'xyz'[e.axis]} = ${e.position.toFixed(3)}: cost ${e.cost.toFixed(2)} beats the leaf's ${e.leafCost.toFixed(2)}; ${e.countLeft} left, ${e.countRight} right.`, `Разбиваем ${node} по ${'xyz'[e.axis]} = ${e.position.toFixed(3)}: стоимость ${e.cost.toFixed(2)} меньше, чем у листа (${e.leafCost.toFixed(2)}); слева ${e.countLeft}, справа ${e.countRight}.`);
      case 'leaf': return t(`Node ${node} becomes a leaf with ${e.count} primitive(s): ${leafReason(e.reason)}.`, `Узел ${node} становится листом с примитивами (${e.count}): ${leafReasonRu(e.reason)}.`);
    }
  }

  private drawScene(g: CanvasRenderingContext2D, view: Canvas2D): void {
    if (!this.scene) return;
    const rect = (cell: NodeEvent['cell'], fill: string | null, stroke: string | null, width = 1.5) => {
      const [ax, ay] = view.toScreen(cell.min[0], cell.min[1]), [bx, by] = view.toScreen(cell.max[0], cell.max[1]);
      if (fill) { g.fillStyle = fill; g.fillRect(ax, by, bx - ax, ay - by); }
      if (stroke) { g.strokeStyle = stroke; g.lineWidth = width; g.strokeRect(ax, by, bx - ax, ay - by); }
    };
    const root = this.cells.get(0);
    if (root) rect(root.cell, 'rgba(255,255,255,0.02)', '#56627a');
    const { node, candidates } = this.focus();
    if (node) rect(node.cell, 'rgba(255, 180, 84, 0.12)', '#ffb454', 2);
    // Splits made so far, each across its own cell.
    for (const e of this.events.slice(0, this.cursor.index)) {
      if (e.step !== 'split') continue;
      const c = this.cells.get(e.node);
      if (c) line(g, view, c.cell, e.axis, e.position, depthColor(c.depth), Math.max(1, 3 - c.depth * 0.4));
    }
    if (node) for (const c of candidates) for (const p of c.positions) line(g, view, node.cell, c.axis, p, 'rgba(232, 236, 243, 0.25)', 1);
    drawPrimitives(g, view, this.scene, new Set(), -1);
  }

  private drawPlot(g: CanvasRenderingContext2D, view: Canvas2D): void {
    const { node, candidates, split } = this.focus();
    if (!node || candidates.length === 0) {
      const [x, y] = view.toScreen(0.5, 0.5);
      g.fillStyle = '#98a3b5';
      g.font = '14px system-ui, sans-serif';
      g.textAlign = 'center';
      g.fillText(t('Candidate costs appear here when a node is evaluated.', 'Здесь появится стоимость кандидатов, когда узел будет оценён.'), x, y);
      return;
    }
    const all = candidates.flatMap((c) => c.costs).filter(Number.isFinite);
    const leafCost = candidates[0].leafCost;
    const maxCost = Math.max(leafCost, ...all) * 1.08 || 1;
    // x: the position within the cell on each axis, as a fraction, so both axes share the plot.
    const frac = (axis: number, p: number) => (p - node.cell.min[axis]) / ((node.cell.max[axis] - node.cell.min[axis]) || 1);
    const Y = (c: number) => c / maxCost;
    const [x0, y0] = view.toScreen(0, 0), [x1, y1] = view.toScreen(1, 1);
    g.strokeStyle = '#3a4458';
    g.lineWidth = 1;
    g.strokeRect(x0, y1, x1 - x0, y0 - y1);
    const [, ly] = view.toScreen(0, Y(leafCost));
    g.save(); g.setLineDash([6, 4]); g.strokeStyle = '#f07178'; g.beginPath(); g.moveTo(x0, ly); g.lineTo(x1, ly); g.stroke(); g.restore();
    g.fillStyle = '#f07178'; g.font = '14px ui-monospace, monospace'; g.textAlign = 'left';
    g.fillText(t(`leaf ${leafCost.toFixed(1)}`, `лист ${leafCost.toFixed(1)}`), x0 + 6, ly - 6);
    for (const c of candidates) {
      const colour = c.axis === 0 ? '#5fb3ff' : '#9be37a';
      const order = c.positions.map((p, i) => [frac(c.axis, p), c.costs[i]] as const).filter(([, k]) => Number.isFinite(k)).sort((a, b) => a[0] - b[0]);
      g.strokeStyle = colour; g.fillStyle = colour; g.lineWidth = 2;
      g.beginPath();
      order.forEach(([fx, k], i) => { const [sx, sy] = view.toScreen(fx, Y(k)); if (i === 0) g.moveTo(sx, sy); else g.lineTo(sx, sy); });
      g.stroke();
      for (const [fx, k] of order) { const [sx, sy] = view.toScreen(fx, Y(k)); g.beginPath(); g.arc(sx, sy, 2.5, 0, Math.PI * 2); g.fill(); }
      const [lx, lyy] = view.toScreen(0.01, 0.97 - 0.06 * c.axis);
      g.fillText(`${'xyz'[c.axis]} ${t('planes', 'плоскости')}`, lx + 4, lyy);
    }
    // The best candidate over all axes.
    let best: { axis: number; p: number; k: number } | null = null;
    for (const c of candidates) c.positions.forEach((p, i) => { if (Number.isFinite(c.costs[i]) && (!best || c.costs[i] < best.k)) best = { axis: c.axis, p, k: c.costs[i] }; });
    if (best) {
      const b = best as { axis: number; p: number; k: number };
      const [sx, sy] = view.toScreen(frac(b.axis, b.p), Y(b.k));
      g.strokeStyle = '#ffb454'; g.lineWidth = 2.5;
      g.beginPath(); g.arc(sx, sy, 7, 0, Math.PI * 2); g.stroke();
      g.fillStyle = '#ffb454';
      g.fillText(`${t('min', 'минимум')} ${b.k.toFixed(1)}${split ? ' ✓' : ''}`, sx + 10, sy + 4);
    }
  }
}

function line(g: CanvasRenderingContext2D, view: Canvas2D, cell: NodeEvent['cell'], axis: number, p: number, colour: string, width: number): void {
  const [ax, ay] = axis === 0 ? view.toScreen(p, cell.min[1]) : view.toScreen(cell.min[0], p);
  const [bx, by] = axis === 0 ? view.toScreen(p, cell.max[1]) : view.toScreen(cell.max[0], p);
  g.strokeStyle = colour; g.lineWidth = width;
  g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
}

function leafReason(reason: string): string {
  return ({ small: 'few enough primitives', depth: 'the depth limit is reached', cost: 'no split is cheaper than the leaf', 'no-split': 'no plane separates anything', precision: 'the float32 split cannot separate the primitives' } as Record<string, string>)[reason] ?? reason;
}

function leafReasonRu(reason: string): string {
  return ({ small: 'примитивов уже мало', depth: 'достигнут предел глубины', cost: 'ни одно разбиение не дешевле листа', 'no-split': 'ни одна плоскость ничего не разделяет', precision: 'разбиение во float32 не разделяет примитивы' } as Record<string, string>)[reason] ?? reason;
}

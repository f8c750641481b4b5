/**
 * The precision study of the grid walk (lecture section 6: "the ray is given
 * in floating point, so precision matters"). One long 2D ray on the lattice,
 * walked by float32 (every operation through Math.fround, as on a GPU), by
 * float64 and by the fixed-point integer walk, against the exact cell path;
 * the picture zooms in where float32 first leaves the exact path. Below, the
 * core's measureWalkPrecision over seeded rays, as a table.
 */
import { firstDivergence, latticeWalkExact, latticeWalkFloat, latticeWalkInteger, measureWalkPrecision, type WalkPrecisionReport } from '../../core/grid';
import type { Vec3 } from '../../core/types';
import { Canvas2D } from '../base/canvas2d';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { fillRect, label } from '../base/draw2d';

export const gridPrecisionWidget = defineWidget({
  name: 'grid-precision',
  title: { en: 'Precision: when does a float32 walk leave the path?', ru: 'Точность: когда обход во float32 сходит с пути?' },
  has3d: false,
  schema: {
    cells: { kind: 'int', default: 5000, min: 10, max: 200000 },
  },
  create(values, ctx) {
    return new GridPrecisionWidget(values, ctx);
  },
});

// A 2D ray of float32 numbers (so the float32 walk starts from the very same ray), slope 1 / golden ratio.
const ORIGIN: Vec3 = [Math.fround(0.8), Math.fround(0.637), 0.5];
const DIRECTION: Vec3 = [1, Math.fround(0.6180339887), 0];
const INTEGER_BITS = 24;

interface Walks { exact: Int32Array; f32: Int32Array; f64: Int32Array; int: Int32Array; d32: number; d64: number; dInt: number }

interface Values { cells: number }

class GridPrecisionWidget implements Widget {
  readonly element: HTMLElement;
  private readonly view: Canvas2D;
  private readonly error = el('p', { class: 'field-error', role: 'alert', 'data-testid': 'precision-error' });
  private readonly verdict = el('p', { class: 'widget-result', 'data-testid': 'precision-verdict' });
  private readonly table = el('div', { 'data-testid': 'precision-table' });
  private readonly track = el('div', { class: 'grid-track', 'aria-hidden': 'true' });
  private walks: Walks | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.view = new Canvas2D({ world: { minX: 0, minY: 0, maxX: 20, maxY: 12 }, yUp: true, label: t('The cells of the three walks near the first divergence', 'Ячейки трёх обходов около первого расхождения'), height: 420 });
    this.view.draw = (g, view) => this.draw(g, view);
    const slider = el('input', { type: 'range', min: 1, max: Math.log10(200000), step: 0.01, value: Math.log10(v.cells), 'aria-label': t('cells (log scale)', 'ячейки (логарифмическая шкала)'), 'data-testid': 'precision-slider' });
    const field = el('input', { type: 'number', min: 10, max: 200000, step: 1, value: v.cells, 'aria-label': t('cells', 'ячейки'), 'data-testid': 'precision-cells' });
    const apply = (n: number) => {
      if (!Number.isInteger(n) || n < 10 || n > 200000) {
        this.error.textContent = t(`cells must be a whole number from 10 to 200000, got "${field.value}"`, `ячейки — целое число от 10 до 200000, а не «${field.value}»`);
        return;
      }
      this.error.textContent = '';
      this.v.cells = n;
      field.value = String(n);
      slider.value = String(Math.log10(n));
      this.update();
    };
    slider.addEventListener('input', () => apply(Math.round(10 ** Number(slider.value))));
    field.addEventListener('change', () => apply(Number(field.value)));
    this.element = el('div', { class: 'widget grid-precision', 'data-widget': 'grid-precision' },
      el('p', { class: 'widget-lead' }, t(
        'Amanatides & Woo add tDelta to tMax at every step, so the rounding error of tMax grows with the walk. In float32 it soon swaps two crossings and the walk steps into a wrong cell; float64 lasts far longer; the integer walk (only additions and comparisons of integers) never drifts.',
        'Amanatides и Woo прибавляют tDelta к tMax на каждом шаге, и ошибка округления tMax растёт с длиной обхода. Во float32 она скоро меняет местами два пересечения, и обход шагает не в ту ячейку; float64 держится гораздо дольше; целочисленный обход (только сложения и сравнения целых) не уплывает никогда.')),
      el('div', { class: 'operand-row' },
        el('label', { class: 'operand' }, el('span', {}, t('cells walked', 'пройти ячеек')), slider),
        el('label', { class: 'operand' }, el('span', {}, t('cells', 'ячеек')), field),
        this.error),
      this.verdict,
      this.track,
      this.view.element,
      el('h3', {}, t('Over 8 seeded 3D rays (the core\'s measureWalkPrecision)', 'На 8 случайных трёхмерных лучах (measureWalkPrecision из ядра)')),
      this.table);
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.update();
  }

  dispose(): void {
    if (this.timer) clearTimeout(this.timer);
    this.view.dispose();
  }

  private update(): void {
    const n = this.v.cells;
    const res: Vec3 = [n + 2, n + 2, 1];
    const exact = latticeWalkExact(ORIGIN, DIRECTION, res, n);
    const f32 = latticeWalkFloat(ORIGIN, DIRECTION, res, n, 'float32');
    const f64 = latticeWalkFloat(ORIGIN, DIRECTION, res, n, 'float64');
    const int = latticeWalkInteger(ORIGIN, DIRECTION, res, n, INTEGER_BITS);
    this.walks = { exact, f32, f64, int, d32: firstDivergence(exact, f32), d64: firstDivergence(exact, f64), dInt: firstDivergence(exact, int) };
    const w = this.walks;
    const say = (name: string, d: number) => (d < 0
      ? t(`${name} stays on the exact path for all ${n} cells.`, `${name} идёт по точному пути все ${n} ячеек.`)
      : t(`${name} leaves the exact path at cell ${d}.`, `${name} сходит с точного пути на ячейке ${d}.`));
    this.verdict.replaceChildren(
      el('span', { class: w.d32 >= 0 ? 'hiz-wrong' : '', 'data-testid': 'precision-f32', 'data-divergence': w.d32 }, say('float32', w.d32)), ' ',
      el('span', { 'data-testid': 'precision-f64', 'data-divergence': w.d64 }, say('float64', w.d64)), ' ',
      el('span', { 'data-testid': 'precision-int', 'data-divergence': w.dInt }, say(t(`The integer walk (${INTEGER_BITS} fraction bits)`, `Целочисленный обход (${INTEGER_BITS} бита дроби)`), w.dInt)));
    // The whole walk as a track from cell 0 to cell n, with a mark where each walk first leaves the path.
    const mark = (d: number, cls: string, text: string) => (d < 0 ? null : el('span', { class: `grid-track-mark ${cls}`, style: `left: ${(100 * d) / n}%`, title: text }, el('span', {}, text)));
    this.track.replaceChildren(
      el('span', { class: 'grid-track-end start' }, '0'),
      el('span', { class: 'grid-track-end stop' }, String(n)),
      ...[mark(w.d32, 'f32', `float32: ${w.d32}`), mark(w.d64, 'f64', `float64: ${w.d64}`), mark(w.dInt, 'int', `integer: ${w.dInt}`)].filter((x): x is HTMLSpanElement => x !== null));
    this.view.requestDraw();
    this.ctx.onState?.({ cells: n });
    // The table measures many rays: after the picture, so the slider stays responsive.
    if (this.timer) clearTimeout(this.timer);
    this.table.replaceChildren(el('p', { class: 'muted' }, t('measuring…', 'измеряю…')));
    this.timer = setTimeout(() => this.measure(), 30);
  }

  private measure(): void {
    let report: WalkPrecisionReport;
    try {
      report = measureWalkPrecision({ cells: Math.min(this.v.cells, 50000), rays: 8, seed: 3 });
    } catch (error) {
      this.table.replaceChildren(el('p', { class: 'field-error' }, (error as Error).message));
      return;
    }
    const head = [t('walk', 'обход'), t('rays that left the path', 'лучей сошло с пути'), t('earliest cell', 'самая ранняя ячейка'), t('median cell', 'медианная ячейка')];
    this.table.replaceChildren(
      el('table', { class: 'data-table' },
        el('thead', {}, el('tr', {}, ...head.map((h) => el('th', { scope: 'col' }, h)))),
        el('tbody', {}, ...report.rows.map((r) => el('tr', { 'data-testid': 'precision-row' },
          el('th', { scope: 'row' }, walkName(r.walk)),
          el('td', { class: r.diverged ? 'bad' : 'good' }, `${r.diverged} / ${r.rays}`),
          el('td', {}, r.diverged ? String(r.min) : '—'),
          el('td', {}, r.median < report.cells ? String(r.median) : `≥ ${report.cells}`))))),
      el('p', { class: 'muted' }, t(
        `Each ray walks ${report.cells} cells of a ${report.cells}³ lattice${this.v.cells > 50000 ? ' (the table stops at 50000 cells to stay quick)' : ''}. The integer walk rounds the ray once to its fixed point; after that it is exact, so it leaves the path only when that first rounding moved the ray.`,
        `Каждый луч проходит ${report.cells} ячеек решётки ${report.cells}³${this.v.cells > 50000 ? ' (таблица ограничена 50000 ячеек ради скорости)' : ''}. Целочисленный обход один раз округляет луч до фиксированной точки; дальше он точен и сходит с пути, только если это округление сдвинуло луч.`)));
  }

  /** A window of cells around the float32 divergence (or the end of the walk), each walk in its own mark. */
  private draw(g: CanvasRenderingContext2D, view: Canvas2D): void {
    const w = this.walks;
    if (!w) return;
    const count = w.exact.length / 3;
    const centre = w.d32 >= 0 ? w.d32 : count - 1;
    const from = Math.max(0, centre - 8), to = Math.min(count, centre + 12);
    const i0 = w.exact[3 * from], j0 = w.exact[3 * from + 1];
    // World: cells relative to the window's first exact cell.
    const put = (walk: Int32Array, k: number, draw: (x: number, y: number) => void) => {
      if (3 * k + 1 >= walk.length) return;
      draw(walk[3 * k] - i0 + 1, walk[3 * k + 1] - j0 + 1);
    };
    for (let x = 0; x <= 20; x++) fillRect(g, view, x, 0, x, 12, null, '#2b3446', 1);
    for (let y = 0; y <= 12; y++) fillRect(g, view, 0, y, 20, y, null, '#2b3446', 1);
    // A float32 cell off the exact path is red; the swap of two crossings puts the walk into a cell the exact ray never enters.
    const onPath = new Set<string>();
    for (let k = Math.max(0, from - 4); k < Math.min(count, to + 4); k++) onPath.add(`${w.exact[3 * k]},${w.exact[3 * k + 1]}`);
    for (let k = from; k < to; k++) {
      const off = 3 * k + 1 < w.f32.length && !onPath.has(`${w.f32[3 * k]},${w.f32[3 * k + 1]}`);
      put(w.f32, k, (x, y) => fillRect(g, view, x, y, x + 1, y + 1, off ? 'rgba(255, 107, 107, 0.75)' : 'rgba(255, 180, 84, 0.45)', off ? '#ff6b6b' : undefined, 2));
    }
    for (let k = from; k < to; k++) put(w.exact, k, (x, y) => fillRect(g, view, x + 0.04, y + 0.04, x + 0.96, y + 0.96, null, '#e6edf3', 2));
    for (let k = from; k < to; k++) put(w.f64, k, (x, y) => fillRect(g, view, x + 0.3, y + 0.3, x + 0.5, y + 0.5, '#5fb3ff'));
    for (let k = from; k < to; k++) put(w.int, k, (x, y) => fillRect(g, view, x + 0.55, y + 0.3, x + 0.75, y + 0.5, '#9be37a'));
    for (let k = from; k < to; k++) put(w.exact, k, (x, y) => label(g, view, x + 0.5, y + 0.78, String(k), '#98a3b5', 10));
    // The ray itself, in the window's coordinates.
    const [ox, oy] = ORIGIN, [dx, dy] = DIRECTION;
    const tA = (i0 - 1 - ox) / dx, tB = (i0 + 20 - ox) / dx;
    const [ax, ay] = view.toScreen(ox + dx * tA - i0 + 1, oy + dy * tA - j0 + 1), [bx, by] = view.toScreen(ox + dx * tB - i0 + 1, oy + dy * tB - j0 + 1);
    g.strokeStyle = '#ff6b6b'; g.lineWidth = 1.5;
    g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
    g.font = '13px system-ui, sans-serif';
    g.fillStyle = '#e6edf3';
    const [lx, ly] = view.toScreen(0.2, 11.7);
    g.fillText(t(`cells ${from}–${to - 1} of ${count}: white outline = exact path, orange = float32 (red: off the path), blue dot = float64, green dot = integer`,
      `ячейки ${from}–${to - 1} из ${count}: белая рамка — точный путь, оранжевые — float32 (красные — вне пути), синяя точка — float64, зелёная — целочисленный`), lx, ly);
  }
}

/** A walk's name from core's report ("integer, 16 fraction bits") in the interface's language. */
function walkName(name: string): string {
  const bits = /^integer, (\d+) fraction bits$/.exec(name);
  if (bits) return t(name, `целочисленный, ${bits[1]} бит дроби`);
  return name;
}

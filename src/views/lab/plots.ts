/**
 * A Pareto plot drawn with uPlot: every configuration a point, labelled; the
 * front (core/measure/pareto.ts) joined by a line and drawn larger; a click
 * on a point picks that configuration (its pictures open). Smaller x and
 * larger y are better, so the front runs along the upper left.
 *
 * The page must stay responsive while rows arrive (no task over 100 ms), so
 * update() only takes the numbers; the drawing waits for a task of its own
 * (one a plot, several updates drawn once), and the uPlot instance is kept
 * and given new data instead of being made again (making one lays out its DOM).
 */
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { el } from '../base/dom';
import { paretoFront } from '../../core/measure/pareto';

export interface PlotPoint {
  id: string;
  label: string;
  x: number;
  y: number;
}

export interface PlotSpec {
  title: string;
  xLabel: string;
  yLabel: string;
  /** 'log' for times, 'asinh' for quantities that can be 0 (bytes, wrong answers). */
  xScale: 'log' | 'asinh';
  testId: string;
}

const AXIS = { stroke: '#98a3b5', grid: { stroke: '#2b3446', width: 1 }, ticks: { stroke: '#2b3446', width: 1 } };

export class ParetoPlot {
  readonly element: HTMLElement;
  private readonly body: HTMLElement;
  private readonly caption: HTMLElement;
  private plot: uPlot | null = null;
  private points: PlotPoint[] = [];
  private front: string[] = [];
  private selected: string | null = null;
  private width = 300;
  /** What the drawn plot shows: the points sorted by x, their x as drawn, the front. */
  private shown: { sorted: PlotPoint[]; xs: number[]; onFront: Set<string> } = { sorted: [], xs: [], onFront: new Set() };
  private drawTimer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly spec: PlotSpec, private readonly onPick: (id: string) => void) {
    this.body = el('div', { class: 'lab-plot-body' });
    this.caption = el('p', { class: 'lab-plot-front muted', 'data-testid': `${spec.testId}-front` });
    this.element = el('figure', { class: 'lab-plot', 'data-testid': spec.testId },
      el('figcaption', {}, spec.title), this.body, this.caption);
  }

  update(points: PlotPoint[], selected: string | null, frontLabel: (labels: string[]) => string): void {
    this.points = points.filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y));
    this.front = paretoFront(this.points);
    this.selected = selected;
    const byId = new Map(this.points.map((p) => [p.id, p]));
    this.caption.textContent = this.points.length ? frontLabel(this.front.map((id) => byId.get(id)!.label)) : '';
    this.element.dataset.points = String(this.points.length);
    this.element.dataset.front = this.front.join(' ');
    this.drawSoon();
  }

  /** Draws in a task of its own, once for any number of updates before it. */
  private drawSoon(): void {
    if (this.drawTimer !== null) return;
    this.drawTimer = setTimeout(() => { this.drawTimer = null; this.draw(); }, 0);
  }

  resize(width: number): void {
    const w = Math.max(240, Math.floor(width));
    if (Math.abs(w - this.width) < 4) return;
    this.width = w;
    // A new width is a new plot.
    this.plot?.destroy();
    this.plot = null;
    this.drawSoon();
  }

  private draw(): void {
    if (this.points.length === 0) {
      this.plot?.destroy();
      this.plot = null;
      this.body.replaceChildren();
      return;
    }
    const sorted = [...this.points].sort((a, b) => a.x - b.x);
    const onFront = new Set(this.front);
    const floor = this.spec.xScale === 'log' ? 1e-3 : 0;
    const xs = sorted.map((p) => Math.max(floor, p.x));
    const lo = xs[0], hi = xs[xs.length - 1];
    this.shown = { sorted, xs, onFront };
    const data: uPlot.AlignedData = [xs, sorted.map((p) => p.y), sorted.map((p) => (onFront.has(p.id) ? p.y : null))];
    if (this.plot) this.plot.setData(data);
    else this.plot = this.makePlot(data);
    // The x range set by hand (uPlot cannot autorange points that all share one x, e.g. no wrong answers anywhere):
    // whole decades on a log axis, from 0 on an asinh one. Setting it redraws.
    this.plot.setScale('x', this.spec.xScale === 'log'
      ? { min: 10 ** Math.floor(Math.log10(lo)), max: 10 ** Math.max(Math.ceil(Math.log10(hi)), Math.floor(Math.log10(lo)) + 1) }
      : { min: Math.min(0, lo), max: hi > 0 ? hi * 1.5 : 1 });
  }

  /** The uPlot instance, made once a width: its hooks and its click read what is shown now. */
  private makePlot(data: uPlot.AlignedData): uPlot {
    const labels = (u: uPlot) => {
      const { sorted, xs, onFront } = this.shown;
      // Where each point is, in CSS pixels of the plotting area (for tests, and for a reader of the DOM).
      this.element.dataset.positions = JSON.stringify(Object.fromEntries(sorted.map((p, i) => [p.id, [Math.round(u.valToPos(xs[i], 'x')), Math.round(u.valToPos(p.y, 'y'))]])));
      const ctx = u.ctx;
      ctx.save();
      ctx.font = `${Math.round(11 * devicePixelRatio)}px system-ui, sans-serif`;
      ctx.textBaseline = 'bottom';
      sorted.forEach((p, i) => {
        const x = u.valToPos(xs[i], 'x', true), y = u.valToPos(p.y, 'y', true);
        ctx.fillStyle = p.id === this.selected ? '#ffb454' : onFront.has(p.id) ? '#e6eaf1' : '#98a3b5';
        // Labels right of the point, or left of it near the right edge.
        const w = ctx.measureText(p.label).width;
        const right = x + w + 8 * devicePixelRatio < u.bbox.left + u.bbox.width;
        ctx.textAlign = right ? 'left' : 'right';
        ctx.fillText(p.label, x + (right ? 6 : -6) * devicePixelRatio, y - 3 * devicePixelRatio);
        if (p.id === this.selected) {
          ctx.strokeStyle = '#ffb454';
          ctx.lineWidth = 2 * devicePixelRatio;
          ctx.beginPath();
          ctx.arc(x, y, 8 * devicePixelRatio, 0, 2 * Math.PI);
          ctx.stroke();
        }
      });
      ctx.restore();
    };
    const options: uPlot.Options = {
      width: this.width,
      height: 260,
      legend: { show: false },
      cursor: { drag: { x: false, y: false, setScale: false }, points: { show: false } },
      scales: {
        x: this.spec.xScale === 'log' ? { time: false, distr: 3 } : { time: false, distr: 4, asinh: 1 },
        y: { range: (_u, _min, max) => [0, max > 0 ? max * 1.15 : 1] },
      },
      axes: [
        { ...AXIS, label: this.spec.xLabel, labelSize: 20, size: 40 },
        { ...AXIS, label: this.spec.yLabel, labelSize: 20, size: 52 },
      ],
      series: [
        {},
        { stroke: 'transparent', paths: () => null, points: { show: true, size: 7, stroke: '#5fb3ff', fill: '#5fb3ff' } },
        { stroke: '#9be37a', width: 2, spanGaps: true, points: { show: true, size: 11, stroke: '#9be37a', fill: '#171c27', width: 2 } },
      ],
      hooks: { draw: [labels] },
    };
    this.body.replaceChildren();
    const plot = new uPlot(options, data, this.body);
    plot.over.addEventListener('click', (event: MouseEvent) => {
      const { sorted, xs } = this.shown;
      // The click in CSS pixels of the plotting area, where valToPos measures too.
      const rect = plot.over.getBoundingClientRect();
      const cx = event.clientX - rect.left, cy = event.clientY - rect.top;
      let best: PlotPoint | null = null, bestD = 14;
      sorted.forEach((p, i) => {
        const d = Math.hypot(plot.valToPos(xs[i], 'x') - cx, plot.valToPos(p.y, 'y') - cy);
        if (d < bestD) { best = p; bestD = d; }
      });
      if (best) this.onPick((best as PlotPoint).id);
    });
    plot.over.style.cursor = 'pointer';
    return plot;
  }

  /** Where a point is drawn, in CSS pixels of the page (for tests and keyboard users: null if not drawn). */
  pointPosition(id: string): { x: number; y: number } | null {
    const u = this.plot, p = this.points.find((q) => q.id === id);
    if (!u || !p) return null;
    const rect = u.over.getBoundingClientRect();
    const floor = this.spec.xScale === 'log' ? 1e-3 : 0;
    return { x: rect.left + u.valToPos(Math.max(floor, p.x), 'x'), y: rect.top + u.valToPos(p.y, 'y') };
  }

  dispose(): void {
    if (this.drawTimer !== null) clearTimeout(this.drawTimer);
    this.drawTimer = null;
    this.plot?.destroy();
    this.plot = null;
  }
}

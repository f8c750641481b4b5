/**
 * The range-query widget: points on a 2^k grid sorted by Z-code, a rectangle
 * (drag its corners), and the scan of zrange.ts stepped: codes inside are
 * reported, a code outside makes BIGMIN jump to the next code that can be
 * inside. The Z-region [zMin, zMax] of the rectangle is shaded.
 */
import zrangeText from '../../core/zorder/zrange.ts?raw';
import { mortonDecode2, mortonEncode2, zRangeSearch, zRangeSource, zSortPoints, type ZRangeEvent, type ZSortedPoints } from '../../core/zorder';
import { mulberry32 } from '../../core/random';
import { record } from '../../core/trace';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { Stepper } from '../panels/stepper';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { COLORS, drawCurve, drawGrid, fillCell } from './draw';
import { mortonPath } from './curves';

export const rangeWidget = defineWidget({
  name: 'zorder-range',
  title: { en: 'Rectangle query with BIGMIN', ru: 'Запрос по прямоугольнику и BIGMIN' },
  has3d: false,
  schema: {
    x0: { kind: 'int', default: 3, min: 0, max: 63 },
    y0: { kind: 'int', default: 2, min: 0, max: 63 },
    x1: { kind: 'int', default: 9, min: 0, max: 63 },
    y1: { kind: 'int', default: 5, min: 0, max: 63 },
    order: { kind: 'int', default: 4, min: 2, max: 6 },
    points: { kind: 'int', default: 90, min: 1, max: 4000 },
    seed: { kind: 'int', default: 1, min: 0, max: 2 ** 31 - 1 },
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new RangeWidget(values, ctx);
  },
});

interface RangeValues { x0: number; y0: number; x1: number; y1: number; order: number; points: number; seed: number; step: number }

class RangeWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code = new CodePanel(zrangeText, zRangeSource);
  private readonly state = new StatePanel(t('Scan', 'Просмотр'));
  private readonly view: Canvas2D;
  private readonly points: [number, number][];
  private readonly sorted: ZSortedPoints;
  private events: ZRangeEvent[] = [];
  private found: Set<number> = new Set();
  private readonly n: number;
  private rect: { x0: number; y0: number; x1: number; y1: number };

  constructor(private readonly values: RangeValues, private readonly ctx: WidgetContext) {
    this.n = 2 ** values.order;
    const clampC = (v: number) => Math.min(this.n - 1, v);
    this.rect = {
      x0: clampC(Math.min(values.x0, values.x1)), x1: clampC(Math.max(values.x0, values.x1)),
      y0: clampC(Math.min(values.y0, values.y1)), y1: clampC(Math.max(values.y0, values.y1)),
    };
    const random = mulberry32(values.seed);
    const unique = new Map<number, [number, number]>();
    const target = Math.min(values.points, this.n * this.n);
    while (unique.size < target) {
      const x = Math.floor(random() * this.n), y = Math.floor(random() * this.n);
      unique.set(y * this.n + x, [x, y]);
    }
    this.points = [...unique.values()];
    this.sorted = zSortPoints(this.points);
    this.view = new Canvas2D({ world: { minX: 0, minY: 0, maxX: this.n, maxY: this.n }, label: t('Points, the query rectangle and the Z-curve', 'Точки, прямоугольник запроса и Z-кривая'), height: 420, navigable: false });
    this.view.draw = (g, v) => this.draw(g, v);
    this.view.hover = (x, y) => {
      const cx = Math.floor(x), cy = Math.floor(y);
      return cx >= 0 && cy >= 0 && cx < this.n && cy < this.n ? `(${cx}, ${cy}) z = ${mortonEncode2(cx, cy)}` : null;
    };
    this.view.drag = this.cornerDrag();
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget range', 'data-widget': 'zorder-range' },
      el('p', { class: 'widget-lead' }, t('Drag a corner of the rectangle. Step the scan: inside codes are reported, an outside code jumps ahead by BIGMIN.', 'Перетащите угол прямоугольника. Шагайте по просмотру: коды внутри попадают в ответ, код снаружи — прыжок вперёд по BIGMIN.')),
      this.view.element, this.stepper.element,
      el('div', { class: 'panels' }, this.code.element, this.state.element));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.cursor.onChange(() => this.show());
    this.rerecord(values.step);
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.view.dispose();
  }

  private cornerDrag() {
    let corner: 0 | 1 | null = null;
    return {
      start: (x: number, y: number) => {
        const near = (cx: number, cy: number) => Math.hypot(x - cx, y - cy) < 0.9;
        if (near(this.rect.x0, this.rect.y0)) corner = 0;
        else if (near(this.rect.x1 + 1, this.rect.y1 + 1)) corner = 1;
        else corner = null;
        return corner !== null;
      },
      move: (x: number, y: number) => {
        const cx = Math.max(0, Math.min(this.n - 1, Math.floor(corner === 0 ? x + 0.5 : x - 0.5)));
        const cy = Math.max(0, Math.min(this.n - 1, Math.floor(corner === 0 ? y + 0.5 : y - 0.5)));
        if (corner === 0) { this.rect.x0 = Math.min(cx, this.rect.x1); this.rect.y0 = Math.min(cy, this.rect.y1); }
        else { this.rect.x1 = Math.max(cx, this.rect.x0); this.rect.y1 = Math.max(cy, this.rect.y0); }
        this.rerecord(Number.MAX_SAFE_INTEGER);
      },
    };
  }

  private rerecord(step: number): void {
    const { x0, y0, x1, y1 } = this.rect;
    this.events = record<ZRangeEvent, number[]>((trace) => zRangeSearch(this.sorted, x0, y0, x1, y1, trace)).events;
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  private show(): void {
    const e = this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
    this.found = new Set(this.events.slice(0, this.cursor.index).filter((x) => x.step === 'inside').map((x) => x.index));
    this.code.show(e?.step ?? null);
    const { x0, y0, x1, y1 } = this.rect;
    const zMin = mortonEncode2(x0, y0), zMax = mortonEncode2(x1, y1);
    const read = this.events.slice(0, this.cursor.index).filter((x) => x.step === 'inside' || x.step === 'outside').length;
    this.state.show([
      [t('rectangle', 'прямоугольник'), `[${x0}..${x1}] × [${y0}..${y1}]`],
      [t('Z-region [zMin, zMax]', 'Z-регион [zMin, zMax]'), `[${zMin}, ${zMax}]`],
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('code at the scan', 'код под курсором'), e && e.code >= 0 ? e.code : '—'],
      ...(e?.step === 'jump' ? [['BIGMIN', e.bigmin] as [string, number]] : []),
      [t('points found', 'найдено точек'), this.found.size],
      [t('codes read / in the Z-region', 'прочитано кодов / точек в Z-регионе'), `${read} / ${this.sorted.codes.filter((c) => c >= zMin && c <= zMax).length}`],
    ]);
    this.stepper.caption(this.caption(e, zMin, zMax));
    this.view.requestDraw();
    this.ctx.onState?.({ ...this.values, ...this.rect, step: this.cursor.index });
  }

  private caption(e: ZRangeEvent | null, zMin: number, zMax: number): string {
    if (!e) return t(`Every point inside has a code in [${zMin}, ${zMax}]; the scan starts at the first code ≥ ${zMin}.`, `У каждой точки внутри код из [${zMin}, ${zMax}]; просмотр начинается с первого кода ≥ ${zMin}.`);
    const at = e.code >= 0 ? mortonDecode2(e.code) : null;
    switch (e.step) {
      case 'start': return t(`Binary search: the first code ≥ zMin = ${zMin} is at index ${e.index}.`, `Двоичный поиск: первый код ≥ zMin = ${zMin} стоит под номером ${e.index}.`);
      case 'inside': return t(`Code ${e.code} (${at}) is inside the rectangle: report it and read the next code.`, `Код ${e.code} (${at}) внутри прямоугольника: в ответ, читаем следующий.`);
      case 'outside': return t(`Code ${e.code} (${at}) is in the Z-region but outside the rectangle.`, `Код ${e.code} (${at}) в Z-регионе, но вне прямоугольника.`);
      case 'jump': return t(`BIGMIN = ${e.bigmin}: no code between can be inside, so jump there (index ${e.index}).`, `BIGMIN = ${e.bigmin}: коды между ними внутрь не попадают, прыгаем туда (номер ${e.index}).`);
      case 'done': return t(`Past zMax = ${zMax}: done, ${e.found} points found.`, `Дальше zMax = ${zMax}: готово, найдено точек: ${e.found}.`);
    }
  }

  private draw(g: CanvasRenderingContext2D, view: Canvas2D): void {
    const { x0, y0, x1, y1 } = this.rect;
    const zMin = mortonEncode2(x0, y0), zMax = mortonEncode2(x1, y1);
    const path = mortonPath(Math.log2(this.n));
    // The Z-region: every cell whose code lies in [zMin, zMax].
    for (let z = zMin; z <= zMax; z++) fillCell(g, view, path[z][0], path[z][1], 'rgba(95, 179, 255, 0.13)');
    drawGrid(g, view, this.n);
    drawCurve(g, view, path, path.length - 1, COLORS.faint, 1);
    drawCurve(g, view, path.slice(zMin, zMax + 1), zMax - zMin, 'rgba(95, 179, 255, 0.6)', 1.5);
    const [ax, ay] = view.toScreen(x0, y0), [bx, by] = view.toScreen(x1 + 1, y1 + 1);
    g.strokeStyle = COLORS.y;
    g.lineWidth = 2.5;
    g.strokeRect(ax, ay, bx - ax, by - ay);
    for (const [cx, cy] of [[ax, ay], [bx, by]]) {
      g.fillStyle = COLORS.y;
      g.beginPath(); g.arc(cx, cy, 6, 0, Math.PI * 2); g.fill();
    }
    const e = this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
    const r = Math.max(3, view.scale * 0.22);
    this.sorted.codes.forEach((code, i) => {
      const [x, y] = mortonDecode2(code);
      const [sx, sy] = view.toScreen(x + 0.5, y + 0.5);
      g.fillStyle = this.found.has(i) ? COLORS.z : 'rgba(232, 236, 243, 0.75)';
      g.beginPath(); g.arc(sx, sy, r, 0, Math.PI * 2); g.fill();
    });
    if (e && e.code >= 0 && e.step !== 'done') {
      const [x, y] = mortonDecode2(e.code);
      const [sx, sy] = view.toScreen(x + 0.5, y + 0.5);
      g.strokeStyle = e.step === 'outside' ? COLORS.bad : '#ffffff';
      g.lineWidth = 3;
      g.beginPath(); g.arc(sx, sy, r + 5, 0, Math.PI * 2); g.stroke();
    }
    if (e?.step === 'jump' && e.bigmin >= 0 && e.bigmin < path.length) {
      outlineBig(g, view, path[e.bigmin][0], path[e.bigmin][1]);
    }
  }
}

function outlineBig(g: CanvasRenderingContext2D, view: Canvas2D, x: number, y: number): void {
  const [ax, ay] = view.toScreen(x, y), [bx, by] = view.toScreen(x + 1, y + 1);
  g.save();
  g.strokeStyle = COLORS.z;
  g.setLineDash([4, 3]);
  g.lineWidth = 2.5;
  g.strokeRect(ax, ay, bx - ax, by - ay);
  g.restore();
}

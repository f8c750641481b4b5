/**
 * The lecture's "time to work", watched: an image (or the three matrices of a
 * product) drawn as a grid, each element in the colour of its cache line, so
 * a row-major line is a piece of a row and a Z-ordered line a small block.
 * Step the walk (rows, columns, a 3 x 3 filter; or C = A * B by the triple
 * loop or by blocks): the element read is outlined, the lines in the cache
 * are bright, and every miss is counted. The table runs every layout.
 */
import imageSourceText from '../../core/layout/image.ts?raw';
import matrixSourceText from '../../core/layout/matrix.ts?raw';
import {
  CacheSimulator, StoredImage, StoredMatrix, multiply, placeMatrices, readImage,
  type ImageReadEvent, type ImageWalk, type MatrixEvent, type MultiplyOrder, type PlanarLayout, type PlanarLayoutName,
} from '../../core/layout';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { choiceName } from '../base/choices';
import { el, selectField } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { Stepper } from '../panels/stepper';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { lineColor } from './memory-strip';

const LAYOUTS: PlanarLayoutName[] = ['row-major', 'z-order', 'tiled'];
const GAP = 1.5;

export const zgridWidget = defineWidget({
  name: 'layout-zorder',
  title: { en: 'Time to work: an image and a matrix in Z-order', ru: 'Пора поработать: изображение и матрица в Z-порядке' },
  has3d: false,
  schema: {
    task: { kind: 'enum', default: 'image', values: ['image', 'matrix'] },
    layout: { kind: 'enum', default: 'row-major', values: LAYOUTS },
    walk: { kind: 'enum', default: 'columns', values: ['rows', 'columns', 'blocks'] },
    order: { kind: 'enum', default: 'ijk', values: ['ijk', 'recursive'] },
    // Image side (8, 16, 32) or matrix size (4, 8, 16); 0: 16.
    size: { kind: 'int', default: 0, min: 0, max: 32 },
    // Tiles are 2^tile a side ('tiled').
    tile: { kind: 'int', default: 2, min: 1, max: 3 },
    lines: { kind: 'int', default: 4, min: 1, max: 64 },
    // The table of every layout holds the answers to the exercises: a slide can hide it (table=0).
    table: { kind: 'bool', default: true },
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new ZGridWidget(values, ctx);
  },
});

interface Values { task: string; layout: string; walk: string; order: string; size: number; tile: number; lines: number; table: boolean; step: number }

/** One grid on screen: the image, or A, B or C. */
interface Grid {
  name: string;
  side: number;
  base: number;
  elementBytes: number;
  layout: PlanarLayout;
  /** Where it is drawn: its left edge in world units. */
  left: number;
}

interface Read { grid: number; x: number; y: number; line: number; missed: boolean }

interface Frame {
  event: ImageReadEvent | MatrixEvent;
  reads: Read[];
  misses: number;
  total: number;
  cached: Set<number>;
}

function addressOf(g: Grid, x: number, y: number): number {
  return g.base + g.elementBytes * (g.layout.rowPart[y] + g.layout.colPart[x]);
}

/** Runs the task on one layout: its steps, each with the byte addresses read since the step before. */
function runTask(v: Values, layout: PlanarLayoutName): { grids: Grid[]; steps: { event: ImageReadEvent | MatrixEvent; addresses: number[] }[] } {
  const n = v.size;
  const steps: { event: ImageReadEvent | MatrixEvent; addresses: number[] }[] = [];
  let pending: number[] = [];
  const probe = { touch: (address: number) => { pending.push(address); } };
  const trace = (event: ImageReadEvent | MatrixEvent) => { steps.push({ event, addresses: pending }); pending = []; };
  let grids: Grid[];
  if (v.task === 'image') {
    const image = new StoredImage(layout, n, n, v.tile);
    grids = [{ name: t('image', 'изображение'), side: n, base: 0, elementBytes: 4, layout: image.layout, left: 0 }];
    readImage(image, v.walk as ImageWalk, probe, trace);
  } else {
    const m = [0, 1, 2].map(() => new StoredMatrix(layout, n, v.tile).fill((i, j) => (i + 2 * j) % 5));
    placeMatrices(m[0], m[1], m[2]);
    grids = m.map((matrix, k) => ({ name: ['A', 'B', 'C'][k], side: n, base: matrix.base, elementBytes: 8, layout: matrix.layout, left: k * (n + GAP) }));
    multiply(m[0], m[1], m[2], v.order as MultiplyOrder, probe, trace);
  }
  // The last write of C comes after the last step: it belongs to it.
  if (pending.length && steps.length) steps[steps.length - 1].addresses.push(...pending);
  return { grids, steps };
}

function newCache(lines: number): CacheSimulator {
  return new CacheSimulator([{ name: 'cache', sizeBytes: 64 * lines, lineBytes: 64, ways: lines }]);
}

/** The steps replayed through the widget's cache: what each read found, and the running counts. */
function replayTask(grids: Grid[], steps: { event: ImageReadEvent | MatrixEvent; addresses: number[] }[], lines: number): Frame[] {
  const where = new Map<number, [number, number, number]>();
  grids.forEach((g, k) => { for (let y = 0; y < g.side; y++) for (let x = 0; x < g.side; x++) where.set(addressOf(g, x, y), [k, x, y]); });
  const cache = newCache(lines);
  let misses = 0, total = 0;
  return steps.map(({ event, addresses }) => {
    const reads = addresses.map((address): Read => {
      const missed = cache.access(address, 1) > 0;
      const [grid, x, y] = where.get(address) ?? [0, -1, -1];
      return { grid, x, y, line: Math.floor(address / 64), missed };
    });
    misses += reads.filter((r) => r.missed).length;
    total += reads.length;
    return { event, reads, misses, total, cached: new Set(cache.levels[0].lines()) };
  });
}

class ZGridWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private code: CodePanel;
  private readonly codeSlot = el('div', { class: 'code-slot' });
  private readonly state = new StatePanel(t('Reads and misses', 'Чтения и промахи'));
  private readonly view: Canvas2D;
  private readonly table = el('table', { class: 'layout-table', 'data-testid': 'zorder-table' });
  private readonly tableNote = el('p', { class: 'muted layout-table-note' });
  private readonly controls = el('div', { class: 'operand-row' });
  private frames: Frame[] = [];
  private grids: Grid[] = [];

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.fixSize();
    this.code = new CodePanel(imageSourceText, 'src/core/layout/image.ts');
    this.view = new Canvas2D({ world: this.world(), label: t('The elements coloured by cache line, and the walk', 'Элементы, окрашенные по строкам кэша, и обход'), height: 340, navigable: false });
    this.view.draw = (g, view) => this.draw(g, view);
    this.view.hover = (x, y) => this.hover(x, y);
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget layout-zorder', 'data-widget': 'layout-zorder' },
      el('p', { class: 'widget-lead' }, t('Each colour is one 64-byte cache line. Step the walk: the element read is outlined in white, the lines in the cache are bright, and a read whose line is not there is a miss.', 'Каждый цвет — одна строка кэша в 64 байта. Шагайте по обходу: читаемый элемент обведён белым, строки, лежащие в кэше, яркие, а чтение, чьей строки там нет, — промах.')),
      this.controls, this.view.element, this.stepper.element,
      el('div', { class: 'panels' }, this.codeSlot, this.state.element),
      v.table ? el('section', { class: 'layout-compare' }, el('header', { class: 'panel-title' }, t('The whole walk in each layout, with this cache', 'Весь обход в каждой раскладке при этом кэше')), this.table, this.tableNote) : null);
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.cursor.onChange(() => this.show());
    this.rebuild(v.step);
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.view.dispose();
  }

  /** Size 0 means the task's default; an image side of 8, 16 or 32, a matrix of 4, 8 or 16. */
  private fixSize(): void {
    const allowed = this.v.task === 'image' ? [8, 16, 32] : [4, 8, 16];
    if (!allowed.includes(this.v.size)) this.v.size = 16;
  }

  private world() {
    const n = this.v.size;
    return this.v.task === 'matrix' ? { minX: -0.3, minY: -0.3, maxX: 3 * n + 2 * GAP + 0.3, maxY: n + 1.4 } : { minX: 0, minY: 0, maxX: n, maxY: n };
  }

  private renderControls(): void {
    const pick = (key: 'task' | 'layout' | 'walk' | 'order' | 'size' | 'tile' | 'lines', label: string, values: string[]) =>
      selectField(label, values, String(this.v[key]), (value) => {
        if (key === 'task' || key === 'layout' || key === 'walk' || key === 'order') this.v[key] = value; else this.v[key] = Number(value);
        if (key === 'task') { this.v.size = 0; this.fixSize(); }
        if (key === 'task' || key === 'size') this.view.setWorld(this.world());
        this.rebuild(0);
      }, `zorder-${key}`);
    const fields = [
      pick('task', t('task', 'задача'), ['image', 'matrix']),
      pick('layout', t('layout', 'раскладка'), LAYOUTS),
      this.v.task === 'image' ? pick('walk', t('walk', 'обход'), ['rows', 'columns', 'blocks']) : pick('order', t('loop', 'цикл'), ['ijk', 'recursive']),
      pick('size', t('size', 'размер'), this.v.task === 'image' ? ['8', '16', '32'] : ['4', '8', '16']),
      this.v.layout === 'tiled' ? pick('tile', t('tile side 2^k, k', 'сторона тайла 2^k, k'), ['1', '2', '3']) : null,
      pick('lines', t('cache lines', 'строк в кэше'), ['1', '2', '4', '8', '16', '32', '64'])];
    this.controls.replaceChildren(...fields.filter((f): f is HTMLElement => f !== null));
  }

  private rebuild(step: number): void {
    this.renderControls();
    const image = this.v.task === 'image';
    this.code = image ? new CodePanel(imageSourceText, 'src/core/layout/image.ts') : new CodePanel(matrixSourceText, 'src/core/layout/matrix.ts');
    this.codeSlot.replaceChildren(this.code.element);
    const run = runTask(this.v, this.v.layout as PlanarLayoutName);
    this.grids = run.grids;
    this.frames = replayTask(run.grids, run.steps, this.v.lines);
    this.fillTable();
    this.cursor.reset(this.frames.length, step);
    this.show();
  }

  private fillTable(): void {
    if (!this.v.table) return;
    const variants = this.v.task === 'image' ? ['rows', 'columns', 'blocks'] : ['ijk', 'recursive'];
    const cell = (layout: PlanarLayoutName, variant: string) => {
      const values = { ...this.v, layout, ...(this.v.task === 'image' ? { walk: variant } : { order: variant }) };
      const run = runTask(values, layout);
      const last = replayTask(run.grids, run.steps, this.v.lines).at(-1);
      return last ? `${last.misses} / ${last.total}` : '—';
    };
    this.table.replaceChildren(
      el('tr', {}, el('th', {}, t('layout', 'раскладка')), ...variants.map((w) => el('th', {}, choiceName(w)))),
      ...LAYOUTS.map((layout) => el('tr', { class: layout === this.v.layout ? 'current' : '', 'data-layout': layout },
        el('td', {}, el('code', {}, layout)),
        ...variants.map((w) => el('td', { class: w === (this.v.task === 'image' ? this.v.walk : this.v.order) ? 'current' : '' }, cell(layout, w))))));
    const what = this.v.task === 'image'
      ? t(`a ${this.v.size} x ${this.v.size} float32 image (16 pixels a line)`, `изображение ${this.v.size} x ${this.v.size} из float32 (16 пикселей в строке кэша)`)
      : t(`three ${this.v.size} x ${this.v.size} float64 matrices (8 elements a line)`, `три матрицы ${this.v.size} x ${this.v.size} из float64 (8 элементов в строке кэша)`);
    this.tableNote.textContent = t(`Misses / reads for ${what}, a cache of ${this.v.lines} lines (${64 * this.v.lines} bytes), fully associative, LRU, empty at the start.`,
      `Промахи / чтения: ${what}, кэш из ${this.v.lines} строк (${64 * this.v.lines} байт), полностью ассоциативный, LRU, в начале пуст.`);
  }

  private frame(): Frame | null {
    return this.cursor.index === 0 ? null : this.frames[this.cursor.index - 1];
  }

  private show(): void {
    const f = this.frame();
    this.code.show(f?.event.step ?? null);
    const read = f?.reads.at(-1);
    const name = (r: Read) => (this.v.task === 'image' ? `(${r.x}, ${r.y})` : `${this.grids[r.grid].name}[${r.y}][${r.x}]`);
    this.state.show([
      [t('step', 'шаг'), f?.event.step ?? t('(start)', '(начало)')],
      [t('read', 'чтение'), f && f.reads.length ? f.reads.map((r) => `${name(r)} #${r.line} ${r.missed ? t('miss', 'промах') : t('hit', 'попадание')}`).join(', ') : '—'],
      [t('misses / reads so far', 'промахов / чтений'), f ? `${f.misses} / ${f.total}` : '0 / 0'],
      [t('cache', 'кэш'), `${f?.cached.size ?? 0} / ${this.v.lines} ${t('lines', 'строк')}`],
      [t('layout', 'раскладка'), this.v.layout === 'tiled' ? `tiled, ${2 ** this.v.tile} x ${2 ** this.v.tile}` : this.v.layout],
    ]);
    this.stepper.caption(this.caption(f, read));
    this.view.requestDraw();
    this.ctx.onState?.({ ...this.v, step: this.cursor.index });
  }

  private caption(f: Frame | null, read: Read | undefined): string {
    if (!f) {
      return this.v.task === 'image'
        ? t(`Read the image by ${this.v.walk}. The cache is empty; press →.`, `Читаем изображение: ${this.v.walk === 'rows' ? 'по строкам' : this.v.walk === 'columns' ? 'по столбцам' : 'фильтром 3 x 3'}. Кэш пуст; нажмите →.`)
        : t(`C = A * B by the ${this.v.order} loop. The cache is empty; press →.`, `C = A * B, цикл ${this.v.order}. Кэш пуст; нажмите →.`);
    }
    const e = f.event;
    if (e.step === 'centre') return t(`Next output pixel (${e.x}, ${e.y}): its 3 x 3 neighbourhood comes next.`, `Следующий пиксель результата (${e.x}, ${e.y}): дальше читаем его окрестность 3 x 3.`);
    if (e.step === 'block') return t(`A block: rows ${e.i}..${e.i + e.rows - 1}, columns ${e.j}..${e.j + e.cols - 1} of C, from k = ${e.k}.`, `Блок: строки ${e.i}..${e.i + e.rows - 1}, столбцы ${e.j}..${e.j + e.cols - 1} матрицы C, начиная с k = ${e.k}.`);
    const misses = f.reads.filter((r) => r.missed).length;
    const what = this.v.task === 'image' && read
      ? t(`Pixel (${read.x}, ${read.y}), line #${read.line}`, `Пиксель (${read.x}, ${read.y}), строка #${read.line}`)
      : 'i' in e ? t(`C[${e.i}][${e.j}] += A[${e.i}][${e.k}] * B[${e.k}][${e.j}]`, `C[${e.i}][${e.j}] += A[${e.i}][${e.k}] * B[${e.k}][${e.j}]`) : '';
    const extra = f.reads.some((r) => r.grid === 2) && e.step === 'multiply-add' ? t(' (and the C element of the last sum written)', ' (и записан элемент C предыдущей суммы)') : '';
    return `${what}${extra}: ${misses === 0 ? t('in the cache.', 'в кэше.') : t(`${misses} miss${misses > 1 ? 'es' : ''}.`, `промахов: ${misses}.`)} ${t(`So far ${f.misses} misses in ${f.total} reads.`, `Всего ${f.misses} промахов на ${f.total} чтений.`)}`;
  }

  private hover(x: number, y: number): string | null {
    for (const g of this.grids) {
      const cx = Math.floor(x - g.left), cy = Math.floor(y);
      if (cx >= 0 && cy >= 0 && cx < g.side && cy < g.side) {
        const a = addressOf(g, cx, cy);
        return this.v.task === 'image'
          ? t(`(${cx}, ${cy}): index ${(a - g.base) / g.elementBytes}, line #${Math.floor(a / 64)}`, `(${cx}, ${cy}): индекс ${(a - g.base) / g.elementBytes}, строка #${Math.floor(a / 64)}`)
          : t(`${g.name}[${cy}][${cx}]: line #${Math.floor(a / 64)}`, `${g.name}[${cy}][${cx}]: строка #${Math.floor(a / 64)}`);
      }
    }
    return null;
  }

  private draw(g: CanvasRenderingContext2D, view: Canvas2D): void {
    const f = this.frame();
    const cached = f?.cached ?? new Set<number>();
    const rect = (grid: Grid, x: number, y: number) => {
      const [ax, ay] = view.toScreen(grid.left + x, y), [bx, by] = view.toScreen(grid.left + x + 1, y + 1);
      return [ax, ay, bx - ax, by - ay] as const;
    };
    for (const grid of this.grids) {
      for (let y = 0; y < grid.side; y++) {
        for (let x = 0; x < grid.side; x++) {
          const line = Math.floor(addressOf(grid, x, y) / 64);
          const [rx, ry, rw, rh] = rect(grid, x, y);
          g.fillStyle = lineColor(line);
          g.globalAlpha = cached.has(line) ? 0.85 : 0.2;
          g.fillRect(rx + 0.5, ry + 0.5, rw - 1, rh - 1);
        }
      }
      g.globalAlpha = 1;
      if (this.grids.length > 1) {
        const [lx, ly] = view.toScreen(grid.left + grid.side / 2, grid.side + 0.7);
        g.fillStyle = '#c9d1dc';
        g.font = '15px ui-monospace, monospace';
        g.textAlign = 'center';
        g.fillText(grid.name, lx, ly);
        g.textAlign = 'left';
      }
    }
    // The path of the image reads so far (the last 64), then the current reads outlined.
    if (f && this.v.task === 'image') {
      const upTo = this.frames.slice(Math.max(0, this.cursor.index - 64), this.cursor.index).flatMap((fr) => fr.reads);
      g.strokeStyle = 'rgba(255, 255, 255, 0.55)';
      g.lineWidth = 1.5;
      g.beginPath();
      upTo.forEach((r, i) => {
        const [sx, sy] = view.toScreen(r.x + 0.5, r.y + 0.5);
        if (i === 0) g.moveTo(sx, sy); else g.lineTo(sx, sy);
      });
      g.stroke();
      const e = f.event;
      if ('reads' in e && this.v.walk === 'blocks') {
        const centre = [...this.frames.slice(0, this.cursor.index)].reverse().find((fr) => fr.event.step === 'centre')?.event as ImageReadEvent | undefined;
        if (centre) {
          const [ax, ay] = view.toScreen(Math.max(0, centre.x - 1), Math.max(0, centre.y - 1));
          const [bx, by] = view.toScreen(Math.min(this.v.size, centre.x + 2), Math.min(this.v.size, centre.y + 2));
          g.strokeStyle = '#ffb454';
          g.lineWidth = 2;
          g.strokeRect(ax, ay, bx - ax, by - ay);
        }
      }
    }
    for (const r of f?.reads ?? []) {
      if (r.x < 0) continue;
      const [rx, ry, rw, rh] = rect(this.grids[r.grid], r.x, r.y);
      g.strokeStyle = r.missed ? '#ff6b6b' : '#ffffff';
      g.lineWidth = 3;
      g.strokeRect(rx + 1.5, ry + 1.5, rw - 3, rh - 3);
    }
  }
}

/**
 * Memory as the cache sees it: a strip of 64-byte lines in address order,
 * each line a box holding the nodes that sit in it (coloured by the line, so
 * the tree beside it shows which nodes share a line), empty slots hatched,
 * the leaves' data after the nodes. Lines in the cache are lit; the lines of
 * the current step flash green (hit) or red (miss). Long memories keep only
 * the lines a walk touches, with the gaps between them marked.
 */
import { el } from '../base/dom';
import { t } from '../base/i18n';

/** Eight hues far apart: neighbouring lines never share a colour. */
const PALETTE = ['#5fb3ff', '#ffb454', '#9be37a', '#f07178', '#c792ea', '#89ddff', '#ffcb6b', '#e6a2ff'];

/** Drawn width of a line in CSS pixels (the .mem-line width), to know which labels fit. */
const LINE_PX = 128;

export function lineColor(line: number): string {
  return PALETTE[((line % PALETTE.length) + PALETTE.length) % PALETTE.length];
}

/** What one slot of memory holds: a node of the tree (its label), leaf data, or nothing of the tree. */
export interface StripSlot {
  address: number;
  bytes: number;
  node: number;
  label: string;
  kind: 'node' | 'empty' | 'data' | 'header';
}

export interface StripMarks {
  /** Lines in the cache after this step. */
  cached: Set<number>;
  /** Lines touched by this step and where they were found (0: in the cache; 1: missed). */
  touched: Map<number, number>;
  /** The node the step is at. */
  current: number;
  /** Nodes visited so far. */
  visited: Set<number>;
}

export class MemoryStrip {
  readonly element: HTMLElement;
  private readonly body: HTMLElement;
  private readonly lineBoxes = new Map<number, HTMLElement>();
  private readonly nodeCells = new Map<number, HTMLElement>();
  private readonly header: HTMLElement;

  constructor(title: string, private readonly lineBytes = 64) {
    this.header = el('header', { class: 'panel-title' }, title);
    this.body = el('div', { class: 'mem-strip', 'data-testid': 'memory-strip' });
    const legend = el('div', { class: 'mem-legend' },
      el('span', { class: 'mem-cell node', style: '--c: #5fb3ff' }, '3'), t('a node (its number)', 'узел (его номер)'),
      el('span', { class: 'mem-cell current' }, '5'), t('the current node', 'текущий узел'),
      el('span', { class: 'mem-cell empty' }), t('not of this tree: padding or other objects', 'не этого дерева: пропуск или чужие объекты'),
      el('span', { class: 'mem-cell header' }), t('heap header', 'заголовок кучи'),
      el('span', { class: 'mem-cell data' }), t('leaf data', 'данные листьев'),
      el('span', { class: 'mem-swatch hit' }), t('read, in the cache', 'прочитана, в кэше'),
      el('span', { class: 'mem-swatch miss' }), t('read, missed', 'прочитана, промах'));
    this.element = el('section', { class: 'mem-panel' }, this.header, this.body, legend);
  }

  /**
   * Lays the strip out: the slots given (nodes, empty slots, data), grouped
   * into lines. `only` keeps just those lines (a long memory), marking gaps.
   */
  setSlots(slots: StripSlot[], only?: Set<number>, note?: string): void {
    this.body.replaceChildren();
    this.lineBoxes.clear();
    this.nodeCells.clear();
    const byLine = new Map<number, StripSlot[]>();
    for (const s of slots) {
      // A slot straddling two lines is drawn in each, clipped.
      const first = Math.floor(s.address / this.lineBytes), last = Math.floor((s.address + s.bytes - 1) / this.lineBytes);
      for (let line = first; line <= last; line++) {
        const from = Math.max(s.address, line * this.lineBytes), to = Math.min(s.address + s.bytes, (line + 1) * this.lineBytes);
        if (!byLine.has(line)) byLine.set(line, []);
        byLine.get(line)!.push({ ...s, address: from, bytes: to - from });
      }
    }
    const lines = [...byLine.keys()].filter((l) => !only || only.has(l)).sort((a, b) => a - b);
    let previous = -1;
    for (const line of lines) {
      if (previous >= 0 && line > previous + 1) {
        this.body.append(el('div', { class: 'mem-gap', title: t(`${line - previous - 1} lines not shown`, `не показано строк: ${line - previous - 1}`) }, '…'));
      }
      previous = line;
      const box = el('div', { class: 'mem-line', 'data-line': line, style: `--c: ${lineColor(line)}` });
      const label = el('span', { class: 'mem-line-label' }, `#${line}`);
      const cells = el('div', { class: 'mem-cells' });
      let at = line * this.lineBytes;
      const parts = byLine.get(line)!.sort((a, b) => a.address - b.address);
      for (const s of parts) {
        if (s.address > at) cells.append(this.cell({ address: at, bytes: s.address - at, node: -1, label: '', kind: 'empty' }));
        cells.append(this.cell(s));
        at = s.address + s.bytes;
      }
      if (at < (line + 1) * this.lineBytes) cells.append(this.cell({ address: at, bytes: (line + 1) * this.lineBytes - at, node: -1, label: '', kind: 'empty' }));
      box.append(cells, label);
      this.body.append(box);
      this.lineBoxes.set(line, box);
    }
    if (note) this.body.append(el('p', { class: 'mem-note' }, note));
  }

  private cell(s: StripSlot): HTMLElement {
    const width = (100 * s.bytes) / this.lineBytes;
    const cell = el('span', {
      class: `mem-cell ${s.kind}`, style: `width: ${width}%`,
      title: s.kind === 'node' ? t(`node ${s.label}: bytes ${s.address}..${s.address + s.bytes - 1}`, `узел ${s.label}: байты ${s.address}..${s.address + s.bytes - 1}`)
        : s.kind === 'data' ? t('leaf data', 'данные листьев') : s.kind === 'header' ? t('allocator header', 'заголовок блока кучи') : t('not a node of this tree', 'не узел этого дерева'),
    }, s.kind === 'node' && s.label.length * 6.5 <= (LINE_PX * s.bytes) / this.lineBytes - 2 ? s.label : '');
    if (s.kind === 'node' && s.node >= 0 && !this.nodeCells.has(s.node)) {
      cell.dataset.node = String(s.node);
      this.nodeCells.set(s.node, cell);
    }
    return cell;
  }

  mark(marks: StripMarks): void {
    for (const [line, box] of this.lineBoxes) {
      const touched = marks.touched.get(line);
      box.classList.toggle('cached', marks.cached.has(line));
      box.classList.toggle('hit', touched === 0);
      box.classList.toggle('miss', touched !== undefined && touched > 0);
    }
    for (const [node, cell] of this.nodeCells) {
      cell.classList.toggle('current', node === marks.current);
      cell.classList.toggle('visited', node !== marks.current && marks.visited.has(node));
    }
  }
}

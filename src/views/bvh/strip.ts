/**
 * The node array as the memory holds it: nodes 0..n-1 left to right (depth
 * first, so the left child is always the next cell), with each skip link drawn
 * as an arc to the node it jumps to, "up, more exactly to the right".
 * Dual (both traversals in lockstep): under each cell two bars, the box
 * tested by the skip-link walk (orange) and by the stack walk (blue), solid on
 * a hit, hollow on a miss; below them a pointer for where each walk is.
 */
import { el } from '../base/dom';
import { t } from '../base/i18n';
import type { BvhViewNode } from './model';

const SVG = 'http://www.w3.org/2000/svg';
const CELL = 30;

export class NodeStrip {
  readonly element: HTMLElement;
  private readonly svg: SVGSVGElement;
  private cells: SVGGElement[] = [];
  private arcs: SVGPathElement[] = [];
  private bars: { skip: SVGRectElement; stack: SVGRectElement }[] = [];
  private pointers: { skip: SVGGElement; stack: SVGGElement } | null = null;
  /** The node the next frame scrolls to, and that frame's request (0: none). */
  private scrollTarget = -1;
  private scrollFrame = 0;
  private readonly header: HTMLElement;

  constructor(title: string) {
    this.svg = document.createElementNS(SVG, 'svg');
    this.svg.setAttribute('class', 'strip-svg');
    this.header = el('header', { class: 'panel-title' }, title);
    this.element = el('section', { class: 'strip-panel' }, this.header);
    const scroller = el('div', { class: 'strip-scroll' });
    scroller.append(this.svg);
    this.element.append(scroller);
  }

  /** A legend after the title (the dual strip's colours). */
  setLegend(legend: HTMLElement | null): void {
    this.header.querySelector('.bvh-strip-legend')?.remove();
    if (legend) { legend.classList.add('bvh-strip-legend'); this.header.append(legend); }
  }

  setNodes(nodes: BvhViewNode[], dual = false): void {
    const n = nodes.length;
    const width = (n + 1) * CELL + 10, height = dual ? 132 : 96;
    this.svg.setAttribute('viewBox', `0 0 ${width} ${height}`);
    this.svg.setAttribute('width', String(width));
    this.svg.setAttribute('height', String(height));
    this.svg.replaceChildren();
    this.cells = [];
    this.arcs = [];
    this.bars = [];
    this.pointers = null;
    const defs = document.createElementNS(SVG, 'defs');
    defs.innerHTML = '<marker id="strip-arrow" viewBox="0 0 8 8" refX="7" refY="4" markerWidth="5" markerHeight="5" orient="auto"><path d="M0,0 L8,4 L0,8 z" fill="#9be37a"/></marker>';
    this.svg.append(defs);
    const y = 62;
    for (const node of nodes) {
      const x0 = 5 + node.index * CELL + CELL / 2, x1 = 5 + node.skip * CELL + CELL / 2;
      const arc = document.createElementNS(SVG, 'path');
      const lift = Math.min(50, 10 + (node.skip - node.index) * 4);
      arc.setAttribute('d', `M${x0},${y - 12} C${x0},${y - 12 - lift} ${x1},${y - 12 - lift} ${x1},${y - 14}`);
      arc.setAttribute('class', 'strip-arc');
      arc.setAttribute('marker-end', 'url(#strip-arrow)');
      this.svg.append(arc);
      this.arcs.push(arc);
    }
    for (let i = 0; i <= n; i++) {
      const g = document.createElementNS(SVG, 'g');
      g.setAttribute('transform', `translate(${5 + i * CELL},${y - 12})`);
      const rect = document.createElementNS(SVG, 'rect');
      rect.setAttribute('width', String(CELL - 4)); rect.setAttribute('height', '24'); rect.setAttribute('rx', '3');
      const text = document.createElementNS(SVG, 'text');
      text.setAttribute('x', String((CELL - 4) / 2)); text.setAttribute('y', '16');
      text.textContent = i === n ? t('end', 'конец') : String(i);
      g.append(rect, text);
      g.setAttribute('class', i === n ? 'strip-cell end' : nodes[i].leaf ? 'strip-cell leaf' : 'strip-cell');
      this.svg.append(g);
      this.cells.push(g);
      if (dual && i < n) {
        const bar = (kind: 'skip' | 'stack', by: number) => {
          const r = document.createElementNS(SVG, 'rect');
          r.setAttribute('x', '1'); r.setAttribute('y', String(by)); r.setAttribute('width', String(CELL - 6)); r.setAttribute('height', '5'); r.setAttribute('rx', '1');
          r.setAttribute('class', `bvh-bar ${kind}`);
          g.append(r);
          return r;
        };
        this.bars.push({ skip: bar('skip', 28), stack: bar('stack', 36) });
      }
    }
    if (dual) {
      // The labels on two rows, so that the walks on neighbouring cells do not print over each other.
      const pointer = (kind: 'skip' | 'stack', label: string) => {
        const p = document.createElementNS(SVG, 'g');
        p.setAttribute('class', `bvh-pointer ${kind}`);
        const tri = document.createElementNS(SVG, 'path');
        tri.setAttribute('d', 'M0,0 L6,9 L-6,9 z');
        const text = document.createElementNS(SVG, 'text');
        text.setAttribute('y', kind === 'skip' ? '21' : '34');
        text.textContent = label;
        p.append(tri, text);
        this.svg.append(p);
        return p;
      };
      this.pointers = { skip: pointer('skip', 'skip'), stack: pointer('stack', t('stack', 'стек')) };
    }
  }

  /** Dual marks: where each walk is, the boxes each has tested, the skip link just followed. */
  markDual(skip: { current: number; tested: Map<number, boolean> }, stack: { current: number; tested: Map<number, boolean> }, followed: number | null): void {
    this.cells.forEach((g, i) => {
      const base = g.getAttribute('class')!.replace(/ (current|visited|bvh-stack-at)/g, '');
      g.setAttribute('class', `${base}${i === skip.current ? ' current' : ''}${i === stack.current ? ' bvh-stack-at' : ''}`);
    });
    const barClass = (kind: string, hit: boolean | undefined) => `bvh-bar ${kind}${hit === undefined ? '' : hit ? ' hit' : ' miss'}`;
    this.bars.forEach((b, i) => {
      b.skip.setAttribute('class', barClass('skip', skip.tested.get(i)));
      b.stack.setAttribute('class', barClass('stack', stack.tested.get(i)));
    });
    this.arcs.forEach((a, i) => a.setAttribute('class', i === followed ? 'strip-arc followed' : 'strip-arc'));
    if (this.pointers) {
      const same = skip.current >= 0 && skip.current === stack.current;
      const place = (p: SVGGElement, node: number, dx: number, anchor: string) => {
        p.style.display = node >= 0 && node < this.cells.length ? '' : 'none';
        p.setAttribute('transform', `translate(${5 + node * CELL + (CELL - 4) / 2 + dx},${50 + 44})`);
        p.querySelector('text')!.setAttribute('text-anchor', anchor);
      };
      place(this.pointers.skip, skip.current, same ? -5 : 0, 'middle');
      place(this.pointers.stack, stack.current, same ? 5 : 0, 'middle');
    }
    this.scrollTo(skip.current >= 0 ? skip.current : stack.current);
  }

  /** Lights the current node, the visited ones and the skip link just followed. */
  mark(current: number, visited: Set<number>, followed: number | null): void {
    this.cells.forEach((g, i) => {
      const base = g.getAttribute('class')!.replace(/ (current|visited)/g, '');
      g.setAttribute('class', `${base}${i === current ? ' current' : visited.has(i) ? ' visited' : ''}`);
    });
    this.arcs.forEach((a, i) => a.setAttribute('class', i === followed ? 'strip-arc followed' : 'strip-arc'));
    this.scrollTo(current);
  }

  /**
   * Scrolls the strip to node `current` on the next frame: reading the scroll position here,
   * in the middle of a step's writes, made the browser lay the page out once for this read
   * and again for the rest of the step.
   */
  private scrollTo(current: number): void {
    this.scrollTarget = current;
    if (this.scrollFrame) return;
    this.scrollFrame = requestAnimationFrame(() => {
      this.scrollFrame = 0;
      if (!this.cells[this.scrollTarget]) return;
      const scroller = this.element.querySelector('.strip-scroll') as HTMLElement;
      const x = this.scrollTarget * CELL;
      if (x < scroller.scrollLeft || x > scroller.scrollLeft + scroller.clientWidth - CELL) scroller.scrollLeft = Math.max(0, x - scroller.clientWidth / 2);
    });
  }
}

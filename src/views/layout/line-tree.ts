/**
 * The tree with each node filled in the colour of the cache line it sits in
 * (the same colours as the memory strip): a layout that keeps a parent and
 * its children in one line shows as patches of one colour; the pointer layout
 * as confetti. Laid out by d3-hierarchy's tidy tree.
 */
import { hierarchy, tree as tidyTree } from 'd3-hierarchy';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { lineColor } from './memory-strip';

export interface LineTreeNode {
  id: number;
  parent: number;
  label: string;
  leaf: boolean;
  /** The cache line of the node's first byte. */
  line: number;
}

interface Shape { id: number; children: Shape[] }

const SVG = 'http://www.w3.org/2000/svg';
const MAX_DRAWN = 255;

export class LineTree {
  readonly element: HTMLElement;
  private readonly svg: SVGSVGElement;
  private readonly groups = new Map<number, SVGGElement>();
  private readonly note = el('p', { class: 'stack-empty' });

  constructor(title: string, private readonly height = 250) {
    this.svg = document.createElementNS(SVG, 'svg');
    this.svg.setAttribute('class', 'tree-svg line-tree');
    this.svg.setAttribute('role', 'img');
    this.svg.setAttribute('aria-label', title);
    this.element = el('section', { class: 'tree-panel' }, el('header', { class: 'panel-title' }, title), this.svg, this.note);
  }

  /** Draws the tree; returns false (and shows a note) when it is too big to draw. */
  setTree(nodes: LineTreeNode[]): boolean {
    this.svg.replaceChildren();
    this.groups.clear();
    const drawable = nodes.length <= MAX_DRAWN;
    this.svg.style.display = drawable ? '' : 'none';
    this.note.hidden = drawable;
    if (!drawable) {
      this.note.textContent = t(`${nodes.length} nodes: too many to draw; the strip below shows the lines the ray touches.`,
        `${nodes.length} узлов — слишком много для рисунка; полоса ниже показывает строки, которых касается луч.`);
      return false;
    }
    const byId = new Map(nodes.map((n) => [n.id, n]));
    const shapes = new Map<number, Shape>(nodes.map((n) => [n.id, { id: n.id, children: [] }]));
    let root: Shape | undefined;
    for (const n of nodes) {
      if (n.parent < 0) root = shapes.get(n.id);
      else shapes.get(n.parent)?.children.push(shapes.get(n.id)!);
    }
    if (!root) return false;
    const layout = tidyTree<Shape>().nodeSize([22, 40])(hierarchy(root));
    let minX = Infinity, maxX = -Infinity, maxY = 0;
    layout.each((p) => { minX = Math.min(minX, p.x); maxX = Math.max(maxX, p.x); maxY = Math.max(maxY, p.y); });
    this.svg.setAttribute('viewBox', `${minX - 16} -16 ${maxX - minX + 32} ${maxY + 40}`);
    this.svg.style.height = `${Math.min(this.height, Math.max(120, maxY + 40))}px`;
    const edges = document.createElementNS(SVG, 'g');
    edges.setAttribute('class', 'tree-edges');
    for (const link of layout.links()) {
      const line = document.createElementNS(SVG, 'line');
      line.setAttribute('x1', String(link.source.x)); line.setAttribute('y1', String(link.source.y));
      line.setAttribute('x2', String(link.target.x)); line.setAttribute('y2', String(link.target.y));
      edges.append(line);
    }
    this.svg.append(edges);
    layout.each((p) => {
      const n = byId.get(p.data.id)!;
      const g = document.createElementNS(SVG, 'g');
      g.setAttribute('class', 'line-node');
      g.setAttribute('transform', `translate(${p.x},${p.y})`);
      g.setAttribute('data-node', String(n.id));
      const shape = document.createElementNS(SVG, n.leaf ? 'rect' : 'circle');
      if (n.leaf) {
        shape.setAttribute('x', '-8'); shape.setAttribute('y', '-8'); shape.setAttribute('width', '16'); shape.setAttribute('height', '16'); shape.setAttribute('rx', '3');
      } else {
        shape.setAttribute('r', '9');
      }
      shape.setAttribute('style', `fill: ${lineColor(n.line)}`);
      const text = document.createElementNS(SVG, 'text');
      text.setAttribute('y', '4');
      text.textContent = n.label;
      const title = document.createElementNS(SVG, 'title');
      title.textContent = t(`node ${n.label}, cache line #${n.line}`, `узел ${n.label}, строка кэша #${n.line}`);
      g.append(shape, text, title);
      this.svg.append(g);
      this.groups.set(n.id, g);
    });
    return true;
  }

  mark(current: number, visited: Set<number>): void {
    for (const [id, g] of this.groups) {
      g.classList.toggle('current', id === current);
      g.classList.toggle('visited', id !== current && visited.has(id));
    }
  }
}

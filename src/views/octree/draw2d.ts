/**
 * The quadtree traversal in 2D: the cells, the leaves entered tinted, the path
 * of nested nodes down to the current one (brightest), the sub-node numbers of
 * the current inner node, the segments (tested yellow, the hit green) and the
 * ray with the current node's parameters tx0, ty0, tx1, ty1, txm, tym marked.
 */
import type { QuadtreeCell } from '../../core/octree';
import type { Segment2 } from '../../core/scenes/scenes2d';
import type { Ray } from '../../core/types';
import type { Canvas2D } from '../base/canvas2d';
import { fillRect, label, line } from '../base/draw2d';
import { drawRay } from '../base/ray2d';
import type { OctreeWalk } from './walk';

export function drawQuadtree2d(
  g: CanvasRenderingContext2D, view: Canvas2D, cells: QuadtreeCell[], segments: Segment2[], ray: Ray, f: OctreeWalk,
): void {
  const square = (c: QuadtreeCell, fill: string | null, stroke?: string, width?: number) =>
    fillRect(g, view, c.min[0], c.min[1], c.min[0] + c.size, c.min[1] + c.size, fill, stroke, width);
  for (const n of f.leaves) if (cells[n]) square(cells[n], 'rgba(95, 179, 255, 0.12)');
  for (const c of cells) square(c, null, c.depth === 0 ? '#56627a' : 'rgba(120, 135, 160, 0.55)', c.depth === 0 ? 2 : 1);
  // The path of nested nodes to the current one, the current one brightest.
  f.path.forEach((n, i) => {
    if (!cells[n]) return;
    const last = i === f.path.length - 1;
    square(cells[n], last ? 'rgba(255, 180, 84, 0.18)' : null, last ? '#ffb454' : 'rgba(255, 180, 84, 0.45)', last ? 3 : 1.5);
  });
  // Sub-node numbers (real) of the current inner node's children.
  const cur = cells[f.node];
  if (cur && !cur.leaf) {
    const h = cur.size / 2;
    for (let c = 0; c < 4; c++) {
      const x = cur.min[0] + (c & 2 ? h : 0) + h / 2, y = cur.min[1] + (c & 1 ? h : 0) + h / 2;
      label(g, view, x, y, `${c}`, 'rgba(255, 203, 107, 0.9)', Math.min(22, Math.max(11, view.scale * h * 0.18)));
    }
  }
  const e = f.event;
  const tested = new Set<number>(e?.step === 'leaf-test' && 'segments' in e ? e.segments : []);
  segments.forEach((s, i) => {
    const hit = f.hit?.id === i;
    line(g, view, s.a[0], s.a[1], s.b[0], s.b[1], hit ? '#9be37a' : tested.has(i) ? '#ffcb6b' : '#c9d1dc', hit || tested.has(i) ? 4 : 2);
  });
  // The parameters of the current node on the ray.
  const marks: { t: number; label: string; color: string }[] = [];
  if (f.t0 && f.t1) {
    marks.push({ t: f.t0[0], label: 'tx0', color: '#f07178' }, { t: f.t0[1], label: 'ty0', color: '#5fb3ff' });
    marks.push({ t: f.t1[0], label: 'tx1', color: '#f07178' }, { t: f.t1[1], label: 'ty1', color: '#5fb3ff' });
  }
  const tm = f.tm.get(f.node);
  if (tm) marks.push({ t: tm[0], label: 'txm', color: '#ffcb6b' }, { t: tm[1], label: 'tym', color: '#c792ea' });
  if (f.hit) marks.push({ t: f.hit.t, label: 'hit', color: '#9be37a' });
  const len = Math.hypot(ray.direction[0], ray.direction[1]) || 1;
  drawRay(g, view, ray, 2.2 / len, marks);
}

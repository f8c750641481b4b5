/**
 * The BIH traversal in 2D: the boxes, the current node's box with its two
 * planes (clipL, clipR) and the slab between them shaded as a gap or an
 * overlap, the stacked nodes, the ray with tNear / tFar and, at a visit, the
 * children's clipped intervals as two bars beside the ray.
 */
import type { BihTree } from '../../core/bih';
import type { Box2 } from '../../core/scenes/scenes2d';
import type { Ray } from '../../core/types';
import type { Canvas2D } from '../base/canvas2d';
import { drawRay } from '../base/ray2d';
import { S } from './strings';
import type { BihVisit, BihWalk } from './walk';

export const LEFT_COLOUR = '#5fb3ff', RIGHT_COLOUR = '#f07178';
export const GAP_FILL = 'rgba(155, 227, 122, 0.16)', OVERLAP_FILL = 'rgba(199, 146, 234, 0.28)';

/** What the picture is of: the scene's boxes, the tree and its node boxes (6 numbers a node). */
export interface BihScene2 { boxes: Box2[]; tree: BihTree; nodeBoxes: Float64Array }

export function drawBih2d(g: CanvasRenderingContext2D, view: Canvas2D, scene: BihScene2, ray: Ray, w: BihWalk): void {
  const nb = scene.nodeBoxes, e = w.event;
  const rect = (n: number) => {
    const [ax, ay] = view.toScreen(nb[6 * n], nb[6 * n + 1]), [bx, by] = view.toScreen(nb[6 * n + 3], nb[6 * n + 4]);
    return { x: ax, y: by, w: bx - ax, h: ay - by };
  };
  const root = rect(0);
  g.strokeStyle = '#56627a'; g.lineWidth = 1.5; g.strokeRect(root.x, root.y, root.w, root.h);
  const current = e ? e.node : -1;
  const tested = new Set<number>(e?.step === 'leaf-test' ? e.items : []);
  // The boxes (the scene's items).
  scene.boxes.forEach((b, i) => {
    const [ax, ay] = view.toScreen(b.min[0], b.min[1]), [bx, by] = view.toScreen(b.max[0], b.max[1]);
    const hit = w.hit?.item === i;
    g.fillStyle = hit ? 'rgba(155, 227, 122, 0.6)' : tested.has(i) ? 'rgba(255, 203, 107, 0.45)' : 'rgba(201, 209, 220, 0.2)';
    g.strokeStyle = hit ? '#9be37a' : tested.has(i) ? '#ffcb6b' : '#c9d1dc';
    g.lineWidth = 1.5;
    g.fillRect(ax, by, bx - ax, ay - by);
    g.strokeRect(ax, by, bx - ax, ay - by);
    g.fillStyle = '#8b95a7'; g.font = '14px ui-monospace, monospace';
    g.fillText(String(i), ax + 2, by + 13);
  });
  // The current node: its box, and for an inner node the two planes and what lies between them.
  if (current >= 0 && nb[6 * current] <= nb[6 * current + 3]) {
    const r = rect(current);
    g.save();
    g.strokeStyle = '#ffb454'; g.lineWidth = 2.5; g.setLineDash([7, 5]);
    g.strokeRect(r.x, r.y, r.w, r.h);
    g.restore();
    if (!scene.tree.isLeaf(current)) drawPlanes(g, view, scene, current);
  }
  for (const s of w.stack) {
    const r = rect(s.node);
    if (r.w < 0 || r.h < 0) continue;
    g.strokeStyle = 'rgba(255, 180, 84, 0.5)'; g.lineWidth = 1; g.strokeRect(r.x, r.y, r.w, r.h);
  }
  const marks = w.interval ? [
    { t: w.interval[0], label: 'tNear', color: '#89ddff' },
    { t: w.interval[1], label: 'tFar', color: '#c792ea' },
  ] : [];
  const len = Math.hypot(ray.direction[0], ray.direction[1]) || 1;
  if (e?.step === 'visit') drawChildIntervals(g, view, ray, e);
  drawRay(g, view, ray, 3 / len, marks);
  if (w.hit) {
    const [x, y] = view.toScreen(ray.origin[0] + ray.direction[0] * w.hit.t, ray.origin[1] + ray.direction[1] * w.hit.t);
    g.fillStyle = '#9be37a'; g.beginPath(); g.arc(x, y, 6, 0, Math.PI * 2); g.fill();
  }
}

/** The node's two planes across its box, and the slab between them: a gap (green) or an overlap (violet). */
function drawPlanes(g: CanvasRenderingContext2D, view: Canvas2D, scene: BihScene2, node: number): void {
  const nb = scene.nodeBoxes, axis = scene.tree.axis(node);
  const lo = nb[6 * node + axis], hi = nb[6 * node + 3 + axis];
  const clamp = (x: number) => Math.min(hi, Math.max(lo, x));
  const clipL = scene.tree.clipL(node), clipR = scene.tree.clipR(node);
  const at = (value: number, which: 0 | 1): [number, number] => {
    const p = [nb[6 * node], nb[6 * node + 1]];
    const q = [nb[6 * node + 3], nb[6 * node + 4]];
    const point = which === 0 ? p : q;
    point[axis] = value;
    return view.toScreen(point[0], point[1]);
  };
  // The slab between the planes.
  if (Number.isFinite(clipL) && Number.isFinite(clipR) && clipL !== clipR) {
    const [a0, a1] = [clamp(Math.min(clipL, clipR)), clamp(Math.max(clipL, clipR))];
    const [x0, y0] = at(a0, 0), [x1, y1] = at(a1, 1);
    g.fillStyle = clipL < clipR ? GAP_FILL : OVERLAP_FILL;
    g.fillRect(Math.min(x0, x1), Math.min(y0, y1), Math.abs(x1 - x0), Math.abs(y1 - y0));
    const [mx, my] = [(x0 + x1) / 2, (y0 + y1) / 2];
    g.fillStyle = clipL < clipR ? '#9be37a' : '#c792ea';
    g.font = 'bold 14px ui-monospace, monospace';
    g.textAlign = 'center';
    g.fillText(clipL < clipR ? S.gap() : S.overlap(), mx, axis === 0 ? Math.min(y0, y1) + 14 : my + 4);
    g.textAlign = 'left';
  }
  const line = (value: number, colour: string, label: string) => {
    if (!Number.isFinite(value)) return;
    const [x0, y0] = at(clamp(value), 0), [x1, y1] = at(clamp(value), 1);
    g.strokeStyle = colour; g.lineWidth = 3;
    g.beginPath(); g.moveTo(x0, y0); g.lineTo(x1, y1); g.stroke();
    g.fillStyle = colour; g.font = 'bold 14px ui-monospace, monospace';
    const left = label === 'clipL';
    g.fillText(label, axis === 0 ? x1 + (left ? -52 : 4) : x1 + 4, axis === 0 ? y1 - 6 : y1 + (left ? 14 : -4));
  };
  line(clipL, LEFT_COLOUR, 'clipL');
  line(clipR, RIGHT_COLOUR, 'clipR');
}

/** The ray's interval cut for each child: [tNear, t(clipL)] for the left, [t(clipR), tFar] for the right (for d > 0). */
function drawChildIntervals(g: CanvasRenderingContext2D, view: Canvas2D, ray: Ray, e: BihVisit): void {
  const o = ray.origin[e.axis], d = ray.direction[e.axis];
  if (d === 0) return;
  const tL = (e.clipL - o) / d, tR = (e.clipR - o) / d;
  const left: [number, number] = d > 0 ? [e.tNear, Math.min(e.tFar, tL)] : [Math.max(e.tNear, tL), e.tFar];
  const right: [number, number] = d > 0 ? [Math.max(e.tNear, tR), e.tFar] : [e.tNear, Math.min(e.tFar, tR)];
  const len = Math.hypot(ray.direction[0], ray.direction[1]) || 1;
  const nx = -ray.direction[1] / len, ny = ray.direction[0] / len;
  const bar = (range: [number, number], colour: string, offset: number) => {
    if (!(range[0] <= range[1]) || !Number.isFinite(range[0]) || !Number.isFinite(range[1])) return;
    const p = (tt: number) => view.toScreen(
      ray.origin[0] + ray.direction[0] * tt + nx * offset, ray.origin[1] + ray.direction[1] * tt + ny * offset);
    const [ax, ay] = p(range[0]), [bx, by] = p(range[1]);
    g.strokeStyle = colour; g.lineWidth = 5; g.lineCap = 'butt';
    g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
  };
  bar(left, LEFT_COLOUR, 0.018);
  bar(right, RIGHT_COLOUR, -0.018);
}

/** 2D drawing of kd-trees and their scenes, shared by the traversal, build and comparison widgets. */
export { drawRay, rayDrag } from '../base/ray2d';
import type { Canvas2D } from '../base/canvas2d';
import type { KdTraversalEvent } from '../../core/kdtree';
import type { Box2, Segment2 } from '../../core/scenes/scenes2d';
import type { Ray } from '../../core/types';
import { drawRay } from '../base/ray2d';
import { depthColor, type KdViewNode } from './model';

export function drawPrimitives(g: CanvasRenderingContext2D, v: Canvas2D, scene: { boxes?: Box2[]; segments?: Segment2[] }, highlight: Set<number>, hit: number): void {
  const colour = (i: number) => (i === hit ? '#9be37a' : highlight.has(i) ? '#ffcb6b' : '#c9d1dc');
  scene.boxes?.forEach((b, i) => {
    const [ax, ay] = v.toScreen(b.min[0], b.min[1]), [bx, by] = v.toScreen(b.max[0], b.max[1]);
    g.fillStyle = i === hit ? 'rgba(155, 227, 122, 0.6)' : highlight.has(i) ? 'rgba(255, 203, 107, 0.45)' : 'rgba(201, 209, 220, 0.25)';
    g.strokeStyle = colour(i);
    g.lineWidth = 1.5;
    g.fillRect(ax, by, bx - ax, ay - by);
    g.strokeRect(ax, by, bx - ax, ay - by);
  });
  scene.segments?.forEach((s, i) => {
    const [ax, ay] = v.toScreen(s.a[0], s.a[1]), [bx, by] = v.toScreen(s.b[0], s.b[1]);
    g.strokeStyle = colour(i);
    g.lineWidth = i === hit || highlight.has(i) ? 3.5 : 2;
    g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
  });
}

/** Split lines of the inner nodes, each clipped to its cell, coloured by depth; `only` limits to some nodes. */
export function drawSplits(g: CanvasRenderingContext2D, v: Canvas2D, nodes: KdViewNode[], only?: Set<number>, alpha = 1): void {
  for (const n of nodes) {
    if (!n || n.leaf || (only && !only.has(n.index))) continue;
    const { min, max } = n.cell;
    const [ax, ay] = n.axis === 0 ? v.toScreen(n.split, min[1]) : v.toScreen(min[0], n.split);
    const [bx, by] = n.axis === 0 ? v.toScreen(n.split, max[1]) : v.toScreen(max[0], n.split);
    g.save();
    g.globalAlpha = alpha;
    g.strokeStyle = depthColor(n.depth);
    g.lineWidth = Math.max(1, 3 - n.depth * 0.4);
    g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
    g.restore();
  }
}

export function fillCell(g: CanvasRenderingContext2D, v: Canvas2D, n: KdViewNode, fill: string, stroke?: string): void {
  const [ax, ay] = v.toScreen(n.cell.min[0], n.cell.min[1]), [bx, by] = v.toScreen(n.cell.max[0], n.cell.max[1]);
  g.fillStyle = fill;
  g.fillRect(ax, by, bx - ax, ay - by);
  if (stroke) {
    g.strokeStyle = stroke;
    g.lineWidth = 2;
    g.strokeRect(ax, by, bx - ax, ay - by);
  }
}

export function drawRoot(g: CanvasRenderingContext2D, v: Canvas2D, root: KdViewNode): void {
  fillCell(g, v, root, 'rgba(255,255,255,0.02)', '#56627a');
}


/**
 * The traversal at event `e` (null: before the first): leaves visited so far tinted, stacked cells and the current
 * one outlined, the splits (bright where visited), the primitives tested and hit, the ray with tNear / tSplit / tFar.
 */
export function drawKdTraversal2d(
  g: CanvasRenderingContext2D, v: Canvas2D, nodes: KdViewNode[], scene: { boxes?: Box2[]; segments?: Segment2[] }, ray: Ray,
  visited: Set<number>, e: KdTraversalEvent | null,
): void {
  drawRoot(g, v, nodes[0]);
  for (const id of visited) if (nodes[id]?.leaf) fillCell(g, v, nodes[id], 'rgba(95, 179, 255, 0.10)');
  for (const id of e?.stackNodes ?? []) fillCell(g, v, nodes[id], 'rgba(255, 180, 84, 0.10)', 'rgba(255, 180, 84, 0.6)');
  if (e) fillCell(g, v, nodes[e.node], 'rgba(255, 180, 84, 0.22)', '#ffb454');
  drawSplits(g, v, nodes, undefined, 0.35);
  drawSplits(g, v, nodes, visited, 1);
  const tested = new Set<number>(e?.step === 'leaf-test' ? e.primitives ?? [] : []);
  drawPrimitives(g, v, scene, tested, e && (e.step === 'hit' || e.step === 'leaf-test') ? e.hitPrimitive : -1);
  const marks = e ? [
    { t: e.tNear, label: 'tNear', color: '#89ddff' },
    { t: e.tSplit, label: 'tSplit', color: '#ffb454' },
    { t: e.tFar, label: 'tFar', color: '#c792ea' },
  ] : [];
  const len = Math.hypot(ray.direction[0], ray.direction[1]) || 1;
  drawRay(g, v, ray, 3 / len, marks);
}

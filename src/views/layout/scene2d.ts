/**
 * The 2D pieces the memory widget draws and walks: each kd node's cell (read
 * from the tree's own arrays), walls as thin upright quads (so a BVH over
 * triangles can stand for a 2D scene: a ray in z = 0 meets a quad exactly
 * where it crosses its wall), and the drawing of boxes and split lines.
 */
import { isLeaf, leftChild, splitAxis, splitPosition, type KdTree } from '../../core/kdtree';
import type { AABB, TriangleMesh } from '../../core/types';
import type { Box2, Segment2 } from '../../core/scenes/scenes2d';
import type { Canvas2D } from '../base/canvas2d';

export interface KdCell {
  cell: AABB;
  leaf: boolean;
  axis: number;
  split: number;
}

/** Every node's cell, from the root's box down through the splits. */
export function kdCells(tree: KdTree): KdCell[] {
  const out: KdCell[] = new Array(tree.nodeCount);
  const stack: [number, AABB][] = [[0, { min: [...tree.bounds.min], max: [...tree.bounds.max] }]];
  while (stack.length > 0) {
    const [node, cell] = stack.pop()!;
    if (isLeaf(tree, node)) { out[node] = { cell, leaf: true, axis: -1, split: NaN }; continue; }
    const axis = splitAxis(tree, node), split = splitPosition(tree, node), left = leftChild(tree, node);
    out[node] = { cell, leaf: false, axis, split };
    const below: AABB = { min: [...cell.min], max: [...cell.max] }, above: AABB = { min: [...cell.min], max: [...cell.max] };
    below.max[axis] = split;
    above.min[axis] = split;
    stack.push([left + 1, above], [left, below]);
  }
  return out;
}

/** Each wall as a quad (two triangles) from z = -h to z = h; triangle t belongs to wall t >> 1. */
export function extrudeWalls(walls: Segment2[], h = 0.01): TriangleMesh {
  const positions = new Float32Array(walls.length * 12), indices = new Uint32Array(walls.length * 6);
  walls.forEach((s, i) => {
    positions.set([s.a[0], s.a[1], -h, s.b[0], s.b[1], -h, s.b[0], s.b[1], h, s.a[0], s.a[1], h], 12 * i);
    indices.set([4 * i, 4 * i + 1, 4 * i + 2, 4 * i, 4 * i + 2, 4 * i + 3], 6 * i);
  });
  return { positions, indices };
}

export function fillBox(g: CanvasRenderingContext2D, v: Canvas2D, box: AABB, fill: string | null, stroke?: string, width = 1.5): void {
  const [ax, ay] = v.toScreen(box.min[0], box.min[1]), [bx, by] = v.toScreen(box.max[0], box.max[1]);
  const x = Math.min(ax, bx), y = Math.min(ay, by), w = Math.abs(bx - ax), h = Math.abs(by - ay);
  if (fill) { g.fillStyle = fill; g.fillRect(x, y, w, h); }
  if (stroke) { g.strokeStyle = stroke; g.lineWidth = width; g.strokeRect(x, y, w, h); }
}

/** The split line of an inner node across its cell. */
export function drawSplit(g: CanvasRenderingContext2D, v: Canvas2D, node: KdCell, color: string, width: number): void {
  const { min, max } = node.cell;
  const [ax, ay] = node.axis === 0 ? v.toScreen(node.split, min[1]) : v.toScreen(min[0], node.split);
  const [bx, by] = node.axis === 0 ? v.toScreen(node.split, max[1]) : v.toScreen(max[0], node.split);
  g.strokeStyle = color;
  g.lineWidth = width;
  g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
}

export function drawBoxes2(g: CanvasRenderingContext2D, v: Canvas2D, boxes: Box2[]): void {
  for (const b of boxes) fillBox(g, v, { min: [b.min[0], b.min[1], 0], max: [b.max[0], b.max[1], 0] }, 'rgba(201, 209, 220, 0.22)', '#c9d1dc', 1.2);
}

export function drawWalls(g: CanvasRenderingContext2D, v: Canvas2D, walls: Segment2[]): void {
  g.strokeStyle = '#c9d1dc';
  g.lineWidth = 2;
  for (const w of walls) {
    const [ax, ay] = v.toScreen(w.a[0], w.a[1]), [bx, by] = v.toScreen(w.b[0], w.b[1]);
    g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
  }
}

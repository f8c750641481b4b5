/**
 * The grid DDA in 2D: the cells walked so far, tinted and numbered in walk
 * order, the current cell outlined, the walls (tested yellow, skipped by the
 * mailbox violet and dashed, the best hit green), and the ray with tEnter,
 * tMax.x, tMax.y marked and a dashed tDelta bracket after each tMax.
 */
import type { UniformGrid } from '../../core/grid';
import type { Ray } from '../../core/types';
import type { Canvas2D } from '../base/canvas2d';
import { fillRect, fmt, freeSpot, label, LABEL_PX, line, orderColor, type LabelBox } from '../base/draw2d';
import { drawRay } from '../base/ray2d';
import { GRID_WALLS } from './scenes';
import { S } from './strings';
import { AXES, type GridWalk } from './walk';

const X_COLOUR = '#f07178', Y_COLOUR = '#5fb3ff';

export function drawGrid2d(g: CanvasRenderingContext2D, view: Canvas2D, grid: UniformGrid, ray: Ray, s: GridWalk): void {
  const { min, max } = grid.data.bounds;
  const [nx, ny] = grid.data.resolution;
  const [cx, cy] = grid.data.cellSize;
  const cell = (c: number[], fill: string | null, stroke?: string, width?: number) =>
    fillRect(g, view, min[0] + c[0] * cx, min[1] + c[1] * cy, min[0] + (c[0] + 1) * cx, min[1] + (c[1] + 1) * cy, fill, stroke, width);
  fillRect(g, view, min[0], min[1], max[0], max[1], 'rgba(255,255,255,0.02)');
  // Cells walked so far, numbered in order.
  s.cells.forEach((c, n) => cell(c, orderColor(n, Math.max(2, s.cells.length), 0.28)));
  for (let i = 0; i <= nx; i++) line(g, view, min[0] + i * cx, min[1], min[0] + i * cx, max[1], '#3a4558', 1);
  for (let j = 0; j <= ny; j++) line(g, view, min[0], min[1] + j * cy, max[0], min[1] + j * cy, '#3a4558', 1);
  if (s.current) cell(s.current, null, '#ffb454', 3);
  const size = Math.min(14, Math.max(9, view.scale * Math.min(cx, cy) * 0.28));
  s.cells.forEach((c, n) => label(g, view, min[0] + (c[0] + 0.5) * cx, min[1] + (c[1] + 0.5) * cy, String(n + 1), '#e6edf3', size));
  drawWalls(g, view, s);
  // The ray with the next crossings: tMax.x and tMax.y (and tDelta as the gap to the crossing after).
  const marks: { t: number; label: string; color: string }[] = [];
  if (!Number.isNaN(s.tEnter)) marks.push({ t: s.tEnter, label: 'tEnter', color: '#89ddff' });
  if (s.tMax && s.tDelta) {
    marks.push({ t: s.tMax[0], label: 'tMax.x', color: X_COLOUR });
    marks.push({ t: s.tMax[1], label: 'tMax.y', color: Y_COLOUR });
  }
  if (s.best) marks.push({ t: s.best.t, label: `hit ${fmt(s.best.t, 2)}`, color: '#9be37a' });
  const len = Math.hypot(ray.direction[0], ray.direction[1]) || 1;
  const end = s.event?.step === 'stop' && s.best ? Math.max(s.best.t, 0) : 2.2 / len;
  const taken = drawRay(g, view, ray, end, marks);
  if (s.tMax && s.tDelta) drawDeltas(g, view, ray, s.tMax, s.tDelta, taken);
}

/** The walls: tested ones yellow, mailbox-skipped ones violet and dashed, the best hit green. */
function drawWalls(g: CanvasRenderingContext2D, view: Canvas2D, s: GridWalk): void {
  const tested = new Set(s.tested.map((x) => x >> 1));
  const skipped = new Set(s.skipped.map((x) => x >> 1));
  GRID_WALLS.forEach((w, i) => {
    const hit = s.best !== null && s.best.triangle >> 1 === i;
    const color = hit ? '#9be37a' : skipped.has(i) ? '#c792ea' : tested.has(i) ? '#ffcb6b' : '#c9d1dc';
    const dash = skipped.has(i) && !hit && !tested.has(i) ? [8, 5] : [];
    line(g, view, w.a[0], w.a[1], w.b[0], w.b[1], color, hit || tested.has(i) || skipped.has(i) ? 4 : 2.5, dash);
    const mx = (w.a[0] + w.b[0]) / 2, my = (w.a[1] + w.b[1]) / 2;
    label(g, view, mx, my + 0.025, skipped.has(i) ? S.wallSkipped(i) : S.wall(i), color);
  });
}

/** tDelta: a bracket from each tMax to the crossing after it, dashed, beside the ray. */
function drawDeltas(g: CanvasRenderingContext2D, view: Canvas2D, ray: Ray, tMax: number[], tDelta: number[], taken: LabelBox[]): void {
  const [ox, oy] = ray.origin, [dx, dy] = ray.direction;
  const len = Math.hypot(dx, dy) || 1;
  const colors = [X_COLOUR, Y_COLOUR];
  for (let a = 0; a < 2; a++) {
    const t0 = tMax[a], t1 = t0 + tDelta[a];
    if (!Number.isFinite(t0) || !Number.isFinite(t1)) continue;
    // Above the ray for x, below it for y, so the two brackets never cover each other or the marks.
    const off = a === 0 ? 0.045 : -0.045;
    const px = -dy * off / len, py = dx * off / len;
    line(g, view, ox + dx * t0 + px, oy + dy * t0 + py, ox + dx * t1 + px, oy + dy * t1 + py, colors[a], 2, [5, 3]);
    line(g, view, ox + dx * t0, oy + dy * t0, ox + dx * t0 + px, oy + dy * t0 + py, colors[a], 1);
    line(g, view, ox + dx * t1, oy + dy * t1, ox + dx * t1 + px, oy + dy * t1 + py, colors[a], 1);
    // The name beside the bracket's middle, moved further out while it would cover the marks' names.
    const tm = (t0 + t1) / 2, text = `tDelta.${AXES[a]} = ${fmt(tDelta[a], 3)}`;
    g.font = `${LABEL_PX}px ui-monospace, monospace`;
    const w = g.measureText(text).width, h = LABEL_PX + 2;
    const spots = [1.6, 2.4, 3.2, 4, 4.8, 5.6].map((k) => {
      const [sx, sy] = view.toScreen(ox + dx * tm + px * k, oy + dy * tm + py * k);
      return { x0: sx - w / 2, y0: sy - h / 2, x1: sx + w / 2, y1: sy + h / 2 };
    });
    const box = freeSpot(taken, spots);
    const [wx, wy] = view.toWorld((box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2);
    label(g, view, wx, wy, text, colors[a]);
  }
}

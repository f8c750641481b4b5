/** A 2D ray on a Canvas2D: drawn with marks at named parameters t, and dragged by its origin or direction handle. */
import type { Canvas2D } from './canvas2d';
import { freeSpot, LABEL_PX, type LabelBox } from './draw2d';
import type { Ray } from '../../core/types';

/** The ray as a line with its origin handle and direction handle, and marks at named parameters t. */
/**
 * The ray from its origin handle, with its marks (a diamond at each t and its
 * name). Returns the boxes of the names, so a widget can place more labels
 * beside them without covering them (freeSpot in draw2d.ts).
 */
export function drawRay(g: CanvasRenderingContext2D, v: Canvas2D, ray: Ray, length: number, marks: { t: number; label: string; color: string }[], handles = true): LabelBox[] {
  const [ox, oy] = ray.origin, [dx, dy] = ray.direction;
  const at = (t: number) => v.toScreen(ox + dx * t, oy + dy * t);
  const [sx, sy] = at(0), [ex, ey] = at(length);
  g.strokeStyle = '#ff6b6b';
  g.lineWidth = 2;
  g.beginPath(); g.moveTo(sx, sy); g.lineTo(ex, ey); g.stroke();
  if (handles) {
    g.fillStyle = '#ff6b6b';
    g.beginPath(); g.arc(sx, sy, 7, 0, Math.PI * 2); g.fill();
    const [hx, hy] = directionHandle(v, ray);
    g.strokeStyle = '#ff6b6b';
    g.lineWidth = 2;
    g.beginPath(); g.arc(hx, hy, 6, 0, Math.PI * 2); g.stroke();
  }
  // The marks' names (tNear, tSplit, tFar ...) at 14 px, readable from the back row at 720p (issue #14).
  g.font = `${LABEL_PX}px ui-monospace, monospace`;
  const taken: LabelBox[] = [];
  for (const m of marks) {
    if (!Number.isFinite(m.t)) continue;
    const [x, y] = at(m.t);
    g.fillStyle = m.color;
    g.beginPath(); g.moveTo(x, y - 7); g.lineTo(x + 7, y); g.lineTo(x, y + 7); g.lineTo(x - 7, y); g.closePath(); g.fill();
    // The name above and right of its diamond; when a name already sits there, one row higher, or below.
    const w = g.measureText(m.label).width, h = LABEL_PX + 2;
    const rows = [0, 1, -2, 2, -3, 3];
    const box = freeSpot(taken, rows.map((r) => ({ x0: x + 9, y0: y - 8 - h * (r + 1) + 3, x1: x + 9 + w, y1: y - 8 - h * r + 3 })));
    g.fillText(m.label, box.x0, box.y1 - 3);
  }
  return taken;
}

/** Where the direction handle is drawn: 0.25 world units along the unit direction. */
export function directionHandle(v: Canvas2D, ray: Ray): [number, number] {
  const len = Math.hypot(ray.direction[0], ray.direction[1]) || 1;
  return v.toScreen(ray.origin[0] + (ray.direction[0] / len) * 0.25, ray.origin[1] + (ray.direction[1] / len) * 0.25);
}

/** A drag handler moving the ray's origin or its direction handle; calls `changed` on every move. */
export function rayDrag(v: Canvas2D, getRay: () => Ray, changed: (ray: Ray) => void) {
  let grabbed: 'origin' | 'direction' | null = null;
  return {
    start(x: number, y: number): boolean {
      const ray = getRay();
      const [px, py] = v.toScreen(x, y);
      const [sx, sy] = v.toScreen(ray.origin[0], ray.origin[1]);
      const [hx, hy] = directionHandle(v, ray);
      grabbed = Math.hypot(px - sx, py - sy) < 12 ? 'origin' : Math.hypot(px - hx, py - hy) < 12 ? 'direction' : null;
      return grabbed !== null;
    },
    move(x: number, y: number): void {
      const ray = getRay();
      if (grabbed === 'origin') {
        changed({ ...ray, origin: [x, y, 0] });
      } else if (grabbed === 'direction') {
        const dx = x - ray.origin[0], dy = y - ray.origin[1];
        if (Math.hypot(dx, dy) > 1e-3) changed({ ...ray, direction: [dx, dy, 0] });
      }
    },
    end(): void { grabbed = null; },
  };
}

/**
 * The keyboard's way to move the ray on a focused canvas: the arrows move the origin by `stride`
 * world units, and with Shift the left / up arrows turn the direction 5° anticlockwise, right / down
 * clockwise. Returns true when the key was one of these (the caller then keeps it from the stepper).
 */
export function rayKey(event: KeyboardEvent, ray: Ray, stride: number, changed: (ray: Ray) => void): boolean {
  const moves: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
  const move = moves[event.key];
  if (!move || event.ctrlKey || event.metaKey || event.altKey) return false;
  const [ox, oy] = ray.origin, [dx, dy] = ray.direction;
  if (event.shiftKey) {
    const turn = (event.key === 'ArrowLeft' || event.key === 'ArrowUp' ? 5 : -5) * Math.PI / 180;
    const c = Math.cos(turn), s = Math.sin(turn);
    changed({ ...ray, direction: [dx * c - dy * s, dx * s + dy * c, 0] });
  } else {
    changed({ ...ray, origin: [ox + move[0] * stride, oy + move[1] * stride, 0] });
  }
  return true;
}

/** 2D canvas primitives shared by the structure widgets: world rectangles, lines, labels, number formats, walk colours. */
import type { Canvas2D } from './canvas2d';

/** A colour along the walk: early cells blue, later ones green-yellow (i of n). */
export function orderColor(i: number, n: number, alpha = 1): string {
  const f = n <= 1 ? 0 : i / (n - 1);
  const hue = 205 - 150 * f;
  return `hsla(${hue.toFixed(0)}, 80%, 62%, ${alpha})`;
}

/** A filled world rectangle, optionally outlined. */
export function fillRect(g: CanvasRenderingContext2D, v: Canvas2D, x0: number, y0: number, x1: number, y1: number, fill: string | null, stroke?: string, width = 2): void {
  const [ax, ay] = v.toScreen(x0, y0), [bx, by] = v.toScreen(x1, y1);
  const left = Math.min(ax, bx), top = Math.min(ay, by), w = Math.abs(bx - ax), h = Math.abs(by - ay);
  if (fill) {
    g.fillStyle = fill;
    g.fillRect(left, top, w, h);
  }
  if (stroke) {
    g.strokeStyle = stroke;
    g.lineWidth = width;
    g.strokeRect(left, top, w, h);
  }
}

/** The size of a canvas label: readable from the back row of a lecture hall on a 720p projector. */
export const LABEL_PX = 14;

/** Text at a world point, centred, with a dark halo so it reads on any fill (`size` below LABEL_PX only where a label must fit a small cell). */
export function label(g: CanvasRenderingContext2D, v: Canvas2D, x: number, y: number, text: string, color = '#e6edf3', size = LABEL_PX): void {
  const [sx, sy] = v.toScreen(x, y);
  g.font = `${size}px ui-monospace, monospace`;
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.lineWidth = 3;
  g.strokeStyle = 'rgba(16, 20, 29, 0.85)';
  g.strokeText(text, sx, sy);
  g.fillStyle = color;
  g.fillText(text, sx, sy);
  g.textAlign = 'start';
  g.textBaseline = 'alphabetic';
}

/** A label's box on the canvas, in CSS pixels: what a later label must not cover. */
export interface LabelBox { x0: number; y0: number; x1: number; y1: number }

/**
 * Where a label goes so that it covers no label drawn before it: the first of
 * `spots` (candidate boxes, in the order of preference) that overlaps none of
 * `taken`, or the first spot when every one is covered. The chosen box joins
 * `taken`. Labels of marks that fall close together on a ray (tMax.x and tMax.y
 * a hair apart) then stack instead of printing over each other.
 */
export function freeSpot(taken: LabelBox[], spots: LabelBox[]): LabelBox {
  const overlaps = (a: LabelBox, b: LabelBox) => a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
  const spot = spots.find((s) => !taken.some((t) => overlaps(s, t))) ?? spots[0];
  taken.push(spot);
  return spot;
}

export function line(g: CanvasRenderingContext2D, v: Canvas2D, x0: number, y0: number, x1: number, y1: number, color: string, width = 1, dash: number[] = []): void {
  const [ax, ay] = v.toScreen(x0, y0), [bx, by] = v.toScreen(x1, y1);
  g.save();
  g.strokeStyle = color;
  g.lineWidth = width;
  g.setLineDash(dash);
  g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
  g.restore();
}

/** Number formatting for state panels: 3 decimals, ±∞ spelled out. */
export function fmt(x: number, digits = 3): string {
  if (x === Infinity) return '∞';
  if (x === -Infinity) return '−∞';
  if (Number.isNaN(x)) return '—';
  return x.toFixed(digits);
}

/**
 * The 2D canvas every structure's 2D view draws on: sharp on HiDPI screens,
 * resized with its container, with pan (drag) and zoom (wheel) over a world
 * rectangle, hover tooltips, and draggable handles (a ray's origin, a rectangle).
 *
 * A view supplies `draw(ctx, view)` in world coordinates and optionally
 * `hover(x, y)` returning a tooltip and `drag` handlers; this class owns the rest.
 * Its element carries data-drawn (base/ready.ts): false while a draw is pending.
 */
import { markDrawn } from './ready';

export interface WorldRect { minX: number; minY: number; maxX: number; maxY: number }

export interface DragHandler {
  /** Return true to take the drag (then panning does not start). */
  start(x: number, y: number): boolean;
  move(x: number, y: number): void;
  end?(): void;
}

export interface Canvas2DOptions {
  world: WorldRect;
  /** World y grows upwards (math) or downwards (screen, as in image and Z-curve pictures). */
  yUp?: boolean;
  /** Allow pan and zoom (default true). */
  navigable?: boolean;
  height?: number;
  label: string;
}

export class Canvas2D {
  readonly canvas: HTMLCanvasElement;
  readonly element: HTMLElement;
  private readonly ctx: CanvasRenderingContext2D;
  private readonly tooltip: HTMLElement;
  private readonly resizeObserver: ResizeObserver;
  private world: WorldRect;
  private zoom = 1;
  private panX = 0;
  private panY = 0;
  private cssWidth = 1;
  private cssHeight = 1;
  private frame = 0;
  /** Laid out at least once: before that a draw is at 1 px and does not count as drawn. */
  private sized = false;
  private dragging: { kind: 'pan'; x: number; y: number } | { kind: 'handle'; handler: DragHandler } | null = null;

  draw: (ctx: CanvasRenderingContext2D, view: Canvas2D) => void = () => {};
  hover: ((x: number, y: number) => string | null) | null = null;
  drag: DragHandler | null = null;

  constructor(private readonly options: Canvas2DOptions) {
    this.world = options.world;
    this.canvas = document.createElement('canvas');
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', options.label);
    this.canvas.className = 'view2d';
    this.tooltip = document.createElement('div');
    this.tooltip.className = 'tooltip';
    this.tooltip.hidden = true;
    this.element = document.createElement('div');
    this.element.className = 'canvas-wrap';
    this.element.style.height = `${options.height ?? 420}px`;
    this.element.append(this.canvas, this.tooltip);
    markDrawn(this.element, false);
    const ctx = this.canvas.getContext('2d');
    if (!ctx) throw new Error('This browser cannot draw on a 2D canvas.');
    this.ctx = ctx;
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(this.element);
    this.canvas.addEventListener('pointerdown', this.onDown);
    this.canvas.addEventListener('pointermove', this.onMove);
    this.canvas.addEventListener('pointerup', this.onUp);
    this.canvas.addEventListener('pointerleave', () => { this.tooltip.hidden = true; });
    this.canvas.addEventListener('wheel', this.onWheel, { passive: false });
    this.canvas.addEventListener('dblclick', () => this.resetView());
  }

  setWorld(world: WorldRect): void {
    this.world = world;
    this.resetView();
  }

  resetView(): void {
    this.zoom = 1;
    this.panX = 0;
    this.panY = 0;
    this.requestDraw();
  }

  /** Pixels per world unit (world fitted into the canvas, aspect kept, 16 px margin). */
  get scale(): number {
    const w = this.world.maxX - this.world.minX || 1, h = this.world.maxY - this.world.minY || 1;
    // Before the first layout the canvas is 1 px wide: keep the scale positive anyway.
    return Math.max(1e-3, Math.min((this.cssWidth - 32) / w, (this.cssHeight - 32) / h) * this.zoom);
  }

  toScreen(x: number, y: number): [number, number] {
    const s = this.scale;
    const cx = (this.world.minX + this.world.maxX) / 2, cy = (this.world.minY + this.world.maxY) / 2;
    const sx = this.cssWidth / 2 + (x - cx) * s + this.panX;
    const sy = this.cssHeight / 2 + (this.options.yUp ? -(y - cy) : y - cy) * s + this.panY;
    return [sx, sy];
  }

  toWorld(sx: number, sy: number): [number, number] {
    const s = this.scale;
    const cx = (this.world.minX + this.world.maxX) / 2, cy = (this.world.minY + this.world.maxY) / 2;
    const x = cx + (sx - this.cssWidth / 2 - this.panX) / s;
    const dy = (sy - this.cssHeight / 2 - this.panY) / s;
    return [x, this.options.yUp ? cy - dy : cy + dy];
  }

  /** Redraws on the next animation frame (many changes in one frame draw once). */
  requestDraw(): void {
    markDrawn(this.element, false);
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.render();
    });
  }

  /** Draws now: the view's draw() runs with the world transform applied. */
  render(): void {
    const dpr = window.devicePixelRatio || 1;
    const ctx = this.ctx;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, this.cssWidth, this.cssHeight);
    this.draw(ctx, this);
    if (this.sized || this.undisplayed()) markDrawn(this.element, true);
  }

  dispose(): void {
    if (this.frame) cancelAnimationFrame(this.frame);
    this.resizeObserver.disconnect();
    this.element.remove();
  }

  /** In the page but not laid out (display: none): it shows nothing, so it waits for nothing. */
  private undisplayed(): boolean {
    return this.element.isConnected && this.element.getClientRects().length === 0;
  }

  private resize(): void {
    this.sized = true;
    const rect = this.element.getBoundingClientRect();
    this.cssWidth = Math.max(1, rect.width);
    this.cssHeight = Math.max(1, rect.height);
    const dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.round(this.cssWidth * dpr);
    this.canvas.height = Math.round(this.cssHeight * dpr);
    this.canvas.style.width = `${this.cssWidth}px`;
    this.canvas.style.height = `${this.cssHeight}px`;
    this.render();
  }

  private local(event: PointerEvent | WheelEvent): [number, number] {
    const rect = this.canvas.getBoundingClientRect();
    return [event.clientX - rect.left, event.clientY - rect.top];
  }

  private readonly onDown = (event: PointerEvent) => {
    const [sx, sy] = this.local(event);
    const [x, y] = this.toWorld(sx, sy);
    if (this.drag?.start(x, y)) {
      this.dragging = { kind: 'handle', handler: this.drag };
    } else if (this.options.navigable !== false) {
      this.dragging = { kind: 'pan', x: sx, y: sy };
    } else {
      return;
    }
    this.canvas.setPointerCapture(event.pointerId);
  };

  private readonly onMove = (event: PointerEvent) => {
    const [sx, sy] = this.local(event);
    if (this.dragging?.kind === 'handle') {
      const [x, y] = this.toWorld(sx, sy);
      this.dragging.handler.move(x, y);
      return;
    }
    if (this.dragging?.kind === 'pan') {
      this.panX += sx - this.dragging.x;
      this.panY += sy - this.dragging.y;
      this.dragging.x = sx;
      this.dragging.y = sy;
      this.requestDraw();
      return;
    }
    const text = this.hover ? this.hover(...this.toWorld(sx, sy)) : null;
    this.tooltip.hidden = !text;
    if (text) {
      this.tooltip.textContent = text;
      this.tooltip.style.left = `${Math.min(sx + 14, this.cssWidth - 180)}px`;
      this.tooltip.style.top = `${sy + 14}px`;
    }
  };

  private readonly onUp = (event: PointerEvent) => {
    if (this.dragging?.kind === 'handle') this.dragging.handler.end?.();
    this.dragging = null;
    if (this.canvas.hasPointerCapture(event.pointerId)) this.canvas.releasePointerCapture(event.pointerId);
  };

  private readonly onWheel = (event: WheelEvent) => {
    if (this.options.navigable === false) return;
    event.preventDefault();
    const [sx, sy] = this.local(event);
    const factor = Math.exp(-event.deltaY * 0.0015);
    const next = Math.min(40, Math.max(0.25, this.zoom * factor));
    // Zoom about the pointer: the world point under it stays put.
    const ratio = next / this.zoom;
    this.panX = sx - this.cssWidth / 2 - (sx - this.cssWidth / 2 - this.panX) * ratio;
    this.panY = sy - this.cssHeight / 2 - (sy - this.cssHeight / 2 - this.panY) * ratio;
    this.zoom = next;
    this.requestDraw();
  };
}

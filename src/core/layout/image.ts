/**
 * The lecture's `class Image` stored row by row, in Z-order or in Z-ordered
 * tiles (planar.ts), read three ways:
 *
 *   'rows'     for each row, every pixel left to right (what row-major is made for)
 *   'columns'  for each column, every pixel top to bottom (row-major's worst case:
 *              each read is a whole row further on)
 *   'blocks'   a 3 x 3 box filter: for each pixel in row order, its square
 *              neighbourhood (clamped at the borders): local in 2D, in every direction
 *
 * `readImage` does the real work (it sums what it reads, and for 'blocks'
 * writes the filtered image) and, when given a probe, reports the byte
 * address of every pixel it reads (4 bytes a float32 pixel); the bench times
 * it without a probe and simulates it with one: the same loop either way.
 */
import type { Tracer } from '../trace';
import type { MemoryProbe } from './cache';
import { planarLayout, type PlanarLayout, type PlanarLayoutName } from './planar';
import { describe } from '../errors';

export const IMAGE_WALKS = ['rows', 'columns', 'blocks'] as const;
export type ImageWalk = (typeof IMAGE_WALKS)[number];
export const IMAGE_STEPS = ['centre', 'read'] as const;
export const imageSource = 'src/core/layout/image.ts';

export interface ImageReadEvent {
  step: (typeof IMAGE_STEPS)[number];
  /** The pixel read ('read') or the output pixel whose neighbourhood comes next ('centre'). */
  x: number;
  y: number;
  /** Its storage index. */
  index: number;
  /** Reads so far. */
  reads: number;
}

/** A float32 image in one of the planar layouts. */
export class StoredImage {
  readonly layout: PlanarLayout;
  readonly data: Float32Array;

  constructor(layout: PlanarLayoutName, width: number, height: number, tileLog2 = 2) {
    this.layout = planarLayout(layout, width, height, tileLog2);
    this.data = new Float32Array(this.layout.cells);
  }

  get width(): number { return this.layout.width; }
  get height(): number { return this.layout.height; }

  get(x: number, y: number): number {
    return this.data[this.layout.rowPart[y] + this.layout.colPart[x]];
  }

  set(x: number, y: number, value: number): void {
    this.data[this.layout.rowPart[y] + this.layout.colPart[x]] = value;
  }

  /** Fills every pixel with f(x, y). */
  fill(f: (x: number, y: number) => number): this {
    for (let y = 0; y < this.height; y++) for (let x = 0; x < this.width; x++) this.set(x, y, f(x, y));
    return this;
  }
}

export function requireImageWalk(walk: unknown): ImageWalk {
  if (typeof walk !== 'string' || !(IMAGE_WALKS as readonly string[]).includes(walk)) {
    const err = typeof walk === 'string' ? RangeError : TypeError;
    throw new err(`walk must be one of ${IMAGE_WALKS.map((w) => `'${w}'`).join(', ')}, got ${describe(walk)}`);
  }
  return walk as ImageWalk;
}

/**
 * Reads `image` along `walk` and returns the sum of what it read; 'blocks'
 * writes each pixel's 3 x 3 mean into `out` (same size, any layout) when given.
 */
export function readImage(image: StoredImage, walk: ImageWalk, probe?: MemoryProbe, trace?: Tracer<ImageReadEvent>, out?: StoredImage): number {
  requireImageWalk(walk);
  const { width, height, rowPart, colPart } = image.layout;
  const data = image.data;
  let sum = 0, reads = 0;
  // One read: the pixel's index from the two tables, its 4 bytes reported, its value added.
  const read = (x: number, y: number): number => {
    const index = rowPart[y] + colPart[x];
    probe?.touch(4 * index, 4);
    reads++;
    trace?.({ step: 'read', x, y, index, reads }); // @step read
    return data[index];
  };
  if (walk === 'rows') {
    for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) sum += read(x, y);
  } else if (walk === 'columns') {
    for (let x = 0; x < width; x++) for (let y = 0; y < height; y++) sum += read(x, y);
  } else {
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        trace?.({ step: 'centre', x, y, index: rowPart[y] + colPart[x], reads }); // @step centre
        let s = 0, n = 0;
        for (let dy = -1; dy <= 1; dy++) {
          const yy = y + dy;
          if (yy < 0 || yy >= height) continue;
          for (let dx = -1; dx <= 1; dx++) {
            const xx = x + dx;
            if (xx < 0 || xx >= width) continue;
            s += read(xx, yy);
            n++;
          }
        }
        sum += s / n;
        out?.set(x, y, s / n);
      }
    }
  }
  return sum;
}

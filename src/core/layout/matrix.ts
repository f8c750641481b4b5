/**
 * The lecture's `template <class T> class Matrix` stored row by row or in
 * Z-order (Morton), multiplied two ways:
 *
 *   'ijk'        the textbook triple loop: C[i][j] = sum over k of A[i][k] * B[k][j].
 *                A is read along a row, B down a column: row by row, each
 *                step down B's column is a whole row (n * 8 bytes) further on.
 *   'recursive'  divide and conquer (the cache-oblivious multiply of Frigo,
 *                Leiserson, Prokop, Ramachandran 1999): split the largest of
 *                the three extents (rows of C, columns of C, the sum) in half
 *                until a block is at most 8 a side, then the triple loop on
 *                the block. Each block is a quadrant of a quadrant ..., which
 *                is exactly what Z-order keeps together in memory.
 *
 * Element (i, j) is at rowPart[i] + colPart[j] (planar.ts); with a probe,
 * every read and write reports its byte address (8 bytes a float64; A, then
 * B, then C, each starting on a 4 KiB page).
 */
import type { Tracer } from '../trace';
import type { MemoryProbe } from './cache';
import { planarLayout, type PlanarLayout, type PlanarLayoutName } from './planar';
import { describe, requireInteger } from '../errors';

export const MULTIPLY_ORDERS = ['ijk', 'recursive'] as const;
export type MultiplyOrder = (typeof MULTIPLY_ORDERS)[number];
export const MATRIX_STEPS = ['multiply-add', 'block', 'block-multiply-add'] as const;
export const matrixSource = 'src/core/layout/matrix.ts';
/** A block of the recursive multiply is at most this many a side. */
export const RECURSIVE_LEAF = 8;

export interface MatrixEvent {
  step: (typeof MATRIX_STEPS)[number];
  /** C[i][j] += A[i][k] * B[k][j] ('block': the block's first row, column and k). */
  i: number;
  j: number;
  k: number;
  /** 'block': the block's extents. */
  rows: number;
  cols: number;
  depth: number;
}

/** An n x n float64 matrix in a planar layout ('row-major', 'z-order' or 'tiled'). */
export class StoredMatrix {
  readonly n: number;
  readonly layout: PlanarLayout;
  readonly data: Float64Array;
  /** Where the matrix starts in the address space its probe reports (bytes). */
  base = 0;

  constructor(layout: PlanarLayoutName, n: number, tileLog2 = 2) {
    requireInteger('n', n, 1, 1 << 12);
    this.n = n;
    // Columns are x, rows are y: element (i, j) is (x = j, y = i).
    this.layout = planarLayout(layout, n, n, tileLog2);
    this.data = new Float64Array(this.layout.cells);
  }

  get(i: number, j: number): number {
    return this.data[this.layout.rowPart[i] + this.layout.colPart[j]];
  }

  set(i: number, j: number, value: number): void {
    this.data[this.layout.rowPart[i] + this.layout.colPart[j]] = value;
  }

  fill(f: (i: number, j: number) => number): this {
    for (let i = 0; i < this.n; i++) for (let j = 0; j < this.n; j++) this.set(i, j, f(i, j));
    return this;
  }

  get bytes(): number {
    return this.data.byteLength;
  }
}

/** Gives A, B and C consecutive places in one address space, each on a 4 KiB page (for the probe). */
export function placeMatrices(a: StoredMatrix, b: StoredMatrix, c: StoredMatrix): void {
  const page = (x: number) => Math.ceil(x / 4096) * 4096;
  a.base = 0;
  b.base = page(a.bytes);
  c.base = b.base + page(b.bytes);
}

function requireOrder(order: unknown): MultiplyOrder {
  if (typeof order !== 'string' || !(MULTIPLY_ORDERS as readonly string[]).includes(order)) {
    const err = typeof order === 'string' ? RangeError : TypeError;
    throw new err(`order must be one of ${MULTIPLY_ORDERS.map((o) => `'${o}'`).join(', ')}, got ${describe(order)}`);
  }
  return order as MultiplyOrder;
}

/** C = A * B (C is overwritten). All three n x n; their layouts may differ. */
export function multiply(a: StoredMatrix, b: StoredMatrix, c: StoredMatrix, order: MultiplyOrder, probe?: MemoryProbe, trace?: Tracer<MatrixEvent>): void {
  requireOrder(order);
  if (!(a instanceof StoredMatrix) || !(b instanceof StoredMatrix) || !(c instanceof StoredMatrix)) {
    throw new TypeError('multiply(a, b, c, order): a, b and c must be StoredMatrix objects');
  }
  if (a.n !== b.n || a.n !== c.n) throw new RangeError(`multiply: the matrices must have the same size, got ${a.n}, ${b.n} and ${c.n}`);
  const n = a.n;
  const A = a.data, B = b.data, C = c.data;
  const aRow = a.layout.rowPart, aCol = a.layout.colPart, bRow = b.layout.rowPart, bCol = b.layout.colPart;
  const cRow = c.layout.rowPart, cCol = c.layout.colPart;
  const aBase = a.base, bBase = b.base, cBase = c.base;
  if (order === 'ijk') {
    for (let i = 0; i < n; i++) {
      const ra = aRow[i];
      for (let j = 0; j < n; j++) {
        const cb = bCol[j];
        let s = 0;
        for (let k = 0; k < n; k++) {
          const ia = ra + aCol[k], ib = bRow[k] + cb;
          if (probe) { probe.touch(aBase + 8 * ia, 8); probe.touch(bBase + 8 * ib, 8); }
          trace?.({ step: 'multiply-add', i, j, k, rows: 1, cols: 1, depth: 0 }); // @step multiply-add
          s += A[ia] * B[ib];
        }
        const ic = cRow[i] + cCol[j];
        probe?.touch(cBase + 8 * ic, 8);
        C[ic] = s;
      }
    }
    return;
  }
  C.fill(0);
  // The recursion on ranges [i0, i1) x [j0, j1) x [k0, k1): halve the largest until a block is small.
  const block = (i0: number, i1: number, j0: number, j1: number, k0: number, k1: number, depth: number): void => {
    const di = i1 - i0, dj = j1 - j0, dk = k1 - k0;
    if (di <= RECURSIVE_LEAF && dj <= RECURSIVE_LEAF && dk <= RECURSIVE_LEAF) {
      trace?.({ step: 'block', i: i0, j: j0, k: k0, rows: di, cols: dj, depth }); // @step block
      for (let i = i0; i < i1; i++) {
        const ra = aRow[i], rc = cRow[i];
        for (let j = j0; j < j1; j++) {
          const cb = bCol[j], ic = rc + cCol[j];
          probe?.touch(cBase + 8 * ic, 8);
          let s = C[ic];
          for (let k = k0; k < k1; k++) {
            const ia = ra + aCol[k], ib = bRow[k] + cb;
            if (probe) { probe.touch(aBase + 8 * ia, 8); probe.touch(bBase + 8 * ib, 8); }
            trace?.({ step: 'block-multiply-add', i, j, k, rows: di, cols: dj, depth }); // @step block-multiply-add
            s += A[ia] * B[ib];
          }
          C[ic] = s;
        }
      }
      return;
    }
    if (di >= dj && di >= dk) {
      const m = i0 + (di >> 1);
      block(i0, m, j0, j1, k0, k1, depth + 1); block(m, i1, j0, j1, k0, k1, depth + 1);
    } else if (dj >= dk) {
      const m = j0 + (dj >> 1);
      block(i0, i1, j0, m, k0, k1, depth + 1); block(i0, i1, m, j1, k0, k1, depth + 1);
    } else {
      // Splitting the sum: both halves add into the same block of C, one after the other.
      const m = k0 + (dk >> 1);
      block(i0, i1, j0, j1, k0, m, depth + 1); block(i0, i1, j0, j1, m, k1, depth + 1);
    }
  };
  block(0, n, 0, n, 0, n, 0);
}

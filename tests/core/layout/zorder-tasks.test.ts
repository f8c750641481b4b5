/** The lecture's "time to work": class Image and class Matrix, row by row and in Z-order, with simulated misses. */
import { describe, expect, it } from 'vitest';
import {
  CacheSimulator, StoredImage, StoredMatrix, multiply, placeMatrices, planarIndex, planarLayout, readImage, ReadCounter,
  type ImageReadEvent, type MatrixEvent, type PlanarLayoutName,
} from '../../../src/core/layout';
import { record } from '../../../src/core/trace';

describe('where (x, y) lives', () => {
  it('row-major: y * width + x', () => {
    const l = planarLayout('row-major', 5, 3);
    expect(planarIndex(l, 4, 2)).toBe(14);
    expect(l.cells).toBe(15);
  });

  it('z-order: the Morton code, x on the even bits; the grid padded to a power-of-two square', () => {
    const l = planarLayout('z-order', 4, 4);
    expect([[1, 0], [0, 1], [1, 1], [2, 0], [2, 1], [3, 3]].map(([x, y]) => planarIndex(l, x, y))).toEqual([1, 2, 3, 4, 6, 15]);
    expect(planarLayout('z-order', 5, 3).cells).toBe(64);
  });

  it('tiled: 2x2 tiles row by row, Z-order inside each, padded only to whole tiles', () => {
    const l = planarLayout('tiled', 6, 5, 1);
    // 3 x 3 tiles of 4 cells. (3, 2) is in tile (1, 1) = number 4, at (1, 0) inside it: 4 * 4 + 1.
    expect(planarIndex(l, 3, 2)).toBe(17);
    expect(planarIndex(l, 5, 4)).toBe(33);
    expect(l.cells).toBe(36);
  });

  it('every layout puts every element in a cell of its own', () => {
    for (const name of ['row-major', 'z-order', 'tiled'] as PlanarLayoutName[]) {
      const l = planarLayout(name, 13, 7, 2);
      const seen = new Set<number>();
      for (let y = 0; y < 7; y++) for (let x = 0; x < 13; x++) seen.add(planarIndex(l, x, y));
      expect(seen.size, name).toBe(91);
      expect(Math.max(...seen), name).toBeLessThan(l.cells);
    }
  });

  it('refuses unknown layouts and sizes out of range', () => {
    expect(() => planarLayout('hilbert' as never, 4, 4)).toThrow(/layout must be one of 'row-major', 'z-order', 'tiled', got "hilbert"/);
    expect(() => planarLayout('row-major', 0, 4)).toThrow(RangeError);
    expect(() => planarLayout('tiled', 4, 4, 9)).toThrow(/tileLog2/);
  });
});

/** Misses of a walk over an 8 x 8 float32 image (256 bytes) with a cache of two 64-byte lines (16 pixels each). */
function misses(layout: PlanarLayoutName, walk: 'rows' | 'columns' | 'blocks'): number {
  const image = new StoredImage(layout, 8, 8, 2);
  const cache = new CacheSimulator([{ sizeBytes: 128, lineBytes: 64, ways: 2 }]);
  readImage(image, walk, cache);
  return cache.stats()[0].misses;
}

describe('class Image: the misses of three walks, counted by hand', () => {
  it('row by row: rows read each line once (4 misses), columns miss on every second pixel (32)', () => {
    // A line holds two rows. Down a column: lines 0, 0, 1, 1, 2, 2, 3, 3, and two lines of cache cannot keep
    // line 0 until the next column comes back to it.
    expect(misses('row-major', 'rows')).toBe(4);
    expect(misses('row-major', 'columns')).toBe(32);
  });

  it('in Z-order a line is a 4 x 4 block: columns miss only when they enter a new block column (4)', () => {
    // Column 0 loads blocks (0, 0) and (0, 1); columns 1-3 find both; column 4 loads the other two.
    expect(misses('z-order', 'columns')).toBe(4);
    expect(misses('z-order', 'rows')).toBe(4);
    // 4 x 4 tiles of 64 bytes on an 8 x 8 image are the same four blocks.
    expect(misses('tiled', 'columns')).toBe(4);
  });

  it('the 3 x 3 box filter reads each pixel\'s clamped neighbourhood and writes the mean', () => {
    const image = new StoredImage('z-order', 8, 8).fill((x) => x);
    const out = new StoredImage('row-major', 8, 8);
    const counter = new ReadCounter();
    readImage(image, 'blocks', counter, undefined, out);
    // 2 neighbours at a border, 3 inside, on each axis: (2 + 6 * 3 + 2)^2 reads.
    expect(counter.reads).toBe(22 * 22);
    expect([out.get(0, 3), out.get(3, 3), out.get(7, 7)]).toEqual([0.5, 3, 6.5]);
  });

  it('every walk reads every pixel the same number of times whatever the layout, and sums the same', () => {
    for (const walk of ['rows', 'columns', 'blocks'] as const) {
      const sums = (['row-major', 'z-order', 'tiled'] as const).map((l) => readImage(new StoredImage(l, 11, 6).fill((x, y) => x * 10 + y), walk));
      expect(new Set(sums).size, walk).toBe(1);
    }
  });

  it('steps: one "read" per pixel read, and a "centre" before each neighbourhood', () => {
    const { events } = record<ImageReadEvent, number>((trace) => readImage(new StoredImage('row-major', 3, 2), 'blocks', undefined, trace));
    expect(events.filter((e) => e.step === 'centre').length).toBe(6);
    // Neighbourhoods clamped to the 3 x 2 image: 2, 3, 2 columns times 2, 2 rows.
    expect(events.filter((e) => e.step === 'read').length).toBe((2 + 3 + 2) * (2 + 2));
    expect(events[0]).toEqual({ step: 'centre', x: 0, y: 0, index: 0, reads: 0 });
    expect(() => readImage(new StoredImage('row-major', 2, 2), 'diagonal' as never)).toThrow(/walk must be one of 'rows', 'columns', 'blocks'/);
  });
});

describe('class Matrix: C = A * B', () => {
  const plain = (n: number, f: (i: number, j: number) => number, g: (i: number, j: number) => number) =>
    Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => { let s = 0; for (let k = 0; k < n; k++) s += f(i, k) * g(k, j); return s; }));

  for (const n of [5, 16]) {
    it(`n = ${n}: both loop orders on both layouts give the plain product`, () => {
      const f = (i: number, j: number) => (i * 7 + j * 3) % 11 - 5, g = (i: number, j: number) => (i * 5 + j) % 7 - 3;
      const expected = plain(n, f, g);
      for (const layout of ['row-major', 'z-order'] as const) {
        for (const order of ['ijk', 'recursive'] as const) {
          const a = new StoredMatrix(layout, n).fill(f), b = new StoredMatrix(layout, n).fill(g), c = new StoredMatrix(layout, n);
          multiply(a, b, c, order);
          const got = Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => c.get(i, j)));
          expect(got, `${layout} ${order}`).toEqual(expected);
        }
      }
    });
  }

  it('counts its reads: ijk 2n^3 + n^2; recursive on n = 16 cuts into eight 8 x 8 x 8 blocks and touches C twice', () => {
    const n = 16;
    const make = () => new StoredMatrix('row-major', n);
    const ijk = new ReadCounter(), rec = new ReadCounter();
    multiply(make(), make(), make(), 'ijk', ijk);
    const { events } = record<MatrixEvent, void>((trace) => multiply(make(), make(), make(), 'recursive', rec, trace));
    expect(ijk.reads).toBe(2 * n ** 3 + n ** 2);
    expect(events.filter((e) => e.step === 'block').length).toBe(8);
    // Each C element is read and written once a block it belongs to: two blocks (the two halves of k).
    expect(rec.reads).toBe(2 * n ** 3 + 2 * n ** 2);
    expect(events.filter((e) => e.step === 'block-multiply-add').length).toBe(n ** 3);
  });

  it('row by row, ijk with a 4-line cache misses 19 times for each C element (hand count)', () => {
    // n = 16 float64: a row is two 64-byte lines. For each (i, j): the 16 reads down B's column are 16
    // different lines (16 misses); A's row is two lines, both lost during the previous (i, j) (2 misses);
    // C[i][j]'s line was lost too (1 miss).
    const n = 16;
    const a = new StoredMatrix('row-major', n), b = new StoredMatrix('row-major', n), c = new StoredMatrix('row-major', n);
    placeMatrices(a, b, c);
    const cache = new CacheSimulator([{ sizeBytes: 256, lineBytes: 64, ways: 4 }]);
    multiply(a, b, c, 'ijk', cache);
    expect(cache.stats()[0].misses).toBe(19 * n * n);
    // In Z-order the same loop misses less: a line of B is a 4 x 2 block, so the walk down a column needs half the lines.
    const za = new StoredMatrix('z-order', n), zb = new StoredMatrix('z-order', n), zc = new StoredMatrix('z-order', n);
    placeMatrices(za, zb, zc);
    const zcache = new CacheSimulator([{ sizeBytes: 256, lineBytes: 64, ways: 4 }]);
    multiply(za, zb, zc, 'ijk', zcache);
    expect(zcache.stats()[0].misses).toBeLessThan(19 * n * n);
  });

  it('refuses matrices of different sizes and unknown loop orders', () => {
    expect(() => multiply(new StoredMatrix('row-major', 2), new StoredMatrix('row-major', 3), new StoredMatrix('row-major', 2), 'ijk')).toThrow(/same size, got 2, 3 and 2/);
    expect(() => multiply(new StoredMatrix('row-major', 2), new StoredMatrix('row-major', 2), new StoredMatrix('row-major', 2), 'kij' as never)).toThrow(/order must be one of 'ijk', 'recursive'/);
  });
});

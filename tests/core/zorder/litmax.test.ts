import { describe, expect, it } from 'vitest';
import { bigmin, litmax, mortonDecode2, mortonEncode2, zRangeSearch, zRangeSearchSplit, zSortPoints } from '../../../src/core/zorder';

/** LITMAX by brute force: the previous code before z whose point is inside the box. */
function litmaxBrute(z: number, x0: number, y0: number, x1: number, y1: number): number {
  for (let c = z - 1; c >= mortonEncode2(x0, y0); c--) {
    const [x, y] = mortonDecode2(c);
    if (x >= x0 && x <= x1 && y >= y0 && y <= y1) return c;
  }
  return -1;
}

describe('LITMAX', () => {
  it('equals the brute-force previous code inside the box on a 16 x 16 grid', () => {
    const boxes = [[2, 1, 5, 6], [3, 3, 12, 4], [0, 7, 15, 9], [9, 2, 10, 14], [1, 1, 1, 1]];
    for (const [x0, y0, x1, y1] of boxes) {
      const zMin = mortonEncode2(x0, y0), zMax = mortonEncode2(x1, y1);
      for (let z = zMin + 1; z <= zMax; z++) {
        const [x, y] = mortonDecode2(z);
        if (x >= x0 && x <= x1 && y >= y0 && y <= y1) continue;
        expect(litmax(z, zMin, zMax), `z = ${z} in [${x0}..${x1}] x [${y0}..${y1}]`).toBe(litmaxBrute(z, x0, y0, x1, y1));
      }
    }
  });

  it('the lesson\'s example: x in [2, 3], y in [2, 6] on 8 x 8 leaves the box at 16 and 40', () => {
    // Keys 12..45; inside: 12-15, 36-39, 44-45 (the 08-zorder lesson). Leaving at 16: BIGMIN 36, LITMAX 15.
    const zMin = mortonEncode2(2, 2), zMax = mortonEncode2(3, 6);
    expect([zMin, zMax]).toEqual([12, 45]);
    expect([bigmin(16, zMin, zMax), litmax(16, zMin, zMax)]).toEqual([36, 15]);
    expect([bigmin(40, zMin, zMax), litmax(40, zMin, zMax)]).toEqual([44, 39]);
  });
});

describe('zRangeSearchSplit (divide and conquer with BIGMIN and LITMAX)', () => {
  it('finds exactly the points of the rectangle, in Z order, as the scan does', () => {
    const points: [number, number][] = [];
    for (let x = 0; x < 16; x++) for (let y = 0; y < 16; y++) if ((x * 7 + y * 3) % 5 !== 0) points.push([x, y]);
    const sorted = zSortPoints(points);
    for (const [x0, y0, x1, y1] of [[3, 2, 9, 5], [0, 0, 15, 15], [7, 7, 7, 7], [10, 0, 11, 15], [0, 12, 15, 13]]) {
      const got = zRangeSearchSplit(sorted, x0, y0, x1, y1);
      const filter = [...sorted.codes.keys()].filter((i) => {
        const [x, y] = mortonDecode2(sorted.codes[i]);
        return x >= x0 && x <= x1 && y >= y0 && y <= y1;
      });
      expect(got).toEqual(filter);
      expect(got).toEqual(zRangeSearch(sorted, x0, y0, x1, y1));
    }
  });

  it('refuses a rectangle with its corners swapped', () => {
    expect(() => zRangeSearchSplit(zSortPoints([[1, 1]]), 5, 0, 2, 3)).toThrow(/x1 must be an integer from 5/);
  });
});

describe('BIGMIN and LITMAX check their codes', () => {
  it('refuse codes outside [0, 2^32), fractions, and corners out of order, by name', () => {
    expect(() => bigmin(-1, 0, 10)).toThrow(/bigmin: z must be an integer from 0 to 4294967295, got -1/);
    expect(() => bigmin(3, 0.5, 10)).toThrow(RangeError);
    expect(() => litmax(3, 0, 2 ** 32)).toThrow(/litmax: zMax/);
    expect(() => bigmin(3, 12, 10)).toThrow(/zMin \(12\) is greater than zMax \(10\)/);
    expect(() => bigmin('3' as unknown as number, 0, 10)).toThrow(TypeError);
  });
});

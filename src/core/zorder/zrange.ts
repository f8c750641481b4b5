/**
 * Rectangle queries over points sorted by their Z-code (the idea behind the
 * UB-tree: Bayer 1997, Markl 2000). The rectangle's corners have codes zMin and
 * zMax; every point inside has a code in [zMin, zMax], but that Z-region also
 * holds points outside the rectangle. When the scan meets such a point, BIGMIN
 * (Tropf & Herzog 1981) computes the smallest code greater than it that lies
 * inside the rectangle, and the scan jumps there by binary search instead of
 * reading every code in between.
 *
 * LITMAX is its mirror: the largest code less than the point that lies inside.
 * With both, a search can also divide and conquer (zRangeSearchSplit): probe
 * the middle code of the candidates; if it is outside, everything inside lies
 * at or below LITMAX or at or above BIGMIN, so each half searches only its part.
 *
 * Z-regions are intervals [lo, hi] of the curve, so two of them intersect
 * exactly when lo1 <= hi2 and lo2 <= hi1: that is why they are as easy to
 * intersect as intervals on a line.
 */
import type { Tracer } from '../trace';
import { requireInteger } from '../errors';
import { mortonDecode2, mortonEncode2 } from './morton';

export interface ZRangeEvent {
  step: 'start' | 'inside' | 'outside' | 'jump' | 'done';
  /** Index into the sorted code array, and the code there (-1 past the end). */
  index: number;
  code: number;
  /** For 'jump': the BIGMIN code the scan jumps to. */
  bigmin: number;
  /** Points reported so far (indices into the sorted array). */
  found: number;
}

export const ZRANGE_STEPS = ['start', 'inside', 'outside', 'jump', 'done'] as const;
export const zRangeSource = 'src/core/zorder/zrange.ts';

/** A set of 2D integer points sorted by Z-code: the flat "tree" a UB-tree indexes. */
export interface ZSortedPoints {
  codes: Uint32Array;
  /** order[i] = index of the original point with the i-th smallest code. */
  order: Uint32Array;
}

/** Sorts integer points (16 bits an axis) by their Z-code. */
export function zSortPoints(points: ReadonlyArray<readonly [number, number]>): ZSortedPoints {
  const codes = points.map(([x, y], i) => {
    requireInteger(`points[${i}][0]`, x, 0, 0xffff);
    requireInteger(`points[${i}][1]`, y, 0, 0xffff);
    return mortonEncode2(x, y);
  });
  const order = Uint32Array.from(points.keys()).sort((a, b) => codes[a] - codes[b] || a - b);
  return { codes: Uint32Array.from(order, (i) => codes[i]), order };
}

/**
 * The indices (into `sorted.order`) of the points with x0 <= x <= x1 and y0 <= y <= y1,
 * in Z order, found by a scan that jumps with BIGMIN past the parts of [zMin, zMax]
 * outside the rectangle.
 */
export function zRangeSearch(
  sorted: ZSortedPoints,
  x0: number, y0: number, x1: number, y1: number,
  trace?: Tracer<ZRangeEvent>,
): number[] {
  requireInteger('x0', x0, 0, 0xffff);
  requireInteger('y0', y0, 0, 0xffff);
  requireInteger('x1', x1, x0, 0xffff);
  requireInteger('y1', y1, y0, 0xffff);
  const zMin = mortonEncode2(x0, y0);
  const zMax = mortonEncode2(x1, y1);
  const { codes } = sorted;
  const found: number[] = [];
  let index = lowerBound(codes, zMin);
  trace?.({ step: 'start', index, code: codes[index] ?? -1, bigmin: zMin, found: 0 }); // @step start
  while (index < codes.length && codes[index] <= zMax) {
    const code = codes[index];
    const [x, y] = mortonDecode2(code);
    if (x >= x0 && x <= x1 && y >= y0 && y <= y1) {
      found.push(index);
      trace?.({ step: 'inside', index, code, bigmin: -1, found: found.length }); // @step inside
      index++;
    } else {
      trace?.({ step: 'outside', index, code, bigmin: -1, found: found.length }); // @step outside
      // Skip every code up to the next one that can lie in the rectangle.
      const next = bigmin(code, zMin, zMax);
      index = lowerBound(codes, next);
      trace?.({ step: 'jump', index, code: codes[index] ?? -1, bigmin: next, found: found.length }); // @step jump
    }
  }
  trace?.({ step: 'done', index, code: -1, bigmin: -1, found: found.length }); // @step done
  return found;
}

/**
 * BIGMIN and LITMAX read 32-bit codes bit by bit: a code outside [0, 2^32), a
 * fraction, or corners out of order would give a meaningless jump, silently.
 */
function checkCodes(name: string, z: number, zMin: number, zMax: number): void {
  requireInteger(`${name}: z`, z, 0, 2 ** 32 - 1);
  requireInteger(`${name}: zMin`, zMin, 0, 2 ** 32 - 1);
  requireInteger(`${name}: zMax`, zMax, 0, 2 ** 32 - 1);
  if (zMin > zMax) throw new RangeError(`${name}: zMin (${zMin}) is greater than zMax (${zMax}); the box's corners are (min, max)`);
}

/**
 * BIGMIN (Tropf & Herzog 1981): the smallest Z-code greater than `z` whose point
 * lies in the box with corner codes zMin <= zMax. Requires zMin <= z < zMax and z
 * outside the box. Walks the bits from the top, comparing z with the box's corners.
 */
export function bigmin(z: number, zMin: number, zMax: number): number {
  checkCodes('bigmin', z, zMin, zMax);
  let result = 0;
  let min = zMin, max = zMax;
  for (let bit = 31; bit >= 0; bit--) {
    const mask = 2 ** bit;
    const zb = Math.floor(z / mask) % 2, minb = Math.floor(min / mask) % 2, maxb = Math.floor(max / mask) % 2;
    if (zb === 0 && minb === 0 && maxb === 1) {
      // The box straddles this bit: the upper half starts at min "loaded" with 1000…,
      // and the search continues in the lower half, with max loaded with 0111….
      result = load(min, bit, 1);
      max = load(max, bit, 0);
    } else if (zb === 0 && minb === 1) {
      // The whole box lies above z: its smallest code is the answer.
      return min;
    } else if (zb === 1 && maxb === 0) {
      // The whole box lies below z: the best candidate found so far is the answer.
      return result;
    } else if (zb === 1 && minb === 0 && maxb === 1) {
      min = load(min, bit, 1);
    }
    // (0,0,0) and (1,1,1): z and the box agree on this bit; go on.
  }
  return result;
}

/**
 * LITMAX (Tropf & Herzog 1981): the largest Z-code less than `z` whose point
 * lies in the box with corner codes zMin <= zMax. Requires zMin < z <= zMax
 * and z outside the box. BIGMIN's mirror: the same walk down the bits, with
 * the roles of the box's two corners exchanged.
 */
export function litmax(z: number, zMin: number, zMax: number): number {
  checkCodes('litmax', z, zMin, zMax);
  let result = 0;
  let min = zMin, max = zMax;
  for (let bit = 31; bit >= 0; bit--) {
    const mask = 2 ** bit;
    const zb = Math.floor(z / mask) % 2, minb = Math.floor(min / mask) % 2, maxb = Math.floor(max / mask) % 2;
    if (zb === 1 && minb === 0 && maxb === 1) {
      // The box straddles this bit and z is in the upper half: the lower half's largest code, max
      // "loaded" with 0111..., is a candidate; the search continues in the upper half (min loaded with 1000...).
      result = load(max, bit, 0);
      min = load(min, bit, 1);
    } else if (zb === 1 && maxb === 0) {
      // The whole box lies below z: its largest code is the answer.
      return max;
    } else if (zb === 0 && minb === 1) {
      // The whole box lies above z: the best candidate found so far is the answer.
      return result;
    } else if (zb === 0 && minb === 0 && maxb === 1) {
      max = load(max, bit, 0);
    }
    // (0,0,0) and (1,1,1): z and the box agree on this bit; go on.
  }
  return result;
}

/**
 * The same answer as zRangeSearch, found by divide and conquer with both
 * BIGMIN and LITMAX: take the middle of the candidate codes; if it is inside,
 * report it and search both halves; if not, the lower half searches up to
 * LITMAX and the upper half from BIGMIN, and each half first cuts its index
 * range to its codes by binary search. Indices into the sorted codes, in Z order.
 */
export function zRangeSearchSplit(sorted: ZSortedPoints, x0: number, y0: number, x1: number, y1: number): number[] {
  requireInteger('x0', x0, 0, 0xffff);
  requireInteger('y0', y0, 0, 0xffff);
  requireInteger('x1', x1, x0, 0xffff);
  requireInteger('y1', y1, y0, 0xffff);
  const zMin = mortonEncode2(x0, y0), zMax = mortonEncode2(x1, y1);
  const { codes } = sorted;
  const found: number[] = [];
  // Codes in [zLo, zHi] among indices [lo, hi); the recursion halves the index range, so its depth is log2(n).
  const search = (lo: number, hi: number, zLo: number, zHi: number): void => {
    lo = lowerBound(codes, zLo, lo, hi);
    hi = lowerBound(codes, zHi + 1, lo, hi);
    if (lo >= hi) return;
    const mid = (lo + hi) >>> 1, z = codes[mid];
    const [x, y] = mortonDecode2(z);
    if (x >= x0 && x <= x1 && y >= y0 && y <= y1) {
      search(lo, mid, zLo, z);
      found.push(mid);
      search(mid + 1, hi, z, zHi);
    } else {
      // zMin and zMax are corners, so an outside z lies strictly between them: both functions apply.
      search(lo, mid, zLo, litmax(z, zMin, zMax));
      search(mid + 1, hi, bigmin(z, zMin, zMax), zHi);
    }
  };
  search(0, codes.length, zMin, zMax);
  return found;
}

/**
 * Sets bit `bit` of `code` to `value` and every lower bit of the same dimension
 * (bit - 2, bit - 4, …) to the opposite: "1000…" for value 1, "0111…" for value 0.
 */
function load(code: number, bit: number, value: 0 | 1): number {
  const dimensionMask = bit % 2 === 0 ? 0x55555555 : 0xaaaaaaaa;
  const lower = (dimensionMask & (2 ** bit - 1)) >>> 0;
  const cleared = (code & ~((lower | (2 ** bit)) >>> 0)) >>> 0;
  return value === 1 ? (cleared + 2 ** bit) >>> 0 : (cleared | lower) >>> 0;
}

/** The first index in [lo, hi) whose code is >= value (hi if none). */
function lowerBound(codes: Uint32Array, value: number, lo = 0, hi = codes.length): number {
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (codes[mid] < value) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

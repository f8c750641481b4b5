/**
 * LBVH (Lauterbach et al. 2009, "Fast BVH construction on GPUs"; the split
 * rule of Karras 2012, "Maximizing parallelism in the construction of BVHs,
 * octrees, and k-d trees"). Quantize each centroid to 10 bits an axis inside
 * the centroid bounds, interleave the bits into a 30-bit Morton code
 * (mortonEncode3 of src/core/zorder: x on bits 0, 3, 6, ...), and sort the
 * primitives by code. Then a node's range splits where its highest differing
 * bit flips from 0 to 1: the codes are sorted, so that is one binary search,
 * and the plane is a power-of-two subdivision of the centroid bounds on the
 * axis of that bit (bit % 3). No SAH at all: the fastest build, the loosest tree.
 */
import type { Tracer } from '../trace';
import type { BuildState, BvhBuildEvent } from './build';
import { rangeBounds } from './buildUtils';
import { mortonEncode3, mortonDecode3 } from '../zorder/morton';

export const BVH_LBVH_STEPS = ['morton', 'radix-split'] as const;
export const bvhLbvhSource = 'src/core/bvh/buildLbvh.ts';

export type LbvhEvent =
  /** The Morton codes in sorted order, with the primitive at each position. */
  | { step: 'morton'; codes: number[]; order: number[] }
  /** Node split where `bit` (of the 30) first becomes 1 in the range's sorted codes. */
  | { step: 'radix-split'; node: number; bit: number; axis: number; mid: number; position: number };

const GRID = 1024; // 10 bits an axis

/**
 * Computes every primitive's Morton code and sorts the build arrays by it
 * (radix sort, 3 passes of 10 bits). The codes stay for the splits (given
 * back by the driver); the sort's second buffers and the copies for the
 * permutation are temporaries, counted and given back here.
 */
export function mortonOrder(state: BuildState, trace?: Tracer<BvhBuildEvent>): void {
  const { boxes, refs, budget } = state;
  const n = refs.length;
  const temporary = 3 * 4 * n + 4 * GRID + boxes.byteLength + refs.byteLength;
  budget.take(4 * n, `the Morton codes of ${n} triangles`);
  budget.take(temporary, `sorting ${n} Morton codes`);
  const c = new Float64Array(12);
  rangeBounds(boxes, 0, n, c, 0);
  const lo = [c[6], c[7], c[8]];
  const scale = [0, 1, 2].map((k) => (c[9 + k] > c[6 + k] ? GRID / (c[9 + k] - c[6 + k]) : 0));
  let codes = new Uint32Array(n), order = new Uint32Array(n);
  // Clamped into the grid (and a NaN, which no finite scene makes, to cell 0: the encoder must get an integer).
  const quantize = (i: number, k: number) => {
    const q = Math.floor(((boxes[6 * i + k] + boxes[6 * i + k + 3]) * 0.5 - lo[k]) * scale[k]);
    return q > 0 ? (q < GRID ? q : GRID - 1) : 0;
  };
  for (let i = 0; i < n; i++) {
    codes[i] = mortonEncode3(quantize(i, 0), quantize(i, 1), quantize(i, 2));
    order[i] = i;
  }
  // LSD radix sort of (code, position) pairs: stable, so equal codes keep their input order.
  let codes2 = new Uint32Array(n), order2 = new Uint32Array(n);
  const histogram = new Uint32Array(GRID);
  for (let shift = 0; shift < 30; shift += 10) {
    histogram.fill(0);
    for (let i = 0; i < n; i++) histogram[(codes[i] >>> shift) & 1023]++;
    let sum = 0;
    for (let d = 0; d < GRID; d++) { const h = histogram[d]; histogram[d] = sum; sum += h; }
    for (let i = 0; i < n; i++) {
      const dst = histogram[(codes[i] >>> shift) & 1023]++;
      codes2[dst] = codes[i];
      order2[dst] = order[i];
    }
    [codes, codes2] = [codes2, codes];
    [order, order2] = [order2, order];
  }
  // Permute the build arrays into code order.
  const oldBoxes = boxes.slice(), oldRefs = refs.slice();
  for (let i = 0; i < n; i++) {
    const from = order[i];
    refs[i] = oldRefs[from];
    for (let k = 0; k < 6; k++) boxes[6 * i + k] = oldBoxes[6 * from + k];
  }
  budget.give(temporary);
  state.codes = codes;
  state.lbvhBounds = [lo[0], lo[1], lo[2], c[9], c[10], c[11]];
  trace?.({ step: 'morton', codes: Array.from(codes), order: Array.from(refs) }); // @step morton
}

export function splitLbvh(
  state: BuildState, start: number, end: number, _box: Float64Array, _centroid: Float64Array,
  node: number, trace?: Tracer<BvhBuildEvent>,
): number {
  const codes = state.codes as Uint32Array;
  const first = codes[start], last = codes[end - 1];
  // Equal codes (centroids in one grid cell): no bit separates them; the driver splits by count.
  if (first === last) return -1;
  const bit = 31 - Math.clz32(first ^ last);
  const mask = 1 << bit;
  // Binary search for the first position whose code has `bit` set.
  let lo = start, hi = end - 1;
  while (lo < hi) {
    const m = (lo + hi) >>> 1;
    if (codes[m] & mask) hi = m; else lo = m + 1;
  }
  const mid = lo;
  const axis = bit % 3;
  // The plane: the grid coordinate of codes[mid] on `axis`, cut below the split level.
  const level = (bit - axis) / 3;
  const cell = (mortonDecode3(codes[mid])[axis] >>> level) << level;
  const b = state.lbvhBounds as number[];
  state.axis = axis;
  state.position = b[axis] + (cell * (b[axis + 3] - b[axis])) / GRID;
  trace?.({ step: 'radix-split', node, bit, axis, mid, position: state.position }); // @step radix-split
  rangeBounds(state.boxes, start, mid, state.childBounds, 0);
  rangeBounds(state.boxes, mid, end, state.childBounds, 12);
  return mid;
}

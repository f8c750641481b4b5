/**
 * Full-sweep SAH (MacDonald & Booth 1990; the BVH form of Wald & Havran 2006's
 * O(N log N) idea): try the plane between EVERY pair of neighbouring centroids
 * on all three axes, not just bin borders. Sorting at every node would cost
 * O(N log^2 N); instead the primitives are sorted once per axis, and after a
 * split each sorted list is partitioned STABLY (left ids first, then right),
 * which keeps every list sorted for the children: O(N log N) overall.
 *
 * The lists hold primitive ids; after choosing a split, the driver's arrays for
 * the range are rewritten in the order of the winning axis's list.
 */
import type { Tracer } from '../trace';
import type { BuildState, BvhBuildEvent } from './build';
import { rangeBounds } from './buildUtils';
import { SAH_INTERSECTION_COST, SAH_TRAVERSAL_COST } from './layout';
import { JS_SLOT_BYTES } from '../budget';

export const BVH_SWEEP_STEPS = ['sweep-axis', 'sweep-best'] as const;
export const bvhSweepSource = 'src/core/bvh/buildSweep.ts';

export type SweepEvent =
  /** The best plane of one axis: after `leftCount` primitives in centroid order. */
  | { step: 'sweep-axis'; node: number; axis: number; leftCount: number; cost: number }
  /** The chosen plane, or leftCount 0 when no plane helps (the driver then splits by count). */
  | { step: 'sweep-best'; node: number; axis: number; leftCount: number; position: number; cost: number; leafCost: number };

export interface SweepData {
  /** For each axis, the ids of every node's primitives sorted by centroid, range by range. */
  lists: [Uint32Array, Uint32Array, Uint32Array];
  /** The original boxes, by primitive id. */
  boxesById: Float32Array | Float64Array;
  /** Scratch: SA(right) * N(right) from each position, the side of each id, a partition buffer. */
  rightCost: Float64Array;
  isLeft: Uint8Array;
  scratch: Uint32Array;
}

/**
 * Sorts the primitive ids by centroid on each axis (ties by id, so the order
 * is total). Everything is counted in the build's budget first: the lists
 * stay until the tree is done; the keys and the plain array that sorts them
 * (with the sort's own buffer, about as large again) are given back after
 * each axis.
 */
export function createSweep(state: BuildState): SweepData {
  const n = state.refs.length, boxes = state.boxes, budget = state.budget;
  budget.take(sweepBytesOf(n, boxes.BYTES_PER_ELEMENT), `the sweep's three sorted lists of ${n} triangles and its scratch`);
  const sortBytes = 8 * n + 2 * JS_SLOT_BYTES * n;
  const make = (axis: number) => {
    budget.take(sortBytes, `sorting ${n} triangle centres`);
    const keys = new Float64Array(n);
    for (let i = 0; i < n; i++) keys[i] = boxes[6 * i + axis] + boxes[6 * i + axis + 3];
    const ids = Array.from({ length: n }, (_, i) => i);
    ids.sort((a, b) => keys[a] - keys[b] || a - b);
    const list = Uint32Array.from(ids);
    budget.give(sortBytes);
    return list;
  };
  return {
    lists: [make(0), make(1), make(2)],
    boxesById: boxes.slice(),
    rightCost: new Float64Array(n + 1),
    isLeft: new Uint8Array(n),
    scratch: new Uint32Array(n),
  };
}

/** Bytes of the sweep's data for n primitives (boxes of `boxBytes` a number): three lists, a copy of the boxes, scratch. */
function sweepBytesOf(n: number, boxBytes: number): number {
  return 3 * 4 * n + 6 * boxBytes * n + 8 * (n + 1) + n + 4 * n;
}

/** Bytes of a sweep's data, to give back to the budget when the build is done. */
export function sweepBytes(data: SweepData): number {
  return sweepBytesOf(data.isLeft.length, data.boxesById.BYTES_PER_ELEMENT);
}

export function splitSweep(
  state: BuildState, start: number, end: number, box: Float64Array, _centroid: Float64Array,
  node: number, trace?: Tracer<BvhBuildEvent>,
): number {
  const data = state.sweep as SweepData;
  const { boxesById: b, rightCost, isLeft } = data;
  const count = end - start;
  const nodeArea = area(box[0], box[1], box[2], box[3], box[4], box[5]);
  const leafCost = SAH_INTERSECTION_COST * count;
  let bestCost = Infinity, bestAxis = -1, bestK = 0;
  for (let a = 0; a < 3; a++) {
    // The best plane of this axis: its cost, and how many primitives go left (in sweepResult).
    const axisBest = sweepAxis(data.lists[a], b, rightCost, start, end, nodeArea);
    const axisK = sweepResult.leftCount;
    trace?.({ step: 'sweep-axis', node, axis: a, leftCount: axisK, cost: axisBest }); // @step sweep-axis
    if (axisBest < bestCost) { bestCost = axisBest; bestAxis = a; bestK = axisK; }
  }
  // Stop when no plane helps at all (every child as big as the node: identical boxes),
  // so the driver splits by count and the tree stays balanced.
  const stop = bestAxis < 0 || bestCost >= leafCost + SAH_TRAVERSAL_COST;
  const win = data.lists[Math.max(0, bestAxis)];
  const position = bestAxis >= 0 ? centre(b, win[start + bestK], bestAxis) : NaN;
  trace?.({ step: 'sweep-best', node, axis: bestAxis, leftCount: stop ? 0 : bestK, position, cost: bestCost, leafCost }); // @step sweep-best
  if (stop) return -1;

  // Mark the sides, then partition the two other lists stably so they stay sorted.
  const mid = start + bestK;
  for (let i = start; i < end; i++) isLeft[win[i]] = i < mid ? 1 : 0;
  for (let a = 0; a < 3; a++) if (a !== bestAxis) stablePartition(data.lists[a], start, end, isLeft, data.scratch);
  // The driver's arrays for the range follow the winning list.
  gather(state, win, b, start, end);
  rangeBounds(state.boxes, start, mid, state.childBounds, 0);
  rangeBounds(state.boxes, mid, end, state.childBounds, 12);
  state.axis = bestAxis;
  state.position = position;
  return mid;
}

const sweepResult = { leftCount: 0 };

/**
 * Sweeps one axis's sorted list of a range: SA(right) * N(right) from the
 * right, then the cost of the plane after each k primitives from the left.
 * Returns the best cost (sweepResult.leftCount = its k). The loops live in
 * small functions of their own so V8 optimizes them apart from splitSweep.
 */
function sweepAxis(list: Uint32Array, b: Float32Array | Float64Array, rightCost: Float64Array, start: number, end: number, nodeArea: number): number {
  const count = end - start;
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (let i = end - 1; i > start; i--) {
    const p = 6 * list[i];
    if (b[p] < x0) x0 = b[p]; if (b[p + 1] < y0) y0 = b[p + 1]; if (b[p + 2] < z0) z0 = b[p + 2];
    if (b[p + 3] > x1) x1 = b[p + 3]; if (b[p + 4] > y1) y1 = b[p + 4]; if (b[p + 5] > z1) z1 = b[p + 5];
    rightCost[i - start] = area(x0, y0, z0, x1, y1, z1) * (end - i);
  }
  x0 = y0 = z0 = Infinity; x1 = y1 = z1 = -Infinity;
  let best = Infinity, bestK = 0;
  // The constants in locals: an imported binding can be a getter call in this loop (tsx's transform).
  const cTrav = SAH_TRAVERSAL_COST, cIsect = SAH_INTERSECTION_COST;
  for (let k = 1; k < count; k++) {
    const p = 6 * list[start + k - 1];
    if (b[p] < x0) x0 = b[p]; if (b[p + 1] < y0) y0 = b[p + 1]; if (b[p + 2] < z0) z0 = b[p + 2];
    if (b[p + 3] > x1) x1 = b[p + 3]; if (b[p + 4] > y1) y1 = b[p + 4]; if (b[p + 5] > z1) z1 = b[p + 5];
    const cost = nodeArea > 0
      ? cTrav + cIsect * (area(x0, y0, z0, x1, y1, z1) * k + rightCost[k]) / nodeArea
      : cTrav + cIsect * count;
    if (cost < best) { best = cost; bestK = k; }
  }
  sweepResult.leftCount = bestK;
  return best;
}

/** Rewrites the driver's arrays for [start, end) in the order of the winning list. */
function gather(state: BuildState, win: Uint32Array, b: Float32Array | Float64Array, start: number, end: number): void {
  const { boxes, refs } = state;
  for (let i = start; i < end; i++) {
    const id = win[i];
    refs[i] = id;
    for (let k = 0; k < 6; k++) boxes[6 * i + k] = b[6 * id + k];
  }
}

function stablePartition(list: Uint32Array, start: number, end: number, isLeft: Uint8Array, scratch: Uint32Array): void {
  let l = start, r = 0;
  for (let i = start; i < end; i++) {
    const id = list[i];
    if (isLeft[id]) list[l++] = id; else scratch[r++] = id;
  }
  for (let i = 0; i < r; i++) list[l + i] = scratch[i];
}

function centre(b: ArrayLike<number>, id: number, axis: number): number {
  return (b[6 * id + axis] + b[6 * id + axis + 3]) / 2;
}

function area(x0: number, y0: number, z0: number, x1: number, y1: number, z1: number): number {
  const w = x1 - x0, h = y1 - y0, d = z1 - z0;
  return 2 * (w * h + w * d + h * d);
}

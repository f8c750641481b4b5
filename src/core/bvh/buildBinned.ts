/**
 * Binned SAH (Wald 2007, "On fast construction of SAH-based bounding volume
 * hierarchies"). Instead of trying a plane at every primitive, drop each
 * centroid into one of `bins` equal slices of the centroid bounds, on all three
 * axes in ONE pass (or on the longest only), then sweep the bins: the SAH cost of the plane after bin i is
 *
 *   cost(i) = C_trav + C_isect * (SA(left) * N_left + SA(right) * N_right) / SA(node)
 *
 * (MacDonald & Booth 1990). A node costs one binning pass, one partition pass
 * and, when the binning saw only a sample, one pass measuring the two children
 * (their boxes and centroid bounds). Small nodes use fewer bins: max(4,
 * count / 4), at most `bins`.
 *
 * Ways to trade build time for tree quality (the bench measures them):
 * - a node of more than BIN_SAMPLE primitives bins only a strided sample of
 *   them: the plane is chosen from estimates anyway, while the partition and
 *   the children's boxes still use every primitive;
 * - binAxes 'longest' (the default) bins one axis, the longest of the
 *   centroid bounds, as in Wald's paper: one bin update a primitive instead
 *   of three, for an SAH cost 2-4% higher than 'all''s (the bench's scenes);
 * - binAxes 'adaptive' bins the longest axis first and the other two only
 *   when its best plane is poor (POOR_SPLIT): most nodes pay for one axis,
 *   the nodes where another axis matters still get it.
 *
 * A one-axis pass over every primitive of a node (no sample) also keeps the
 * centroid bounds of each bin, so the children's boxes and centroid bounds
 * are unions of bins: no pass over the primitives measures them.
 *
 * The passes over the primitives are where a build spends its time, so they
 * are written out flat (locals, no small helper calls), and the partition
 * swaps only primitives that are both on the wrong side (Hoare 1961).
 */
import type { Tracer } from '../trace';
import type { BuildState, BvhBuildEvent } from './build';
import { SAH_INTERSECTION_COST, SAH_TRAVERSAL_COST } from './layout';
import { longestAxis, rangeBounds } from './buildUtils';

export const BVH_BINNED_STEPS = ['bin-costs', 'bin-best'] as const;
export const bvhBinnedSource = 'src/core/bvh/buildBinned.ts';

export type BinnedEvent =
  /** The SAH cost of the plane after each bin of one axis (Infinity where a side is empty). */
  | { step: 'bin-costs'; node: number; axis: number; bins: number; costs: number[]; planes: number[] }
  /** The chosen plane, or bin -1 when no plane helps (the driver then splits by count). */
  | { step: 'bin-best'; node: number; axis: number; bin: number; position: number; cost: number; leafCost: number };

const MAX_BINS = 256;
// Scratch for one node, reused by every node (no allocation a node): per axis
// and bin a count and a box (minX, minY, minZ, maxX, maxY, maxZ), and the
// right-to-left sweep's SA(right) * N(right).
const binCount = new Int32Array(3 * MAX_BINS);
const binBox = new Float64Array(3 * MAX_BINS * 6);
// The bounds of each bin's centroids, as min + max (twice the centre, as the bin
// index reads it), kept by a one-axis pass over a whole node: the children's
// centroid bounds are then unions of bins too.
const binCentroids = new Float64Array(3 * MAX_BINS * 6);
const rightCost = new Float64Array(MAX_BINS);
const scale = new Float64Array(3);
/** Nodes with more primitives than this bin a strided sample of about this many. */
export const BIN_SAMPLE = 2048;

/**
 * binAxes 'adaptive' bins the other two axes as well when the longest axis's
 * best plane leaves the children this much of the node's work or more:
 * (cost - C_trav) / (C_isect * N), the children's area-weighted share of the
 * primitives. A good split of a long node sits near 0.5 (two halves of about
 * half the area each); long primitives spanning the plane push it towards 1.
 */
export const POOR_SPLIT = 0.65;

// The best plane found so far in this node (sweepAxis updates it).
let bestCost = Infinity, bestAxis = -1, bestBin = -1;

export function splitBinned(
  state: BuildState, start: number, end: number, box: Float64Array, centroid: Float64Array,
  node: number, trace?: Tracer<BvhBuildEvent>,
): number {
  const count = end - start;
  // Small nodes get fewer bins (at least 4, about one a 4 primitives): the bins'
  // fixed cost would otherwise dominate near the leaves, for almost no SAH gain.
  const bins = Math.min(state.options.bins, Math.max(4, count >> 2));
  // Which axes can be split at all (centroid extent > 0).
  // Bin index = floor((2 * centre - 2 * centroidMin) * scale): boxes give 2 * centre
  // as min + max, so the factor 1/2 goes into the scale.
  for (let a = 0; a < 3; a++) {
    const extent = centroid[a + 3] - centroid[a];
    const s = bins / (2 * extent);
    scale[a] = extent > 0 && Number.isFinite(s) ? s : 0;
  }
  if (scale[0] === 0 && scale[1] === 0 && scale[2] === 0) return -1;

  // @step bin-costs
  const last = bins - 1;
  // A big node bins a sample: every step-th primitive, about BIN_SAMPLE of them.
  // The plane it picks is as good (the bins' counts and boxes are estimates
  // either way); the partition below still puts EVERY primitive by the same
  // arithmetic and measures the children's exact boxes.
  const step = count > BIN_SAMPLE ? count / BIN_SAMPLE : 1;
  // Costs count primitives: a sample's counts are scaled up to the node's.
  const weight = count > BIN_SAMPLE ? count / Math.ceil(count / step) : 1;
  const nodeArea = area(box[0], box[1], box[2], box[3], box[4], box[5]);
  const leafCost = SAH_INTERSECTION_COST * count;
  bestCost = Infinity; bestAxis = -1; bestBin = -1;
  // A one-axis pass over the whole node keeps its bins' centroid bounds (binOneAxis).
  const exact = step === 1 && state.options.binAxes !== 'all';
  if (state.options.binAxes === 'all') {
    // One pass: each primitive goes into one bin on every axis.
    for (let a = 0; a < 3; a++) resetBins(a, bins);
    binPrimitives(state.boxes, start, end, step, centroid, last);
    for (let a = 0; a < 3; a++) if (scale[a] > 0) sweepAxis(a, bins, weight, nodeArea, count, centroid, node, trace);
  } else {
    // 'longest': Wald's (2007) cheaper variant, one axis only, the longest of the centroid bounds.
    const first = longestAxis(centroid);
    if (scale[first] > 0) {
      resetBins(first, bins);
      binOneAxis(state.boxes, start, end, step, first, centroid[first], last, exact);
      sweepAxis(first, bins, weight, nodeArea, count, centroid, node, trace);
    }
    // 'adaptive': when that axis's best plane is poor, one more pass bins the other two.
    if (state.options.binAxes === 'adaptive' && bestCost - SAH_TRAVERSAL_COST >= POOR_SPLIT * leafCost) {
      for (let a = 0; a < 3; a++) {
        if (a === first || scale[a] === 0) continue;
        resetBins(a, bins);
        binOneAxis(state.boxes, start, end, step, a, centroid[a], last, exact);
        sweepAxis(a, bins, weight, nodeArea, count, centroid, node, trace);
      }
    }
  }

  const position = bestAxis >= 0 ? centroid[bestAxis] + (bestBin + 1) / (2 * scale[bestAxis]) : NaN;
  // Stop when no plane helps at all (every child as big as the node: identical boxes),
  // so the driver splits by count and the tree stays balanced.
  const stop = bestAxis < 0 || bestCost >= leafCost + SAH_TRAVERSAL_COST;
  trace?.({ step: 'bin-best', node, axis: bestAxis, bin: stop ? -1 : bestBin, position, cost: bestCost, leafCost }); // @step bin-best
  if (stop) return -1;

  // Partition by the same bin arithmetic as the binning pass, so each side holds
  // exactly its bins' primitives. The children's boxes and centroid bounds are
  // then the unions of those bins, or, when the bins saw a sample (or, with
  // 'all', kept no centroid bounds), one pass over each child measures them.
  const mid = partitionByBin(state, start, end, bestAxis, centroid[bestAxis], bestBin, last);
  if (exact) {
    childBoundsFromBins(bestAxis, 0, bestBin, state.childBounds, 0);
    childBoundsFromBins(bestAxis, bestBin + 1, last, state.childBounds, 12);
  } else {
    rangeBounds(state.boxes, start, mid, state.childBounds, 0);
    rangeBounds(state.boxes, mid, end, state.childBounds, 12);
  }
  state.axis = bestAxis;
  state.position = position;
  return mid;
}

/** Empties the first `bins` bins of axis a: no primitives, an empty box, empty centroid bounds. */
function resetBins(a: number, bins: number): void {
  binCount.fill(0, a * MAX_BINS, a * MAX_BINS + bins);
  for (let o = 6 * a * MAX_BINS, e = o + 6 * bins; o < e; o += 6) {
    binBox[o] = binBox[o + 1] = binBox[o + 2] = Infinity;
    binBox[o + 3] = binBox[o + 4] = binBox[o + 5] = -Infinity;
    binCentroids[o] = binCentroids[o + 1] = binCentroids[o + 2] = Infinity;
    binCentroids[o + 3] = binCentroids[o + 4] = binCentroids[o + 5] = -Infinity;
  }
}

/**
 * A child's box (out[o..o+5]) and centroid bounds (out[o+6..o+11]) as the union
 * of bins from..to of axis a (an empty bin's box is empty, so it adds nothing).
 * Exact when the node's every primitive was binned on that axis.
 */
function childBoundsFromBins(a: number, from: number, to: number, out: Float64Array, o: number): void {
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  let cx0 = Infinity, cy0 = Infinity, cz0 = Infinity, cx1 = -Infinity, cy1 = -Infinity, cz1 = -Infinity;
  for (let i = from; i <= to; i++) {
    const b = 6 * (a * MAX_BINS + i), c = binCentroids;
    if (binBox[b] < x0) x0 = binBox[b]; if (binBox[b + 1] < y0) y0 = binBox[b + 1]; if (binBox[b + 2] < z0) z0 = binBox[b + 2];
    if (binBox[b + 3] > x1) x1 = binBox[b + 3]; if (binBox[b + 4] > y1) y1 = binBox[b + 4]; if (binBox[b + 5] > z1) z1 = binBox[b + 5];
    if (c[b] < cx0) cx0 = c[b]; if (c[b + 1] < cy0) cy0 = c[b + 1]; if (c[b + 2] < cz0) cz0 = c[b + 2];
    if (c[b + 3] > cx1) cx1 = c[b + 3]; if (c[b + 4] > cy1) cy1 = c[b + 4]; if (c[b + 5] > cz1) cz1 = c[b + 5];
  }
  out[o] = x0; out[o + 1] = y0; out[o + 2] = z0; out[o + 3] = x1; out[o + 4] = y1; out[o + 5] = z1;
  // The bins keep min + max; a centre is half of it (as rangeBounds computes it, so the bounds are the same numbers).
  out[o + 6] = cx0 * 0.5; out[o + 7] = cy0 * 0.5; out[o + 8] = cz0 * 0.5;
  out[o + 9] = cx1 * 0.5; out[o + 10] = cy1 * 0.5; out[o + 11] = cz1 * 0.5;
}

/**
 * Sweeps the bins of axis a: SA * N of the right side from the right, then the
 * cost of each plane from the left; a cheaper plane than the best so far
 * becomes the best.
 */
function sweepAxis(
  a: number, bins: number, weight: number, nodeArea: number, count: number, centroid: Float64Array,
  node: number, trace?: Tracer<BvhBuildEvent>,
): void {
  const base = a * MAX_BINS, last = bins - 1;
  let n = 0;
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (let i = last; i > 0; i--) {
    const c = binCount[base + i];
    if (c > 0) {
      const o = 6 * (base + i);
      n += c;
      if (binBox[o] < x0) x0 = binBox[o]; if (binBox[o + 1] < y0) y0 = binBox[o + 1]; if (binBox[o + 2] < z0) z0 = binBox[o + 2];
      if (binBox[o + 3] > x1) x1 = binBox[o + 3]; if (binBox[o + 4] > y1) y1 = binBox[o + 4]; if (binBox[o + 5] > z1) z1 = binBox[o + 5];
    }
    rightCost[i] = n > 0 ? area(x0, y0, z0, x1, y1, z1) * n : -1;
  }
  const costs: number[] | null = trace ? [] : null;
  let leftCount = 0;
  x0 = y0 = z0 = Infinity; x1 = y1 = z1 = -Infinity;
  for (let i = 0; i < last; i++) {
    const c = binCount[base + i];
    if (c > 0) {
      const o = 6 * (base + i);
      leftCount += c;
      if (binBox[o] < x0) x0 = binBox[o]; if (binBox[o + 1] < y0) y0 = binBox[o + 1]; if (binBox[o + 2] < z0) z0 = binBox[o + 2];
      if (binBox[o + 3] > x1) x1 = binBox[o + 3]; if (binBox[o + 4] > y1) y1 = binBox[o + 4]; if (binBox[o + 5] > z1) z1 = binBox[o + 5];
    }
    const right = rightCost[i + 1];
    let cost = Infinity;
    if (leftCount > 0 && right >= 0) {
      cost = nodeArea > 0
        ? SAH_TRAVERSAL_COST + SAH_INTERSECTION_COST * weight * (area(x0, y0, z0, x1, y1, z1) * leftCount + right) / nodeArea
        : SAH_TRAVERSAL_COST + SAH_INTERSECTION_COST * count; // a point-sized node: every plane costs the same
    }
    costs?.push(cost);
    if (cost < bestCost) { bestCost = cost; bestAxis = a; bestBin = i; }
  }
  if (costs) {
    const planes = costs.map((_, i) => centroid[a] + (i + 1) / (2 * scale[a]));
    trace?.({ step: 'bin-costs', node, axis: a, bins, costs, planes });
  }
}

/**
 * The binning pass over positions [start, end): on each axis, the primitive's
 * bin gets one more count and grows by its box. Written out per axis: this
 * loop runs about N log N times in a build.
 */
function binPrimitives(boxes: Float32Array | Float64Array, start: number, end: number, step: number, centroid: Float64Array, last: number): void {
  // Twice the centroid minimum, to compare with min + max (twice the centre).
  const cx = 2 * centroid[0], cy = 2 * centroid[1], cz = 2 * centroid[2];
  const sx = scale[0], sy = scale[1], sz = scale[2];
  const counts = binCount, bb = binBox;
  const yBase = MAX_BINS, zBase = 2 * MAX_BINS;
  for (let k = start; k < end; k += step) {
    const p = 6 * (k | 0);
    const x0 = boxes[p], y0 = boxes[p + 1], z0 = boxes[p + 2], x1 = boxes[p + 3], y1 = boxes[p + 4], z1 = boxes[p + 5];
    // The offsets are >= 0, so `| 0` is the floor (and cheaper than Math.floor).
    let b = ((x0 + x1 - cx) * sx) | 0; if (b > last) b = last;
    counts[b]++;
    let o = 6 * b;
    if (x0 < bb[o]) bb[o] = x0; if (y0 < bb[o + 1]) bb[o + 1] = y0; if (z0 < bb[o + 2]) bb[o + 2] = z0;
    if (x1 > bb[o + 3]) bb[o + 3] = x1; if (y1 > bb[o + 4]) bb[o + 4] = y1; if (z1 > bb[o + 5]) bb[o + 5] = z1;
    b = ((y0 + y1 - cy) * sy) | 0; if (b > last) b = last;
    b += yBase; counts[b]++; o = 6 * b;
    if (x0 < bb[o]) bb[o] = x0; if (y0 < bb[o + 1]) bb[o + 1] = y0; if (z0 < bb[o + 2]) bb[o + 2] = z0;
    if (x1 > bb[o + 3]) bb[o + 3] = x1; if (y1 > bb[o + 4]) bb[o + 4] = y1; if (z1 > bb[o + 5]) bb[o + 5] = z1;
    b = ((z0 + z1 - cz) * sz) | 0; if (b > last) b = last;
    b += zBase; counts[b]++; o = 6 * b;
    if (x0 < bb[o]) bb[o] = x0; if (y0 < bb[o + 1]) bb[o + 1] = y0; if (z0 < bb[o + 2]) bb[o + 2] = z0;
    if (x1 > bb[o + 3]) bb[o + 3] = x1; if (y1 > bb[o + 4]) bb[o + 4] = y1; if (z1 > bb[o + 5]) bb[o + 5] = z1;
  }
}

/**
 * Partitions positions [start, end) by the bin arithmetic of the binning pass
 * (bin <= bestBin goes left), swapping only pairs that are both on the wrong
 * side (Hoare 1961). Returns the first position of the right side.
 */
function partitionByBin(state: BuildState, start: number, end: number, axis: number, c0: number, bestBin: number, last: number): number {
  const { boxes, refs } = state;
  const s = scale[axis], c2 = 2 * c0;
  let i = start, j = end - 1;
  for (;;) {
    // Advance i over primitives that belong left, j over those that belong right.
    for (; i <= j; i++) {
      let b = ((boxes[6 * i + axis] + boxes[6 * i + axis + 3] - c2) * s) | 0; if (b > last) b = last;
      if (b > bestBin) break;
    }
    for (; j > i; j--) {
      let b = ((boxes[6 * j + axis] + boxes[6 * j + axis + 3] - c2) * s) | 0; if (b > last) b = last;
      if (b <= bestBin) break;
    }
    if (i >= j) return i;
    // i belongs right and j belongs left: swap them.
    const p = 6 * i, q = 6 * j;
    for (let k = 0; k < 6; k++) { const t = boxes[p + k]; boxes[p + k] = boxes[q + k]; boxes[q + k] = t; }
    const r = refs[i]; refs[i] = refs[j]; refs[j] = r;
    i++; j--;
  }
}

/**
 * The binning pass on one axis only: one bin a primitive. With `exact` (step 1:
 * every primitive of the node) each bin also keeps the bounds of its centroids
 * (as min + max), for childBoundsFromBins.
 */
function binOneAxis(boxes: Float32Array | Float64Array, start: number, end: number, step: number, axis: number, c0: number, last: number, exact: boolean): void {
  const c = 2 * c0, s = scale[axis], base = axis * MAX_BINS;
  const counts = binCount, bb = binBox;
  if (exact) {
    const cb = binCentroids;
    for (let p = 6 * start, e = 6 * end; p < e; p += 6) {
      const x0 = boxes[p], y0 = boxes[p + 1], z0 = boxes[p + 2], x1 = boxes[p + 3], y1 = boxes[p + 4], z1 = boxes[p + 5];
      let b = ((boxes[p + axis] + boxes[p + axis + 3] - c) * s) | 0; if (b > last) b = last;
      b += base; counts[b]++;
      const o = 6 * b;
      if (x0 < bb[o]) bb[o] = x0; if (y0 < bb[o + 1]) bb[o + 1] = y0; if (z0 < bb[o + 2]) bb[o + 2] = z0;
      if (x1 > bb[o + 3]) bb[o + 3] = x1; if (y1 > bb[o + 4]) bb[o + 4] = y1; if (z1 > bb[o + 5]) bb[o + 5] = z1;
      const cx = x0 + x1, cy = y0 + y1, cz = z0 + z1;
      if (cx < cb[o]) cb[o] = cx; if (cx > cb[o + 3]) cb[o + 3] = cx;
      if (cy < cb[o + 1]) cb[o + 1] = cy; if (cy > cb[o + 4]) cb[o + 4] = cy;
      if (cz < cb[o + 2]) cb[o + 2] = cz; if (cz > cb[o + 5]) cb[o + 5] = cz;
    }
    return;
  }
  for (let k = start; k < end; k += step) {
    const p = 6 * (k | 0);
    const x0 = boxes[p], y0 = boxes[p + 1], z0 = boxes[p + 2], x1 = boxes[p + 3], y1 = boxes[p + 4], z1 = boxes[p + 5];
    let b = ((boxes[p + axis] + boxes[p + axis + 3] - c) * s) | 0; if (b > last) b = last;
    b += base; counts[b]++;
    const o = 6 * b;
    if (x0 < bb[o]) bb[o] = x0; if (y0 < bb[o + 1]) bb[o + 1] = y0; if (z0 < bb[o + 2]) bb[o + 2] = z0;
    if (x1 > bb[o + 3]) bb[o + 3] = x1; if (y1 > bb[o + 4]) bb[o + 4] = y1; if (z1 > bb[o + 5]) bb[o + 5] = z1;
  }
}

function area(x0: number, y0: number, z0: number, x1: number, y1: number, z1: number): number {
  const w = x1 - x0, h = y1 - y0, d = z1 - z0;
  return 2 * (w * h + w * d + h * d);
}

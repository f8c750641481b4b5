/**
 * Binned SAH (Wald 2007 for BVHs; Popov et al. 2006 and Hunt et al. 2006 for
 * kd-trees): instead of every event, only `bins - 1` evenly spaced planes an
 * axis are priced. One pass drops each clipped box's min into a "start" bin
 * and its max into an "end" bin; prefix sums then give, at plane j,
 *   N_left(j)  = boxes that start in a bin < j   (they reach left of the plane),
 *   N_right(j) = boxes that end in a bin >= j    (they reach right of it).
 * The counts are exact for boxes that do not end exactly on a plane; the
 * partition afterwards is always exact. Linear in N a node, so the build is
 * O(N log N) without any sort.
 */
import type { Tracer } from '../trace';
import type { KdTree } from './layout';
import type { KdPrimitives } from './primitives';
import { cellMeasure, leafCost, linearMeasure, splitCost, storeSplit, type ResolvedKdOptions } from './options';
import {
  KdTreeBuilder, cellToAABB, countSides, partition, pushChildren, refsOf, separates,
  type KdBuildEvent, type KdLeafReason, type KdWorkItem,
} from './builder';

export const kdBuildBinnedSource = 'src/core/kdtree/buildBinned.ts';

export function buildBinned(prims: KdPrimitives, opts: ResolvedKdOptions, trace?: Tracer<KdBuildEvent>): KdTree {
  const builder = new KdTreeBuilder(prims, opts);
  const stack: KdWorkItem[] = [builder.root()];
  const bins = opts.bins;
  const startBins = new Uint32Array(bins), endBins = new Uint32Array(bins);
  while (stack.length > 0) {
    const item = builder.next(stack);
    const { node, path, count, cell, depth } = item;
    trace?.({ step: 'node', node, path, depth, cell: cellToAABB(cell), count }); // @step node
    let reason: KdLeafReason | null = count <= opts.leafSize ? 'small' : depth >= opts.maxDepth ? 'depth' : null;
    let bestAxis = -1, bestPos = 0, bestCost = Infinity;
    for (let axis = 0; reason === null && axis < opts.dims; axis++) {
      const lo = cell[axis], extent = cell[3 + axis] - lo;
      if (!(extent > 0)) continue;
      startBins.fill(0);
      endBins.fill(0);
      const scale = bins / extent;
      for (let i = 0; i < count; i++) {
        startBins[Math.min(bins - 1, Math.floor((item.boxes[6 * i + axis] - lo) * scale))]++;
        endBins[Math.min(bins - 1, Math.floor((item.boxes[6 * i + 3 + axis] - lo) * scale))]++;
      }
      const positions: number[] = [], costs: number[] = [];
      // p(child) = (c0 + c1 * childExtent) / m: one multiply-add a plane.
      const m = cellMeasure(opts.dims, cell[0], cell[1], cell[2], cell[3], cell[4], cell[5]);
      const [c0, c1] = linearMeasure(opts.dims, cell, axis);
      let nLeft = 0, nRight = count;
      for (let j = 1; j < bins; j++) {
        nLeft += startBins[j - 1];
        nRight -= endBins[j - 1];
        const position = lo + (j * extent) / bins;
        const pLeft = m > 0 ? (c0 + c1 * (position - lo)) / m : 1, pRight = m > 0 ? (c0 + c1 * (cell[3 + axis] - position)) / m : 1;
        const cost = splitCost(opts, pLeft, pRight, nLeft, nRight);
        if (trace) { positions.push(position); costs.push(cost); }
        if (cost < bestCost) { bestCost = cost; bestAxis = axis; bestPos = position; }
      }
      trace?.({ step: 'candidates', node, path, axis, positions, costs, leafCost: leafCost(opts, count) }); // @step candidates
    }
    let split = 0, nLeft = 0, nRight = 0;
    if (reason === null) {
      split = storeSplit(bestPos, opts.precision);
      if (bestAxis < 0) reason = 'no-split';
      else if (bestCost >= leafCost(opts, count)) reason = 'cost';
      else if (!(split > cell[bestAxis] && split < cell[3 + bestAxis])) reason = 'precision';
    }
    if (reason === null) {
      [nLeft, nRight] = countSides(item, bestAxis, split, true);
      if (!separates(item, bestAxis, split, nLeft, nRight)) reason = 'no-split';
    }
    if (reason !== null) {
      builder.makeLeaf(node, item.refs, count);
      trace?.({ step: 'leaf', node, path, depth, count, reason, primitives: refsOf(item.refs, count) }); // @step leaf
      continue;
    }
    const parts = partition(item, bestAxis, split, true, builder.chunks);
    const left = builder.makeInner(node, bestAxis, split);
    trace?.({ // @step split
      step: 'split', node, path, axis: bestAxis, position: split, cost: bestCost, leafCost: leafCost(opts, count),
      countLeft: nLeft, countRight: nRight, left, right: left + 1,
    });
    pushChildren(stack, item, bestAxis, split, left, parts, trace !== undefined);
  }
  return builder.finish();
}

/**
 * Build by the object median: along the axis where the primitives' centres
 * spread most, split at the median centre, so each child gets about half of
 * the primitives (the balanced tree of Bentley 1975 and of classic photon
 * maps). Balanced is not the same as fast for rays: it ignores empty space
 * (Wald, Günther, Slusallek 2004, "Balancing considered harmful").
 *
 * The centres are those of the boxes clipped to the cell, so a long
 * primitive that straddles many cells counts where it is in THIS cell. For an
 * even count the plane lies halfway between the two middle centres.
 */
import type { Tracer } from '../trace';
import type { KdTree } from './layout';
import type { KdPrimitives } from './primitives';
import { leafCost, planeCost, storeSplit, type ResolvedKdOptions } from './options';
import {
  KdTreeBuilder, cellToAABB, countSides, partition, pushChildren, refsOf, separates,
  type KdBuildEvent, type KdLeafReason, type KdWorkItem,
} from './builder';

export const kdBuildMedianSource = 'src/core/kdtree/buildMedian.ts';

export function buildMedian(prims: KdPrimitives, opts: ResolvedKdOptions, trace?: Tracer<KdBuildEvent>): KdTree {
  const builder = new KdTreeBuilder(prims, opts);
  const stack: KdWorkItem[] = [builder.root()];
  while (stack.length > 0) {
    const item = builder.next(stack);
    const { node, path, count, cell, depth } = item;
    trace?.({ step: 'node', node, path, depth, cell: cellToAABB(cell), count }); // @step node
    let reason: KdLeafReason | null = count <= opts.leafSize ? 'small' : depth >= opts.maxDepth ? 'depth' : null;
    let axis = 0, split = 0, cost = Infinity, nLeft = 0, nRight = 0;
    if (reason === null) {
      axis = widestCentreAxis(item, opts.dims);
      builder.temporary(8 * count, 'the sorted centres of a cell');
      const centres = new Float64Array(count);
      for (let i = 0; i < count; i++) centres[i] = (item.boxes[6 * i + axis] + item.boxes[6 * i + 3 + axis]) / 2;
      centres.sort();
      split = storeSplit((centres[(count - 1) >> 1] + centres[count >> 1]) / 2, opts.precision);
      if (!(split >= cell[axis] && split <= cell[3 + axis])) reason = 'precision';
    }
    if (reason === null) {
      [nLeft, nRight] = countSides(item, axis, split, true);
      cost = planeCost(opts, cell, axis, split, nLeft, nRight);
      trace?.({ step: 'candidates', node, path, axis, positions: [split], costs: [cost], leafCost: leafCost(opts, count) }); // @step candidates
      if (!separates(item, axis, split, nLeft, nRight)) reason = 'no-split';
    }
    if (reason !== null) {
      builder.makeLeaf(node, item.refs, count);
      trace?.({ step: 'leaf', node, path, depth, count, reason, primitives: refsOf(item.refs, count) }); // @step leaf
      continue;
    }
    const parts = partition(item, axis, split, true, builder.chunks);
    const left = builder.makeInner(node, axis, split);
    trace?.({ // @step split
      step: 'split', node, path, axis, position: split, cost, leafCost: leafCost(opts, count),
      countLeft: nLeft, countRight: nRight, left, right: left + 1,
    });
    pushChildren(stack, item, axis, split, left, parts, trace !== undefined);
  }
  return builder.finish();
}

/** The axis (below dims) along which the clipped boxes' centres spread most; ties go to the lower axis. */
function widestCentreAxis(item: KdWorkItem, dims: number): number {
  let best = 0, bestSpread = -1;
  for (let k = 0; k < dims; k++) {
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < item.count; i++) {
      const c = (item.boxes[6 * i + k] + item.boxes[6 * i + 3 + k]) / 2;
      if (c < lo) lo = c;
      if (c > hi) hi = c;
    }
    if (hi - lo > bestSpread) { bestSpread = hi - lo; best = k; }
  }
  return best;
}

/**
 * Build by the spatial centre: split each cell's longest axis in its middle
 * (the lecture's first strategy). Cheap and blind to where the primitives
 * are: it cuts empty space and crowded space alike. A cell stops splitting
 * when it holds at most leafSize primitives, at the depth limit, or when the
 * middle separates nothing (every primitive straddles it).
 */
import type { Tracer } from '../trace';
import type { KdTree } from './layout';
import type { KdPrimitives } from './primitives';
import { leafCost, planeCost, storeSplit, type ResolvedKdOptions } from './options';
import {
  KdTreeBuilder, cellToAABB, countSides, longestAxis, partition, pushChildren, refsOf, separates,
  type KdBuildEvent, type KdLeafReason, type KdWorkItem,
} from './builder';

export const kdBuildCentreSource = 'src/core/kdtree/buildCentre.ts';

export function buildCentre(prims: KdPrimitives, opts: ResolvedKdOptions, trace?: Tracer<KdBuildEvent>): KdTree {
  const builder = new KdTreeBuilder(prims, opts);
  const stack: KdWorkItem[] = [builder.root()];
  while (stack.length > 0) {
    const item = builder.next(stack);
    const { node, path, count, cell, depth } = item;
    trace?.({ step: 'node', node, path, depth, cell: cellToAABB(cell), count }); // @step node
    let reason: KdLeafReason | null = count <= opts.leafSize ? 'small' : depth >= opts.maxDepth ? 'depth' : null;
    const axis = longestAxis(cell, opts.dims);
    // The middle of the cell, rounded to the stored precision before anything is classified against it.
    const split = storeSplit((cell[axis] + cell[3 + axis]) / 2, opts.precision);
    let cost = Infinity, nLeft = 0, nRight = 0;
    if (reason === null && !(cell[axis] < cell[3 + axis])) reason = 'no-split';
    if (reason === null && !(split > cell[axis] && split < cell[3 + axis])) reason = 'precision';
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

/**
 * The Voxel Volume Heuristic for photon maps (Wald, Günther, Slusallek 2004,
 * "Balancing considered harmful: faster photon mapping using the voxel volume
 * heuristic"). A photon query is a ball of radius R around a point; it visits
 * a cell when its centre lies in the cell grown by R. So the probability is a
 * ratio of grown VOLUMES, not of surface areas:
 *   VVH(x) = C_ts + C_L(x) * V(d_L(x) ± R) / V(d ± R) + C_R(x) * V(d_R(x) ± R) / V(d ± R),
 * with C_ts = traversalCost and C_L, C_R = intersectionCost * (points left, right).
 * A node becomes a leaf when no plane beats intersectionCost * N.
 *
 * Candidates are the coordinates of the points (the box centres for other
 * primitives), sorted per node and axis: O(N log^2 N) overall, which is fine
 * for the photon counts of a lesson. A point on the plane goes left.
 */
import type { Tracer } from '../trace';
import type { KdTree } from './layout';
import type { KdPrimitives } from './primitives';
import { leafCost, storeSplit, type ResolvedKdOptions } from './options';
import {
  KdTreeBuilder, cellToAABB, countSides, partition, pushChildren, refsOf, separates,
  type KdBuildEvent, type KdLeafReason, type KdWorkItem,
} from './builder';

export const kdBuildVvhSource = 'src/core/kdtree/buildVvh.ts';

export function buildVvh(prims: KdPrimitives, opts: ResolvedKdOptions, trace?: Tracer<KdBuildEvent>): KdTree {
  const builder = new KdTreeBuilder(prims, opts);
  const stack: KdWorkItem[] = [builder.root()];
  const R = opts.radius;
  while (stack.length > 0) {
    const item = builder.next(stack);
    const { node, path, count, cell, depth } = item;
    trace?.({ step: 'node', node, path, depth, cell: cellToAABB(cell), count }); // @step node
    let reason: KdLeafReason | null = count <= opts.leafSize ? 'small' : depth >= opts.maxDepth ? 'depth' : null;
    let bestAxis = -1, bestPos = 0, bestCost = Infinity;
    const grownVolume = grown(cell, opts.dims, R, -1, 0, 0);
    for (let axis = 0; reason === null && axis < opts.dims; axis++) {
      if (!(cell[axis] < cell[3 + axis])) continue;
      builder.temporary(8 * count, 'the sorted centres of a cell');
      const centres = new Float64Array(count);
      for (let i = 0; i < count; i++) centres[i] = (item.boxes[6 * i + axis] + item.boxes[6 * i + 3 + axis]) / 2;
      centres.sort();
      const positions: number[] = [], costs: number[] = [];
      for (let i = 0; i < count; i++) {
        // All points at this coordinate go left: price the plane after the last of them.
        if (i + 1 < count && centres[i + 1] === centres[i]) continue;
        const x = centres[i];
        if (!(x < cell[3 + axis])) continue; // nothing would be right of it: no progress
        const nLeft = i + 1, nRight = count - nLeft;
        const vLeft = grown(cell, opts.dims, R, axis, cell[axis], x) / grownVolume;
        const vRight = grown(cell, opts.dims, R, axis, x, cell[3 + axis]) / grownVolume;
        const cost = opts.traversalCost + opts.intersectionCost * (nLeft * vLeft + nRight * vRight);
        if (trace) { positions.push(x); costs.push(cost); }
        if (cost < bestCost) { bestCost = cost; bestAxis = axis; bestPos = x; }
      }
      trace?.({ step: 'candidates', node, path, axis, positions, costs, leafCost: leafCost(opts, count) }); // @step candidates
    }
    let split = 0, nLeft = 0, nRight = 0;
    if (reason === null) {
      split = storeSplit(bestPos, opts.precision);
      if (bestAxis < 0) reason = 'no-split';
      else if (bestCost >= opts.intersectionCost * count) reason = 'cost';
      else if (!(split >= cell[bestAxis] && split <= cell[3 + bestAxis])) reason = 'precision';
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

/** V(cell ± R): the volume (area in 2D) of the cell, with `axis` clipped to [lo, hi] (axis -1: none), grown by R on every side. */
function grown(cell: Float64Array, dims: number, R: number, axis: number, lo: number, hi: number): number {
  let v = 1;
  for (let k = 0; k < dims; k++) {
    const a = k === axis ? lo : cell[k], b = k === axis ? hi : cell[3 + k];
    v *= b - a + 2 * R;
  }
  return v;
}

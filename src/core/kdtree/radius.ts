/**
 * Radius search in a point kd-tree: every point within distance R of the
 * query (the photon-map density estimate gathers these). At each inner node
 * the query's side is always visited; the other side only when the plane is
 * within R (diff² <= R²), so with the VVH tree, tuned for this R, few cells
 * are touched. Results are sorted nearest first, ties by index. Distances are
 * measured in the oracle's scaled units, as in knn.ts, so a scene at 1e160 or
 * 1e-170 is answered as at scale 1.
 */
import type { TraceEvent, Tracer } from '../trace';
import { requireFinite } from '../errors';
import { powerOfTwo } from '../geometry/range';
import { distanceExponent, scaledDistance2 } from '../brute/points';
import { LEAF_FLAG, MAX_OFFSET } from './layout';
import { queryPoint, type KdPointTree } from './points';
import type { KnnResult } from './knn';

export const KD_RADIUS_STEPS = ['descend-both', 'descend-near', 'leaf-scan', 'pop', 'done'] as const;
export type KdRadiusStep = (typeof KD_RADIUS_STEPS)[number];
export const kdRadiusSource = 'src/core/kdtree/radius.ts';

export interface KdRadiusEvent extends TraceEvent {
  step: KdRadiusStep;
  node: number;
  path: string;
  /** descend-*: squared distance from the query to the plane. */
  planeDistance2: number;
  /** Points found so far (indices, in the order found). */
  found: number[];
  stack: string[];
}

export function radiusSearch(pt: KdPointTree, query: number[], radius: number, trace?: Tracer<KdRadiusEvent>): KnnResult {
  const { tree, points } = pt;
  const [qx, qy, qz] = queryPoint('query', query, points.dims);
  requireFinite('radius', radius);
  if (radius < 0) throw new RangeError(`radius must be at least 0, got ${radius}`);
  // The unit of this query's distances: f = 2^s (see knn.ts); planes are in frame units.
  const s = distanceExponent(pt.largest, qx, qy, qz), f = powerOfTwo(s), planeScale = powerOfTwo(s - pt.frame);
  const fx = qx * f, fy = qy * f, fz = qz * f;
  const q = [fx, fy, fz];
  const r = radius * f, r2 = r * r;
  const user2 = (d2: number) => d2 / f / f; // for the trace: back to the points' units
  const { flags, splits, wordsPerNode, leafTable, primIndices } = tree;
  const found: { d2: number; index: number }[] = [];
  const stack: number[] = [0];
  const event = (step: KdRadiusStep, node: number, planeDistance2: number): KdRadiusEvent => ({
    step, node, path: tree.pathOf(node), planeDistance2: user2(planeDistance2), found: found.map((e) => e.index), stack: stack.map((n) => tree.pathOf(n)),
  });
  while (stack.length > 0) {
    let node = stack.pop()!;
    trace?.(event('pop', node, 0)); // @step pop
    let word = flags[node * wordsPerNode];
    while ((word & LEAF_FLAG) === 0) {
      const axis = word & 3, left = (word >>> 2) & MAX_OFFSET;
      const diff = q[axis] - splits[2 * node + 1] * planeScale;
      const near = diff < 0 ? left : left + 1;
      if (diff * diff <= r2) {
        // The ball reaches across the plane: the far side too, later.
        stack.push(diff < 0 ? left + 1 : left);
        trace?.(event('descend-both', node, diff * diff)); // @step descend-both
      } else {
        trace?.(event('descend-near', node, diff * diff)); // @step descend-near
      }
      node = near;
      word = flags[node * wordsPerNode];
    }
    const leaf = (word >>> 2) & MAX_OFFSET;
    for (let i = leafTable[2 * leaf], end = i + leafTable[2 * leaf + 1]; i < end; i++) {
      const p = primIndices[i];
      const d2 = scaledDistance2(points.xyz, p, f, fx, fy, fz);
      if (d2 <= r2) found.push({ d2, index: p });
    }
    trace?.(event('leaf-scan', node, 0)); // @step leaf-scan
  }
  found.sort((a, b) => a.d2 - b.d2 || a.index - b.index);
  trace?.({ step: 'done', node: 0, path: '', planeDistance2: 0, found: found.map((e) => e.index), stack: [] }); // @step done
  return { indices: found.map((e) => e.index), distances: found.map((e) => Math.sqrt(e.d2) / f) };
}

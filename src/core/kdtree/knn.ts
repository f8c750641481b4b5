/**
 * k nearest neighbours in a point kd-tree (Friedman, Bentley, Finkel 1977;
 * Jensen's photon-map lookup). Descend towards the query, pushing the far
 * child with the squared distance to its plane; a far child is visited only if
 * that distance can still beat the k-th best so far. The k best live in a
 * max-heap ordered by (distance², index), so ties resolve exactly like the
 * brute-force oracle: nearest first, lower index first.
 *
 * The pruning is exact in floating point: a point p beyond the plane has
 * |p[axis] - q[axis]| >= |split - q[axis]|, and rounding of a subtraction and
 * a square is monotone, so its computed distance² is never below the plane's.
 *
 * Distances are measured in the oracle's units (brute/points.ts): everything
 * is first scaled by f = 2^s, chosen from the largest magnitude of the points
 * and the query, so no square overflows or underflows at 1e160 or 1e-170; the
 * tree's planes (in frame units, see points.ts) by 2^(s - frame). Both are
 * exact, and the trace reports distances² in the points' own units.
 */
import type { TraceEvent, Tracer } from '../trace';
import { requireInteger } from '../errors';
import { powerOfTwo } from '../geometry/range';
import { distanceExponent, scaledDistance2 } from '../brute/points';
import { LEAF_FLAG, MAX_OFFSET } from './layout';
import { queryPoint, type KdPointTree } from './points';

export const KD_KNN_STEPS = ['descend', 'leaf-scan', 'pop', 'prune', 'done'] as const;
export type KdKnnStep = (typeof KD_KNN_STEPS)[number];
export const kdKnnSource = 'src/core/kdtree/knn.ts';

export interface KdKnnEvent extends TraceEvent {
  step: KdKnnStep;
  node: number;
  path: string;
  /** descend/prune: the squared distance from the query to the plane (or the popped bound). */
  bound: number;
  /** The current k best, nearest first, and the squared radius they span (Infinity until k are found). */
  best: number[];
  worst2: number;
  stack: string[];
}

export interface KnnResult {
  indices: number[];
  distances: number[];
}

export function kNearest(pt: KdPointTree, query: number[], k: number, trace?: Tracer<KdKnnEvent>): KnnResult {
  const { tree, points } = pt;
  const [qx, qy, qz] = queryPoint('query', query, points.dims);
  requireInteger('k', k, 1, 2 ** 31);
  // The unit of this query's distances: f = 2^s; a plane (frame units) times planeScale is in the same unit.
  const s = distanceExponent(pt.largest, qx, qy, qz), f = powerOfTwo(s), planeScale = powerOfTwo(s - pt.frame);
  const fx = qx * f, fy = qy * f, fz = qz * f;
  const q = [fx, fy, fz];
  const user2 = (d2: number) => d2 / f / f; // for the trace: back to the points' units
  const limit = Math.min(k, points.count);
  const heap = new MaxHeap(limit);
  const { flags, splits, wordsPerNode, leafTable, primIndices } = tree;
  const stackNode: number[] = [0], stackBound: number[] = [0];
  const event = (step: KdKnnStep, node: number, bound: number): KdKnnEvent => ({
    step, node, path: tree.pathOf(node), bound: user2(bound), best: heap.sorted().map((e) => e.index), worst2: user2(heap.worst()),
    stack: stackNode.map((n) => tree.pathOf(n)),
  });
  while (stackNode.length > 0 && limit > 0) {
    let node = stackNode.pop()!;
    const bound = stackBound.pop()!;
    trace?.(event('pop', node, bound)); // @step pop
    if (bound > heap.worst()) {
      trace?.(event('prune', node, bound)); // @step prune
      continue;
    }
    let word = flags[node * wordsPerNode];
    while ((word & LEAF_FLAG) === 0) {
      const axis = word & 3, left = (word >>> 2) & MAX_OFFSET;
      const diff = q[axis] - splits[2 * node + 1] * planeScale;
      // Go to the query's side; the other side is at least diff² away.
      stackNode.push(diff < 0 ? left + 1 : left);
      stackBound.push(Math.max(bound, diff * diff));
      trace?.(event('descend', node, diff * diff)); // @step descend
      node = diff < 0 ? left : left + 1;
      word = flags[node * wordsPerNode];
    }
    const leaf = (word >>> 2) & MAX_OFFSET;
    for (let i = leafTable[2 * leaf], end = i + leafTable[2 * leaf + 1]; i < end; i++) {
      const p = primIndices[i];
      heap.offer(scaledDistance2(points.xyz, p, f, fx, fy, fz), p);
    }
    trace?.(event('leaf-scan', node, bound)); // @step leaf-scan
  }
  const result = heap.sorted();
  trace?.({ step: 'done', node: 0, path: '', bound: 0, best: result.map((e) => e.index), worst2: user2(heap.worst()), stack: [] }); // @step done
  return { indices: result.map((e) => e.index), distances: result.map((e) => Math.sqrt(e.d2) / f) };
}

/** A binary max-heap of the k best (distance², index) pairs; the root is the worst kept. */
class MaxHeap {
  private readonly d2: Float64Array;
  private readonly index: Int32Array;
  private size = 0;
  constructor(private readonly capacity: number) {
    this.d2 = new Float64Array(capacity);
    this.index = new Int32Array(capacity);
  }

  /** The k-th best squared distance so far (Infinity until the heap is full). */
  worst(): number {
    return this.size < this.capacity ? Infinity : this.d2[0];
  }

  private less(a: number, b: number): boolean {
    return this.d2[a] < this.d2[b] || (this.d2[a] === this.d2[b] && this.index[a] < this.index[b]);
  }

  private swap(a: number, b: number): void {
    const d = this.d2[a]; this.d2[a] = this.d2[b]; this.d2[b] = d;
    const i = this.index[a]; this.index[a] = this.index[b]; this.index[b] = i;
  }

  offer(d2: number, index: number): void {
    if (this.size < this.capacity) {
      let c = this.size++;
      this.d2[c] = d2; this.index[c] = index;
      while (c > 0) {
        const parent = (c - 1) >> 1;
        if (!this.less(parent, c)) break;
        this.swap(parent, c);
        c = parent;
      }
      return;
    }
    if (!(d2 < this.d2[0] || (d2 === this.d2[0] && index < this.index[0]))) return;
    this.d2[0] = d2; this.index[0] = index;
    let c = 0;
    for (;;) {
      const l = 2 * c + 1, r = l + 1;
      let largest = c;
      if (l < this.size && this.less(largest, l)) largest = l;
      if (r < this.size && this.less(largest, r)) largest = r;
      if (largest === c) break;
      this.swap(c, largest);
      c = largest;
    }
  }

  sorted(): { d2: number; index: number }[] {
    const out: { d2: number; index: number }[] = [];
    for (let i = 0; i < this.size; i++) out.push({ d2: this.d2[i], index: this.index[i] });
    return out.sort((a, b) => a.d2 - b.d2 || a.index - b.index);
  }
}

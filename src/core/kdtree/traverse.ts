/**
 * kd-tree ray traversal, the lecture's way: whatever the dimension, an inner
 * node is one of only three cases, decided by where the ray meets the split
 * plane, t_split = (split - o[axis]) * invDir[axis] (one subtraction and one
 * multiplication):
 *
 *   tNear < tSplit < tFar : visit the near child now, push the far one   'push-far'
 *   (a rounding-sized slack decides ties in favour of push-far)
 *   tNear < tFar < tSplit : the ray leaves before the plane: near only   'near-only'
 *   tSplit < tNear        : the ray is already past the plane: far only  'far-only'
 *
 * "Near" is the child the ray enters first along the axis: the left (below)
 * child when the direction's component is positive (or +0), the right one
 * when negative (or -0, whose reciprocal is -Infinity). With a zero component
 * tSplit is ±Infinity and the comparisons pick the side the origin is on; a
 * ray lying IN the plane (tSplit NaN) visits both children, since primitives
 * touching the plane from either side can be hit.
 *
 * Nothing here assumes t >= 0: a ray with tMin < 0 walks from behind its
 * origin, front to back all the same (the root clip widens negative far
 * bounds towards zero, see widenFar in geometry/ray.ts).
 *
 * The stack holds (node, tNear, tFar) and at most one entry a level, so its
 * size is the tree's depth + 1. It is what the view draws: events carry it as
 * path names (root '', children 'A' and 'B', children of B 'BA' and 'BB').
 *
 * One implementation serves 2D and 3D trees and every primitive kind: the
 * leaf test is a callback (triangles, 2D boxes, 2D segments), and a 2D tree
 * simply never stores a split on axis 2.
 */
import type { TraceEvent, Tracer } from '../trace';
import type { PreparedRay } from '../geometry/ray';
import { slabEntry, slabExit } from '../geometry/ray';
import { emptyTriangleHit, type TriangleHit } from '../geometry/triangle';
import { LEAF_FLAG, MAX_OFFSET, type KdTree } from './layout';

export const KD_TRAVERSE_STEPS = ['enter', 'push-far', 'near-only', 'far-only', 'leaf-test', 'pop', 'hit', 'miss'] as const;
export type KdTraverseStep = (typeof KD_TRAVERSE_STEPS)[number];
export const kdTraverseSource = 'src/core/kdtree/traverse.ts';

/**
 * Relative slack of the three-case comparisons: t_split = (split - o) * invDir
 * and the slab values are each within 3 roundings of exact (subtraction,
 * reciprocal, product), so two of them compare within 6 ulps; 8 * EPSILON is
 * a safe margin. Borderline cases then take 'push-far', which is always safe.
 */
export const SPLIT_SLACK = 8 * Number.EPSILON;
/** Relative slack of the stop test (hit t against the nearest pending cell): wider, since it compares a triangle test's t. */
export const STOP_SLACK = 64 * Number.EPSILON;

export interface KdTraversalEvent extends TraceEvent {
  step: KdTraverseStep;
  /** The node the step is at (for 'pop': the node just popped). */
  node: number;
  path: string;
  tNear: number;
  /** NaN where no plane is involved (enter, leaf-test, pop, hit, miss). */
  tSplit: number;
  tFar: number;
  /** The stack after the step, bottom first, as path names, and as node indices. */
  stack: string[];
  stackNodes: number[];
  /** leaf-test: the leaf's primitives. */
  primitives?: number[];
  /** The best hit so far (t Infinity, primitive -1 when none). */
  hitT: number;
  hitPrimitive: number;
}

/** Tests primitive `prim` for tMin <= t <= tMax; on a hit fills `out` and returns true. */
export type KdLeafTest = (prim: number, ray: PreparedRay, tMin: number, tMax: number, out: TriangleHit) => boolean;

/** The result of a traversal: t, the primitive (-1 on a miss) and the triangle's u, v. */
export interface KdHitRecord {
  t: number;
  prim: number;
  u: number;
  v: number;
}

/**
 * Walks the tree front to back. anyHit = false: the nearest hit (ties at equal
 * t go to the lower primitive index, as the brute-force oracle does);
 * anyHit = true: stops at the first hit found (shadow rays). Returns whether
 * something was hit; `out` holds it.
 */
export function traverseKd(tree: KdTree, ray: PreparedRay, test: KdLeafTest, anyHit: boolean, out: KdHitRecord,
  scratch: KdTraversalScratch = new KdTraversalScratch(tree), trace?: Tracer<KdTraversalEvent>): boolean {
  const { flags, splits, wordsPerNode, leafTable, primIndices } = tree;
  const { stackNode, stackNear, stackFar, origin, invDir, hit } = scratch;
  origin[0] = ray.ox; origin[1] = ray.oy; origin[2] = ray.oz;
  invDir[0] = ray.invDx; invDir[1] = ray.invDy; invDir[2] = ray.invDz;
  out.t = Infinity; out.prim = -1; out.u = 0; out.v = 0;
  const b = tree.bounds;
  // Clip the ray to the root cell: the interval [tNear, tFar] the walk narrows.
  scratch.boxesTested++;
  let tNear = slabEntry(ray, b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2], ray.tMin, ray.tMax);
  let tFar = slabExit(ray, b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2], ray.tMin, ray.tMax);
  let node = tNear <= tFar ? 0 : -1;
  let sp = 0;
  if (node === 0) trace?.(scratch.event('enter', 0, tNear, NaN, tFar, sp, out)); // @step enter
  while (node >= 0) {
    scratch.nodesVisited++;
    const word = flags[node * wordsPerNode];
    if ((word & LEAF_FLAG) === 0) {
      const axis = word & 3, left = (word >>> 2) & MAX_OFFSET;
      const tSplit = (splits[2 * node + 1] - origin[axis]) * invDir[axis];
      const nearIsLeft = invDir[axis] > 0;
      const near = nearIsLeft ? left : left + 1, far = nearIsLeft ? left + 1 : left;
      // tSplit, tNear and tFar each carry a few ulps of rounding; a plane through the very point where
      // the ray enters or leaves the cell must not send it to one child only, so both cases get a slack.
      const slack = Math.abs(tSplit) < Infinity ? Math.abs(tSplit) * SPLIT_SLACK : 0;
      if (tSplit - slack > tFar) {
        // The ray leaves the cell before it reaches the plane: only the near child.
        trace?.(scratch.event('near-only', node, tNear, tSplit, tFar, sp, out)); // @step near-only
        node = near;
      } else if (tSplit + slack < tNear) {
        // The ray meets the plane before it enters the cell: only the far child.
        trace?.(scratch.event('far-only', node, tNear, tSplit, tFar, sp, out)); // @step far-only
        node = far;
      } else {
        // The ray crosses the plane inside the cell (or lies in it): near child now, far child later.
        const inPlane = tSplit !== tSplit;
        stackNode[sp] = far; stackNear[sp] = inPlane ? tNear : tSplit; stackFar[sp] = tFar; sp++;
        trace?.(scratch.event('push-far', node, tNear, tSplit, tFar, sp, out)); // @step push-far
        if (!inPlane) tFar = tSplit;
        node = near;
      }
      continue;
    }
    // A leaf: test its primitives, keeping the nearest hit (it may lie beyond this cell).
    const leaf = (word >>> 2) & MAX_OFFSET;
    const first = leafTable[2 * leaf], end = first + leafTable[2 * leaf + 1];
    for (let i = first; i < end; i++) {
      const prim = primIndices[i];
      scratch.trianglesTested++;
      if (test(prim, ray, ray.tMin, out.t < ray.tMax ? out.t : ray.tMax, hit) && (hit.t < out.t || prim < out.prim)) {
        out.t = hit.t; out.prim = prim; out.u = hit.u; out.v = hit.v;
        if (anyHit) break;
      }
    }
    trace?.(scratch.event('leaf-test', node, tNear, NaN, tFar, sp, out, Array.from(primIndices.subarray(first, end)))); // @step leaf-test
    // Stop when the hit lies before every cell still on the stack. Usually the top cell is the
    // nearest, but a ray lying in a split plane pushes a far child that shares the near child's
    // interval, so the minimum over the stack is taken (only after a hit: at most depth entries).
    // The hit's t comes from the triangle test, not from the planes, so it gets a slack too: a hit on
    // a primitive lying in the next cell's plane can round to just before that plane.
    if (out.prim >= 0 && (anyHit || out.t + Math.abs(out.t) * STOP_SLACK < nearestPending(stackNear, sp))) break;
    if (sp === 0) break;
    sp--;
    node = stackNode[sp]; tNear = stackNear[sp]; tFar = stackFar[sp];
    trace?.(scratch.event('pop', node, tNear, NaN, tFar, sp, out)); // @step pop
  }
  if (out.prim >= 0) {
    trace?.(scratch.event('hit', node, tNear, NaN, tFar, sp, out)); // @step hit
    return true;
  }
  trace?.(scratch.event('miss', Math.max(node, 0), tNear, NaN, tFar, sp, out)); // @step miss
  return false;
}

/** The smallest tNear on the stack (Infinity when it is empty). */
function nearestPending(stackNear: Float64Array, sp: number): number {
  let t = Infinity;
  for (let i = 0; i < sp; i++) if (stackNear[i] < t) t = stackNear[i];
  return t;
}

/** Reusable per-tree scratch (stack, ray copies) and counters: a query allocates nothing per node. */
export class KdTraversalScratch {
  readonly stackNode: Int32Array;
  readonly stackNear: Float64Array;
  readonly stackFar: Float64Array;
  readonly origin = new Float64Array(3);
  readonly invDir = new Float64Array(3);
  readonly hit: TriangleHit = emptyTriangleHit();
  /**
   * Counters summed over every traversal with this scratch (QueryCounters: the
   * lab and the benchmarks read them): nodes entered, box tests (the root
   * cell's, one a ray: inner nodes test a plane, not a box) and primitive tests
   * (triangles, or the boxes and segments of a 2D scene).
   */
  nodesVisited = 0;
  boxesTested = 0;
  trianglesTested = 0;
  private readonly tree: KdTree;

  constructor(tree: KdTree) {
    this.tree = tree;
    // One entry a level at most: a push happens once per inner node on the path.
    const size = tree.buildStats.maxDepth + 1;
    this.stackNode = new Int32Array(size);
    this.stackNear = new Float64Array(size);
    this.stackFar = new Float64Array(size);
  }

  resetCounters(): void {
    this.nodesVisited = 0; this.boxesTested = 0; this.trianglesTested = 0;
  }

  /** A plain-data event (tracing only). */
  event(step: KdTraverseStep, node: number, tNear: number, tSplit: number, tFar: number, sp: number, best: KdHitRecord,
    primitives?: number[]): KdTraversalEvent {
    const stackNodes = Array.from(this.stackNode.subarray(0, sp));
    const e: KdTraversalEvent = {
      step, node, path: this.tree.pathOf(node), tNear, tSplit, tFar,
      stack: stackNodes.map((n) => this.tree.pathOf(n)), stackNodes, hitT: best.t, hitPrimitive: best.prim,
    };
    if (primitives) e.primitives = primitives;
    return e;
  }
}

export function emptyKdHit(): KdHitRecord {
  return { t: Infinity, prim: -1, u: 0, v: 0 };
}

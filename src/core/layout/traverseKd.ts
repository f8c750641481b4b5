/**
 * The kd-tree's traversal (src/core/kdtree/traverse.ts: the lecture's three
 * cases with a stack) on any layout of the tree. It reads the nodes only
 * through the layout's accessor (NodeMemory: word, float, left, right), so the
 * code is the same whatever the order and the node format, and it answers
 * exactly as the tree's own traversal: the same arithmetic in the same order
 * on the same float32 splits, only read from other addresses.
 *
 * A MemoryProbe is told every read: the whole node when it is entered, and at
 * a leaf its leaf-table entry and its reference list. Fed to a CacheSimulator
 * that gives each layout's misses (the triangles' vertices are left out:
 * every layout reads the same ones).
 */
import type { Tracer } from '../trace';
import { slabEntry, slabExit, type PreparedRay } from '../geometry/ray';
import { emptyTriangleHit, type TriangleHit } from '../geometry/triangle';
import { SPLIT_SLACK, STOP_SLACK, type KdHitRecord, type KdLeafTest } from '../kdtree/traverse';
import { LEAF_BIT, nodeAtAddress, type TreeLayout } from './layout';
import type { MemoryProbe } from './cache';
import { requireKind } from './check';

const INDEX_MASK = (1 << 29) - 1;

export const LAYOUT_KD_STEPS = ['enter', 'push-far', 'near-only', 'far-only', 'leaf-test', 'pop', 'hit', 'miss'] as const;
export const layoutKdSource = 'src/core/layout/traverseKd.ts';

/** A step of a traversal on a layout: where it is (node in the source's numbering, and its address) and what it knows. */
export interface LayoutKdEvent {
  step: (typeof LAYOUT_KD_STEPS)[number];
  node: number;
  address: number;
  tNear: number;
  /** NaN where no plane is involved. */
  tSplit: number;
  tFar: number;
  /** The stack after the step, bottom first (source numbering). */
  stack: number[];
  hitT: number;
  hitPrimitive: number;
}

/** Stacks and counters for kd traversals of one layout (nothing is allocated per ray). */
export class KdLayoutScratch {
  readonly stackNode: Uint32Array;
  readonly stackNear: Float64Array;
  readonly stackFar: Float64Array;
  readonly hit: TriangleHit = emptyTriangleHit();
  nodesVisited = 0;
  boxesTested = 0;
  trianglesTested = 0;

  constructor(layout: TreeLayout) {
    const size = layout.shape.maxDepth + 1;
    this.stackNode = new Uint32Array(size);
    this.stackNear = new Float64Array(size);
    this.stackFar = new Float64Array(size);
  }
}

/**
 * The kd-tree's traversal (src/core/kdtree/traverse.ts) on a layout of it.
 * Returns whether something was hit; `out` holds the hit (prim -1 when none).
 */
export function traverseKdLayout(layout: TreeLayout, ray: PreparedRay, test: KdLeafTest, anyHit: boolean, out: KdHitRecord,
  scratch: KdLayoutScratch, probe?: MemoryProbe, trace?: Tracer<LayoutKdEvent>): boolean {
  requireKind(layout, 'kd', 'traverseKdLayout');
  if (layout.source.kind !== 'kd') return false;
  const tree = layout.source.tree;
  const mem = layout.memory;
  const nodeBytes = layout.payloadBytes;
  const { leafTable, primIndices } = tree;
  const leafBase = layout.dataBase, refBase = layout.dataBase + leafTable.byteLength;
  const { stackNode, stackNear, stackFar, hit } = scratch;
  const ox = ray.ox, oy = ray.oy, oz = ray.oz, ix = ray.invDx, iy = ray.invDy, iz = ray.invDz;
  out.t = Infinity; out.prim = -1; out.u = 0; out.v = 0;
  const b = tree.bounds;
  scratch.boxesTested++;
  let tNear = slabEntry(ray, b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2], ray.tMin, ray.tMax);
  let tFar = slabExit(ray, b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2], ray.tMin, ray.tMax);
  let a = tNear <= tFar ? mem.root : -1;
  let sp = 0;
  if (a >= 0) trace?.(kdEvent('enter', layout, a, tNear, NaN, tFar, stackNode, sp, out)); // @step enter
  while (a >= 0) {
    scratch.nodesVisited++;
    probe?.touch(a, nodeBytes);
    const word = mem.word(a);
    if ((word & LEAF_BIT) === 0) {
      const axis = word & 3;
      const o = axis === 0 ? ox : axis === 1 ? oy : oz, inv = axis === 0 ? ix : axis === 1 ? iy : iz;
      const tSplit = (mem.float(a, 1) - o) * inv;
      const nearIsLeft = inv > 0;
      const left = mem.left(a), right = mem.right(a);
      const near = nearIsLeft ? left : right, far = nearIsLeft ? right : left;
      const slack = Math.abs(tSplit) < Infinity ? Math.abs(tSplit) * SPLIT_SLACK : 0;
      if (tSplit - slack > tFar) {
        // The ray leaves the cell before it reaches the plane: only the near child.
        trace?.(kdEvent('near-only', layout, a, tNear, tSplit, tFar, stackNode, sp, out)); // @step near-only
        a = near;
      } else if (tSplit + slack < tNear) {
        // The ray meets the plane before it enters the cell: only the far child.
        trace?.(kdEvent('far-only', layout, a, tNear, tSplit, tFar, stackNode, sp, out)); // @step far-only
        a = far;
      } else {
        // The ray crosses the plane inside the cell (or lies in it): near child now, far child later.
        const inPlane = tSplit !== tSplit;
        stackNode[sp] = far; stackNear[sp] = inPlane ? tNear : tSplit; stackFar[sp] = tFar; sp++;
        trace?.(kdEvent('push-far', layout, a, tNear, tSplit, tFar, stackNode, sp, out)); // @step push-far
        if (!inPlane) tFar = tSplit;
        a = near;
      }
      continue;
    }
    // A leaf: its leaf-table entry, then its references, then the primitives themselves.
    const leaf = (word >>> 2) & INDEX_MASK;
    const first = leafTable[2 * leaf], end = first + leafTable[2 * leaf + 1];
    probe?.touch(leafBase + 8 * leaf, 8);
    if (end > first) probe?.touch(refBase + 4 * first, 4 * (end - first));
    for (let i = first; i < end; i++) {
      const prim = primIndices[i];
      scratch.trianglesTested++;
      if (test(prim, ray, ray.tMin, out.t < ray.tMax ? out.t : ray.tMax, hit) && (hit.t < out.t || prim < out.prim)) {
        out.t = hit.t; out.prim = prim; out.u = hit.u; out.v = hit.v;
        if (anyHit) break;
      }
    }
    trace?.(kdEvent('leaf-test', layout, a, tNear, NaN, tFar, stackNode, sp, out)); // @step leaf-test
    if (out.prim >= 0 && (anyHit || out.t + Math.abs(out.t) * STOP_SLACK < nearestPending(stackNear, sp))) break;
    if (sp === 0) break;
    sp--;
    a = stackNode[sp]; tNear = stackNear[sp]; tFar = stackFar[sp];
    trace?.(kdEvent('pop', layout, a, tNear, NaN, tFar, stackNode, sp, out)); // @step pop
  }
  if (out.prim >= 0) {
    trace?.(kdEvent('hit', layout, a, tNear, NaN, tFar, stackNode, sp, out)); // @step hit
    return true;
  }
  trace?.(kdEvent('miss', layout, a >= 0 ? a : mem.root, tNear, NaN, tFar, stackNode, sp, out)); // @step miss
  return false;
}

/** A plain-data event (tracing only). */
function kdEvent(step: LayoutKdEvent['step'], layout: TreeLayout, at: number, tNear: number, tSplit: number, tFar: number,
  stackNode: Uint32Array, sp: number, best: KdHitRecord): LayoutKdEvent {
  return {
    step, node: nodeAtAddress(layout, at), address: at, tNear, tSplit, tFar,
    stack: Array.from(stackNode.subarray(0, sp), (x) => nodeAtAddress(layout, x)), hitT: best.t, hitPrimitive: best.prim,
  };
}

function nearestPending(stackNear: Float64Array, sp: number): number {
  let t = Infinity;
  for (let i = 0; i < sp; i++) if (stackNear[i] < t) t = stackNear[i];
  return t;
}

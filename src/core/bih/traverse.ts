/**
 * Ray traversal of the BIH (Wächter & Keller 2006, section 3): a kd-tree walk
 * with a stack of intervals, except that the two children have two planes.
 * The ray's interval [tNear, tFar] is cut by clipL for the left child and by
 * clipR for the right one; where the planes leave a gap, a ray can pass
 * between the children and visit neither, where they overlap it may visit both.
 *
 * For a direction d > 0 along the node's axis (t = (clip - o) * invD, one
 * subtraction and one multiplication):
 *   left  (near) child: [tNear, min(tFar, tClipL)]
 *   right (far)  child: [max(tNear, tClipR), tFar]
 * and mirrored for d < 0. With d = 0 (or d so small that 1 / d overflows) the ray runs parallel to the planes:
 * it is in the left child iff o <= clipL, in the right one iff o >= clipR.
 * If both are live, the far child is pushed with its interval and the near one
 * walked; a popped entry whose tNear lies past the best hit so far is dropped.
 *
 * The cut t values are widened by the rounding slack of the shared slab test
 * (SLAB_FAR_SCALE, after Ize 2013), so rounding cannot make a child be skipped
 * whose primitive the ray hits; primitive tests use [tMin, best] exactly.
 */
import type { Tracer } from '../trace';
import { SLAB_FAR_SCALE, slabEntry, slabExit, type PreparedRay } from '../geometry/ray';
import type { BihTree } from './tree';

export interface BihStackEntry {
  node: number;
  tNear: number;
  tFar: number;
}

export type BihTraverseEvent =
  | { step: 'visit'; node: number; axis: number; clipL: number; clipR: number; gap: number; tNear: number; tFar: number; stack: BihStackEntry[] }
  | { step: 'push'; node: number; tNear: number; tFar: number; stack: BihStackEntry[] }
  | { step: 'pop'; node: number; tNear: number; tFar: number; skipped: boolean; stack: BihStackEntry[] }
  | { step: 'leaf-test'; node: number; items: number[]; tNear: number; tFar: number }
  | { step: 'hit'; node: number; item: number; t: number };

export const BIH_TRAVERSE_STEPS = ['visit', 'push', 'pop', 'leaf-test', 'hit'] as const;
export const bihTraverseSource = 'src/core/bih/traverse.ts';

/** Tests one item against the ray on [tMin, tMax]: the hit's t, or Infinity for a miss. */
export type BihItemTest = (item: number, tMin: number, tMax: number) => number;

/** The stack of a traversal, allocated once per structure (depth + 1 entries: one push a level at most). */
export class BihStack {
  readonly node: Int32Array;
  readonly tNear: Float64Array;
  readonly tFar: Float64Array;
  /** The ray by axis: origin 0..2, direction 3..5, 1 / direction 6..8 (indexable by the node's axis). */
  readonly ray = new Float64Array(9);
  /**
   * The work of every traversal with this stack (QueryCounters): nodes entered
   * (inner and leaf), box tests (the scene box, one a ray: a node tests planes)
   * and item tests (triangles, or the segments and boxes of a 2D scene).
   */
  nodesVisited = 0;
  boxesTested = 0;
  trianglesTested = 0;
  constructor(depth: number) {
    this.node = new Int32Array(depth + 1);
    this.tNear = new Float64Array(depth + 1);
    this.tFar = new Float64Array(depth + 1);
  }
}

/** The result of a traversal: the item hit (-1: none) and its t. */
export interface BihHit {
  item: number;
  t: number;
}

/**
 * Walks the tree along a prepared ray. With `anyHit` it stops at the first
 * item hit (shadow rays); otherwise it finds the nearest (ties: lower item).
 * Fills `out` and returns whether anything was hit.
 */
export function traverseBih(
  tree: BihTree, r: PreparedRay, test: BihItemTest, anyHit: boolean, stack: BihStack, out: BihHit,
  trace?: Tracer<BihTraverseEvent>,
): boolean {
  out.item = -1; out.t = Infinity;
  const b = tree.bounds;
  // The root's interval is where the ray is inside the scene box: a BIH node bounds only one axis, so without the
  // exit t a ray leaving the scene through the top would still "reach" every child across the x and z planes.
  stack.boxesTested++;
  const entry = slabEntry(r, b[0], b[1], b[2], b[3], b[4], b[5], r.tMin, r.tMax);
  if (entry === Infinity || tree.nodeCount === 0) return false;
  const exit = slabExit(r, b[0], b[1], b[2], b[3], b[4], b[5], r.tMin, r.tMax);
  const words = tree.words, clips = tree.clips;
  const ray = stack.ray;
  ray[0] = r.ox; ray[1] = r.oy; ray[2] = r.oz; ray[3] = r.dx; ray[4] = r.dy; ray[5] = r.dz; ray[6] = r.invDx; ray[7] = r.invDy; ray[8] = r.invDz;
  let best = r.tMax, bestItem = -1;
  let node = 0, tNear = entry, tFar = exit, top = 0;
  while (true) {
    // Down to a leaf, pushing the far child wherever both children are live.
    while (node !== -1 && words[3 * node] >>> 30 !== 3) {
      stack.nodesVisited++;
      const axis = words[3 * node] >>> 30, left = words[3 * node] & 0x3fffffff;
      const clipL = clips[3 * node + 1], clipR = clips[3 * node + 2];
      trace?.({ step: 'visit', node, axis, clipL, clipR, gap: clipR - clipL, tNear, tFar, stack: copyStack(stack, top) }); // @step visit
      let nearChild: number, nLo: number, nHi: number, farChild: number, fLo: number, fHi: number;
      const o = ray[axis], dir = ray[3 + axis], inv = ray[6 + axis];
      // A direction so small that 1 / d overflows (a subnormal d) counts as parallel: (clip - o) * inv could be 0 * Infinity = NaN.
      if (dir > 0 && inv < Infinity) {
        nearChild = left; nLo = tNear; nHi = Math.min(tFar, widen((clipL - o) * inv));
        farChild = left + 1; fLo = Math.max(tNear, narrow((clipR - o) * inv)); fHi = tFar;
      } else if (dir < 0 && inv > -Infinity) {
        nearChild = left + 1; nLo = tNear; nHi = Math.min(tFar, widen((clipR - o) * inv));
        farChild = left; fLo = Math.max(tNear, narrow((clipL - o) * inv)); fHi = tFar;
      } else {
        nearChild = left; nLo = tNear; nHi = o <= clipL ? tFar : -Infinity;
        farChild = left + 1; fLo = tNear; fHi = o >= clipR ? tFar : -Infinity;
      }
      const nearLive = nLo <= nHi, farLive = fLo <= fHi && fLo <= best;
      if (nearLive && farLive) {
        stack.node[top] = farChild; stack.tNear[top] = fLo; stack.tFar[top] = fHi; top++;
        trace?.({ step: 'push', node: farChild, tNear: fLo, tFar: fHi, stack: copyStack(stack, top) }); // @step push
        node = nearChild; tNear = nLo; tFar = nHi;
      } else if (nearLive) { node = nearChild; tNear = nLo; tFar = nHi; }
      else if (farLive) { node = farChild; tNear = fLo; tFar = fHi; }
      else node = -1;
    }
    if (node !== -1) {
      stack.nodesVisited++;
      const start = words[3 * node] & 0x3fffffff, count = words[3 * node + 1];
      trace?.({ step: 'leaf-test', node, items: Array.from(tree.items.subarray(start, start + count)), tNear, tFar }); // @step leaf-test
      for (let i = start; i < start + count; i++) {
        const item = tree.items[i];
        stack.trianglesTested++;
        const t = test(item, r.tMin, best);
        if (t < best || (t === best && t !== Infinity && (bestItem === -1 || item < bestItem))) {
          best = t; bestItem = item;
          trace?.({ step: 'hit', node, item, t }); // @step hit
          if (anyHit) { out.item = item; out.t = t; return true; }
        }
      }
    }
    // Next interval from the stack; intervals starting past the best hit cannot hold a nearer one.
    node = -1;
    while (top > 0 && node === -1) {
      top--;
      const skipped = stack.tNear[top] > best;
      trace?.({ step: 'pop', node: stack.node[top], tNear: stack.tNear[top], tFar: stack.tFar[top], skipped, stack: copyStack(stack, top) }); // @step pop
      if (!skipped) { node = stack.node[top]; tNear = stack.tNear[top]; tFar = Math.min(stack.tFar[top], best); }
    }
    if (node === -1) break;
  }
  out.item = bestItem; out.t = bestItem === -1 ? Infinity : best;
  return bestItem !== -1;
}

/**
 * A larger t (for an interval's end): rounding can only make a child look longer. A t behind the origin (a ray
 * with tMin < 0) is divided, which moves it up towards zero: scaling it up would shrink the interval instead.
 */
function widen(t: number): number { return t > 0 ? t * SLAB_FAR_SCALE : t / SLAB_FAR_SCALE; }
/** A smaller t (for an interval's start): the mirror of widen, for t of either sign. */
function narrow(t: number): number { return t > 0 ? t / SLAB_FAR_SCALE : t * SLAB_FAR_SCALE; }

function copyStack(stack: BihStack, top: number): BihStackEntry[] {
  const out: BihStackEntry[] = [];
  for (let i = 0; i < top; i++) out.push({ node: stack.node[i], tNear: stack.tNear[i], tFar: stack.tFar[i] });
  return out;
}

/**
 * BVH ray traversal with an ordered explicit stack (Kay & Kajiya 1986 order
 * the children by distance). At an inner node, test the ray against BOTH
 * children's boxes on [tMin, tClosest]: go on to the nearer one (smaller entry
 * t) and push the farther one WITH its entry t; a child the ray misses is never
 * visited. At a leaf, test its triangles. A popped node whose entry t is
 * beyond the closest hit found since it was pushed is dropped without a test:
 * that is what ordering buys. (Equal entries go left first, so the order is
 * the same on every run.)
 *
 * `anyHit` (shadow rays) returns the first hit found, in no particular order.
 * Ties at equal t go to the lower triangle index, as in BruteForce. For that
 * the boxes are tested against tCull, the closest hit widened by a hair
 * (CULL_SLACK): a box's entry and a triangle's t are rounded differently, so a
 * box holding a triangle at exactly the closest t can compute an entry an ulp
 * beyond it. Without the hair that box is dropped, and a copy of the wall
 * with the lower index is never tested (a higher index wins the tie).
 *
 * Nothing is allocated per node or per ray: the ray is prepared into one
 * scratch object, the stack is the BVH's own, and with `out` the hit is
 * written into the caller's object.
 */
import type { Hit, QueryCounters, Ray } from '../types';
import type { Tracer } from '../trace';
import { prepareRay, emptyPreparedRay, boxEntry } from '../geometry/ray';
import { emptyTriangleHit, intersectTriangle } from '../geometry/triangle';
import { isLeafWord, leafEndOfWord, leafFirstOfWord, rightChildOfWord } from './layout';
import type { BvhMeshData } from './bvh';

export const BVH_STACK_STEPS = ['root', 'visit', 'push', 'pop', 'leaf-test', 'hit', 'done'] as const;
export const bvhStackSource = 'src/core/bvh/traverseStack.ts';

export type BvhStackEvent =
  /** The root's box test: entry distance tEntry, Infinity on a miss (then the query is over). */
  | { step: 'root'; node: number; hit: boolean; tEntry: number }
  /** Inner node `node`: the boxes of both children tested; entry t of each (Infinity on a miss). */
  | { step: 'visit'; node: number; left: number; right: number; tLeft: number; tRight: number; stack: number[] }
  /** Both children hit: the far one goes on the stack with its entry t; `near` is visited next. */
  | { step: 'push'; node: number; near: number; far: number; tEntry: number; stack: number[] }
  /** A node taken off the stack; `culled` when its entry t is beyond the closest hit so far. */
  | { step: 'pop'; node: number; tEntry: number; culled: boolean; stack: number[] }
  | { step: 'leaf-test'; node: number; triangle: number; hit: boolean; t: number }
  /** A new closest hit (or, for anyHit, the hit that ends the query). */
  | { step: 'hit'; node: number; triangle: number; t: number }
  | { step: 'done'; triangle: number; t: number };

/**
 * The work of a walk, added to once a ray when given: nodes entered, boxes
 * tested (both children of each inner node entered, and the root's), triangles tested.
 */
export type TraversalCounters = QueryCounters;

/**
 * How far past the closest hit a box may start and still be entered, relative
 * to t: 2^-32. A box's entry and a triangle's t are rounded differently; at a
 * tie they differ by an ulp or two, and for a ray that grazes a wall (the
 * triangle's t is then less accurate) by up to about 2^-38 in a measurement of
 * 400 000 random rays in a box room. 2^-32 covers that with room to spare and
 * is far too little to enter a box that does not touch the hit.
 * Widening moves the bound away from tMin: up for t >= 0, towards zero below.
 */
export const CULL_SLACK = 2 ** -32;
export const CULL_SCALE = 1 + CULL_SLACK;
export const CULL_SHRINK = 1 - CULL_SLACK;

/** The bound the boxes are tested against when the closest hit so far is at t. */
export function cullBound(t: number): number {
  return t >= 0 ? t * CULL_SCALE : t * CULL_SHRINK;
}

const scratchRay = emptyPreparedRay();
const scratchHit = emptyTriangleHit();
let stackT = new Float64Array(64);

export function traverseStack(
  bvh: BvhMeshData, ray: Ray, anyHit = false, trace?: Tracer<BvhStackEvent>, counters?: TraversalCounters, out?: Hit,
): Hit | null {
  const r = prepareRay(ray, scratchRay);
  const { nodes, leafIndices, stack } = bvh;
  // The test and what it reads: the vertices, or the precomputed triangles (options.triangles).
  const test = bvh.triangleTest ?? intersectTriangle, positions = bvh.triangleData ?? bvh.positions;
  const { bounds: b, words: w, nodeCount, floatStride, wordStride, wordOffset, triangles } = nodes;
  if (stackT.length < stack.length) stackT = new Float64Array(stack.length);
  const tStack = stackT;
  // The ray in locals for the whole walk (the box test's inputs).
  const ox = r.ox, oy = r.oy, oz = r.oz, ix = r.invDx, iy = r.invDy, iz = r.invDz, nx = r.nearX, ny = r.nearY, nz = r.nearZ;
  const tMin = r.tMin;
  let tClosest = r.tMax, bestTri = -1, bestU = 0, bestV = 0;
  // Boxes are tested up to tCull, a hair past tClosest: a box tying with the closest hit is still entered.
  let tCull = cullBound(tClosest);
  // The counts: boxes tested (the root's, then two an inner node), leaves entered, triangles tested.
  let boxes = 1, leaves = 0, tested = 0;
  let sp = 0, node = 0;
  // The root's box first: a ray that misses it is done.
  const tEntry = nodeCount > 0 ? boxEntry(b, 0, ox, oy, oz, ix, iy, iz, nx, ny, nz, tMin, tCull) : Infinity;
  trace?.({ step: 'root', node, hit: tEntry !== Infinity, tEntry }); // @step root
  if (tEntry === Infinity) sp = -1;
  while (sp >= 0) {
    const word = w[node * wordStride + wordOffset + 1];
    if (!isLeafWord(word)) {
      // Inner node: test both children, go to the nearer, keep the farther for later.
      const left = node + 1, right = rightChildOfWord(word);
      const tLeft = boxEntry(b, left * floatStride, ox, oy, oz, ix, iy, iz, nx, ny, nz, tMin, tCull);
      const tRight = boxEntry(b, right * floatStride, ox, oy, oz, ix, iy, iz, nx, ny, nz, tMin, tCull);
      boxes += 2;
      trace?.({ step: 'visit', node, left, right, tLeft, tRight, stack: Array.from(stack.subarray(0, sp)) }); // @step visit
      if (tLeft !== Infinity && tRight !== Infinity) {
        const leftFirst = tLeft <= tRight;
        node = leftFirst ? left : right;
        stack[sp] = leftFirst ? right : left;
        tStack[sp++] = leftFirst ? tRight : tLeft;
        trace?.({ step: 'push', node, near: node, far: stack[sp - 1], tEntry: tStack[sp - 1], stack: Array.from(stack.subarray(0, sp)) }); // @step push
        continue;
      }
      if (tLeft !== Infinity) { node = left; continue; }
      if (tRight !== Infinity) { node = right; continue; }
    } else {
      // Leaf: test its triangles, keeping the closest (ties to the lower index).
      const first = leafFirstOfWord(word), end = leafEndOfWord(word);
      leaves++;
      for (let i = first; i < end; i++) {
        const hit = test(r, positions, leafIndices, i, tMin, tClosest, scratchHit);
        tested++;
        trace?.({ step: 'leaf-test', node, triangle: triangles[i], hit, t: hit ? scratchHit.t : Infinity }); // @step leaf-test
        if (hit && (bestTri < 0 || scratchHit.t < tClosest || triangles[i] < bestTri)) {
          tClosest = scratchHit.t; bestTri = triangles[i]; bestU = scratchHit.u; bestV = scratchHit.v;
          tCull = tClosest >= 0 ? tClosest * CULL_SCALE : tClosest * CULL_SHRINK;
          trace?.({ step: 'hit', node, triangle: bestTri, t: tClosest }); // @step hit
          if (anyHit) break;
        }
      }
      if (anyHit && bestTri >= 0) break;
    }
    // Take the next node off the stack, dropping those that start beyond the closest hit.
    let next = -1;
    while (sp > 0) {
      sp--;
      const culled = tStack[sp] > tCull;
      trace?.({ step: 'pop', node: stack[sp], tEntry: tStack[sp], culled, stack: Array.from(stack.subarray(0, sp)) }); // @step pop
      if (!culled) { next = stack[sp]; break; }
    }
    if (next < 0) break;
    node = next;
  }
  // Each inner node entered tested two boxes: (boxes - 1) / 2 of them, and the leaves.
  if (counters && nodeCount > 0) { counters.nodesVisited += (boxes - 1) / 2 + leaves; counters.boxesTested += boxes; counters.trianglesTested += tested; }
  trace?.({ step: 'done', triangle: bestTri, t: bestTri >= 0 ? tClosest : Infinity }); // @step done
  if (bestTri < 0) return null;
  if (!out) return { t: tClosest, triangle: bestTri, u: bestU, v: bestV };
  out.t = tClosest; out.triangle = bestTri; out.u = bestU; out.v = bestV;
  return out;
}

/**
 * The BVH's ordered-stack traversal (src/core/bvh/traverseStack.ts) on any
 * layout of the tree: test both children's boxes, go on to the nearer, push
 * the farther with its entry t, drop a popped node that starts beyond the
 * closest hit (boxes are tested up to cullBound(t), a hair past it, as there). It reads the nodes only through the layout's accessor, and
 * answers exactly as the BVH's own traversal.
 *
 * The MemoryProbe is told each box when it is tested (24 bytes), the node's
 * words when it is entered, and a leaf's vertex indices (12 bytes a
 * triangle, in leaf order, after the nodes). With sibling pairs the two boxes
 * tested together are one 64-byte line; in pre-order they are not.
 */
import type { Hit, Ray } from '../types';
import type { Tracer } from '../trace';
import { prepareRay, emptyPreparedRay, boxEntry } from '../geometry/ray';
import { emptyTriangleHit, intersectTriangle } from '../geometry/triangle';
import { cullBound } from '../bvh/traverseStack';
import { LEAF_BIT, nodeAtAddress, type TreeLayout } from './layout';
import type { MemoryProbe } from './cache';
import { requireKind } from './check';

export const LAYOUT_BVH_STEPS = ['root', 'visit', 'push', 'pop', 'leaf', 'done'] as const;
export const layoutBvhSource = 'src/core/layout/traverseBvh.ts';

export interface LayoutBvhEvent {
  step: (typeof LAYOUT_BVH_STEPS)[number];
  node: number;
  address: number;
  /** 'visit': the children's entry distances (Infinity: missed); 'push', 'pop': the entry of the far or popped node. */
  tLeft: number;
  tRight: number;
  /** 'pop': the popped node starts beyond the closest hit, so it is dropped untested. */
  culled: boolean;
  /** The pending nodes after the step, bottom first. */
  stack: number[];
  hitT: number;
  hitTriangle: number;
}

/** What the BVH traversal reads besides the nodes: the vertices and the leaf-ordered vertex indices (a BVH has both). */
export interface BvhTriangles {
  positions: Float32Array | Float64Array;
  leafIndices: Uint32Array;
}

/** Stacks for BVH traversals of one layout. */
export class BvhLayoutScratch {
  readonly stack: Uint32Array;
  readonly stackT: Float64Array;
  readonly ray = emptyPreparedRay();
  readonly hit = emptyTriangleHit();
  nodesVisited = 0;
  boxesTested = 0;
  trianglesTested = 0;

  constructor(layout: TreeLayout) {
    this.stack = new Uint32Array(layout.shape.maxDepth + 2);
    this.stackT = new Float64Array(layout.shape.maxDepth + 2);
  }
}

/**
 * The BVH's ordered-stack traversal (src/core/bvh/traverseStack.ts) on a
 * layout of it: test both children's boxes, go to the nearer, push the farther
 * with its entry t, drop popped nodes that start beyond the closest hit.
 */
export function traverseBvhLayout(layout: TreeLayout, triangles: BvhTriangles, ray: Ray, anyHit: boolean, scratch: BvhLayoutScratch,
  probe?: MemoryProbe, trace?: Tracer<LayoutBvhEvent>, out?: Hit): Hit | null {
  requireKind(layout, 'bvh', 'traverseBvhLayout');
  if (layout.source.kind !== 'bvh') return null;
  const order = layout.source.nodes.triangles;
  const r = prepareRay(ray, scratch.ray);
  const mem = layout.memory, f32 = mem.f32;
  const { positions, leafIndices } = triangles;
  const { stack, stackT: tStack, hit } = scratch;
  const wordBytes = layout.payloadBytes - 24, indexBase = layout.dataBase;
  const ox = r.ox, oy = r.oy, oz = r.oz, ix = r.invDx, iy = r.invDy, iz = r.invDz, nx = r.nearX, ny = r.nearY, nz = r.nearZ;
  const tMin = r.tMin;
  let tClosest = r.tMax, bestTri = -1, bestU = 0, bestV = 0;
  // Boxes are tested up to tCull, a hair past tClosest, so a box tying with the closest hit is still entered.
  let tCull = cullBound(tClosest);
  let sp = 0, a = mem.root;
  probe?.touch(a, 24);
  const tEntry = boxEntry(f32, a >>> 2, ox, oy, oz, ix, iy, iz, nx, ny, nz, tMin, tCull);
  trace?.(bvhEvent('root', layout, a, tEntry, NaN, false, stack, sp, bestTri, tClosest)); // @step root
  if (tEntry === Infinity) sp = -1;
  while (sp >= 0) {
    scratch.nodesVisited++;
    probe?.touch(a + 24, wordBytes);
    const word = mem.word(a);
    if ((word & LEAF_BIT) === 0) {
      const left = mem.left(a), right = mem.right(a);
      probe?.touch(left, 24);
      probe?.touch(right, 24);
      scratch.boxesTested += 2;
      const tLeft = boxEntry(f32, left >>> 2, ox, oy, oz, ix, iy, iz, nx, ny, nz, tMin, tCull);
      const tRight = boxEntry(f32, right >>> 2, ox, oy, oz, ix, iy, iz, nx, ny, nz, tMin, tCull);
      trace?.(bvhEvent('visit', layout, a, tLeft, tRight, false, stack, sp, bestTri, tClosest)); // @step visit
      if (tLeft !== Infinity && tRight !== Infinity) {
        const leftFirst = tLeft <= tRight;
        a = leftFirst ? left : right;
        stack[sp] = leftFirst ? right : left;
        tStack[sp++] = leftFirst ? tRight : tLeft;
        trace?.(bvhEvent('push', layout, a, tStack[sp - 1], NaN, false, stack, sp, bestTri, tClosest)); // @step push
        continue;
      }
      if (tLeft !== Infinity) { a = left; continue; }
      if (tRight !== Infinity) { a = right; continue; }
    } else {
      const first = word & ((1 << 27) - 1), end = first + ((word >>> 27) & 15) + 1;
      probe?.touch(indexBase + 12 * first, 12 * (end - first));
      for (let i = first; i < end; i++) {
        const got = intersectTriangle(r, positions, leafIndices, i, tMin, tClosest, hit);
        scratch.trianglesTested++;
        if (got && (bestTri < 0 || hit.t < tClosest || order[i] < bestTri)) {
          tClosest = hit.t; bestTri = order[i]; bestU = hit.u; bestV = hit.v;
          tCull = cullBound(tClosest);
          if (anyHit) break;
        }
      }
      trace?.(bvhEvent('leaf', layout, a, NaN, NaN, false, stack, sp, bestTri, tClosest)); // @step leaf
      if (anyHit && bestTri >= 0) break;
    }
    let next = -1;
    while (sp > 0) {
      sp--;
      const culled = tStack[sp] > tCull;
      trace?.(bvhEvent('pop', layout, stack[sp], tStack[sp], NaN, culled, stack, sp, bestTri, tClosest)); // @step pop
      if (!culled) { next = stack[sp]; break; }
    }
    if (next < 0) break;
    a = next;
  }
  trace?.(bvhEvent('done', layout, a, NaN, NaN, false, stack, sp, bestTri, tClosest)); // @step done
  if (bestTri < 0) return null;
  if (!out) return { t: tClosest, triangle: bestTri, u: bestU, v: bestV };
  out.t = tClosest; out.triangle = bestTri; out.u = bestU; out.v = bestV;
  return out;
}

/** A plain-data event (tracing only). */
function bvhEvent(step: LayoutBvhEvent['step'], layout: TreeLayout, at: number, tLeft: number, tRight: number, culled: boolean,
  stack: Uint32Array, sp: number, bestTri: number, tClosest: number): LayoutBvhEvent {
  return {
    step, node: nodeAtAddress(layout, at), address: at, tLeft, tRight, culled,
    stack: Array.from(stack.subarray(0, sp), (x) => nodeAtAddress(layout, x)), hitT: bestTri >= 0 ? tClosest : Infinity, hitTriangle: bestTri,
  };
}

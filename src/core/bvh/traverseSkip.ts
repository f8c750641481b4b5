/**
 * Stackless BVH traversal by skip links (Smits 1998, "Efficiency issues for
 * ray tracing"; the threaded tree). The nodes are stored depth-first, so
 * visiting them strictly left to right is just `node + 1`; every node also
 * stores its skipLink, the first node after its subtree ("up, more exactly to
 * the right"). Box hit: go on to node + 1 (the left child). Box miss, or a leaf
 * done: jump to the skipLink. The skipLink of the last subtree is nodeCount,
 * the end. No stack at all (what GPU tracers of the time needed), at the price
 * of a fixed order: the near child is not chosen by the ray. Boxes are tested
 * up to a hair past the closest hit, as in traverseStack (ties go to the lower index).
 */
import type { Hit, Ray } from '../types';
import type { Tracer } from '../trace';
import { prepareRay, emptyPreparedRay, boxEntry } from '../geometry/ray';
import { emptyTriangleHit, intersectTriangle } from '../geometry/triangle';
import { isLeafWord, leafEndOfWord, leafFirstOfWord } from './layout';
import type { BvhMeshData } from './bvh';
import { CULL_SCALE, CULL_SHRINK, cullBound, type TraversalCounters } from './traverseStack';

export const BVH_SKIP_STEPS = ['box-hit', 'box-miss', 'leaf-test', 'hit', 'done'] as const;
export const bvhSkipSource = 'src/core/bvh/traverseSkip.ts';

export type BvhSkipEvent =
  /** The ray meets the box: go on to `next` (node + 1 at an inner node, the skipLink after a leaf). */
  | { step: 'box-hit'; node: number; tEntry: number; leaf: boolean; next: number }
  /** The ray misses the box: follow the skipLink to `next`. */
  | { step: 'box-miss'; node: number; next: number }
  | { step: 'leaf-test'; node: number; triangle: number; hit: boolean; t: number }
  | { step: 'hit'; node: number; triangle: number; t: number }
  /** The walk reached the end (a skipLink equal to nodeCount), or an any-hit query stopped. */
  | { step: 'done'; triangle: number; t: number };

const scratchRay = emptyPreparedRay();
const scratchHit = emptyTriangleHit();

export function traverseSkip(
  bvh: BvhMeshData, ray: Ray, anyHit = false, trace?: Tracer<BvhSkipEvent>, counters?: TraversalCounters, out?: Hit,
): Hit | null {
  const r = prepareRay(ray, scratchRay);
  const { nodes, leafIndices } = bvh;
  // The test and what it reads: the vertices, or the precomputed triangles (options.triangles).
  const test = bvh.triangleTest ?? intersectTriangle, positions = bvh.triangleData ?? bvh.positions;
  const { bounds: b, words: w, nodeCount, floatStride, wordStride, wordOffset, triangles } = nodes;
  // The ray in locals for the whole walk (the box test's inputs).
  const ox = r.ox, oy = r.oy, oz = r.oz, ix = r.invDx, iy = r.invDy, iz = r.invDz, nx = r.nearX, ny = r.nearY, nz = r.nearZ;
  const tMin = r.tMin;
  let tClosest = r.tMax, bestTri = -1, bestU = 0, bestV = 0;
  // Boxes are tested up to tCull, a hair past tClosest: a box tying with the closest hit is still entered.
  let tCull = cullBound(tClosest);
  // The counts: boxes tested (one a node reached), boxes missed, triangles tested.
  let boxes = 0, missed = 0, tested = 0;
  let node = 0;
  while (node < nodeCount) {
    const f = node * floatStride, wi = node * wordStride + wordOffset;
    const tEntry = boxEntry(b, f, ox, oy, oz, ix, iy, iz, nx, ny, nz, tMin, tCull);
    boxes++;
    if (tEntry === Infinity) {
      missed++;
      trace?.({ step: 'box-miss', node, next: w[wi] }); // @step box-miss
      node = w[wi];
      continue;
    }
    const word = w[wi + 1];
    const leaf = isLeafWord(word);
    trace?.({ step: 'box-hit', node, tEntry, leaf, next: leaf ? w[wi] : node + 1 }); // @step box-hit
    if (!leaf) {
      node++;
      continue;
    }
    const first = leafFirstOfWord(word), end = leafEndOfWord(word);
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
    node = w[wi];
  }
  // A node is entered when the ray meets its box.
  if (counters) { counters.nodesVisited += boxes - missed; counters.boxesTested += boxes; counters.trianglesTested += tested; }
  trace?.({ step: 'done', triangle: bestTri, t: bestTri >= 0 ? tClosest : Infinity }); // @step done
  if (bestTri < 0) return null;
  if (!out) return { t: tClosest, triangle: bestTri, u: bestU, v: bestV };
  out.t = tClosest; out.triangle = bestTri; out.u = bestU; out.v = bestV;
  return out;
}

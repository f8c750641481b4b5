/**
 * The sphere tree: a bounding SPHERE a node (Rubin & Whitted 1980 bounded
 * objects by spheres too), on exactly the same partition as an AABB BVH, so
 * the two differ only in the volume, and tightness and nodes visited compare
 * fairly. The tree shares the AABB tree's node order, skipLinks, children and
 * leaves (layout.ts); it adds one sphere a node:
 *
 * | float | field                                  |
 * |-------|----------------------------------------|
 * | 0..2  | centre x, y, z (the node box's centre) |
 * | 3     | radius (rounded UP, so it still holds) |
 *
 * 16 bytes a node in float32, 32 in float64. A sphere is cheap to test and to
 * rotate, but around a long thin triangle it is much looser than a box: the
 * comparison is the point of this file.
 */
import type { Hit, Ray } from '../types';
import type { Tracer } from '../trace';
import { prepareRay, emptyPreparedRay, type PreparedRay } from '../geometry/ray';
import { emptyTriangleHit, intersectTriangle } from '../geometry/triangle';
import { isLeaf, leafCount, leafFirst, roundUpF32, type BvhNodes } from './layout';
import type { BvhMeshData } from './bvh';
import { CULL_SCALE, CULL_SHRINK, cullBound, type TraversalCounters } from './traverseStack';

export const SPHERE_STEPS = ['root', 'visit', 'push', 'pop', 'leaf-test', 'hit', 'done'] as const;
export const sphereTreeSource = 'src/core/bvh/sphereTree.ts';

export type SphereEvent =
  | { step: 'root'; node: number; hit: boolean; tEntry: number }
  /** Inner node `node`: both children's spheres tested; entry t of each (Infinity on a miss). */
  | { step: 'visit'; node: number; left: number; right: number; tLeft: number; tRight: number; stack: number[] }
  | { step: 'push'; node: number; far: number; tEntry: number; stack: number[] }
  | { step: 'pop'; node: number; tEntry: number; culled: boolean; stack: number[] }
  | { step: 'leaf-test'; node: number; triangle: number; hit: boolean; t: number }
  | { step: 'hit'; node: number; triangle: number; t: number }
  | { step: 'done'; triangle: number; t: number };

export interface SphereTree {
  nodes: BvhNodes;
  /** cx, cy, cz, radius for each node. */
  spheres: Float32Array | Float64Array;
}

/**
 * Puts a sphere around every node of `bvh`: centred at the node box's centre,
 * with the radius of the farthest vertex of the node's triangles. Each vertex
 * updates the node and all its ancestors, found on an explicit path stack
 * while the nodes are walked in their depth-first order: O(N depth).
 */
export function buildSphereTree(bvh: BvhMeshData): SphereTree {
  const { nodes, positions: p, leafIndices } = bvh;
  const { nodeCount, bounds: b, floatStride } = nodes;
  const f32 = nodes.precision === 'float32';
  const spheres = f32 ? new Float32Array(4 * nodeCount) : new Float64Array(4 * nodeCount);
  const r2 = new Float64Array(nodeCount);
  for (let n = 0; n < nodeCount; n++) {
    const f = n * floatStride;
    // The stored (possibly float32-rounded) centre is the one the radius must be measured from.
    for (let k = 0; k < 3; k++) spheres[4 * n + k] = (b[f + k] + b[f + 3 + k]) / 2;
  }
  const path = new Uint32Array(nodeCount + 1);
  let depth = 0;
  for (let n = 0; n < nodeCount; n++) {
    // Leave the ancestors whose subtree ended before n.
    while (depth > 0 && nodes.words[path[depth - 1] * nodes.wordStride + nodes.wordOffset] <= n) depth--;
    path[depth++] = n;
    if (!isLeaf(nodes, n)) continue;
    const first = leafFirst(nodes, n), end = first + leafCount(nodes, n);
    for (let i = 3 * first; i < 3 * end; i++) {
      const v = 3 * leafIndices[i];
      for (let a = 0; a < depth; a++) {
        const s = 4 * path[a];
        const dx = p[v] - spheres[s], dy = p[v + 1] - spheres[s + 1], dz = p[v + 2] - spheres[s + 2];
        const d2 = dx * dx + dy * dy + dz * dz;
        if (d2 > r2[path[a]]) r2[path[a]] = d2;
      }
    }
  }
  // Grow each radius a little past the rounding of sqrt and of the storage.
  for (let n = 0; n < nodeCount; n++) {
    const radius = Math.sqrt(r2[n]) * (1 + 1e-12);
    spheres[4 * n + 3] = f32 ? roundUpF32(radius) : radius;
  }
  return { nodes, spheres };
}

/** Sums for the tightness panel: surface and volume of all boxes and of all spheres. */
export function sphereTreeTightness(tree: SphereTree): { boxArea: number; sphereArea: number; boxVolume: number; sphereVolume: number } {
  const { nodes, spheres } = tree;
  let boxArea = 0, sphereArea = 0, boxVolume = 0, sphereVolume = 0;
  for (let n = 0; n < nodes.nodeCount; n++) {
    const f = n * nodes.floatStride, b = nodes.bounds;
    const w = b[f + 3] - b[f], h = b[f + 4] - b[f + 1], d = b[f + 5] - b[f + 2];
    boxArea += 2 * (w * h + w * d + h * d);
    boxVolume += w * h * d;
    const r = spheres[4 * n + 3];
    sphereArea += 4 * Math.PI * r * r;
    sphereVolume += (4 / 3) * Math.PI * r * r * r;
  }
  return { boxArea, sphereArea, boxVolume, sphereVolume };
}

/**
 * Entry t of the ray into a sphere on [tMin, tMax], or Infinity on a miss.
 * The distance of the centre from the ray's line comes from a cross product
 * (no cancellation of two large squares), and the radius is padded by a
 * relative 2^-40 of the centre's distance, so rounding can only add hits.
 */
export function sphereEntry(r: PreparedRay, cx: number, cy: number, cz: number, radius: number, tMin: number, tMax: number): number {
  const lx = cx - r.ox, ly = cy - r.oy, lz = cz - r.oz;
  const dd = r.dx * r.dx + r.dy * r.dy + r.dz * r.dz;
  const tc = (lx * r.dx + ly * r.dy + lz * r.dz) / dd;
  const qx = ly * r.dz - lz * r.dy, qy = lz * r.dx - lx * r.dz, qz = lx * r.dy - ly * r.dx;
  const perp2 = (qx * qx + qy * qy + qz * qz) / dd;
  const rr = radius + Math.sqrt(lx * lx + ly * ly + lz * lz) * 9.094947017729282e-13;
  if (perp2 > rr * rr) return Infinity;
  const h = Math.sqrt((rr * rr - perp2) / dd) * (1 + 1e-9) + Math.abs(tc) * 1e-12;
  const t0 = tc - h > tMin ? tc - h : tMin;
  const t1 = tc + h < tMax ? tc + h : tMax;
  return t0 <= t1 ? t0 : Infinity;
}

const scratchRay = emptyPreparedRay();
const scratchHit = emptyTriangleHit();
let stackT = new Float64Array(64);

/**
 * Ray traversal of the sphere tree: the same loop as traverseStack, with
 * spheres for boxes (boxesTested counts the sphere tests), and the same hair
 * past the closest hit for ties.
 */
export function traverseSphereTree(
  tree: SphereTree, bvh: BvhMeshData, ray: Ray, anyHit = false, trace?: Tracer<SphereEvent>, counters?: TraversalCounters,
): Hit | null {
  const r = prepareRay(ray, scratchRay);
  const { leafIndices, stack } = bvh;
  const test = bvh.triangleTest ?? intersectTriangle, positions = bvh.triangleData ?? bvh.positions;
  const { nodes, spheres: s } = tree;
  const { words: w, nodeCount, wordStride, wordOffset, triangles } = nodes;
  if (stackT.length < stack.length) stackT = new Float64Array(stack.length);
  const tStack = stackT;
  const tMin = r.tMin;
  let tClosest = r.tMax, bestTri = -1, bestU = 0, bestV = 0;
  let tCull = cullBound(tClosest);
  let spheres = 1, leaves = 0, tested = 0, sp = 0, node = 0;
  const tEntry = nodeCount > 0 ? sphereEntry(r, s[0], s[1], s[2], s[3], tMin, tCull) : Infinity;
  trace?.({ step: 'root', node, hit: tEntry !== Infinity, tEntry }); // @step root
  if (tEntry === Infinity) sp = -1;
  while (sp >= 0) {
    const word = w[node * wordStride + wordOffset + 1];
    // The flagAndData word decoded in place, as layout.ts's isLeafWord / rightChildOfWord / leafFirstOfWord /
    // leafEndOfWord do (tests/core/bvh/layout-words.test.ts holds the two to the same answers). Here, beside two
    // inlined sphere tests, the helper calls used up V8's inlining budget and left one sphere test a real call:
    // 0.73x-0.80x in one process (docs/bvh.md), so this walk keeps the arithmetic.
    if ((word & 0x80000000) === 0) {
      const left = node + 1, right = (word & 0x7fffffff) >>> 2;
      const tLeft = sphereEntry(r, s[4 * left], s[4 * left + 1], s[4 * left + 2], s[4 * left + 3], tMin, tCull);
      const tRight = sphereEntry(r, s[4 * right], s[4 * right + 1], s[4 * right + 2], s[4 * right + 3], tMin, tCull);
      spheres += 2;
      trace?.({ step: 'visit', node, left, right, tLeft, tRight, stack: Array.from(stack.subarray(0, sp)) }); // @step visit
      if (tLeft !== Infinity && tRight !== Infinity) {
        const leftFirst = tLeft <= tRight;
        node = leftFirst ? left : right;
        stack[sp] = leftFirst ? right : left;
        tStack[sp++] = leftFirst ? tRight : tLeft;
        trace?.({ step: 'push', node, far: stack[sp - 1], tEntry: tStack[sp - 1], stack: Array.from(stack.subarray(0, sp)) }); // @step push
        continue;
      }
      if (tLeft !== Infinity) { node = left; continue; }
      if (tRight !== Infinity) { node = right; continue; }
    } else {
      const first = word & 0x7ffffff, end = first + ((word >>> 27) & 15) + 1;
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
  if (counters && nodeCount > 0) { counters.nodesVisited += (spheres - 1) / 2 + leaves; counters.boxesTested += spheres; counters.trianglesTested += tested; }
  trace?.({ step: 'done', triangle: bestTri, t: bestTri >= 0 ? tClosest : Infinity }); // @step done
  return bestTri >= 0 ? { t: tClosest, triangle: bestTri, u: bestU, v: bestV } : null;
}

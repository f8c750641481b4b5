/**
 * The 4-wide BVH (BVH4): the binary SAH tree collapsed so that each node has
 * up to four children, their boxes stored structure-of-arrays in the node
 * (Dammertz, Hanika, Keller 2008, "Shallow bounding volume hierarchies for
 * fast SIMD ray tracing"; Embree's BVH4). A ray tests the four boxes of a
 * node in one pass over contiguous memory and takes about half as many steps
 * down the tree as in the binary one: fewer steps a ray, more boxes a step.
 *
 * Node layout (precision 'float32': 112 bytes; 'float64': 208 bytes):
 *
 * | floats 0..3   | minX of children 0..3   |
 * | floats 4..7   | minY                    |
 * | floats 8..11  | minZ                    |
 * | floats 12..15 | maxX                    |
 * | floats 16..19 | maxY                    |
 * | floats 20..23 | maxZ                    |
 * | words 0..3    | child words (after the 24 bounds)                          |
 *
 * A child word is EMPTY (0xffffffff: a node with fewer than four children;
 * its box is inverted, min = +Infinity, max = -Infinity, so every ray misses
 * it without a branch), a leaf (bit 31 set; bits 27..30 count - 1, bits
 * 0..26 first, exactly the binary leaf word), or an inner child's node index.
 */
import type { Hit, QueryCounters, Ray } from '../types';
import type { Tracer } from '../trace';
import { prepareRay, emptyPreparedRay, SLAB_FAR_SCALE, SLAB_FAR_SHRINK } from '../geometry/ray';
import { emptyTriangleHit, intersectTriangle, type TriangleTest } from '../geometry/triangle';
import { flagAndData, isLeaf, isLeafWord, leafEndOfWord, leafFirstOfWord, rightChild, type BvhNodes } from './layout';
// The slack of the binary walk: a box tying with the closest hit is still entered (see CULL_SLACK there).
import { CULL_SCALE, CULL_SHRINK } from './traverseStack';

export const WIDE_EMPTY = 0xffffffff;
export const BYTES_PER_WIDE_NODE_F32 = 112;
export const BYTES_PER_WIDE_NODE_F64 = 208;
export const bvhWideSource = 'src/core/bvh/wide.ts';
export const BVH_WIDE_STEPS = ['collapse', 'visit4', 'leaf4', 'done4'] as const;

/**
 * The wide nodes: the binary layout's buffer, views and strides (layout.ts), where
 * words[n * wordStride + wordOffset + slot] is child word `slot` of node n.
 */
export interface WideNodes extends Omit<BvhNodes, 'triangles'> {
  /** The word of the root: an inner node 0, or a leaf word when the whole tree is one leaf, or WIDE_EMPTY. */
  rootWord: number;
  /** The root's box in the node layout, slot 0 (minX at 0, minY at 4, … maxZ at 20), for the first test. */
  rootBox: Float64Array;
  maxDepth: number;
}

export type WideBuildEvent =
  /** Node `node` of the wide tree made from binary node `from`: the binary nodes that became its children. */
  { step: 'collapse'; node: number; from: number; children: number[] };

function area(b: ArrayLike<number>, f: number): number {
  const w = b[f + 3] - b[f], h = b[f + 4] - b[f + 1], d = b[f + 5] - b[f + 2];
  return 2 * (w * h + w * d + h * d);
}

/**
 * Collapses a binary BVH into a 4-wide one: at each node, start from its two
 * children and open the inner child of largest surface area (the one a ray
 * is likeliest to enter) until there are four children or only leaves.
 */
export function collapseToWide(binary: BvhNodes, trace?: Tracer<WideBuildEvent>): WideNodes {
  const precision = binary.precision;
  const floatStride = precision === 'float32' ? 28 : 26;
  const bytesPerNode = precision === 'float32' ? BYTES_PER_WIDE_NODE_F32 : BYTES_PER_WIDE_NODE_F64;
  const wordStride = bytesPerNode / 4, wordOffset = precision === 'float32' ? 24 : 48;
  const b = binary.bounds, bs = binary.floatStride;
  const rootBox = new Float64Array(24);
  const empty = (rootWord: number): WideNodes => ({
    precision, buffer: new ArrayBuffer(0), bounds: precision === 'float32' ? new Float32Array(0) : new Float64Array(0), words: new Uint32Array(0),
    nodeCount: 0, floatStride, wordStride, wordOffset, rootWord, rootBox, maxDepth: 0,
  });
  if (binary.nodeCount === 0) return empty(WIDE_EMPTY);
  for (let k = 0; k < 3; k++) { rootBox[4 * k] = b[k]; rootBox[12 + 4 * k] = b[3 + k]; }
  if (isLeaf(binary, 0)) return empty(flagAndData(binary, 0));

  // At most one wide node per binary inner node: enough room, trimmed at the end.
  let inner = 0;
  for (let n = 0; n < binary.nodeCount; n++) if (!isLeaf(binary, n)) inner++;
  const buffer = new ArrayBuffer(inner * bytesPerNode);
  const bounds = precision === 'float32' ? new Float32Array(buffer) : new Float64Array(buffer);
  const words = new Uint32Array(buffer);
  let count = 0, maxDepth = 0;
  // Work list of (binary node, wide node, depth): each wide node is filled when taken.
  const todo: number[] = [0, count++, 0];
  const children: number[] = [];
  while (todo.length > 0) {
    const depth = todo.pop()!, wide = todo.pop()!, from = todo.pop()!;
    if (depth > maxDepth) maxDepth = depth;
    children.length = 0;
    children.push(from + 1, rightChild(binary, from));
    while (children.length < 4) {
      let best = -1, bestArea = -1;
      for (let i = 0; i < children.length; i++) {
        if (isLeaf(binary, children[i])) continue;
        const a = area(b, children[i] * bs);
        if (a > bestArea) { bestArea = a; best = i; }
      }
      if (best < 0) break;
      const open = children[best];
      children.splice(best, 1, open + 1, rightChild(binary, open));
    }
    trace?.({ step: 'collapse', node: wide, from, children: children.slice() }); // @step collapse
    const f = wide * floatStride, w = wide * wordStride + wordOffset;
    for (let slot = 0; slot < 4; slot++) {
      const child = children[slot];
      if (child === undefined) {
        for (let k = 0; k < 3; k++) { bounds[f + 4 * k + slot] = Infinity; bounds[f + 12 + 4 * k + slot] = -Infinity; }
        words[w + slot] = WIDE_EMPTY;
        continue;
      }
      for (let k = 0; k < 3; k++) { bounds[f + 4 * k + slot] = b[child * bs + k]; bounds[f + 12 + 4 * k + slot] = b[child * bs + 3 + k]; }
      if (isLeaf(binary, child)) words[w + slot] = flagAndData(binary, child);
      else { const next = count++; words[w + slot] = next; todo.push(child, next, depth + 1); }
    }
  }
  const trimmed = buffer.slice(0, count * bytesPerNode);
  return {
    precision, buffer: trimmed, bounds: precision === 'float32' ? new Float32Array(trimmed) : new Float64Array(trimmed), words: new Uint32Array(trimmed),
    nodeCount: count, floatStride, wordStride, wordOffset, rootWord: 0, rootBox, maxDepth,
  };
}

/** What the wide traversal needs beyond the nodes: the vertices, leaf-ordered indices and the leaf order. */
export interface WideMeshData {
  wide: WideNodes;
  positions: Float32Array | Float64Array;
  leafIndices: Uint32Array;
  triangles: Uint32Array;
  /** The ray/triangle test (the BVH's options.triangleTest); the watertight one when not given. */
  triangleTest?: TriangleTest;
  /** What the test reads instead of `positions` when given: the precomputed transforms (options.triangles). */
  triangleData?: Float64Array;
}

export type WideTraversalEvent =
  /** A wide node: the entry t of each of its four children (Infinity: missed or empty), the stack after pushing. */
  | { step: 'visit4'; node: number; tEntry: number[]; next: number; stack: number[] }
  | { step: 'leaf4'; first: number; count: number; triangle: number; t: number }
  | { step: 'done4'; triangle: number; t: number };


const scratchRay = emptyPreparedRay();
const scratchHit = emptyTriangleHit();
let stackWords = new Uint32Array(256);
let stackT = new Float64Array(256);
const childT = new Float64Array(4);
const childW = new Uint32Array(4);
const slotT = new Float64Array(4);

/**
 * Nearest hit (or any hit, for shadow rays) through the 4-wide tree, with an
 * ordered stack: at a node, test the four boxes, go on to the nearest child
 * hit and push the others farthest first, so the next pop is the next
 * nearest. Ties at equal t go to the lower triangle index, as everywhere.
 */
export function traverseWide(
  data: WideMeshData, ray: Ray, anyHit = false, trace?: Tracer<WideTraversalEvent>, counters?: QueryCounters, out?: Hit,
): Hit | null {
  const r = prepareRay(ray, scratchRay);
  const { wide, leafIndices, triangles } = data;
  const test = data.triangleTest ?? intersectTriangle, positions = data.triangleData ?? data.positions;
  const { bounds: b, words: w, floatStride, wordStride, wordOffset } = wide;
  // A node pushes at most three children: three a level (and a margin) is enough.
  const need = 3 * wide.maxDepth + 8;
  if (stackWords.length < need) { stackWords = new Uint32Array(need); stackT = new Float64Array(need); }
  const sw = stackWords, st = stackT;
  const ox = r.ox, oy = r.oy, oz = r.oz, ix = r.invDx, iy = r.invDy, iz = r.invDz;
  // The plane a ray meets first on each axis, by the sign of 1/d (Williams et al. 2005):
  // in the node, the mins of x, y, z start at 0, 4, 8 and the maxes at 12, 16, 20.
  const nx = ix >= 0 ? 0 : 12, ny = iy >= 0 ? 4 : 16, nz = iz >= 0 ? 8 : 20;
  const fx = 12 - nx, fy = 20 - ny, fz = 28 - nz;
  const tMin = r.tMin;
  let tClosest = r.tMax, bestTri = -1, bestU = 0, bestV = 0;
  let tCull = tClosest >= 0 ? tClosest * CULL_SCALE : tClosest * CULL_SHRINK;
  let visited = 0, boxes = 0, tested = 0;
  // The root's box first, as the binary walk tests it (stored in the same layout, slot 0).
  let sp = 0, current = WIDE_EMPTY;
  if (wide.rootWord !== WIDE_EMPTY) {
    boxes++;
    if (slabT(wide.rootBox, 0, nx, ny, nz, fx, fy, fz, ox, oy, oz, ix, iy, iz, tMin, tCull) !== Infinity) current = wide.rootWord;
  }
  while (current !== WIDE_EMPTY) {
    visited++;
    if (!isLeafWord(current)) {
      // A wide node: the four boxes, structure-of-arrays; insert each hit child by entry t, nearest last.
      const f = current * floatStride, wo = current * wordStride + wordOffset;
      let hits = 0;
      for (let slot = 0; slot < 4; slot++) {
        const word = w[wo + slot];
        if (word === WIDE_EMPTY) { slotT[slot] = Infinity; continue; }
        boxes++;
        const t = slabT(b, f + slot, nx, ny, nz, fx, fy, fz, ox, oy, oz, ix, iy, iz, tMin, tCull);
        slotT[slot] = t;
        if (t === Infinity) continue;
        // Equal entries keep the slot order (the left child first), as in the binary walk.
        let i = hits++;
        while (i > 0 && childT[i - 1] < t) { childT[i] = childT[i - 1]; childW[i] = childW[i - 1]; i--; }
        childT[i] = t; childW[i] = word;
      }
      // Push all but the nearest (farthest first), go on with the nearest.
      for (let i = 0; i < hits - 1; i++) { sw[sp] = childW[i]; st[sp++] = childT[i]; }
      const next = hits > 0 ? childW[hits - 1] : WIDE_EMPTY;
      trace?.({ step: 'visit4', node: current, tEntry: Array.from(slotT), next, stack: Array.from(sw.subarray(0, sp)) }); // @step visit4
      if (hits > 0) { current = next; continue; }
    } else {
      // A leaf: its triangles, keeping the closest (ties to the lower index).
      const first = leafFirstOfWord(current), end = leafEndOfWord(current);
      for (let i = first; i < end; i++) {
        tested++;
        if (!test(r, positions, leafIndices, i, tMin, tClosest, scratchHit)) continue;
        if (bestTri < 0 || scratchHit.t < tClosest || triangles[i] < bestTri) {
          tClosest = scratchHit.t; bestTri = triangles[i]; bestU = scratchHit.u; bestV = scratchHit.v;
          tCull = tClosest >= 0 ? tClosest * CULL_SCALE : tClosest * CULL_SHRINK;
          trace?.({ step: 'leaf4', first, count: end - first, triangle: bestTri, t: tClosest }); // @step leaf4
          if (anyHit) break;
        }
      }
      if (anyHit && bestTri >= 0) break;
    }
    // The next node: the top of the stack, unless it starts beyond the closest hit.
    current = WIDE_EMPTY;
    while (sp > 0) {
      sp--;
      if (st[sp] <= tCull) { current = sw[sp]; break; }
    }
  }
  if (counters) { counters.nodesVisited += visited; counters.boxesTested += boxes; counters.trianglesTested += tested; }
  trace?.({ step: 'done4', triangle: bestTri, t: bestTri >= 0 ? tClosest : Infinity }); // @step done4
  if (bestTri < 0) return null;
  const hit = out ?? { t: 0, triangle: 0, u: 0, v: 0 };
  hit.t = tClosest; hit.triangle = bestTri; hit.u = bestU; hit.v = bestV;
  return hit;
}

/**
 * The slab test of the box in slot f (f = node start + slot) of a wide node,
 * near planes at f + n*, far planes at f + f*: entry t, or Infinity on a miss.
 * The same arithmetic, NaN rule and far-bound widening as boxEntry.
 */
function slabT(b: ArrayLike<number>, f: number, nx: number, ny: number, nz: number, fx: number, fy: number, fz: number,
  ox: number, oy: number, oz: number, ix: number, iy: number, iz: number, tMin: number, tMax: number): number {
  let exit = Infinity;
  let near = (b[f + nx] - ox) * ix, far = (b[f + fx] - ox) * ix;
  if (near > tMin) tMin = near;
  if (far < exit) exit = far;
  near = (b[f + ny] - oy) * iy; far = (b[f + fy] - oy) * iy;
  if (near > tMin) tMin = near;
  if (far < exit) exit = far;
  near = (b[f + nz] - oz) * iz; far = (b[f + fz] - oz) * iz;
  if (near > tMin) tMin = near;
  if (far < exit) exit = far;
  exit = exit >= 0 ? exit * SLAB_FAR_SCALE : exit * SLAB_FAR_SHRINK;
  if (tMax < exit) exit = tMax;
  return tMin <= exit ? tMin : Infinity;
}

/**
 * The one flat node layout every BVH builder writes and every traversal reads.
 *
 * Nodes are stored depth-first (pre-order): a node's LEFT child is the NEXT
 * node, its right child comes after the whole left subtree. That one order
 * serves both traversals: the stack traversal reads `rightChild`, and the
 * stackless one (Smits 1998, "Efficiency issues for ray tracing": the threaded
 * tree) only ever moves to `node + 1` on a box hit or to `skipLink` on a miss,
 * which is "up, more exactly to the right": the first node after the subtree.
 *
 * Node layout, precision 'float32' (32 bytes, the default):
 *
 * | byte  | type    | field                                                        |
 * |-------|---------|--------------------------------------------------------------|
 * | 0     | float32 | minX   bounds, rounded OUTWARD from the float64 values        |
 * | 4     | float32 | minY                                                         |
 * | 8     | float32 | minZ                                                         |
 * | 12    | float32 | maxX                                                         |
 * | 16    | float32 | maxY                                                         |
 * | 20    | float32 | maxZ                                                         |
 * | 24    | uint32  | skipLink: the node after this subtree (nodeCount = the end)  |
 * | 28    | uint32  | flagAndData:                                                 |
 * |       |         |   bit 31 = 1 (leaf): bits 27..30 count-1, bits 0..26 first  |
 * |       |         |   bit 31 = 0 (inner): bits 2..30 rightChild, bits 0..1 axis |
 *
 * Precision 'float64': the same fields, bounds as six float64, then the two
 * uint32 words: 56 bytes a node (7 float64 slots, so every bound stays 8-byte aligned).
 *
 * `first` indexes `triangles` (the primitive order of the leaves): a leaf holds
 * triangles[first .. first + count). `axis` is the split axis, used to visit
 * the near child first by the sign of the ray direction.
 */
import type { AABB } from '../types';

export type BvhPrecision = 'float32' | 'float64';

/** The node arrays of a BVH; `bounds` and `words` are views on one ArrayBuffer. */
export interface BvhNodes {
  precision: BvhPrecision;
  buffer: ArrayBuffer;
  bounds: Float32Array | Float64Array;
  words: Uint32Array;
  nodeCount: number;
  /** Index of bounds[] where node n starts: n * floatStride. */
  floatStride: number;
  /** Index of words[] of node n's skipLink: n * wordStride + wordOffset (flagAndData is the next word). */
  wordStride: number;
  wordOffset: number;
  /** Leaf order of the primitives: a leaf holds triangles[first .. first + count). */
  triangles: Uint32Array;
}

export const BYTES_PER_NODE_F32 = 32;
export const BYTES_PER_NODE_F64 = 56;
export const LEAF_FLAG = 0x80000000;
/** A leaf holds at most 16 primitives: the count is stored in 4 bits. */
export const MAX_LEAF_SIZE = 16;
/** `first` has 27 bits. */
export const MAX_PRIMITIVES = 1 << 27;
const FIRST_MASK = (1 << 27) - 1;
const AXIS_MASK = 3;

/** The views of a node buffer holding `nodeCount` nodes. */
export function viewNodes(precision: BvhPrecision, buffer: ArrayBuffer, nodeCount: number, triangles: Uint32Array): BvhNodes {
  if (precision === 'float32') {
    return { precision, buffer, bounds: new Float32Array(buffer), words: new Uint32Array(buffer), nodeCount, floatStride: 8, wordStride: 8, wordOffset: 6, triangles };
  }
  return { precision, buffer, bounds: new Float64Array(buffer), words: new Uint32Array(buffer), nodeCount, floatStride: 7, wordStride: 14, wordOffset: 12, triangles };
}

/** Cuts the buffer down to the nodes written (the builders allocate 2n - 1 first). */
export function trimNodes(nodes: BvhNodes, nodeCount: number): BvhNodes {
  const bytesPerNode = nodes.precision === 'float32' ? BYTES_PER_NODE_F32 : BYTES_PER_NODE_F64;
  return viewNodes(nodes.precision, nodes.buffer.slice(0, nodeCount * bytesPerNode), nodeCount, nodes.triangles);
}

// ---- The flagAndData word: the one place that knows its bits ----
// Small functions of one number: V8 inlines them into the traversals' hot loops
// (measured: no slow-down, docs/bvh.md), so every walk decodes the word here.

/** Whether a flagAndData word (or a wide node's child word, wide.ts) is a leaf's. */
export function isLeafWord(word: number): boolean {
  return (word & LEAF_FLAG) !== 0;
}

/** An inner node's word: its right child (the left child is the next node). */
export function rightChildOfWord(word: number): number {
  return (word & 0x7fffffff) >>> 2;
}

/** A leaf's word: the index into `triangles` of its first primitive. */
export function leafFirstOfWord(word: number): number {
  return word & FIRST_MASK;
}

/** A leaf's word: one past its last primitive (first + count). */
export function leafEndOfWord(word: number): number {
  return (word & FIRST_MASK) + ((word >>> 27) & 15) + 1;
}

// ---- Named accessors of node n ----

export function skipLinkOf(nodes: BvhNodes, node: number): number {
  return nodes.words[node * nodes.wordStride + nodes.wordOffset];
}

/** Node n's flagAndData word (the table above). */
export function flagAndData(nodes: BvhNodes, node: number): number {
  return nodes.words[node * nodes.wordStride + nodes.wordOffset + 1];
}

export function isLeaf(nodes: BvhNodes, node: number): boolean {
  return isLeafWord(flagAndData(nodes, node));
}

/** The right child of an inner node (the left child is node + 1). */
export function rightChild(nodes: BvhNodes, node: number): number {
  return rightChildOfWord(flagAndData(nodes, node));
}

export function splitAxis(nodes: BvhNodes, node: number): number {
  return flagAndData(nodes, node) & AXIS_MASK;
}

/** Index into `triangles` of a leaf's first primitive. */
export function leafFirst(nodes: BvhNodes, node: number): number {
  return leafFirstOfWord(flagAndData(nodes, node));
}

export function leafCount(nodes: BvhNodes, node: number): number {
  const word = flagAndData(nodes, node);
  return leafEndOfWord(word) - leafFirstOfWord(word);
}

export function nodeBounds(nodes: BvhNodes, node: number): AABB {
  const b = nodes.bounds, f = node * nodes.floatStride;
  return { min: [b[f], b[f + 1], b[f + 2]], max: [b[f + 3], b[f + 4], b[f + 5]] };
}

/** The primitives of a leaf (original triangle indices). */
export function leafTriangles(nodes: BvhNodes, node: number): number[] {
  const first = leafFirst(nodes, node), out: number[] = [];
  for (let i = 0; i < leafCount(nodes, node); i++) out.push(nodes.triangles[first + i]);
  return out;
}

// ---- Writers ----

export function writeBounds(nodes: BvhNodes, node: number, box: ArrayLike<number>, boxOffset: number): void {
  const f = node * nodes.floatStride;
  for (let k = 0; k < 6; k++) nodes.bounds[f + k] = box[boxOffset + k];
}

export function writeLeaf(nodes: BvhNodes, node: number, first: number, count: number): void {
  nodes.words[node * nodes.wordStride + nodes.wordOffset + 1] = (LEAF_FLAG | ((count - 1) << 27) | first) >>> 0;
}

export function writeInner(nodes: BvhNodes, node: number, axis: number, right: number): void {
  nodes.words[node * nodes.wordStride + nodes.wordOffset + 1] = ((right << 2) | axis) >>> 0;
}

/**
 * Fills every skipLink in one pass in node order (parents come before their
 * children in pre-order): the root's link is the end, a left child's link is
 * its right sibling, a right child's link is its parent's.
 */
export function computeSkipLinks(nodes: BvhNodes): void {
  const { words, wordStride, wordOffset, nodeCount } = nodes;
  if (nodeCount === 0) return;
  words[wordOffset] = nodeCount;
  for (let n = 0; n < nodeCount; n++) {
    if (isLeaf(nodes, n)) continue;
    const right = rightChild(nodes, n);
    words[(n + 1) * wordStride + wordOffset] = right;
    words[right * wordStride + wordOffset] = words[n * wordStride + wordOffset];
  }
}

// ---- Float32 rounding outward ----

const f32 = new Float32Array(1);
const u32 = new Uint32Array(f32.buffer);

/** The largest float32 <= x (x finite). */
export function roundDownF32(x: number): number {
  const r = Math.fround(x);
  if (r <= x) return r;
  return nextF32(r, -1);
}

/** The smallest float32 >= x (x finite). */
export function roundUpF32(x: number): number {
  const r = Math.fround(x);
  if (r >= x) return r;
  return nextF32(r, 1);
}

/** The neighbouring float32 of r in the direction `dir` (+1 up, -1 down). */
function nextF32(r: number, dir: 1 | -1): number {
  if (r === 0) return dir * 1.401298464324817e-45; // the smallest subnormal
  f32[0] = r;
  // Positive floats grow with their bit pattern, negative ones shrink.
  if ((r > 0) === (dir > 0)) u32[0] += 1; else u32[0] -= 1;
  return f32[0];
}

// ---- Quality ----

/** Cost constants of the SAH (MacDonald & Booth 1990) used by the builders and by `sahCost`. */
export const SAH_TRAVERSAL_COST = 1;
export const SAH_INTERSECTION_COST = 1;

/**
 * The SAH cost of a finished tree: sum over inner nodes of C_trav * SA(n)/SA(root)
 * plus over leaves of C_isect * count * SA(l)/SA(root). The bench uses the same
 * formula (sahCostOfBoxes) for three-mesh-bvh's tree.
 */
export function sahCost(nodes: BvhNodes): number {
  const { bounds: b, floatStride } = nodes;
  if (nodes.nodeCount === 0) return 0;
  const rootArea = area(b, 0);
  let cost = 0;
  for (let n = 0; n < nodes.nodeCount; n++) {
    const a = area(b, n * floatStride);
    cost += isLeaf(nodes, n) ? SAH_INTERSECTION_COST * leafCount(nodes, n) * a : SAH_TRAVERSAL_COST * a;
  }
  return rootArea > 0 ? cost / rootArea : cost;
}

function area(b: ArrayLike<number>, f: number): number {
  const w = b[f + 3] - b[f], h = b[f + 4] - b[f + 1], d = b[f + 5] - b[f + 2];
  return 2 * (w * h + w * d + h * d);
}

/** Depth of the deepest node (the root has depth 0), by a walk with an explicit stack. */
export function maxDepthOf(nodes: BvhNodes): number {
  if (nodes.nodeCount === 0) return 0;
  const depth = new Uint32Array(nodes.nodeCount);
  let max = 0;
  for (let n = 0; n < nodes.nodeCount; n++) {
    if (depth[n] > max) max = depth[n];
    if (!isLeaf(nodes, n)) { depth[n + 1] = depth[n] + 1; depth[rightChild(nodes, n)] = depth[n] + 1; }
  }
  return max;
}

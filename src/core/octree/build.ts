/**
 * Building an octree by centre splits (lecture, section 7): the root is a cube
 * around the scene; a node with more than `leafSize` triangles and less than
 * `maxDepth` depth is cut at its centre into eight equal cubes. A triangle goes
 * into every child it touches (exact triangle-box test), so one primitive may sit in many
 * leaves, and many children stay empty: the lecture's two drawbacks, which
 * `octreeStats` counts.
 *
 * Nodes are built breadth-first; the eight children of a node are stored
 * together, so a node needs only the index of its first child. Node layout,
 * two uint32 words (8 bytes) a node:
 *
 * | word | inner node                    | leaf                                      |
 * |------|-------------------------------|-------------------------------------------|
 * | 0    | index of child 0 (children c = 0..7 at first + c) | offset of its first triangle in `refs` |
 * | 1    | 0                             | LEAF_FLAG (bit 31) + triangle count (bits 0..30) |
 *
 * Child numbering as in Revelles et al. 2000: x adds 4, y adds 2, z adds 1
 * (the upper half on an axis sets its bit). Node boxes are not stored: the
 * traversal derives them (and their t parameters) from the root cube.
 *
 * Two rules keep every build bounded:
 * - A node is cut only if the cut makes progress: some non-empty child gets
 *   fewer triangles than the node (the cut separates something), or a single
 *   child gets them all (a cluster in a corner: the box shrinks, and no
 *   reference is copied). When two or more children each get every triangle
 *   and the others nothing, the cut separates nothing and only copies
 *   references; empty children are no progress. (Counting them as progress,
 *   a dozen identical triangles were cut down to maxDepth into millions of
 *   nodes.)
 * - Everything the build allocates is counted in `options.maxBytes` before it
 *   is allocated (budget.ts): the nodes and references, and also the queue of
 *   nodes still to build, their triangle lists and the children masks. The
 *   queue is kept as flat typed arrays a level (no object or view a node), so
 *   what is counted is what the heap holds.
 */
import type { AABB, TriangleMesh } from '../types';
import { validateMesh } from '../geometry/validate';
import { meshBounds, triangleBounds } from '../geometry/mesh';
import { resolveOptions } from '../options';
import { Budget } from '../budget';
import { requireExtent } from '../grid/build';
import { triangleTouchesBox } from './triBoxOverlap';
import { OCTREE_SCHEMA } from './schema';

export interface OctreeOptions {
  /** Deepest level (the root is 0); default 10, at most 20. */
  maxDepth?: number;
  /** A node with at most this many triangles stays a leaf (default 8). */
  leafSize?: number;
  /** The build throws a RangeError instead of allocating more than this (default 256 MiB). */
  maxBytes?: number;
}

export const OCTREE_DEFAULTS = {
  maxDepth: OCTREE_SCHEMA.maxDepth.default, leafSize: OCTREE_SCHEMA.leafSize.default, maxBytes: OCTREE_SCHEMA.maxBytes.default,
} as const;

export const LEAF_FLAG = 0x80000000;

export interface OctreeData {
  /** The root cube. */
  bounds: AABB;
  /** Two words a node, see the table above. */
  nodes: Uint32Array;
  nodeCount: number;
  refs: Uint32Array;
  triangleCount: number;
  maxDepth: number;
}

/** Named accessors for the node layout. */
export function isLeaf(nodes: Uint32Array, node: number): boolean {
  return (nodes[2 * node + 1] & LEAF_FLAG) !== 0;
}
export function firstChild(nodes: Uint32Array, node: number): number {
  return nodes[2 * node];
}
export function leafOffset(nodes: Uint32Array, node: number): number {
  return nodes[2 * node];
}
export function leafCount(nodes: Uint32Array, node: number): number {
  return (nodes[2 * node + 1] & ~LEAF_FLAG) >>> 0;
}

/**
 * The nodes of one level still to build, as flat arrays: node p of the level
 * is tree node `node[p]`, its cube has corner box[4p..4p+2] and side box[4p+3],
 * and its triangles are tris[start[p] .. start[p+1]).
 */
interface Level {
  count: number;
  node: Uint32Array;
  box: Float64Array;
  start: Uint32Array;
  tris: Uint32Array;
}

/** Bytes of a level of `count` nodes holding `refs` triangle references: what the budget counts for it. */
function levelBytes(count: number, refs: number): number {
  return 4 * count + 32 * count + 4 * (count + 1) + 4 * refs;
}

export function buildOctree(mesh: TriangleMesh, options?: OctreeOptions | Record<string, unknown> | null): OctreeData {
  const o = resolveOptions('octree', OCTREE_SCHEMA, options);
  validateMesh(mesh);
  const maxDepth = o.maxDepth as number, leafSize = o.leafSize as number;
  const budget = new Budget('octree', o.maxBytes as number, 'Raise options.leafSize or lower options.maxDepth');
  const n = mesh.indices.length / 3;
  const bounds = rootCube(mesh);
  budget.take(48 * n, `the bounding boxes of ${n} triangles (48 bytes each)`);
  const boxes = triangleBounds(mesh);
  // Child boxes are grown by a billionth of the root, so that rounding in the
  // traversal's t parameters can only add a triangle to a neighbour, never lose it.
  const eps = (bounds.max[0] - bounds.min[0]) * 1e-9;

  // The finished tree: grown once a level, to exactly the size the level needs.
  let nodes = new Uint32Array(2);
  let refs = new Uint32Array(0);
  let nodeCount = 1, refCount = 0, deepest = 0;
  budget.take(8, 'the root node');

  // The first level: the root with every triangle.
  budget.take(levelBytes(1, n), `the build queue's first level (${n} references)`);
  let level: Level = { count: 1, node: new Uint32Array(1), box: new Float64Array(4), start: Uint32Array.of(0, n), tris: new Uint32Array(n) };
  level.box.set([bounds.min[0], bounds.min[1], bounds.min[2], bounds.max[0] - bounds.min[0]]);
  for (let t = 0; t < n; t++) level.tris[t] = t;
  const counts = new Uint32Array(8);

  for (let depth = 0; level.count > 0; depth++) {
    deepest = depth;
    const refsHere = level.tris.length;
    // Pass 1: for each node that may be cut, the children each triangle touches (bit c: child c),
    // then whether the cut separates anything. This sizes the next level before it is allocated.
    budget.take(refsHere + level.count, `the children masks of ${refsHere} references at depth ${depth}`);
    const masks = new Uint8Array(refsHere);
    const cut = new Uint8Array(level.count);
    let cuts = 0, nextNodes = 0, nextRefs = 0, leafRefs = 0;
    for (let p = 0; p < level.count; p++) {
      const from = level.start[p], to = level.start[p + 1], count = to - from;
      if (count > leafSize && depth < maxDepth) {
        counts.fill(0);
        const half = level.box[4 * p + 3] / 2;
        for (let i = from; i < to; i++) {
          const mask = (masks[i] = childMask(mesh, boxes, level.tris[i], level.box, p, half, eps));
          for (let c = 0; c < 8; c++) if (mask & (1 << c)) counts[c]++;
        }
        // The cut is progress if some non-empty child gets fewer triangles than the node (it separates
        // something), or if one child gets them all (the box shrinks around a cluster, no reference is copied).
        // Two or more children with all of them separate nothing and only copy references: stop.
        let separates = false, nonEmpty = 0;
        for (let c = 0; c < 8; c++) {
          if (counts[c] > 0) nonEmpty++;
          if (counts[c] > 0 && counts[c] < count) separates = true;
        }
        const progress = separates || nonEmpty === 1;
        if (progress) {
          cut[p] = 1; cuts++;
          nextNodes += nonEmpty;
          for (let c = 0; c < 8; c++) nextRefs += counts[c];
          continue;
        }
      }
      leafRefs += count;
    }

    // The tree grows by eight nodes a cut and by the references of this level's leaves.
    const grownNodes = nodeCount + 8 * cuts;
    budget.take(8 * grownNodes, `${grownNodes} nodes (8 bytes each) at depth ${depth + 1}`);
    nodes = resize(nodes, 2 * grownNodes);
    budget.give(8 * nodeCount);
    budget.take(4 * (refCount + leafRefs), `${refCount + leafRefs} leaf references (4 bytes each) at depth ${depth}`);
    refs = resize(refs, refCount + leafRefs);
    budget.give(4 * refCount);
    // The next level of the queue: the non-empty children (an empty child is a leaf at once), with their triangle lists.
    budget.take(levelBytes(nextNodes, nextRefs), `the build queue's next level (${nextNodes} nodes, ${nextRefs} references at depth ${depth + 1})`);
    const next: Level = {
      count: nextNodes, node: new Uint32Array(nextNodes), box: new Float64Array(4 * nextNodes),
      start: new Uint32Array(nextNodes + 1), tris: new Uint32Array(nextRefs),
    };

    // Pass 2: leaves take their references; a cut node gets eight consecutive children.
    let q = 0, fill = 0;
    for (let p = 0; p < level.count; p++) {
      const from = level.start[p], to = level.start[p + 1], node = level.node[p];
      if (!cut[p]) {
        refs.set(level.tris.subarray(from, to), refCount);
        nodes[2 * node] = refCount;
        nodes[2 * node + 1] = (LEAF_FLAG | (to - from)) >>> 0;
        refCount += to - from;
        continue;
      }
      const first = nodeCount;
      nodeCount += 8;
      nodes[2 * node] = first;
      nodes[2 * node + 1] = 0;
      const x = level.box[4 * p], y = level.box[4 * p + 1], z = level.box[4 * p + 2], half = level.box[4 * p + 3] / 2;
      for (let c = 0; c < 8; c++) {
        const begin = fill, bit = 1 << c;
        for (let i = from; i < to; i++) if (masks[i] & bit) next.tris[fill++] = level.tris[i];
        if (fill === begin) {
          // An empty child: a leaf now (its offset is set at the end), not a node in the queue.
          nodes[2 * (first + c) + 1] = LEAF_FLAG;
          continue;
        }
        next.node[q] = first + c;
        next.box[4 * q] = x + (c & 4 ? half : 0);
        next.box[4 * q + 1] = y + (c & 2 ? half : 0);
        next.box[4 * q + 2] = z + (c & 1 ? half : 0);
        next.box[4 * q + 3] = half;
        next.start[q] = begin;
        q++;
      }
    }
    next.start[q] = fill;
    // This level and its masks are done with.
    budget.give(levelBytes(level.count, refsHere) + refsHere + level.count);
    level = next;
  }
  // An empty leaf's offset: where the next leaf's references start (leaves read refs in node order, breadth-first).
  for (let node = 0, offset = 0; node < nodeCount; node++) {
    if (!isLeaf(nodes, node)) continue;
    if (leafCount(nodes, node) === 0) nodes[2 * node] = offset;
    else offset = leafOffset(nodes, node) + leafCount(nodes, node);
  }
  return { bounds, nodes, nodeCount, refs, triangleCount: n, maxDepth: deepest };
}

/** `a` with `length` elements: a copy that keeps the first min(length, a.length), or `a` itself if the length is the same. */
function resize(a: Uint32Array<ArrayBuffer>, length: number): Uint32Array<ArrayBuffer> {
  if (length === a.length) return a;
  const b = new Uint32Array(length);
  b.set(length >= a.length ? a : a.subarray(0, length));
  return b;
}

/** Real bytes of the octree's arrays. */
export function octreeBytes(tree: OctreeData): number {
  return tree.nodes.byteLength + tree.refs.byteLength;
}

/** The lecture's claims, counted: empty nodes, references per primitive, depth. */
export function octreeStats(tree: OctreeData): { bytes: number; nodes: number; leaves: number; maxDepth: number; emptyNodes: number; references: number; referencesPerPrimitive: number; innerNodes: number } {
  let leaves = 0, emptyNodes = 0;
  for (let node = 0; node < tree.nodeCount; node++) {
    if (!isLeaf(tree.nodes, node)) continue;
    leaves++;
    if (leafCount(tree.nodes, node) === 0) emptyNodes++;
  }
  return {
    bytes: octreeBytes(tree),
    nodes: tree.nodeCount,
    leaves,
    innerNodes: tree.nodeCount - leaves,
    maxDepth: tree.maxDepth,
    emptyNodes,
    references: tree.refs.length,
    referencesPerPrimitive: tree.triangleCount ? tree.refs.length / tree.triangleCount : 0,
  };
}

/**
 * A cube around the mesh bounds (same centre, side = the longest extent; a
 * point scene gets side 1e-6 of its distance from the origin, at least 1e-6).
 * A scene whose extent would overflow float64 (vertices at ±1.6e308: max - min
 * is Infinity) is refused here, before a NaN can reach a node's cube.
 */
export function rootCube(mesh: TriangleMesh): AABB {
  const b = meshBounds(mesh);
  if (!(b.min[0] <= b.max[0])) return { min: [0, 0, 0], max: [1, 1, 1] };
  requireExtent('octree', b);
  // Halves first: min + max itself could overflow near the top of the range.
  const centre = [0, 1, 2].map((a) => b.min[a] / 2 + b.max[a] / 2);
  let side = Math.max(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]);
  if (!(side > 0)) side = Math.max(1e-6, Math.abs(centre[0]) * 1e-6, Math.abs(centre[1]) * 1e-6, Math.abs(centre[2]) * 1e-6);
  // A little larger than the bounds, so no triangle lies on the root's far faces exactly.
  side *= 1 + 1e-7;
  const min = centre.map((c) => c - side / 2), max = centre.map((c) => c + side / 2);
  return { min: [min[0], min[1], min[2]], max: [max[0], max[1], max[2]] };
}

/**
 * The children (bit c for child c) whose closed cube, grown by eps, the
 * triangle touches: a quick bounding-box test per axis, then the exact
 * separating-axis test (triBoxOverlap.ts).
 */
function childMask(
  mesh: TriangleMesh, boxes: Float64Array, tri: number, cubes: Float64Array, p: number, half: number, eps: number,
): number {
  const x = cubes[4 * p], y = cubes[4 * p + 1], z = cubes[4 * p + 2];
  const midX = x + half, midY = y + half, midZ = z + half;
  const b = 6 * tri;
  // Per axis: does the box reach the lower half and the upper half?
  const lowX = boxes[b] <= midX + eps, highX = boxes[b + 3] >= midX - eps;
  const lowY = boxes[b + 1] <= midY + eps, highY = boxes[b + 4] >= midY - eps;
  const lowZ = boxes[b + 2] <= midZ + eps, highZ = boxes[b + 5] >= midZ - eps;
  const ix = mesh.indices, quarter = half / 2;
  // Only one child under the box: the triangle touches the parent, so it touches that child (no exact test needed).
  if ((lowX !== highX) && (lowY !== highY) && (lowZ !== highZ)) return 1 << ((highX ? 4 : 0) | (highY ? 2 : 0) | (highZ ? 1 : 0));
  let mask = 0;
  for (let c = 0; c < 8; c++) {
    if (!((c & 4 ? highX : lowX) && (c & 2 ? highY : lowY) && (c & 1 ? highZ : lowZ))) continue;
    const cx = x + (c & 4 ? half : 0) + quarter, cy = y + (c & 2 ? half : 0) + quarter, cz = z + (c & 1 ? half : 0) + quarter;
    if (triangleTouchesBox(mesh.positions, 3 * ix[3 * tri], 3 * ix[3 * tri + 1], 3 * ix[3 * tri + 2], cx, cy, cz, quarter, eps)) mask |= 1 << c;
  }
  return mask;
}

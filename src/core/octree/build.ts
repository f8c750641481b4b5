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
 */
import type { AABB, TriangleMesh } from '../types';
import { requireFinite, requireInteger } from '../errors';
import { validateMesh } from '../geometry/validate';
import { meshBounds, triangleBounds } from '../geometry/mesh';
import { triangleTouchesBox } from './triBoxOverlap';
import { Chunks } from '../chunks';

export interface OctreeOptions {
  /** Deepest level (the root is 0); default 10, at most 20. */
  maxDepth?: number;
  /** A node with at most this many triangles stays a leaf (default 8). */
  leafSize?: number;
  /** The build throws a RangeError instead of allocating more than this (default 256 MiB). */
  maxBytes?: number;
}

export const OCTREE_DEFAULTS = { maxDepth: 10, leafSize: 8, maxBytes: 256 * 1024 * 1024 } as const;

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

export function buildOctree(mesh: TriangleMesh, options: OctreeOptions = {}): OctreeData {
  validateMesh(mesh);
  const maxDepth = requireInteger('options.maxDepth', options.maxDepth ?? OCTREE_DEFAULTS.maxDepth, 0, 20);
  const leafSize = requireInteger('options.leafSize', options.leafSize ?? OCTREE_DEFAULTS.leafSize, 0, 1 << 30);
  const maxBytes = requireFinite('options.maxBytes', options.maxBytes ?? OCTREE_DEFAULTS.maxBytes);
  const n = mesh.indices.length / 3;
  const bounds = rootCube(mesh);
  const boxes = triangleBounds(mesh);
  // Child boxes are grown by a billionth of the root, so that rounding in the
  // traversal's t parameters can only add a triangle to a neighbour, never lose it.
  const eps = (bounds.max[0] - bounds.min[0]) * 1e-9;

  let nodes = new Uint32Array(2 * 64);
  let refs = new Uint32Array(Math.max(16, n));
  let nodeCount = 1, refCount = 0, deepest = 0;
  // The queue of nodes still to build: node index, depth, box corner and size, triangles.
  interface Pending { node: number; depth: number; x: number; y: number; z: number; size: number; tris: Uint32Array }
  const all = new Uint32Array(n);
  for (let t = 0; t < n; t++) all[t] = t;
  let queue: Pending[] = [{ node: 0, depth: 0, x: bounds.min[0], y: bounds.min[1], z: bounds.min[2], size: bounds.max[0] - bounds.min[0], tris: all }];
  let pendingRefs = n;
  const counts = new Uint32Array(8);
  // Each node's masks and child lists are pieces of shared chunks (a fresh typed array a node is slow in V8: see chunks.ts).
  const chunks = new Chunks();
  while (queue.length) {
    const next: Pending[] = [];
    for (const p of queue) {
      pendingRefs -= p.tris.length;
      if (p.depth > deepest) deepest = p.depth;
      const half = p.size / 2;
      let split = p.tris.length > leafSize && p.depth < maxDepth;
      // The children each triangle touches (bit c: child c), computed once for counting and filling.
      let masks: Uint8Array = new Uint8Array(0);
      if (split) {
        // Count first: if every child would get every triangle, splitting only multiplies references.
        counts.fill(0);
        masks = chunks.uint8(p.tris.length);
        for (let i = 0; i < p.tris.length; i++) {
          const mask = (masks[i] = childMask(mesh, boxes, p.tris[i], p, half, eps));
          for (let c = 0; c < 8; c++) if (mask & (1 << c)) counts[c]++;
        }
        split = counts.some((c) => c < p.tris.length);
      }
      if (!split) {
        if (refCount + p.tris.length > refs.length) refs = grow(refs, refCount + p.tris.length);
        refs.set(p.tris, refCount);
        nodes[2 * p.node] = refCount;
        nodes[2 * p.node + 1] = (LEAF_FLAG | p.tris.length) >>> 0;
        refCount += p.tris.length;
        continue;
      }
      const first = nodeCount;
      nodeCount += 8;
      if (2 * nodeCount > nodes.length) nodes = grow(nodes, 2 * nodeCount);
      nodes[2 * p.node] = first;
      nodes[2 * p.node + 1] = 0;
      const lists = Array.from(counts, (c) => chunks.uint32(c));
      counts.fill(0);
      for (let i = 0; i < p.tris.length; i++) {
        for (let c = 0; c < 8; c++) if (masks[i] & (1 << c)) lists[c][counts[c]++] = p.tris[i];
      }
      for (let c = 0; c < 8; c++) {
        next.push({
          node: first + c, depth: p.depth + 1,
          x: p.x + (c & 4 ? half : 0), y: p.y + (c & 2 ? half : 0), z: p.z + (c & 1 ? half : 0),
          size: half, tris: lists[c],
        });
        pendingRefs += lists[c].length;
      }
      const bytes = 8 * nodeCount + 4 * (refCount + pendingRefs);
      if (bytes > maxBytes) {
        throw new RangeError(
          `octree needs more than options.maxBytes = ${maxBytes} bytes (${nodeCount} nodes, ${refCount + pendingRefs} references at depth ${p.depth + 1}); lower options.maxDepth or raise options.leafSize`,
        );
      }
    }
    queue = next;
  }
  return { bounds, nodes: nodes.slice(0, 2 * nodeCount), nodeCount, refs: refs.slice(0, refCount), triangleCount: n, maxDepth: deepest };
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

/** A cube around the mesh bounds (same centre, side = the longest extent; a point scene gets side 1). */
export function rootCube(mesh: TriangleMesh): AABB {
  const b = meshBounds(mesh);
  if (!(b.min[0] <= b.max[0])) return { min: [0, 0, 0], max: [1, 1, 1] };
  const centre = [0, 1, 2].map((a) => (b.min[a] + b.max[a]) / 2);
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
  mesh: TriangleMesh, boxes: Float64Array, tri: number, p: { x: number; y: number; z: number }, half: number, eps: number,
): number {
  const midX = p.x + half, midY = p.y + half, midZ = p.z + half;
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
    const cx = p.x + (c & 4 ? half : 0) + quarter, cy = p.y + (c & 2 ? half : 0) + quarter, cz = p.z + (c & 1 ? half : 0) + quarter;
    if (triangleTouchesBox(mesh.positions, 3 * ix[3 * tri], 3 * ix[3 * tri + 1], 3 * ix[3 * tri + 2], cx, cy, cz, quarter, eps)) mask |= 1 << c;
  }
  return mask;
}

function grow(a: Uint32Array, atLeast: number): Uint32Array<ArrayBuffer> {
  const b = new Uint32Array(Math.max(atLeast, 2 * a.length));
  b.set(a);
  return b;
}

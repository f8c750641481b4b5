/**
 * A 2D quadtree over segments, built by centre splits like the octree
 * (build.ts), so that the parametric traversal can be shown in the plane where
 * the paper draws it (Revelles et al. 2000, figures 2 and 3).
 *
 * Node layout, as the octree's, two uint32 words a node:
 *
 * | word | inner node                                        | leaf                                     |
 * |------|---------------------------------------------------|------------------------------------------|
 * | 0    | index of child 0 (children c = 0..3 at first + c) | offset of its first segment in `refs`    |
 * | 1    | 0                                                 | LEAF_FLAG (bit 31) + segment count       |
 *
 * Child numbering: x adds 2, y adds 1 (the octree's rule without z).
 * A segment goes into every child whose closed square it touches (the shared
 * slab test, with the segment as a ray for 0 <= t <= 1).
 */
import type { Vec2 } from '../types';
import type { Segment2 } from '../scenes/scenes2d';
import { describe, requireInteger } from '../errors';
import { prepareRay, slabEntry, type PreparedRay } from '../geometry/ray';
import { LEAF_FLAG } from './build';

export interface QuadtreeOptions {
  /** Deepest level (root 0); default 6, at most 16. */
  maxDepth?: number;
  /** A node with at most this many segments stays a leaf (default 2). */
  leafSize?: number;
}

export interface QuadtreeData {
  /** The root square. */
  min: Vec2;
  size: number;
  nodes: Uint32Array;
  nodeCount: number;
  refs: Uint32Array;
  segments: Segment2[];
  maxDepth: number;
}

/** A node and its square, for views: nodes in build order (breadth-first). */
export interface QuadtreeCell {
  node: number;
  depth: number;
  min: Vec2;
  size: number;
  leaf: boolean;
  /** Segment indices of a leaf (empty for inner nodes). */
  segments: number[];
}

export function buildQuadtree(segments: Segment2[], options: QuadtreeOptions = {}): QuadtreeData {
  if (!Array.isArray(segments)) throw new TypeError(`segments must be an array of { a, b }, got ${describe(segments)}`);
  const maxDepth = requireInteger('options.maxDepth', options.maxDepth ?? 6, 0, 16);
  const leafSize = requireInteger('options.leafSize', options.leafSize ?? 2, 0, 1 << 20);
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  segments.forEach((s, i) => {
    for (const p of [s.a, s.b]) {
      if (!Number.isFinite(p[0]) || !Number.isFinite(p[1])) throw new RangeError(`segments[${i}] has a non-finite coordinate`);
      minX = Math.min(minX, p[0]); minY = Math.min(minY, p[1]); maxX = Math.max(maxX, p[0]); maxY = Math.max(maxY, p[1]);
    }
  });
  if (!segments.length) { minX = minY = 0; maxX = maxY = 1; }
  const size = Math.max(maxX - minX, maxY - minY, 1e-9) * (1 + 1e-7);
  const min: Vec2 = [(minX + maxX) / 2 - size / 2, (minY + maxY) / 2 - size / 2];
  const eps = size * 1e-9;
  // Each segment as a ray from a to b, prepared once (a zero-length segment gets a direction far below the
  // scene's size, yet within the range a ray may have: 2^-60 of the root, at least 2^-190).
  const tiny = Math.max(size * 2 ** -60, 2 ** -190);
  const rays: PreparedRay[] = segments.map((s) => {
    const dx = s.b[0] - s.a[0], dy = s.b[1] - s.a[1];
    return prepareRay({ origin: [s.a[0], s.a[1], 0], direction: dx === 0 && dy === 0 ? [tiny, 0, 0] : [dx, dy, 0], tMin: 0, tMax: 1 });
  });
  const nodes: number[] = [0, 0];
  const refs: number[] = [];
  let queue = [{ node: 0, depth: 0, x: min[0], y: min[1], size, items: segments.map((_, i) => i) }];
  let deepest = 0;
  while (queue.length) {
    const next: typeof queue = [];
    for (const p of queue) {
      deepest = Math.max(deepest, p.depth);
      const half = p.size / 2;
      const lists: number[][] = [[], [], [], []];
      if (p.items.length > leafSize && p.depth < maxDepth) {
        for (const i of p.items) {
          for (let c = 0; c < 4; c++) {
            const x0 = p.x + (c & 2 ? half : 0), y0 = p.y + (c & 1 ? half : 0);
            if (slabEntry(rays[i], x0 - eps, y0 - eps, -1, x0 + half + eps, y0 + half + eps, 1, 0, 1) !== Infinity) lists[c].push(i);
          }
        }
      }
      // Split only when it helps, as the octree (build.ts): some non-empty child gets fewer segments than
      // the node, or a single child gets them all (the square shrinks); empty children alone are no progress.
      const nonEmpty = lists.filter((l) => l.length > 0).length;
      const progress = nonEmpty === 1 || lists.some((l) => l.length > 0 && l.length < p.items.length);
      if (!(p.items.length > leafSize && p.depth < maxDepth && progress)) {
        nodes[2 * p.node] = refs.length;
        nodes[2 * p.node + 1] = (LEAF_FLAG | p.items.length) >>> 0;
        refs.push(...p.items);
        continue;
      }
      const first = nodes.length / 2;
      for (let c = 0; c < 4; c++) nodes.push(0, 0);
      nodes[2 * p.node] = first;
      nodes[2 * p.node + 1] = 0;
      for (let c = 0; c < 4; c++) {
        next.push({ node: first + c, depth: p.depth + 1, x: p.x + (c & 2 ? half : 0), y: p.y + (c & 1 ? half : 0), size: half, items: lists[c] });
      }
    }
    queue = next;
  }
  return { min, size, nodes: Uint32Array.from(nodes), nodeCount: nodes.length / 2, refs: Uint32Array.from(refs), segments, maxDepth: deepest };
}

/** Every node with its square, breadth-first: what a 2D view draws. */
export function quadtreeCells(tree: QuadtreeData): QuadtreeCell[] {
  const cells: QuadtreeCell[] = [];
  const stack = [{ node: 0, depth: 0, min: tree.min, size: tree.size }];
  while (stack.length) {
    const { node, depth, min, size } = stack.shift()!;
    const leaf = (tree.nodes[2 * node + 1] & LEAF_FLAG) !== 0;
    const start = tree.nodes[2 * node], count = tree.nodes[2 * node + 1] & ~LEAF_FLAG;
    cells.push({ node, depth, min, size, leaf, segments: leaf ? Array.from(tree.refs.subarray(start, start + count)) : [] });
    if (!leaf) {
      for (let c = 0; c < 4; c++) {
        stack.push({ node: start + c, depth: depth + 1, min: [min[0] + (c & 2 ? size / 2 : 0), min[1] + (c & 1 ? size / 2 : 0)], size: size / 2 });
      }
    }
  }
  return cells.sort((p, q) => p.node - q.node);
}

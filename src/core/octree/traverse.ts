/**
 * The parametric octree traversal of Revelles, Ureña & Lastra 2000, "An
 * efficient parametric algorithm for octree traversal".
 *
 * A node is described by the ray parameters where the ray crosses its six
 * planes: tx0, tx1 (the planes x = x0, x = x1), ty0, ty1, tz0, tz1. A child's
 * parameters are the parent's and the middle values txm = (tx0 + tx1) / 2, ...:
 * no box is ever intersected again. The sub-nodes are visited in ray order:
 * - first-node: the entry plane is the one of max(tx0, ty0, tz0); compared
 *   with the middle values of the other two axes it gives the first child.
 * - exit table: from the current child, the exit plane is the one with the
 *   smallest exit parameter; the lecture's table gives the next child (End = 8:
 *   the ray leaves the parent).
 * - mirroring: the table assumes every direction component is positive. A
 *   negative component is mirrored about the root's centre, and its bit is
 *   set in `a` (x: 4, y: 2, z: 1); the real child is then c ^ a.
 * Zero (and -0) components are not mirrored: the ray stays on one side of a
 * middle plane forever, so txm is -Infinity or +Infinity (a ray lying in the
 * middle plane belongs to the upper half, as a grid point on a face does).
 * Origins inside the octree need no special case: nodes whose exit lies
 * before tMin are skipped. The recursion of the paper runs on an explicit stack.
 *
 * The walk is bounded: the exit table only ever sets bits, so a node's
 * children are entered at most four times and each node at most once a ray.
 * Entering more nodes than the tree has (or going deeper than its depth) can
 * only come from a broken tree, a NaN in its numbers or a child index that
 * loops back; the walk then stops with a RangeError instead of spinning.
 */
import type { Hit, QueryCounters, Ray, TriangleMesh, Vec3 } from '../types';
import type { Tracer } from '../trace';
import { emptyPreparedRay, prepareRay, type PreparedRay } from '../geometry/ray';
import { emptyTriangleHit, intersectTriangle, type TriangleHit, type TriangleTest } from '../geometry/triangle';
import { firstChild, isLeaf, leafCount, leafOffset, type OctreeData } from './build';

/** End: the ray leaves the current node. */
export const END = 8;

/**
 * The lecture's traversal table: row = current sub-node, column = exit plane
 * (0: YZ, the plane x = const; 1: XZ; 2: XY); the entry is the next sub-node.
 */
export const exitTable: readonly (readonly number[])[] = [
  [4, 2, 1],
  [5, 3, END],
  [6, END, 3],
  [7, END, END],
  [END, 6, 5],
  [END, 7, END],
  [END, END, 7],
  [END, END, END],
];

export const EXIT_PLANES = ['YZ', 'XZ', 'XY'] as const;

export const OCTREE_TRAVERSE_STEPS = [
  'mirror', 'miss-root', 'enter-node', 'skip-node', 'stop', 'leaf-test', 'mailbox-skip', 'test-triangle', 'hit',
  'first-node', 'enter-child', 'exit-table', 'exit-node',
] as const;
export const octreeTraverseSource = 'src/core/octree/traverse.ts';

export type OctreeTraversalEvent =
  | { step: 'mirror'; a: number; origin: Vec3; direction: Vec3 }
  | { step: 'miss-root'; t0: Vec3; t1: Vec3 }
  | { step: 'enter-node'; node: number; path: number[]; depth: number; t0: Vec3; t1: Vec3; leaf: boolean }
  | { step: 'skip-node'; node: number; t0: Vec3; t1: Vec3 }
  | { step: 'stop'; node: number; tEntry: number; t: number; triangle: number }
  | { step: 'leaf-test'; node: number; triangles: number[] }
  | { step: 'mailbox-skip'; node: number; triangle: number }
  | { step: 'test-triangle'; node: number; triangle: number; hit: boolean; t: number }
  | { step: 'hit'; node: number; triangle: number; t: number }
  | { step: 'first-node'; node: number; entryPlane: 'YZ' | 'XZ' | 'XY'; tm: Vec3; child: number; realChild: number; a: number }
  | { step: 'enter-child'; node: number; child: number; realChild: number; childNode: number; t0: Vec3; t1: Vec3; tm: Vec3; a: number }
  | { step: 'exit-table'; node: number; row: number; column: number; plane: 'YZ' | 'XZ' | 'XY'; next: number }
  | { step: 'exit-node'; node: number };

/** Scratch for the queries of one octree: the explicit stack and the mailboxes. */
export interface OctreeQuery {
  ray: PreparedRay;
  /** The ray/triangle test (options.triangleTest). */
  test: TriangleTest;
  hit: TriangleHit;
  /** Stack frames: node, the next sub-node to visit (-1: not yet entered), and the box in mirrored space. */
  node: Int32Array;
  current: Int32Array;
  /** tx0, ty0, tz0, tx1, ty1, tz1 and txm, tym, tzm: 9 numbers a frame. */
  t: Float64Array;
  /** Box corner x, y, z and size in mirrored space: 4 numbers a frame (for zero direction components). */
  box: Float64Array;
  /** Child index (0..7, real) of each frame in its parent: the path for the UI. */
  childOf: Int32Array;
  mailbox: Uint32Array;
  rayId: number;
  /**
   * The work of every query (types.ts): nodesVisited = nodes entered,
   * boxesTested = one a ray (the root's slab test: children's parameters are
   * derived from it, no box is tested again), trianglesTested = ray/triangle
   * tests run (mailbox skips not counted).
   */
  counters: QueryCounters;
}

export function createOctreeQuery(tree: OctreeData, test: TriangleTest = intersectTriangle): OctreeQuery {
  const frames = tree.maxDepth + 2;
  return {
    test, ray: emptyPreparedRay(), hit: emptyTriangleHit(),
    node: new Int32Array(frames), current: new Int32Array(frames), t: new Float64Array(9 * frames),
    box: new Float64Array(4 * frames), childOf: new Int32Array(frames),
    mailbox: new Uint32Array(tree.triangleCount), rayId: 0,
    counters: { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 },
  };
}

/**
 * The nearest hit in [tMin, tMax] (anyHit: the first found), ties to the lower
 * triangle index; or null. With `out`, the hit is written into it and returned.
 */
export function traverseOctree(
  tree: OctreeData,
  mesh: TriangleMesh,
  ray: Ray,
  query: OctreeQuery,
  anyHit = false,
  trace?: Tracer<OctreeTraversalEvent>,
  out?: Hit,
): Hit | null {
  const r = prepareRay(ray, query.ray);
  const work = query.counters;
  const { min, max } = tree.bounds;
  // Mirror negative components about the root's centre; a collects their bits.
  let a = 0;
  let ox = r.ox, oy = r.oy, oz = r.oz, dx = r.dx, dy = r.dy, dz = r.dz;
  if (dx < 0) { ox = min[0] + max[0] - ox; dx = -dx; a |= 4; }
  if (dy < 0) { oy = min[1] + max[1] - oy; dy = -dy; a |= 2; }
  if (dz < 0) { oz = min[2] + max[2] - oz; dz = -dz; a |= 1; }
  trace?.({ step: 'mirror', a, origin: [ox, oy, oz], direction: [dx, dy, dz] }); // @step mirror
  const { t, box, node: stackNode, current, childOf, mailbox, hit } = query;
  // The root's parameters; a zero component is inside its slab for all t, or never.
  rootParameters(ox, dx, min[0], max[0], t, 0);
  rootParameters(oy, dy, min[1], max[1], t, 1);
  rootParameters(oz, dz, min[2], max[2], t, 2);
  work.boxesTested++;
  if (!(Math.max(t[0], t[1], t[2]) <= Math.min(t[3], t[4], t[5]))) {
    trace?.({ step: 'miss-root', t0: [t[0], t[1], t[2]], t1: [t[3], t[4], t[5]] }); // @step miss-root
    return null;
  }
  query.rayId = (query.rayId + 1) >>> 0;
  if (query.rayId === 0) { mailbox.fill(0); query.rayId = 1; }
  const rayId = query.rayId;
  const { nodes, refs } = tree;
  const { positions, indices } = mesh;
  box[0] = min[0]; box[1] = min[1]; box[2] = min[2]; box[3] = max[0] - min[0];
  stackNode[0] = 0; current[0] = -1; childOf[0] = -1;
  let sp = 1;
  let bestT = r.tMax, bestTri = -1, bestU = 0, bestV = 0;
  // Each node is entered at most once a ray; written so that a NaN count fails the test at once.
  let nodesLeft = tree.nodeCount;
  traversal: while (sp > 0) {
    const f = sp - 1, tf = 9 * f, node = stackNode[f];
    if (current[f] < 0) {
      // Entering the node.
      if (!(nodesLeft-- > 0)) throw walkOverrun(tree);
      const tEntry = Math.max(t[tf], t[tf + 1], t[tf + 2]);
      trace?.({ step: 'enter-node', node, path: Array.from(childOf.subarray(1, sp)), depth: f, t0: [t[tf], t[tf + 1], t[tf + 2]], t1: [t[tf + 3], t[tf + 4], t[tf + 5]], leaf: isLeaf(nodes, node) }); // @step enter-node
      work.nodesVisited++;
      if (t[tf + 3] < r.tMin || t[tf + 4] < r.tMin || t[tf + 5] < r.tMin) {
        // The node lies before the ray's interval (an origin inside the octree, or tMin > 0).
        trace?.({ step: 'skip-node', node, t0: [t[tf], t[tf + 1], t[tf + 2]], t1: [t[tf + 3], t[tf + 4], t[tf + 5]] }); // @step skip-node
        sp--;
        continue;
      }
      if (tEntry > bestT) {
        // Nodes come in ray order: this one and every node after it start beyond the nearest hit (or tMax).
        trace?.({ step: 'stop', node, tEntry, t: bestT, triangle: bestTri }); // @step stop
        break;
      }
      if (isLeaf(nodes, node)) {
        const start = leafOffset(nodes, node), end = start + leafCount(nodes, node);
        trace?.({ step: 'leaf-test', node, triangles: Array.from(refs.subarray(start, end)) }); // @step leaf-test
        for (let ref = start; ref < end; ref++) {
          const tri = refs[ref];
          if (mailbox[tri] === rayId) {
            trace?.({ step: 'mailbox-skip', node, triangle: tri }); // @step mailbox-skip
            continue;
          }
          mailbox[tri] = rayId;
          work.trianglesTested++;
          const found = query.test(r, positions, indices, tri, r.tMin, bestT, hit);
          trace?.({ step: 'test-triangle', node, triangle: tri, hit: found, t: found ? hit.t : Infinity }); // @step test-triangle
          if (found && (hit.t < bestT || bestTri < 0 || tri < bestTri)) {
            bestT = hit.t; bestTri = tri; bestU = hit.u; bestV = hit.v;
            trace?.({ step: 'hit', node, triangle: tri, t: hit.t }); // @step hit
            if (anyHit) break traversal;
          }
        }
        sp--;
        continue;
      }
      // An inner node: the middle parameters, then the first sub-node the ray enters.
      const bf = 4 * f, half = box[bf + 3] / 2;
      t[tf + 6] = middle(t[tf], t[tf + 3], ox, dx, box[bf] + half);
      t[tf + 7] = middle(t[tf + 1], t[tf + 4], oy, dy, box[bf + 1] + half);
      t[tf + 8] = middle(t[tf + 2], t[tf + 5], oz, dz, box[bf + 2] + half);
      const entryPlane = firstNode(t, tf);
      current[f] = entryPlane & 7;
      trace?.({ step: 'first-node', node, entryPlane: EXIT_PLANES[entryPlane >> 3], tm: [t[tf + 6], t[tf + 7], t[tf + 8]], child: current[f], realChild: current[f] ^ a, a }); // @step first-node
    }
    const c = current[f];
    if (c === END) {
      trace?.({ step: 'exit-node', node }); // @step exit-node
      sp--;
      continue;
    }
    // The sub-node c's parameters: per axis, the lower half [t0, tm] or the upper half [tm, t1].
    const tc = tf + 9;
    t[tc] = c & 4 ? t[tf + 6] : t[tf];
    t[tc + 3] = c & 4 ? t[tf + 3] : t[tf + 6];
    t[tc + 1] = c & 2 ? t[tf + 7] : t[tf + 1];
    t[tc + 4] = c & 2 ? t[tf + 4] : t[tf + 7];
    t[tc + 2] = c & 1 ? t[tf + 8] : t[tf + 2];
    t[tc + 5] = c & 1 ? t[tf + 5] : t[tf + 8];
    // The exit plane is the one crossed first; the table gives the next sub-node (the paper's new_node).
    const column = exitPlane(t[tc + 3], t[tc + 4], t[tc + 5]);
    current[f] = exitTable[c][column];
    trace?.({ step: 'exit-table', node, row: c, column, plane: EXIT_PLANES[column], next: current[f] }); // @step exit-table
    const bf = 4 * f, half = box[bf + 3] / 2;
    box[bf + 4] = box[bf] + (c & 4 ? half : 0);
    box[bf + 5] = box[bf + 1] + (c & 2 ? half : 0);
    box[bf + 6] = box[bf + 2] + (c & 1 ? half : 0);
    box[bf + 7] = half;
    const childNode = firstChild(nodes, node) + (c ^ a);
    if (sp >= stackNode.length) throw walkOverrun(tree); // deeper than the tree: a broken tree, never a real one
    stackNode[sp] = childNode; current[sp] = -1; childOf[sp] = c ^ a;
    sp++;
    trace?.({ step: 'enter-child', node, child: c, realChild: c ^ a, childNode, t0: [t[tc], t[tc + 1], t[tc + 2]], t1: [t[tc + 3], t[tc + 4], t[tc + 5]], tm: [t[tf + 6], t[tf + 7], t[tf + 8]], a }); // @step enter-child
  }
  if (bestTri < 0) return null;
  const result = out ?? { t: 0, triangle: 0, u: 0, v: 0 };
  result.t = bestT; result.triangle = bestTri; result.u = bestU; result.v = bestV;
  return result;
}

/** The error of a walk that entered more nodes than the tree has, or went deeper than its depth. */
function walkOverrun(tree: OctreeData): RangeError {
  return new RangeError(
    `the octree walk entered more than its ${tree.nodeCount} nodes (depth ${tree.maxDepth}), which a ray never does: ` +
    'the tree is broken (a child index that loops back, or a NaN or Infinity in its root cube)',
  );
}

/**
 * The paper's first_node: the entry plane is the largest of tx0, ty0, tz0;
 * the middle values of the two other axes that lie before the entry say which
 * halves the ray is already in. Returns the sub-node in bits 0..2 and the
 * entry plane (0: YZ, 1: XZ, 2: XY) in bits 3..4.
 */
export function firstNode(t: Float64Array | number[], tf: number): number {
  const tx0 = t[tf], ty0 = t[tf + 1], tz0 = t[tf + 2], txm = t[tf + 6], tym = t[tf + 7], tzm = t[tf + 8];
  let answer = 0;
  if (tx0 > ty0) {
    if (tx0 > tz0) {
      // Entry plane YZ.
      if (tym < tx0) answer |= 2;
      if (tzm < tx0) answer |= 1;
      return answer;
    }
  } else if (ty0 > tz0) {
    // Entry plane XZ.
    if (txm < ty0) answer |= 4;
    if (tzm < ty0) answer |= 1;
    return answer | (1 << 3);
  }
  // Entry plane XY.
  if (txm < tz0) answer |= 4;
  if (tym < tz0) answer |= 2;
  return answer | (2 << 3);
}

/** The paper's new_node, as a column of the exit table: the smallest exit parameter (ties: y before x, z before both). */
export function exitPlane(tx1: number, ty1: number, tz1: number): number {
  if (tx1 < ty1) return tx1 < tz1 ? 0 : 2;
  return ty1 < tz1 ? 1 : 2;
}

/** The root's t0 and t1 on one axis, written to t[axis] and t[axis + 3] (d >= 0 after mirroring). */
function rootParameters(o: number, d: number, lo: number, hi: number, t: Float64Array, axis: number): void {
  if (d === 0) {
    const inside = o >= lo && o <= hi;
    t[axis] = inside ? -Infinity : Infinity;
    t[axis + 3] = inside ? Infinity : -Infinity;
  } else {
    t[axis] = (lo - o) / d;
    t[axis + 3] = (hi - o) / d;
  }
}

/** The middle parameter: (t0 + t1) / 2 as in the paper, or ±Infinity for a ray parallel to the middle plane. */
function middle(t0: number, t1: number, o: number, d: number, mid: number): number {
  if (d !== 0) {
    const tm = 0.5 * (t0 + t1);
    // A subnormal component overflows t0 and t1 to -Infinity and Infinity: then the plane itself decides.
    return tm === tm ? tm : (mid - o) / d;
  }
  return o < mid ? Infinity : -Infinity;
}

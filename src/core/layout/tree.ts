/**
 * The trees the layouts rearrange, seen the same way: a full binary tree
 * (every inner node has two children) in the numbering of the structure that
 * built it. A layout only needs the shape (who is whose child) to choose an
 * order; the node's contents (split, box, key) are copied by the encoder.
 *
 * Three sources:
 *   - the kd-tree (src/core/kdtree): its flat 8-byte nodes, children in pairs;
 *   - the BVH (src/core/bvh): its flat 32-byte nodes, depth first;
 *   - a plain binary search tree over sorted keys, built here for the first
 *     slides: inner nodes hold a separator (keys below it go left), leaves
 *     hold one key each. A 1D kd-tree, in other words.
 */
import { isLeaf as kdIsLeaf, leftChild as kdLeft, type KdTree } from '../kdtree/layout';
import { isLeaf as bvhIsLeaf, rightChild as bvhRight, type BvhNodes } from '../bvh/layout';
import { describe } from '../errors';

export type LayoutTreeKind = 'kd' | 'bvh' | 'bst';

/** A full binary tree in its builder's numbering: node n is a leaf when left[n] < 0. */
export interface TreeShape {
  kind: LayoutTreeKind;
  nodeCount: number;
  left: Int32Array;
  right: Int32Array;
  /** Depth of the deepest node (the root has depth 0). */
  maxDepth: number;
}

/**
 * A binary search tree over distinct integer keys, built balanced by the
 * median, its nodes numbered in the order a recursive builder would create
 * them (pre-order: a node, its left subtree, its right subtree).
 *
 *   inner node: `key` is the separator s; a query q < s goes left, q >= s right
 *   leaf:       `key` is one of the keys, `keyIndex` its index in `keys`
 */
export class SearchTree {
  /** The keys, sorted ascending. */
  readonly keys: Int32Array;
  readonly nodeCount: number;
  readonly left: Int32Array;
  readonly right: Int32Array;
  /** Separator (inner) or key (leaf). */
  readonly key: Int32Array;
  /** Leaves: the key's index in `keys`; -1 for inner nodes. */
  readonly keyIndex: Int32Array;

  constructor(keys: ArrayLike<number>) {
    if (keys === null || typeof keys !== 'object' || typeof keys.length !== 'number') {
      throw new TypeError(`keys must be an array of integers, got ${describe(keys)}`);
    }
    if (keys.length === 0) throw new RangeError('keys must hold at least one key: a search tree with no keys has no nodes to lay out');
    const sorted = Array.from(keys, (k, i) => {
      if (typeof k !== 'number' || !Number.isInteger(k) || k < -(2 ** 31) || k >= 2 ** 31) {
        throw new RangeError(`keys[${i}] must be a 32-bit integer, got ${describe(k)}`);
      }
      return k;
    }).sort((a, b) => a - b);
    for (let i = 1; i < sorted.length; i++) {
      if (sorted[i] === sorted[i - 1]) throw new RangeError(`keys must be distinct, got ${sorted[i]} twice`);
    }
    this.keys = Int32Array.from(sorted);
    this.nodeCount = 2 * sorted.length - 1;
    this.left = new Int32Array(this.nodeCount).fill(-1);
    this.right = new Int32Array(this.nodeCount).fill(-1);
    this.key = new Int32Array(this.nodeCount);
    this.keyIndex = new Int32Array(this.nodeCount).fill(-1);
    // An explicit stack of key ranges [lo, hi) and the number of the node each becomes. In pre-order the
    // left subtree (2 * (mid - lo) - 1 nodes) takes the numbers right after its parent, the right subtree the next ones.
    const stack: [number, number, number][] = [[0, sorted.length, 0]];
    while (stack.length > 0) {
      const [lo, hi, node] = stack.pop()!;
      if (hi - lo === 1) {
        this.key[node] = sorted[lo];
        this.keyIndex[node] = lo;
        continue;
      }
      const mid = (lo + hi) >>> 1;
      this.key[node] = sorted[mid];
      this.left[node] = node + 1;
      this.right[node] = node + 2 * (mid - lo);
      stack.push([mid, hi, this.right[node]], [lo, mid, this.left[node]]);
    }
  }

  /** The index in `keys` of `query`, or -1: the walk from the root, without any layout. */
  find(query: number): number {
    let node = 0;
    while (this.left[node] >= 0) node = query < this.key[node] ? this.left[node] : this.right[node];
    return this.key[node] === query ? this.keyIndex[node] : -1;
  }
}

/** The shape of a kd-tree (node n's children: leftChild(n) and leftChild(n) + 1). */
export function kdShape(tree: KdTree): TreeShape {
  const n = tree.nodeCount;
  const left = new Int32Array(n).fill(-1), right = new Int32Array(n).fill(-1);
  for (let node = 0; node < n; node++) {
    if (kdIsLeaf(tree, node)) continue;
    left[node] = kdLeft(tree, node);
    right[node] = left[node] + 1;
  }
  return withDepth('kd', left, right);
}

/** The shape of a BVH (node n's children: n + 1 and rightChild(n)). */
export function bvhShape(nodes: BvhNodes): TreeShape {
  const n = nodes.nodeCount;
  const left = new Int32Array(n).fill(-1), right = new Int32Array(n).fill(-1);
  for (let node = 0; node < n; node++) {
    if (bvhIsLeaf(nodes, node)) continue;
    left[node] = node + 1;
    right[node] = bvhRight(nodes, node);
  }
  return withDepth('bvh', left, right);
}

export function bstShape(tree: SearchTree): TreeShape {
  return withDepth('bst', Int32Array.from(tree.left), Int32Array.from(tree.right));
}

/** Checks that the arrays describe one full binary tree rooted at 0 (each node reached once) and measures its depth. */
function withDepth(kind: LayoutTreeKind, left: Int32Array, right: Int32Array): TreeShape {
  const nodeCount = left.length;
  if (nodeCount === 0) throw new RangeError(`the ${kind === 'bst' ? 'search tree' : kind === 'kd' ? 'kd-tree' : 'BVH'} is empty (0 nodes): there is nothing to lay out; build it over at least one primitive`);
  const depth = new Int32Array(nodeCount).fill(-1);
  depth[0] = 0;
  let maxDepth = 0, reached = 1;
  const stack = [0];
  while (stack.length > 0) {
    const node = stack.pop()!;
    if (left[node] < 0) continue;
    for (const child of [left[node], right[node]]) {
      if (child <= 0 || child >= nodeCount || depth[child] >= 0) throw new Error(`${kind} tree: node ${node} has a bad child ${child}`);
      depth[child] = depth[node] + 1;
      if (depth[child] > maxDepth) maxDepth = depth[child];
      reached++;
      stack.push(child);
    }
  }
  if (reached !== nodeCount) throw new Error(`${kind} tree: ${nodeCount - reached} nodes are not reachable from the root`);
  return { kind, nodeCount, left, right, maxDepth };
}


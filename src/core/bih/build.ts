/**
 * Building the BIH as Wächter & Keller 2006 do, in O(n log n) with no sorting:
 *
 * 1. Each node has a CANDIDATE box (the root's is the scene box). The split
 *    plane is the middle of the candidate box along its longest axis; the
 *    candidate boxes of the children are its two halves (a virtual regular
 *    grid, "global heuristic", independent of the node's contents).
 * 2. Items are partitioned in place by the centre of their box: left of the
 *    plane or not.
 * 3. Both clip planes are computed: clipL = max of the left items' boxes,
 *    clipR = min of the right items' boxes, on the split axis.
 * 4. If all items fall on one side, the empty half of the candidate box is
 *    discarded and the split repeated in the other half. If the items leave a
 *    large empty slab inside the node's interval on that side, an EMPTY-SPACE
 *    CUT node is made first: one child is an empty leaf, the other child's
 *    clip plane hugs the items, and rays through the empty slab skip them.
 *
 * Termination: every item's centre lies in its node's candidate box, which
 * halves on every step; when the longest candidate extent can no longer be
 * halved (or the depth limit is reached), a leaf is made. Repeated halvings of
 * a node whose items all fall on one side cost no sweep over the items: their
 * centres' bounds, found once, say the side (10^5 copies of one triangle
 * centred at 0 would otherwise sweep them some 3000 times).
 *
 * Memory: each item is in exactly one leaf, so the tree is linear in the
 * items; the arrays are still counted against options.maxBytes before they
 * are allocated (the items' boxes and centres, the growing node array, the
 * finished buffer), as in every builder.
 */
import type { Tracer } from '../trace';
import { resolveOptions } from '../options';
import { Budget } from '../budget';
import { BIH_MAX_INDEX, BIH_NODE_BYTES, BIH_LEAF_FLAG, BihTree, float32Down, float32Up } from './tree';
import { BIH_BUILD_SCHEMA } from './schema';

/** The build's options; every one is declared (type, default, range, meaning) in schema.ts. */
export interface BihBuildOptions {
  /** Make a leaf at this many items or fewer (default 2). */
  leafSize?: number;
  /** The former name of leafSize, an alias (give one of the two). */
  maxLeafSize?: number;
  /** Make a leaf at this depth (default 64: a 2^-64 candidate box is below any float32 feature). */
  maxDepth?: number;
  /** 2: a scene in z = 0, split axes 0 and 1 only; 3 (default). */
  axes?: 2 | 3;
  /** Make an empty-space cut when the empty slab is at least this fraction of the node's extent (default 0.25; Infinity: never). */
  emptySpaceRatio?: number;
  /** The build's memory budget in bytes (default 256 MiB). */
  maxBytes?: number;
}

export type BihBuildEvent =
  | { step: 'split'; node: number; axis: number; split: number; clipL: number; clipR: number; left: number; right: number; leftCount: number; rightCount: number }
  | { step: 'shrink'; node: number; axis: number; split: number; side: 'left' | 'right' }
  | { step: 'empty-cut'; node: number; axis: number; clip: number; empty: 'left' | 'right'; child: number; emptyLeaf: number }
  | { step: 'leaf'; node: number; items: number[]; depth: number };

export const BIH_BUILD_STEPS = ['split', 'shrink', 'empty-cut', 'leaf'] as const;
export const bihBuildSource = 'src/core/bih/build.ts';

/**
 * Builds a BIH over items given by their boxes (6 numbers an item: minX, minY,
 * minZ, maxX, maxY, maxZ), finite, min <= max (a RangeError names the first
 * item that is not).
 */
export function buildBih(itemBounds: Float64Array, options?: BihBuildOptions | null, trace?: Tracer<BihBuildEvent>): BihTree {
  const o = resolveOptions('bih', BIH_BUILD_SCHEMA, options);
  const leafSize = o.leafSize as number, maxDepth = o.maxDepth as number, axes = o.axes as 2 | 3;
  const emptySpaceRatio = o.emptySpaceRatio as number;
  if (!(itemBounds instanceof Float64Array) || itemBounds.length % 6 !== 0) {
    throw new TypeError('itemBounds must be a Float64Array of 6 numbers an item');
  }
  const n = itemBounds.length / 6;
  if (n > BIH_MAX_INDEX) throw new RangeError(`a BIH holds at most ${BIH_MAX_INDEX} items, got ${n}`);
  const budget = new Budget('bih', o.maxBytes as number, 'Raise options.leafSize or lower options.maxDepth');
  // The items' boxes (made by the caller for this build), their order and their centres.
  budget.take(itemBounds.byteLength + 4 * n + 24 * n, 'the items, their boxes and centres');

  const items = new Uint32Array(n);
  const centre = new Float64Array(3 * n);
  const scene = new Float64Array([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
  for (let i = 0; i < n; i++) {
    items[i] = i;
    for (let k = 0; k < 3; k++) {
      if (!(itemBounds[6 * i + k] <= itemBounds[6 * i + 3 + k]) || !Number.isFinite(itemBounds[6 * i + k]) || !Number.isFinite(itemBounds[6 * i + 3 + k])) {
        throw new RangeError(`itemBounds: item ${i} has a non-finite or inverted ${'xyz'[k]} range [${itemBounds[6 * i + k]}, ${itemBounds[6 * i + 3 + k]}]`);
      }
      // Halves first: the same value as (min + max) / 2, and no overflow for boxes near the float64 limit.
      centre[3 * i + k] = itemBounds[6 * i + k] / 2 + itemBounds[6 * i + 3 + k] / 2;
      scene[k] = Math.min(scene[k], itemBounds[6 * i + k]);
      scene[3 + k] = Math.max(scene[3 + k], itemBounds[6 * i + 3 + k]);
    }
  }
  if (n === 0) scene.fill(0);

  // Node words grow in a Uint32Array (doubling), copied into the tree's buffer at the end. New nodes are all zeros.
  budget.take(4 * 3 * 64, 'the nodes');
  let words = new Uint32Array(3 * 64);
  let nodeCount = 1;
  const newPair = (): number => {
    if (3 * (nodeCount + 2) > words.length) {
      // The old and the new array both live while the nodes are copied.
      budget.take(2 * words.byteLength, 'the nodes');
      const grown = new Uint32Array(2 * words.length);
      grown.set(words);
      budget.give(words.byteLength);
      words = grown;
    }
    nodeCount += 2;
    return nodeCount - 2;
  };
  let treeDepth = 0;
  const makeLeaf = (node: number, start: number, end: number, depth: number) => {
    words[3 * node] = ((BIH_LEAF_FLAG << 30) | start) >>> 0;
    words[3 * node + 1] = end - start;
    words[3 * node + 2] = 0;
    trace?.({ step: 'leaf', node, items: Array.from(items.subarray(start, end)), depth }); // @step leaf
  };
  const f32 = new Float32Array(2), asWords = new Uint32Array(f32.buffer);
  const setInner = (node: number, axis: number, left: number, clipL: number, clipR: number) => {
    words[3 * node] = ((axis << 30) | left) >>> 0;
    f32[0] = clipL; f32[1] = clipR;
    words[3 * node + 1] = asWords[0];
    words[3 * node + 2] = asWords[1];
  };

  // The work stack, flat (no allocation a node): 4 ints (node, start, end, depth) and 12 floats (the candidate box,
  // then the node's interval box) a task. Depth-first with the left child on top leaves at most one pending task a
  // level, so maxDepth + 2 slots suffice.
  const capacity = maxDepth + 2;
  budget.take(capacity * (16 + 96), 'the stack of nodes to build');
  const taskInts = new Int32Array(4 * capacity), taskBoxes = new Float64Array(12 * capacity);
  const grid = new Float64Array(6), box = new Float64Array(6); // the current task's two boxes
  let top = 0;
  const push = (node: number, start: number, end: number, depth: number): number => {
    taskInts[4 * top] = node; taskInts[4 * top + 1] = start; taskInts[4 * top + 2] = end; taskInts[4 * top + 3] = depth;
    taskBoxes.set(grid, 12 * top);
    taskBoxes.set(box, 12 * top + 6);
    return 12 * top++; // where the pushed task's boxes start, to adjust them
  };
  // The centres' bounds (min xyz, max xyz) and the boxes' bounds of items[start..end).
  const centreBounds = new Float64Array(6), itemBox = new Float64Array(6);
  const boundsOf = (start: number, end: number) => {
    centreBounds.set([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
    itemBox.set(centreBounds);
    for (let i = start; i < end; i++) {
      const item = items[i];
      for (let k = 0; k < 3; k++) {
        const c = centre[3 * item + k];
        if (c < centreBounds[k]) centreBounds[k] = c;
        if (c > centreBounds[3 + k]) centreBounds[3 + k] = c;
        if (itemBounds[6 * item + k] < itemBox[k]) itemBox[k] = itemBounds[6 * item + k];
        if (itemBounds[6 * item + 3 + k] > itemBox[3 + k]) itemBox[3 + k] = itemBounds[6 * item + 3 + k];
      }
    }
  };
  grid.set(scene); box.set(scene);
  push(0, 0, n, 0);
  while (top > 0) {
    top--;
    const node = taskInts[4 * top], start = taskInts[4 * top + 1], end = taskInts[4 * top + 2], depth = taskInts[4 * top + 3];
    grid.set(taskBoxes.subarray(12 * top, 12 * top + 6));
    box.set(taskBoxes.subarray(12 * top + 6, 12 * top + 12));
    if (depth > treeDepth) treeDepth = depth;
    if (end - start <= leafSize || depth >= maxDepth) { makeLeaf(node, start, end, depth); continue; }
    let done = false;
    // Once a pass finds every item on one side: the bounds of the items' centres and boxes, so later passes need no sweep.
    let bounded = false;
    // Repeat the split in the non-empty half until both sides get items (bounded: each pass halves the candidate box).
    for (let pass = 0; pass < 3 * 1100 && !done; pass++) {
      let axis = 0;
      for (let k = 1; k < axes; k++) if (grid[3 + k] - grid[k] > grid[3 + axis] - grid[axis]) axis = k;
      const split = grid[axis] / 2 + grid[3 + axis] / 2; // halves first: no overflow near the float64 limit
      if (!(split > grid[axis] && split < grid[3 + axis])) break; // the candidate box cannot be halved any more
      let mid = start, clipL = -Infinity, clipR = Infinity;
      if (bounded && centreBounds[3 + axis] < split) {
        mid = end; clipL = itemBox[3 + axis]; // every centre left of the plane
      } else if (bounded && centreBounds[axis] >= split) {
        clipR = itemBox[axis]; // every centre right of it
      } else {
        // Partition in place by centre: [start, mid) left of the plane, [mid, end) right.
        for (let i = start; i < end; i++) {
          if (centre[3 * items[i] + axis] < split) { const t = items[i]; items[i] = items[mid]; items[mid] = t; mid++; }
        }
        for (let i = start; i < mid; i++) clipL = Math.max(clipL, itemBounds[6 * items[i] + 3 + axis]);
        for (let i = mid; i < end; i++) clipR = Math.min(clipR, itemBounds[6 * items[i] + axis]);
      }

      if (mid === start || mid === end) {
        if (!bounded) { boundsOf(start, end); bounded = true; }
        const side = mid === end ? 'left' : 'right';
        // Items all on one side: is the slab between them and the node's interval worth cutting off?
        const extent = box[3 + axis] - box[axis];
        const gap = side === 'left' ? box[3 + axis] - clipL : clipR - box[axis];
        if (gap > emptySpaceRatio * extent && gap > 0) {
          const left = newPair();
          const child = side === 'left' ? left : left + 1, emptyLeaf = side === 'left' ? left + 1 : left;
          if (side === 'left') setInner(node, axis, left, float32Up(clipL), Infinity);
          else setInner(node, axis, left, -Infinity, float32Down(clipR));
          trace?.({ step: 'empty-cut', node, axis, clip: side === 'left' ? clipL : clipR, empty: side === 'left' ? 'right' : 'left', child, emptyLeaf }); // @step empty-cut
          makeLeaf(emptyLeaf, start, start, depth + 1);
          // The child keeps the items and the candidate box; its interval ends at the items.
          const at = push(child, start, end, depth + 1);
          if (side === 'left') taskBoxes[at + 6 + 3 + axis] = clipL; else taskBoxes[at + 6 + axis] = clipR;
          done = true;
          break;
        }
        // Discard the empty half of the candidate box and split again.
        trace?.({ step: 'shrink', node, axis, split, side }); // @step shrink
        if (side === 'left') grid[3 + axis] = split; else grid[axis] = split;
        continue;
      }

      const left = newPair();
      setInner(node, axis, left, float32Up(clipL), float32Down(clipR));
      trace?.({ step: 'split', node, axis, split, clipL, clipR, left, right: left + 1, leftCount: mid - start, rightCount: end - mid }); // @step split
      // The children's candidate boxes are the halves of this one; their intervals end at the clip planes.
      // Right first on the stack, so the left subtree is built (and numbered) first.
      const right = push(left + 1, mid, end, depth + 1);
      taskBoxes[right + axis] = split;
      taskBoxes[right + 6 + axis] = Math.max(box[axis], clipR);
      const leftAt = push(left, start, mid, depth + 1);
      taskBoxes[leftAt + 3 + axis] = split;
      taskBoxes[leftAt + 6 + 3 + axis] = Math.min(box[3 + axis], clipL);
      done = true;
    }
    if (!done) makeLeaf(node, start, end, depth);
  }

  budget.take(nodeCount * BIH_NODE_BYTES, 'the finished tree');
  const buffer = new ArrayBuffer(nodeCount * BIH_NODE_BYTES);
  new Uint32Array(buffer).set(words.subarray(0, 3 * nodeCount));
  return new BihTree(buffer, nodeCount, items, scene, axes, treeDepth);
}

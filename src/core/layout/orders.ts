/**
 * The orders a layout puts the nodes in. Each returns the slots of memory
 * from the first: slot i holds node order[i], or nothing (-1: a padding slot,
 * or, in the heap, another object's chunk).
 *
 *  - `preOrder`: a node, then its left subtree, then its right subtree, so the
 *    LEFT child is always the next node (the BVH's own order).
 *
 *  - Pair orders: the two children of a node always sit side by side, so one
 *    index finds both (right = left + 1, the lecture's improvement). What they
 *    arrange are units: the root alone, then the sibling pairs; the child
 *    units of a pair are the pairs of its two nodes' children. The root's unit
 *    is padded to two slots (slot 1 stays empty), so every pair starts at an
 *    even slot and, when two nodes make a power of two bytes, never straddles
 *    a cache line.
 *      `pairsDepthFirst`    the pairs depth first (the kd-tree builder's own order)
 *      `pairsBreadthFirst`  level by level: the lecture's "breadth-first"
 *      `pairsVanEmdeBoas`   cut the tree at half its height, lay out the top
 *                           part, then each subtree hanging below it, each of
 *                           them recursively the same way (van Emde Boas)
 *      `pairsTreelets`      a treelet grows breadth first until it fills a
 *                           block (a cache line); the next treelets start at
 *                           its frontier; small treelets share a block, but
 *                           none crosses a block boundary
 *
 *  - `scatteredHeap`: each node in a heap chunk of its own, at a seeded random
 *    chunk of a heap `spread` times the tree's size: the "nodes anywhere"
 *    picture of the simple layout in a program that has run for a while.
 */
import { mulberry32 } from '../random';
import type { TreeShape } from './tree';

/** Pre-order, left subtree first: node, left subtree, right subtree. */
export function preOrder(shape: TreeShape): Int32Array {
  const order = new Int32Array(shape.nodeCount);
  const stack = new Int32Array(shape.maxDepth + 2);
  let sp = 0, slot = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const node = stack[--sp];
    order[slot++] = node;
    if (shape.left[node] >= 0) { stack[sp++] = shape.right[node]; stack[sp++] = shape.left[node]; }
  }
  return order;
}

/**
 * The units of the pair orders. Unit 0 is the root; unit u > 0 is the pair of
 * children of inner node `parentOf[u]`. A unit has up to two child units
 * (`first`, `second`, -1 when absent), left to right.
 */
interface Units {
  count: number;
  parentOf: Int32Array;
  first: Int32Array;
  second: Int32Array;
}

function pairUnits(shape: TreeShape): Units {
  let inner = 0;
  for (let n = 0; n < shape.nodeCount; n++) if (shape.left[n] >= 0) inner++;
  const count = inner + 1;
  const parentOf = new Int32Array(count).fill(-1);
  const first = new Int32Array(count).fill(-1), second = new Int32Array(count).fill(-1);
  // Top down: each inner member of a unit gives the unit of its two children.
  let next = 1;
  const stack = new Int32Array(count);
  let sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const u = stack[--sp];
    const a = u === 0 ? 0 : shape.left[parentOf[u]], b = u === 0 ? -1 : shape.right[parentOf[u]];
    for (const node of [a, b]) {
      if (node < 0 || shape.left[node] < 0) continue;
      parentOf[next] = node;
      if (first[u] < 0) first[u] = next; else second[u] = next;
      stack[sp++] = next++;
    }
  }
  return { count, parentOf, first, second };
}

/**
 * Slots from the units in the order given, two slots a unit (the root and an
 * empty slot). With blockUnits > 0 the order is a sequence of treelets
 * (starting at the indices in `treeletStarts`), packed into blocks of
 * blockUnits units: a treelet goes into the current block if it fits in what
 * is left, else the rest of the block stays empty and it starts the next one.
 * So no treelet, and no pair, ever crosses a block boundary.
 */
function placeUnits(shape: TreeShape, units: Units, order: Int32Array, treeletStarts?: Int32Array, blockUnits = 0): Int32Array {
  const place = new Int32Array(order.length);
  let total = order.length;
  if (treeletStarts && blockUnits > 0) {
    let position = 0;
    for (let t = 0; t < treeletStarts.length; t++) {
      const start = treeletStarts[t], end = t + 1 < treeletStarts.length ? treeletStarts[t + 1] : order.length;
      const used = position % blockUnits;
      if (used > 0 && used + (end - start) > blockUnits) position += blockUnits - used;
      for (let i = start; i < end; i++) place[i] = position++;
    }
    total = Math.ceil(position / blockUnits) * blockUnits;
  } else {
    for (let i = 0; i < order.length; i++) place[i] = i;
  }
  const slots = new Int32Array(2 * total).fill(-1);
  for (let i = 0; i < order.length; i++) {
    const u = order[i], slot = 2 * place[i];
    if (u === 0) { slots[slot] = 0; continue; }
    slots[slot] = shape.left[units.parentOf[u]];
    slots[slot + 1] = shape.right[units.parentOf[u]];
  }
  return slots;
}

export function pairsDepthFirst(shape: TreeShape): Int32Array {
  const units = pairUnits(shape);
  const order = new Int32Array(units.count);
  const stack = new Int32Array(units.count);
  let sp = 0, i = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const u = stack[--sp];
    order[i++] = u;
    if (units.second[u] >= 0) stack[sp++] = units.second[u];
    if (units.first[u] >= 0) stack[sp++] = units.first[u];
  }
  return placeUnits(shape, units, order);
}

export function pairsBreadthFirst(shape: TreeShape): Int32Array {
  const units = pairUnits(shape);
  const order = new Int32Array(units.count);
  let tail = 1;
  for (let i = 0; i < tail; i++) {
    const u = order[i];
    if (units.first[u] >= 0) order[tail++] = units.first[u];
    if (units.second[u] >= 0) order[tail++] = units.second[u];
  }
  return placeUnits(shape, units, order);
}

export function pairsVanEmdeBoas(shape: TreeShape): Int32Array {
  const units = pairUnits(shape);
  const height = new Int32Array(units.count);
  // Units are numbered top down, so a sweep from the last sees every child before its parent.
  for (let u = units.count - 1; u >= 0; u--) {
    const a = units.first[u] >= 0 ? height[units.first[u]] : 0, b = units.second[u] >= 0 ? height[units.second[u]] : 0;
    height[u] = 1 + Math.max(a, b);
  }
  const order = new Int32Array(units.count);
  let i = 0;
  // The subtree of unit u cut to h levels: its top floor(h / 2) levels, then each subtree hanging below them.
  const layout = (u: number, h: number): void => {
    if (h === 1) { order[i++] = u; return; }
    const top = Math.floor(h / 2);
    layout(u, top);
    for (const below of unitsAtDepth(units, u, top)) layout(below, h - top);
  };
  layout(0, height[0]);
  return placeUnits(shape, units, order);
}

/** The units exactly `depth` levels below u, left to right. */
function unitsAtDepth(units: Units, u: number, depth: number): number[] {
  let level = [u];
  for (let d = 0; d < depth; d++) {
    const next: number[] = [];
    for (const x of level) {
      if (units.first[x] >= 0) next.push(units.first[x]);
      if (units.second[x] >= 0) next.push(units.second[x]);
    }
    level = next;
  }
  return level;
}

/**
 * Treelets of at most `blockUnits` units: a treelet grows breadth first from
 * its root unit; the child units it has no room for start new treelets, which
 * are laid out depth first (a child treelet soon after its parent).
 */
export function pairsTreelets(shape: TreeShape, blockUnits: number): Int32Array {
  const units = pairUnits(shape);
  const order = new Int32Array(units.count);
  const starts: number[] = [];
  const roots = [0];
  const queue = new Int32Array(Math.max(1, blockUnits));
  let i = 0;
  while (roots.length > 0) {
    const root = roots.pop()!;
    starts.push(i);
    let size = 0;
    queue[size++] = root;
    const frontier: number[] = [];
    for (let q = 0; q < size; q++) {
      for (const c of [units.first[queue[q]], units.second[queue[q]]]) {
        if (c < 0) continue;
        if (size < blockUnits) queue[size++] = c; else frontier.push(c);
      }
    }
    for (let q = 0; q < size; q++) order[i++] = queue[q];
    for (let f = frontier.length - 1; f >= 0; f--) roots.push(frontier[f]);
  }
  return placeUnits(shape, units, order, Int32Array.from(starts), Math.max(1, blockUnits));
}

/** Each node at a seeded random chunk of a heap of nodeCount * spread chunks; the other chunks belong to other objects. */
export function scatteredHeap(shape: TreeShape, spread: number, seed: number): Int32Array {
  const chunks = shape.nodeCount * spread;
  // Fisher-Yates over the chunk numbers; the i-th node created (pre-order) takes the i-th chunk of the shuffle.
  const place = new Int32Array(chunks);
  for (let c = 0; c < chunks; c++) place[c] = c;
  const random = mulberry32(seed);
  for (let c = chunks - 1; c > 0; c--) {
    const j = Math.floor(random() * (c + 1));
    const t = place[c]; place[c] = place[j]; place[j] = t;
  }
  const order = new Int32Array(chunks).fill(-1);
  const created = preOrder(shape);
  for (let n = 0; n < shape.nodeCount; n++) order[place[n]] = created[n];
  return order;
}

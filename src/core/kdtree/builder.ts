/**
 * What every kd build strategy shares: the growing node arrays, the work item
 * of a node (its cell and its primitives' boxes clipped to the cell), the
 * partition of those boxes by a split plane, the "did this split separate
 * anything" guard that makes builds terminate on degenerate input, and the
 * final statistics. Each strategy file (buildCentre, buildMedian, buildSah,
 * buildBinned, buildVvh) runs its own loop over these pieces, so its code
 * reads top to bottom and carries its own `// @step` markers.
 *
 * Classification against a plane x = s on axis k (Wald & Havran 2006, sec. 4.3):
 *   box lies in the plane (min = max = s): the side the strategy chose (planarLeft)
 *   max <= s: left only;  min >= s: right only;  otherwise both (a straddler),
 *   whose box is clipped to each child cell.
 * The plane s is the STORED split (rounded to float32 when that is the
 * precision), so the primitives each child gets are exactly those a traversal
 * that reads the stored split can reach: rounding never loses a primitive.
 */
import type { AABB } from '../types';
import type { TraceEvent } from '../trace';
import { KdTree, innerWord, leafWord } from './layout';
import type { KdPrimitives } from './primitives';
import { cellMeasure, type ResolvedKdOptions } from './options';
import { Chunks } from '../chunks';
import { Budget } from '../budget';

export type KdLeafReason = 'small' | 'depth' | 'cost' | 'no-split' | 'precision';

/** The build trace: one 'node' when a node is taken up, 'candidates' per axis evaluated, then 'split' or 'leaf'. */
export type KdBuildEvent =
  | (TraceEvent & { step: 'node'; node: number; path: string; depth: number; cell: AABB; count: number })
  | (TraceEvent & { step: 'candidates'; node: number; path: string; axis: number; positions: number[]; costs: number[]; leafCost: number })
  | (TraceEvent & {
    step: 'split'; node: number; path: string; axis: number; position: number; cost: number; leafCost: number;
    countLeft: number; countRight: number; left: number; right: number;
  })
  | (TraceEvent & { step: 'leaf'; node: number; path: string; depth: number; count: number; reason: KdLeafReason; primitives: number[] });

export const KD_BUILD_STEPS = ['node', 'candidates', 'split', 'leaf'] as const;

/** A node waiting to be built. */
export interface KdWorkItem {
  node: number;
  depth: number;
  /** Path name ('' root, 'A', 'B', 'BA' ...); only kept when tracing. */
  path: string;
  /** The cell: minX, minY, minZ, maxX, maxY, maxZ. */
  cell: Float64Array;
  count: number;
  /** Primitive index per reference. */
  refs: Uint32Array;
  /** The reference's box clipped to the cell, six numbers each. */
  boxes: Float64Array;
}

export interface KdPartition {
  left: { refs: Uint32Array; boxes: Float64Array; count: number };
  right: { refs: Uint32Array; boxes: Float64Array; count: number };
}

/** A work item's object and its arrays' headers, on top of their elements (an estimate of V8's sizes). */
const ITEM_OVERHEAD_BYTES = 512;

/** The bytes a work item holds: its references, clipped boxes, cell and (SAH) event lists. */
function itemBytes(item: KdWorkItem & { eventPos?: Float64Array; eventMeta?: Uint32Array }): number {
  return ITEM_OVERHEAD_BYTES + item.refs.byteLength + item.boxes.byteLength + item.cell.byteLength
    + (item.eventPos?.byteLength ?? 0) + (item.eventMeta?.byteLength ?? 0);
}

/** The build's chunks, each piece counted in the budget before it is handed out. */
class BudgetedChunks extends Chunks {
  constructor(private readonly budget: Budget) { super(); }
  override float64(length: number): Float64Array { this.budget.take(8 * length, WORK_LIST); return super.float64(length); }
  override uint32(length: number): Uint32Array { this.budget.take(4 * length, WORK_LIST); return super.uint32(length); }
  override int32(length: number): Int32Array { this.budget.take(4 * length, WORK_LIST); return super.int32(length); }
  override uint8(length: number): Uint8Array { this.budget.take(length, WORK_LIST); return super.uint8(length); }
}

const WORK_LIST = 'the list of cells still to split (their references and clipped boxes)';

/** A typed array that grows by doubling; the builder counts its capacity. */
class Growing<T extends Uint32Array | Float64Array> {
  data: T;
  length = 0;
  constructor(private readonly make: new (length: number) => T, private readonly builder: KdTreeBuilder, private readonly what: string) {
    this.data = new make(0);
  }

  push(value: number): void {
    if (this.length === this.data.length) {
      // Old and new arrays both live while the elements are copied: count the new one before making it.
      const length = Math.max(64, 2 * this.data.length);
      this.builder.grew(length * this.data.BYTES_PER_ELEMENT, this.data.byteLength, this.what);
      const grown = new this.make(length);
      grown.set(this.data);
      this.data = grown;
    }
    this.data[this.length++] = value;
  }

  view(): T {
    return this.data.subarray(0, this.length) as T;
  }
}

export class KdTreeBuilder {
  private readonly flags = new Growing(Uint32Array, this, 'the nodes');
  private readonly splits = new Growing(Float64Array, this, 'the split planes');
  private readonly leafTable = new Growing(Uint32Array, this, 'the leaf table');
  private readonly primIndices = new Growing(Uint32Array, this, 'the references of the leaves');
  private readonly opts: ResolvedKdOptions;
  private readonly prims: KdPrimitives;
  readonly rootCell: Float64Array;
  /**
   * options.maxBytes: the tree's arrays, the cells waiting on the stack and each
   * node's temporaries are counted before they are allocated, so a scene whose
   * references multiply (long slivers through one point) stops with a RangeError
   * instead of aborting Node. (Chunks may keep a partly used chunk of each kind
   * alive beyond the pieces counted.)
   */
  readonly budget: Budget;
  /** Where the build's per-node arrays come from; dropped with the builder. */
  readonly chunks: Chunks;
  /** Bytes of the tree's growing arrays (their capacity). */
  private treeBytes = 0;
  /** Bytes of the work items on the stack and of the one being split. */
  private queued = 0;
  private current: KdWorkItem | null = null;
  /** The stack's length after the last pop: items above it were pushed by the current node. */
  private base = 0;

  constructor(prims: KdPrimitives, opts: ResolvedKdOptions) {
    this.prims = prims;
    this.opts = opts;
    this.budget = new Budget('kd-tree', opts.maxBytes,
      'Raise options.leafSize, lower options.maxDepth or use options.strategy \'sah\' (it stops where splitting does not pay)');
    this.chunks = new BudgetedChunks(this.budget);
    this.rootCell = boundsOf(prims);
    this.flags.push(0);
    this.splits.push(0);
  }

  /** The root's work item: every primitive, its box unclipped (it lies inside the root cell). */
  root(): KdWorkItem {
    const n = this.prims.count;
    this.budget.take(52 * n, 'the references of the root');
    const refs = new Uint32Array(n);
    for (let i = 0; i < n; i++) refs[i] = i;
    return { node: 0, depth: 0, path: '', cell: this.rootCell.slice(), count: n, refs, boxes: this.prims.bounds.slice() };
  }

  /**
   * Takes the next work item off the stack (instead of stack.pop()). The node
   * done before it is settled in the budget: its own arrays and temporaries are
   * garbage now, while the children it pushed keep theirs.
   */
  next<T extends KdWorkItem>(stack: T[]): T {
    for (let i = this.base; i < stack.length; i++) this.queued += itemBytes(stack[i]);
    if (this.current !== null) this.queued -= itemBytes(this.current);
    const item = stack.pop()!;
    this.current = item;
    this.base = stack.length;
    this.budget.used = this.treeBytes + this.queued;
    this.budget.check(0, WORK_LIST);
    return item;
  }

  /** Counts a temporary of `bytes` (a sort buffer of one node): it is given back when the next node is taken. */
  temporary(bytes: number, what: string): void {
    this.budget.take(bytes, what);
  }

  /** A growing array went from `oldBytes` to `newBytes` (called by Growing). */
  grew(newBytes: number, oldBytes: number, what: string): void {
    this.budget.take(newBytes, what);
    this.budget.give(oldBytes);
    this.treeBytes += newBytes - oldBytes;
  }

  /** Turns `node` into an inner node and allocates its two children; returns the left child's index. */
  makeInner(node: number, axis: number, split: number): number {
    const left = this.flags.length;
    this.flags.push(0); this.flags.push(0);
    this.splits.push(0); this.splits.push(0);
    this.flags.data[node] = innerWord(axis, left);
    this.splits.data[node] = split;
    return left;
  }

  /** Turns `node` into a leaf holding refs[0..count). */
  makeLeaf(node: number, refs: ArrayLike<number>, count: number): void {
    const leaf = this.leafTable.length / 2;
    this.leafTable.push(this.primIndices.length);
    this.leafTable.push(count);
    for (let i = 0; i < count; i++) this.primIndices.push(refs[i]);
    this.flags.data[node] = leafWord(leaf);
    this.splits.data[node] = 0;
  }

  finish(): KdTree {
    const nodeCount = this.flags.length, leafCount = this.leafTable.length / 2, referenceCount = this.primIndices.length;
    this.budget.take(nodeCount * (this.opts.precision === 'float32' ? 8 : 16) + leafCount * 8 + referenceCount * 4, 'the finished tree');
    const tree = new KdTree({
      nodeCount, flagDimAndOffset: this.flags.view(), split: this.splits.view(),
      leafTable: this.leafTable.view(), leafCount, primIndices: this.primIndices.view(), referenceCount,
    }, this.opts.precision, this.opts.dims, cellToAABB(this.rootCell), this.prims.count);
    computeStats(tree, this.rootCell, this.opts);
    return tree;
  }
}

/** Splits a work item's references by the plane `split` on `axis` (see the table at the top). */
export function partition(item: KdWorkItem, axis: number, split: number, planarLeft: boolean, chunks: Chunks): KdPartition {
  const { count, boxes } = item;
  let nLeft = 0, nRight = 0;
  for (let i = 0; i < count; i++) {
    const side = classify(boxes[6 * i + axis], boxes[6 * i + 3 + axis], split, planarLeft);
    if (side !== SIDE_RIGHT) nLeft++;
    if (side !== SIDE_LEFT) nRight++;
  }
  // The children's arrays are pieces of the build's chunks (see chunks.ts: a fresh typed array a node is slow).
  const left = { refs: chunks.uint32(nLeft), boxes: chunks.float64(6 * nLeft), count: nLeft };
  const right = { refs: chunks.uint32(nRight), boxes: chunks.float64(6 * nRight), count: nRight };
  let l = 0, r = 0;
  for (let i = 0; i < count; i++) {
    const side = classify(boxes[6 * i + axis], boxes[6 * i + 3 + axis], split, planarLeft);
    if (side !== SIDE_RIGHT) {
      left.refs[l] = item.refs[i];
      for (let k = 0; k < 6; k++) left.boxes[6 * l + k] = boxes[6 * i + k];
      if (side === SIDE_BOTH) left.boxes[6 * l + 3 + axis] = split;
      l++;
    }
    if (side !== SIDE_LEFT) {
      right.refs[r] = item.refs[i];
      for (let k = 0; k < 6; k++) right.boxes[6 * r + k] = boxes[6 * i + k];
      if (side === SIDE_BOTH) right.boxes[6 * r + axis] = split;
      r++;
    }
  }
  return { left, right };
}

export const SIDE_LEFT = 1, SIDE_RIGHT = 2, SIDE_BOTH = 3;

/** The side of a box [lo, hi] (on the split axis) relative to the plane `split`. */
export function classify(lo: number, hi: number, split: number, planarLeft: boolean): number {
  if (lo === split && hi === split) return planarLeft ? SIDE_LEFT : SIDE_RIGHT;
  if (hi <= split) return SIDE_LEFT;
  if (lo >= split) return SIDE_RIGHT;
  return SIDE_BOTH;
}

/** Counts (nLeft, nRight) for a plane without building the partition (for the candidate costs of centre and median). */
export function countSides(item: KdWorkItem, axis: number, split: number, planarLeft: boolean): [number, number] {
  let nLeft = 0, nRight = 0;
  for (let i = 0; i < item.count; i++) {
    const side = classify(item.boxes[6 * i + axis], item.boxes[6 * i + 3 + axis], split, planarLeft);
    if (side !== SIDE_RIGHT) nLeft++;
    if (side !== SIDE_LEFT) nRight++;
  }
  return [nLeft, nRight];
}

/**
 * Whether a split makes progress. It does not when both children get every
 * primitive (nothing separated: e.g. 10^5 copies of one triangle), or when a
 * child gets every primitive and has the parent's very cell (the plane lies
 * on the cell's border). Refusing such splits is what makes every strategy
 * terminate on degenerate input before the depth limit multiplies references.
 */
export function separates(item: KdWorkItem, axis: number, split: number, nLeft: number, nRight: number): boolean {
  const n = item.count;
  if (nLeft === n && nRight === n) return false;
  if (nLeft === n && split >= item.cell[3 + axis]) return false;
  if (nRight === n && split <= item.cell[axis]) return false;
  return true;
}

/** The cells of the two children. */
export function childCells(cell: Float64Array, axis: number, split: number): [Float64Array, Float64Array] {
  const left = cell.slice(), right = cell.slice();
  left[3 + axis] = split;
  right[axis] = split;
  return [left, right];
}

/** The union of every primitive's box; an empty scene gets the cell [0, 0]^3. */
export function boundsOf(prims: KdPrimitives): Float64Array {
  const cell = new Float64Array([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
  const b = prims.bounds;
  for (let i = 0; i < prims.count; i++) {
    for (let k = 0; k < 3; k++) {
      if (b[6 * i + k] < cell[k]) cell[k] = b[6 * i + k];
      if (b[6 * i + 3 + k] > cell[3 + k]) cell[3 + k] = b[6 * i + 3 + k];
    }
  }
  if (prims.count === 0) cell.fill(0);
  return cell;
}

export function cellToAABB(cell: ArrayLike<number>): AABB {
  return { min: [cell[0], cell[1], cell[2]], max: [cell[3], cell[4], cell[5]] };
}

/** The first `count` references of a work item as a plain array (for traces). */
export function refsOf(refs: Uint32Array, count: number): number[] {
  return Array.from(refs.subarray(0, count));
}

/**
 * maxDepth, emptyLeaves and the SAH cost of the finished tree, always with
 * the full formula so trees of every strategy and cost model compare:
 * C_trav * sum over inner nodes of p(node) + C_isect * sum over leaves of p(leaf) * N(leaf),
 * p(node) = measure(node) / measure(root).
 */
function computeStats(tree: KdTree, rootCell: Float64Array, opts: ResolvedKdOptions): void {
  const dims = tree.dims;
  const measure = (c: Float64Array) => cellMeasure(dims, c[0], c[1], c[2], c[3], c[4], c[5]);
  const rootMeasure = measure(rootCell);
  const stack: { node: number; depth: number; cell: Float64Array }[] = [{ node: 0, depth: 0, cell: rootCell }];
  let sah = 0, maxDepth = 0, emptyLeaves = 0;
  while (stack.length > 0) {
    const { node, depth, cell } = stack.pop()!;
    const p = rootMeasure > 0 ? measure(cell) / rootMeasure : 1;
    if (depth > maxDepth) maxDepth = depth;
    const word = tree.flags[node * tree.wordsPerNode];
    if (word & 0x80000000) {
      const count = tree.leafTable[2 * ((word >>> 2) & 0x1fffffff) + 1];
      if (count === 0) emptyLeaves++;
      sah += opts.intersectionCost * p * count;
    } else {
      sah += opts.traversalCost * p;
      const axis = word & 3, left = (word >>> 2) & 0x1fffffff;
      const [lc, rc] = childCells(cell, axis, tree.splits[2 * node + 1]);
      stack.push({ node: left + 1, depth: depth + 1, cell: rc }, { node: left, depth: depth + 1, cell: lc });
    }
  }
  tree.buildStats.maxDepth = maxDepth;
  tree.buildStats.sahCost = sah;
  tree.buildStats.emptyLeaves = emptyLeaves;
}

/** Queues the two children, the left one on top so the build (and its trace) goes depth first, left first. */
export function pushChildren(stack: KdWorkItem[], item: KdWorkItem, axis: number, split: number, left: number,
  parts: KdPartition, tracing: boolean): void {
  const [leftCell, rightCell] = childCells(item.cell, axis, split);
  const depth = item.depth + 1;
  stack.push(
    { node: left + 1, depth, path: tracing ? item.path + 'B' : '', cell: rightCell, ...parts.right },
    { node: left, depth, path: tracing ? item.path + 'A' : '', cell: leftCell, ...parts.left },
  );
}

/** The axis (below dims) where the cell is longest; ties go to the lower axis. */
export function longestAxis(cell: ArrayLike<number>, dims: number): number {
  let axis = 0;
  for (let k = 1; k < dims; k++) if (cell[3 + k] - cell[k] > cell[3 + axis] - cell[axis]) axis = k;
  return axis;
}

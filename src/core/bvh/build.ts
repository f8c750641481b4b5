/**
 * The top-down BVH build shared by every builder (median, binned SAH, full
 * sweep SAH, LBVH): a loop over an explicit stack of primitive ranges, written
 * depth-first so the left child is always the next node (see layout.ts). A
 * builder only answers one question, "where does this range split?", in its
 * own file; this file writes the nodes.
 *
 * The input is one box a primitive (six numbers). Triangles enter as their
 * bounds (bvh.ts), 2D boxes and circles as flat boxes in z = 0 (bvh2d.ts).
 * Centroids are box centres, as in Wald 2007.
 */
import type { Tracer } from '../trace';
import type { TriangleMesh } from '../types';
import { resolveOptions } from '../options';
import { Budget } from '../budget';
import { BVH_BUILD_SCHEMA } from './schema';
import {
  computeSkipLinks, trimNodes, viewNodes, writeBounds, writeInner, writeLeaf,
  roundDownF32, roundUpF32, MAX_PRIMITIVES, BYTES_PER_NODE_F32, BYTES_PER_NODE_F64,
  type BvhNodes, type BvhPrecision,
} from './layout';
import { rangeBounds, longestAxis } from './buildUtils';
import { splitMedian, type MedianEvent } from './buildMedian';
import { splitBinned, type BinnedEvent } from './buildBinned';
import { createSweep, splitSweep, sweepBytes, type SweepEvent } from './buildSweep';
import { mortonOrder, splitLbvh, type LbvhEvent } from './buildLbvh';

export type BvhBuilder = 'median' | 'binned' | 'sweep' | 'lbvh';
export type BvhBinAxes = 'all' | 'longest' | 'adaptive';

export interface BvhBuildOptions {
  /** How a range splits. Default 'binned' (Wald 2007). */
  builder?: BvhBuilder;
  /** Bins an axis for 'binned'. Default 16 (2..256). */
  bins?: number;
  /** Which axes 'binned' bins: only the 'longest' of the centroid bounds (Wald 2007), 'all' three, or the longest first and the others when its best plane is poor ('adaptive'). Default 'longest'. */
  binAxes?: BvhBinAxes;
  /** A range of at most this many primitives becomes a leaf. Default 4 (1..16). */
  leafSize?: number;
  /** Storage of node bounds. Default 'float32' (rounded outward, 32-byte nodes). */
  precision?: BvhPrecision;
  /** The build's memory budget in bytes (nodes, leaf order, every builder's scratch). Default 256 MiB. */
  maxBytes?: number;
}

export type ResolvedBuildOptions = Required<BvhBuildOptions>;

export const BVH_BUILD_STEPS = ['split', 'leaf', 'count-split'] as const;
export const bvhBuildSource = 'src/core/bvh/build.ts';

export type BvhBuildEvent =
  | { step: 'split'; node: number; depth: number; start: number; count: number; bounds: number[]; axis: number; position: number; leftCount: number }
  | { step: 'leaf'; node: number; depth: number; first: number; count: number; bounds: number[] }
  | { step: 'count-split'; node: number; count: number }
  | MedianEvent | BinnedEvent | SweepEvent | LbvhEvent;

/**
 * The state a builder's split function works on. `boxes` (6 a primitive) and
 * `refs` (the primitive id at each position) are permuted together, so a
 * range [start, end) of positions is a node's primitives, and the finished
 * `refs` is the leaf order.
 */
export interface BuildState {
  boxes: Float32Array | Float64Array;
  refs: Uint32Array;
  options: ResolvedBuildOptions;
  /** Written by a split: left box (0..5), left centroid box (6..11), right box (12..17), right centroid box (18..23). */
  childBounds: Float64Array;
  /** Written by a split: the axis and the plane position (for the events and the ordered traversal). */
  axis: number;
  position: number;
  /** Counts every array the build allocates (options.maxBytes). */
  budget: Budget;
  /** Builder-private data (the sweep's sorted lists, LBVH's Morton codes). */
  sweep?: ReturnType<typeof createSweep>;
  codes?: Uint32Array;
  lbvhBounds?: number[];
}

/**
 * Splits positions [start, end) of `state` (node `node`, bounds `box` and
 * centroid bounds `centroid`, both six numbers). Returns mid (start < mid <
 * end) after partitioning the range, with child bounds in state.childBounds;
 * or -1 when the builder finds no plane that helps (the driver then splits by count).
 */
export type SplitFunction = (
  state: BuildState, start: number, end: number, box: Float64Array, centroid: Float64Array,
  node: number, trace?: Tracer<BvhBuildEvent>,
) => number;

/**
 * The build options with their defaults, checked against BVH_BUILD_SCHEMA
 * (unknown keys, wrong types and values out of range are refused there).
 */
export function resolveBuildOptions(options?: BvhBuildOptions | null): ResolvedBuildOptions {
  return buildOptionsOf(resolveOptions('bvh', BVH_BUILD_SCHEMA, options));
}

/** The build options out of options already checked by a schema that includes BVH_BUILD_SCHEMA. */
export function buildOptionsOf(o: Record<string, unknown>): ResolvedBuildOptions {
  return {
    builder: o.builder as BvhBuilder, bins: o.bins as number, binAxes: o.binAxes as BvhBinAxes,
    leafSize: o.leafSize as number, precision: o.precision as BvhPrecision, maxBytes: o.maxBytes as number,
  };
}

/** The budget of one build: what to change when it runs out is the same for every builder. */
export function buildBudget(options: ResolvedBuildOptions): Budget {
  return new Budget('bvh', options.maxBytes,
    "The BVH needs memory in proportion to its triangles; use precision 'float32', or builder 'binned' or 'median' (the 'sweep' and 'lbvh' builders keep sorted copies)");
}

/** Bytes of one node in the storage of `precision`. */
export function bytesPerNode(precision: BvhPrecision): number {
  return precision === 'float32' ? BYTES_PER_NODE_F32 : BYTES_PER_NODE_F64;
}

/**
 * Builds the node arrays over primitive boxes (six numbers a primitive, as made
 * by meshBoxes or roundedBoxes for the chosen precision). The array is
 * permuted in place: pass one the caller does not need back. `budget` (made
 * from options.maxBytes if not given) counts every array before it is
 * allocated, so a build past options.maxBytes stops with a RangeError first.
 */
export function buildNodes(
  boxes: Float32Array | Float64Array, options: ResolvedBuildOptions, trace?: Tracer<BvhBuildEvent>, budget = buildBudget(options),
): BvhNodes {
  const n = boxes.length / 6;
  if (n > MAX_PRIMITIVES) throw new RangeError(`a BVH holds at most ${MAX_PRIMITIVES} primitives, got ${n}`);
  // The nodes are written into scratch room for the most a tree can have (2n - 1)
  // and copied out at their real count at the end.
  const capacity = Math.max(1, 2 * n - 1), nodeBytes = bytesPerNode(options.precision);
  budget.take(capacity * nodeBytes, `room for ${capacity} nodes (2 x ${n} triangles - 1)`);
  const nodes = scratchNodes(options.precision, capacity);
  if (n === 0) return trimNodes(nodes, 0);
  budget.take(4 * n, 'the leaf order of the triangles');
  const refs = new Uint32Array(n);
  for (let i = 0; i < n; i++) refs[i] = i;
  const state: BuildState = { boxes, refs, options, budget, childBounds: new Float64Array(24), axis: 0, position: 0 };
  const split = prepareBuilder(state, trace);

  // The explicit stack of ranges still to build: 16 numbers an entry
  // (start, end, depth, parent or -1 for a left child / the root, box, centroid box).
  // It holds at most one pending right sibling a level, so it grows with the depth only.
  budget.take(8 * 16 * 64, 'the stack of ranges to build');
  let stack = new Float64Array(16 * 64);
  const box = new Float64Array(6), centroid = new Float64Array(6), root = new Float64Array(12);
  rangeBounds(boxes, 0, n, root, 0);
  stack.set([0, n, 0, -1], 0);
  stack.set(root, 4);
  let sp = 1;
  let nodeCount = 0;
  while (sp > 0) {
    sp--;
    const e = 16 * sp;
    // `| 0`: integers from the Float64Array stay small integers for the JIT (a float
    // count passed to a split function made V8 deoptimize it again and again).
    const start = stack[e] | 0, end = stack[e + 1] | 0, depth = stack[e + 2] | 0, parent = stack[e + 3] | 0;
    for (let k = 0; k < 6; k++) { box[k] = stack[e + 4 + k]; centroid[k] = stack[e + 10 + k]; }
    const node = nodeCount++;
    // A right child learns its index only now, after its left sibling's whole subtree.
    if (parent >= 0) nodes.words[parent * nodes.wordStride + nodes.wordOffset + 1] |= node << 2;
    writeBounds(nodes, node, box, 0);
    const count = end - start;
    // A range that fits in a leaf becomes one. (With C_trav = C_isect the SAH would split
    // down to single triangles, and every extra node costs a cache miss in traversal.)
    let mid = count > options.leafSize ? split(state, start, end, box, centroid, node, trace) : -1;
    if (mid < 0) {
      if (count <= options.leafSize) {
        writeLeaf(nodes, node, start, count);
        trace?.({ step: 'leaf', node, depth, first: start, count, bounds: Array.from(box) }); // @step leaf
        continue;
      }
      // The builder found no split (all centroids equal, or a flat SAH): split by count,
      // so every leaf still holds at most leafSize primitives and the build terminates.
      mid = (start + end) >>> 1;
      state.axis = longestAxis(centroid);
      state.position = (centroid[state.axis] + centroid[state.axis + 3]) / 2;
      rangeBounds(boxes, start, mid, state.childBounds, 0);
      rangeBounds(boxes, mid, end, state.childBounds, 12);
      trace?.({ step: 'count-split', node, count }); // @step count-split
    }
    writeInner(nodes, node, state.axis, 0);
    trace?.({ step: 'split', node, depth, start, count, bounds: Array.from(box), axis: state.axis, position: state.position, leftCount: mid - start }); // @step split
    if (16 * (sp + 2) > stack.length) {
      budget.take(8 * stack.length * 2, 'the stack of ranges to build');
      const grown = new Float64Array(stack.length * 2); grown.set(stack); stack = grown;
    }
    // Push the right range first, so the left one is popped next and becomes node + 1.
    let r = 16 * sp;
    stack[r] = mid; stack[r + 1] = end; stack[r + 2] = depth + 1; stack[r + 3] = node;
    for (let k = 0; k < 12; k++) stack[r + 4 + k] = state.childBounds[12 + k];
    r += 16;
    stack[r] = start; stack[r + 1] = mid; stack[r + 2] = depth + 1; stack[r + 3] = -1;
    for (let k = 0; k < 12; k++) stack[r + 4 + k] = state.childBounds[k];
    sp += 2;
  }
  releaseBuilder(state);
  budget.take(nodeCount * nodeBytes, `the ${nodeCount} nodes of the tree`);
  const trimmed = trimNodes(nodes, nodeCount);
  trimmed.triangles = refs;
  computeSkipLinks(trimmed);
  return trimmed;
}

/**
 * The boxes of a mesh's triangles in the storage of `precision`, in one pass.
 * Float32 nodes need every box rounded OUTWARD, so that every node box (a
 * union of them) is exact in float32 and still contains its triangles; with
 * Float32Array positions the min and max already are float32 numbers.
 */
export function meshBoxes(mesh: TriangleMesh, precision: BvhPrecision, scratch = false, budget?: Budget): Float32Array | Float64Array {
  const { positions: p, indices: ix } = mesh;
  const n = ix.length / 3;
  budget?.take(6 * n * (precision === 'float32' ? 4 : 8), `the boxes of ${n} triangles`);
  const exact = precision === 'float64' || p instanceof Float32Array;
  const out = scratch ? scratchBoxes(precision, n) : precision === 'float32' ? new Float32Array(6 * n) : new Float64Array(6 * n);
  for (let t = 0; t < n; t++) {
    const a = 3 * ix[3 * t], b = 3 * ix[3 * t + 1], c = 3 * ix[3 * t + 2], o = 6 * t;
    for (let k = 0; k < 3; k++) {
      const va = p[a + k], vb = p[b + k], vc = p[c + k];
      let lo = va < vb ? va : vb, hi = va < vb ? vb : va;
      if (vc < lo) lo = vc;
      if (vc > hi) hi = vc;
      out[o + k] = exact ? lo : roundDownF32(lo);
      out[o + 3 + k] = exact ? hi : roundUpF32(hi);
    }
  }
  return out;
}

/** Float64 primitive boxes (six numbers each) in the storage of `precision`, float32 rounded outward. */
export function roundedBoxes(primitiveBoxes: Float64Array, precision: BvhPrecision): Float32Array | Float64Array {
  if (precision === 'float64') return primitiveBoxes.slice();
  const out = new Float32Array(primitiveBoxes.length);
  for (let i = 0; i < out.length; i += 6) {
    for (let k = 0; k < 3; k++) { out[i + k] = roundDownF32(primitiveBoxes[i + k]); out[i + 3 + k] = roundUpF32(primitiveBoxes[i + 3 + k]); }
  }
  return out;
}

// ---- Scratch memory reused from build to build ----
// A build's working arrays (the primitive boxes it permutes, room for 2n - 1
// nodes) are thrown away when it ends. Fresh memory is not free: the first
// write to each page costs the operating system a page fault (the bench
// measures it), so a scene rebuilt every frame would pay for all of it every
// frame. These grow to the largest build so far and are reused after that.
let scratchBoxBuffer = new ArrayBuffer(0);
let scratchNodeBuffer = new ArrayBuffer(0);

/** Lets the scratch memory go (the next build allocates it afresh): for an app done building. */
export function releaseBuildScratch(): void {
  scratchBoxBuffer = new ArrayBuffer(0);
  scratchNodeBuffer = new ArrayBuffer(0);
}

function scratchBuffer(current: ArrayBuffer, bytes: number): ArrayBuffer {
  // Grow by at least a quarter, so slowly growing scenes do not reallocate every time.
  return current.byteLength >= bytes ? current : new ArrayBuffer(Math.max(bytes, Math.ceil(current.byteLength * 1.25 / 8) * 8));
}

/** Six numbers a primitive, in the build's scratch memory: valid until the next build. */
function scratchBoxes(precision: BvhPrecision, count: number): Float32Array | Float64Array {
  const bytes = 6 * count * (precision === 'float32' ? 4 : 8);
  scratchBoxBuffer = scratchBuffer(scratchBoxBuffer, bytes);
  return precision === 'float32' ? new Float32Array(scratchBoxBuffer, 0, 6 * count) : new Float64Array(scratchBoxBuffer, 0, 6 * count);
}

function scratchNodes(precision: BvhPrecision, capacity: number): BvhNodes {
  scratchNodeBuffer = scratchBuffer(scratchNodeBuffer, capacity * bytesPerNode(precision));
  // The leaf order is the build's `refs`, set when the tree is done.
  return viewNodes(precision, scratchNodeBuffer, 0, new Uint32Array(0));
}

function prepareBuilder(state: BuildState, trace?: Tracer<BvhBuildEvent>): SplitFunction {
  switch (state.options.builder) {
    case 'median': return splitMedian;
    case 'binned': return splitBinned;
    case 'sweep': state.sweep = createSweep(state); return splitSweep;
    case 'lbvh': mortonOrder(state, trace); return splitLbvh;
  }
}

/** Gives back the builder-private arrays (the sweep's lists, LBVH's codes) once the tree is written. */
function releaseBuilder(state: BuildState): void {
  if (state.sweep) { state.budget.give(sweepBytes(state.sweep)); state.sweep = undefined; }
  if (state.codes) { state.budget.give(state.codes.byteLength); state.codes = undefined; }
}

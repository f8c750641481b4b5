/**
 * Layouts of one tree: the same nodes, in another order and another node
 * format. A layout is a permutation (which node sits in which slot of memory)
 * plus a node format (how many bytes a node takes and how it finds its
 * children), encoded into an ArrayBuffer of its own. The traversals read it
 * only through `NodeMemory`, the accessor below, so one traversal runs on
 * every layout; the property tests check each layout answers exactly as the
 * tree it came from.
 *
 * | layout          | order                                  | children found by                         |
 * |-----------------|----------------------------------------|-------------------------------------------|
 * | `pointer`       | each node its own heap object, anywhere | two 8-byte pointers (the simple layout)   |
 * | `two-index`     | pre-order (the order a builder creates) | two 4-byte indices: offsets, not pointers |
 * | `depth-first`   | pre-order: the left child is the next   | one index: right; left = this + 1         |
 * | `sibling`       | sibling pairs, depth first              | one index: left; right = left + 1         |
 * | `breadth-first` | sibling pairs, level by level           | one index: left; right = left + 1         |
 * | `veb`           | sibling pairs, van Emde Boas            | one index: left; right = left + 1         |
 * | `treelet`       | sibling pairs, in treelets of one line  | one index: left; right = left + 1         |
 *
 * Node formats (bytes; a node's address is where its fields start):
 *
 * | tree | fields                                              | one index | two-index | pointer (payload + heap) |
 * |------|-----------------------------------------------------|-----------|-----------|--------------------------|
 * | kd   | +0 word, +4 float32 split                           | 8         | 12        | 24, in a 32-byte chunk   |
 * | bvh  | +0 six float32 bounds, +24 word, +28 second word    | 32        | 32        | 48, in a 64-byte chunk   |
 * | bst  | +0 int32 key, +4 word                               | 8         | 12        | 24, in a 32-byte chunk   |
 *
 * The word: bit 31 leaf flag; inner nodes: bits 2..30 the child index (left,
 * or right for `depth-first`; 0 with pointers), bits 0..1 the split axis.
 * Leaves: kd: bits 2..30 the leaf's index in the kd-tree's leaf table (as in
 * src/core/kdtree/layout.ts); bvh: bits 27..30 count - 1, bits 0..26 the first
 * triangle (as in src/core/bvh/layout.ts); bst: bits 2..30 the key's index.
 * `two-index` keeps the right child's index in the next word (+8; the BVH's
 * +28, which the one-index formats leave as padding: a BVH node is padded to
 * 32 bytes anyway, so the second index costs it nothing). Pointers: +8 and
 * +16 (the BVH's +32 and +40), byte addresses of the children.
 *
 * A pointer node lives in a heap chunk: an 8-byte allocator header (as
 * glibc's malloc on a 64-bit machine) before the fields, the chunk rounded up
 * to 16 bytes. The lecture's 32-bit machine had 4-byte pointers; the saving it
 * names, 4 bytes a node, is the second index `sibling` drops (12 -> 8 bytes).
 *
 * Pair layouts leave slot 1 empty (the root is alone), so every pair starts at
 * an even slot: 16-byte kd pairs and 64-byte BVH pairs never straddle a line.
 */
import { KdTree, isLeaf as kdIsLeaf, leafIndex as kdLeafIndex, splitAxis as kdAxis, splitPosition } from '../kdtree/layout';
import { isLeaf as bvhIsLeaf, leafCount as bvhLeafCount, leafFirst as bvhLeafFirst, splitAxis as bvhAxis, type BvhNodes } from '../bvh/layout';
import { resolveOptions, type OptionSchema } from '../options';
import { describe } from '../errors';
import { SearchTree, bstShape, bvhShape, kdShape, type LayoutTreeKind, type TreeShape } from './tree';
import { pairsBreadthFirst, pairsDepthFirst, pairsTreelets, pairsVanEmdeBoas, preOrder, scatteredHeap } from './orders';

export const LAYOUT_NAMES = ['pointer', 'two-index', 'depth-first', 'sibling', 'breadth-first', 'veb', 'treelet'] as const;
export type LayoutName = (typeof LAYOUT_NAMES)[number];

/** How a node finds its children. */
export type LinkStyle = 'pointers' | 'two-indices' | 'right-index' | 'left-index';

export const LAYOUT_LINKS: Record<LayoutName, LinkStyle> = {
  pointer: 'pointers',
  'two-index': 'two-indices',
  'depth-first': 'right-index',
  sibling: 'left-index',
  'breadth-first': 'left-index',
  veb: 'left-index',
  treelet: 'left-index',
};

export const LAYOUT_SCHEMA = {
  seed: { type: 'integer', min: 0, max: 2 ** 31 - 1, default: 1, doc: "pointer: the seed of the heap's shuffle (where each node object lands)", docRu: "pointer: зерно перемешивания кучи (куда попадает объект каждого узла)" },
  heapSpread: { type: 'integer', min: 1, max: 64, default: 2, doc: 'pointer: the heap is this many times the tree (the other chunks hold other objects)', docRu: "pointer: куча во столько раз больше дерева (в остальных кусках лежат другие объекты)" },
  treeletBytes: { type: 'integer', min: 8, max: 1 << 20, default: 64, doc: 'treelet: bytes a treelet, a power of two (one 64-byte cache line by default)', docRu: "treelet: байт в поддереве-блоке, степень двойки (по умолчанию одна 64-байтовая строка кэша)" },
} as const satisfies OptionSchema;

export interface LayoutOptions {
  seed?: number;
  heapSpread?: number;
  treeletBytes?: number;
}

export const LEAF_BIT = 0x80000000;
const INDEX_MASK = (1 << 29) - 1;
/** The allocator's header before each pointer node, and its chunk alignment. */
export const HEAP_HEADER_BYTES = 8;
const HEAP_ALIGN = 16;

/** Field offsets of a node, by tree kind. */
const FIELDS: Record<LayoutTreeKind, { fields: number; word: number; second: number; pointers: number }> = {
  kd: { fields: 8, word: 0, second: 8, pointers: 8 },
  bvh: { fields: 28, word: 24, second: 28, pointers: 32 },
  bst: { fields: 8, word: 4, second: 8, pointers: 8 },
};

/** The bytes a node takes in a layout: its slot (pointer: its heap chunk) and its fields (pointer: without the header). */
export function nodeSize(kind: LayoutTreeKind, link: LinkStyle): { nodeBytes: number; payloadBytes: number } {
  const f = FIELDS[kind];
  if (link === 'pointers') {
    const payload = f.pointers + 16;
    return { nodeBytes: Math.ceil((payload + HEAP_HEADER_BYTES) / HEAP_ALIGN) * HEAP_ALIGN, payloadBytes: payload };
  }
  // The BVH node is 32 bytes with either one or two indices (its +28 word is padding or the second index).
  if (kind === 'bvh') return { nodeBytes: 32, payloadBytes: 32 };
  const bytes = link === 'two-indices' ? f.second + 4 : f.fields;
  return { nodeBytes: bytes, payloadBytes: bytes };
}

/**
 * The accessor: the only code that knows how each format finds a node's
 * fields and children. Node handles are byte addresses.
 */
export class NodeMemory {
  readonly u32: Uint32Array;
  readonly i32: Int32Array;
  readonly f32: Float32Array;
  /** Byte address of the root. */
  readonly root: number;
  readonly nodeBytes: number;
  private readonly link: 0 | 1 | 2 | 3;
  private readonly wordOffset: number;
  private readonly secondOffset: number;
  private readonly pointerOffset: number;

  constructor(buffer: ArrayBuffer, kind: LayoutTreeKind, link: LinkStyle, nodeBytes: number, root: number) {
    this.u32 = new Uint32Array(buffer);
    this.i32 = new Int32Array(buffer);
    this.f32 = new Float32Array(buffer);
    this.root = root;
    this.nodeBytes = nodeBytes;
    this.link = link === 'pointers' ? 0 : link === 'two-indices' ? 1 : link === 'right-index' ? 2 : 3;
    const f = FIELDS[kind];
    this.wordOffset = f.word;
    this.secondOffset = f.second;
    this.pointerOffset = f.pointers;
  }

  word(a: number): number {
    return this.u32[(a + this.wordOffset) >>> 2];
  }

  isLeaf(a: number): boolean {
    return (this.u32[(a + this.wordOffset) >>> 2] & LEAF_BIT) !== 0;
  }

  /** The k-th 32-bit float of the node (kd: k = 1 is the split; bvh: k = 0..5 the bounds). */
  float(a: number, k: number): number {
    return this.f32[(a >>> 2) + k];
  }

  /** The k-th 32-bit signed integer of the node (bst: k = 0 is the key). */
  int(a: number, k: number): number {
    return this.i32[(a >>> 2) + k];
  }

  left(a: number): number {
    switch (this.link) {
      case 0: return this.u32[(a + this.pointerOffset) >>> 2];
      case 2: return a + this.nodeBytes;
      default: return ((this.u32[(a + this.wordOffset) >>> 2] >>> 2) & INDEX_MASK) * this.nodeBytes;
    }
  }

  right(a: number): number {
    switch (this.link) {
      case 0: return this.u32[(a + this.pointerOffset + 8) >>> 2];
      case 1: return this.u32[(a + this.secondOffset) >>> 2] * this.nodeBytes;
      case 2: return ((this.u32[(a + this.wordOffset) >>> 2] >>> 2) & INDEX_MASK) * this.nodeBytes;
      default: return ((this.u32[(a + this.wordOffset) >>> 2] >>> 2) & INDEX_MASK) * this.nodeBytes + this.nodeBytes;
    }
  }
}

/** A tree laid out in memory. */
export interface TreeLayout {
  name: LayoutName;
  kind: LayoutTreeKind;
  link: LinkStyle;
  nodeCount: number;
  /** Slot i holds node slots[i] (in the source's numbering), or -1: padding, or another object's heap chunk. */
  slots: Int32Array;
  /** The byte address of each node (source numbering). */
  address: Uint32Array;
  /** Bytes a slot: a node's size in this layout (pointer: its heap chunk). */
  nodeBytes: number;
  /** Bytes of a node's fields (pointer: without the allocator header; bvh one-index: with its padding word). */
  payloadBytes: number;
  /** Bytes the tree's nodes take: nodeCount chunks for pointer, every slot (padding too) for the arrays. */
  bytes: number;
  /** The addresses the nodes span: slots.length * nodeBytes (the heap, for pointer). */
  spanBytes: number;
  /** Where the leaves' data (kd: leaf table then references; bvh: leaf-ordered triangle indices) starts: span rounded up to 64. */
  dataBase: number;
  memory: NodeMemory;
  /** The tree the layout was made from. */
  source: { kind: 'kd'; tree: KdTree } | { kind: 'bvh'; nodes: BvhNodes } | { kind: 'bst'; tree: SearchTree };
  shape: TreeShape;
}

/** A kd-tree, a BVH's nodes (or a BVH, a kd accelerator or 2D scene holding one), or a SearchTree. */
export type LayoutSource = KdTree | BvhNodes | SearchTree | { tree: KdTree } | { nodes: BvhNodes };

function isBvhNodes(x: unknown): x is BvhNodes {
  return typeof x === 'object' && x !== null && 'floatStride' in x && 'words' in x && 'bounds' in x;
}

/** The source as one of the three kinds; a clear TypeError for anything else. */
export function layoutSourceOf(source: LayoutSource): TreeLayout['source'] {
  if (source instanceof KdTree) return { kind: 'kd', tree: source };
  if (source instanceof SearchTree) return { kind: 'bst', tree: source };
  if (isBvhNodes(source)) return { kind: 'bvh', nodes: source };
  if (typeof source === 'object' && source !== null) {
    if ('tree' in source && source.tree instanceof KdTree) return { kind: 'kd', tree: source.tree };
    if ('nodes' in source && isBvhNodes(source.nodes)) return { kind: 'bvh', nodes: source.nodes };
  }
  throw new TypeError(`source must be a KdTree (or a kd accelerator holding one), a BVH (or its nodes) or a SearchTree, got ${describe(source)}`);
}

/** Checks a layout name: a TypeError for a non-string, a RangeError naming the layouts for an unknown one. */
export function requireLayoutName(name: unknown): LayoutName {
  if (typeof name !== 'string') throw new TypeError(`layout must be a name such as 'breadth-first', got ${describe(name)}`);
  if (!(LAYOUT_NAMES as readonly string[]).includes(name)) {
    throw new RangeError(`layout must be one of ${LAYOUT_NAMES.map((n) => `'${n}'`).join(', ')}, got ${describe(name)}`);
  }
  return name as LayoutName;
}

/** Lays `source` out as `name`. */
export function buildLayout(source: LayoutSource, name: LayoutName, options?: LayoutOptions): TreeLayout {
  const layoutName = requireLayoutName(name);
  const opts = resolveOptions('layout', LAYOUT_SCHEMA, options) as Required<LayoutOptions>;
  if ((opts.treeletBytes & (opts.treeletBytes - 1)) !== 0) {
    throw new RangeError(`options.treeletBytes of the layout must be a power of two (64 is one cache line), got ${opts.treeletBytes}`);
  }
  const src = layoutSourceOf(source);
  if (src.kind === 'kd' && src.tree.precision !== 'float32') {
    throw new RangeError("the kd-tree was built with precision 'float64' (16-byte nodes); the layouts encode the lecture's 8-byte node: build it with precision 'float32'");
  }
  if (src.kind === 'bvh' && src.nodes.precision !== 'float32') {
    throw new RangeError("the BVH was built with precision 'float64' (56-byte nodes); the layouts encode its 32-byte node: build it with precision 'float32'");
  }
  const shape = src.kind === 'kd' ? kdShape(src.tree) : src.kind === 'bvh' ? bvhShape(src.nodes) : bstShape(src.tree);
  const link = LAYOUT_LINKS[layoutName];
  const { nodeBytes, payloadBytes } = nodeSize(shape.kind, link);
  const slots = orderFor(layoutName, shape, nodeBytes, opts);
  const address = new Uint32Array(shape.nodeCount);
  const slotOf = new Int32Array(shape.nodeCount).fill(-1);
  const header = link === 'pointers' ? HEAP_HEADER_BYTES : 0;
  for (let s = 0; s < slots.length; s++) {
    const n = slots[s];
    if (n < 0) continue;
    slotOf[n] = s;
    address[n] = s * nodeBytes + header;
  }
  const spanBytes = slots.length * nodeBytes;
  if (spanBytes > 2 ** 32 - 64) throw new RangeError(`layout ${layoutName}: ${spanBytes} bytes of nodes do not fit 32-bit addresses`);
  const buffer = new ArrayBuffer(spanBytes);
  encode(src, shape, link, nodeBytes, slots, slotOf, address, buffer);
  const memory = new NodeMemory(buffer, shape.kind, link, nodeBytes, address[0]);
  const bytes = link === 'pointers' ? shape.nodeCount * nodeBytes : spanBytes;
  return {
    name: layoutName, kind: shape.kind, link, nodeCount: shape.nodeCount, slots, address, nodeBytes, payloadBytes,
    bytes, spanBytes, dataBase: Math.ceil(spanBytes / 64) * 64, memory, source: src, shape,
  };
}

/** The node (source numbering) at a byte address of the layout, or -1 (padding or another object). */
export function nodeAtAddress(layout: TreeLayout, address: number): number {
  const slot = Math.floor(address / layout.nodeBytes);
  return slot >= 0 && slot < layout.slots.length ? layout.slots[slot] : -1;
}

function orderFor(name: LayoutName, shape: TreeShape, nodeBytes: number, opts: Required<LayoutOptions>): Int32Array {
  switch (name) {
    case 'pointer': return scatteredHeap(shape, opts.heapSpread, opts.seed);
    case 'two-index':
    case 'depth-first': return preOrder(shape);
    case 'sibling': return pairsDepthFirst(shape);
    case 'breadth-first': return pairsBreadthFirst(shape);
    case 'veb': return pairsVanEmdeBoas(shape);
    // A pair is 2 * nodeBytes; a line smaller than a pair still takes one pair a treelet.
    case 'treelet': return pairsTreelets(shape, Math.max(1, Math.floor(opts.treeletBytes / (2 * nodeBytes))));
  }
}

/** Writes every node's fields and links into the buffer. */
function encode(src: TreeLayout['source'], shape: TreeShape, link: LinkStyle, nodeBytes: number, slots: Int32Array,
  slotOf: Int32Array, address: Uint32Array, buffer: ArrayBuffer): void {
  const u32 = new Uint32Array(buffer), i32 = new Int32Array(buffer), f32 = new Float32Array(buffer);
  const f = FIELDS[shape.kind];
  for (let n = 0; n < shape.nodeCount; n++) {
    const a = address[n];
    const l = shape.left[n], r = shape.right[n];
    let word: number;
    if (l < 0) {
      word = leafWord(src, n);
    } else {
      // The child index this format stores in the word.
      let index = 0;
      if (link === 'two-indices' || link === 'left-index') index = slotOf[l];
      if (link === 'right-index') index = slotOf[r];
      if (link === 'left-index' && slotOf[r] !== slotOf[l] + 1) throw new Error(`layout: children of node ${n} are not side by side`);
      if (link === 'right-index' && slotOf[l] !== slotOf[n] + 1) throw new Error(`layout: the left child of node ${n} does not follow it`);
      if (index > INDEX_MASK) throw new RangeError(`layout: slot ${index} does not fit the 29 index bits of the word`);
      word = ((index << 2) | axisOf(src, n)) >>> 0;
      if (link === 'two-indices') u32[(a + f.second) >>> 2] = slotOf[r];
      if (link === 'pointers') { u32[(a + f.pointers) >>> 2] = address[l]; u32[(a + f.pointers + 8) >>> 2] = address[r]; }
    }
    u32[(a + f.word) >>> 2] = word;
    if (src.kind === 'kd') {
      f32[(a >>> 2) + 1] = l < 0 ? 0 : splitPosition(src.tree, n);
    } else if (src.kind === 'bvh') {
      const b = src.nodes.bounds, from = n * src.nodes.floatStride;
      for (let k = 0; k < 6; k++) f32[(a >>> 2) + k] = b[from + k];
    } else {
      i32[a >>> 2] = src.tree.key[n];
    }
  }
  if (slots.length * nodeBytes !== buffer.byteLength) throw new Error('layout: buffer size mismatch');
}

function leafWord(src: TreeLayout['source'], n: number): number {
  if (src.kind === 'kd') return (LEAF_BIT | (kdLeafIndex(src.tree, n) << 2) | 3) >>> 0;
  if (src.kind === 'bvh') return (LEAF_BIT | ((bvhLeafCount(src.nodes, n) - 1) << 27) | bvhLeafFirst(src.nodes, n)) >>> 0;
  return (LEAF_BIT | (src.tree.keyIndex[n] << 2)) >>> 0;
}

function axisOf(src: TreeLayout['source'], n: number): number {
  if (src.kind === 'kd') return kdIsLeaf(src.tree, n) ? 3 : kdAxis(src.tree, n);
  if (src.kind === 'bvh') return bvhIsLeaf(src.nodes, n) ? 0 : bvhAxis(src.nodes, n);
  return 0;
}

/**
 * What the memory widget shows, computed from the core: the trees (a 2D
 * kd-tree over boxes, a BVH over walls, a search tree over keys; in 3D a
 * kd-tree or BVH over a mesh), a walk recorded on a layout with the reads it
 * made between its steps, and those reads replayed through a cache.
 */
import {
  BvhLayoutScratch, CacheSimulator, KdLayoutScratch, LAYOUT_NAMES, SearchTree, buildLayout, dataBytes, searchLayout, traverseBvhLayout, traverseKdLayout,
  type LayoutName, type LineOutcome, type MemoryProbe, type TreeLayout,
} from '../../core/layout';
import { KdScene2, KdTreeAccelerator, emptyKdHit, isLeaf as kdIsLeaf, leftChild as kdLeftChild, type KdLeafTest, type KdTree } from '../../core/kdtree';
import { BVH, bvhIsLeaf, bvhRightChild } from '../../core/bvh';
import { prepareRay, slabEntry, emptyPreparedRay } from '../../core/geometry/ray';
import { intersectTriangle } from '../../core/geometry/triangle';
import { randomBoxes2, randomSegments2, type Box2, type Segment2 } from '../../core/scenes/scenes2d';
import { mulberry32 } from '../../core/random';
import type { AABB, Ray, TriangleMesh } from '../../core/types';
import { mesh as sceneMesh, type MeshName } from '../base/meshes';
import { extrudeWalls } from './scene2d';
import type { StripSlot } from './memory-strip';

export type TreeChoice = 'kd' | 'bvh' | 'bst';

/** One tree ready to be laid out and walked. */
export interface MemoryScene {
  kind: TreeChoice;
  is3d: boolean;
  /** What buildLayout takes. */
  source: KdScene2 | KdTreeAccelerator | BVH | SearchTree;
  parent: Int32Array;
  leaf: (node: number) => boolean;
  bounds: AABB;
  boxes?: Box2[];
  walls?: Segment2[];
  mesh?: TriangleMesh;
  keys?: number[];
  /** The ray (kd, bvh) or key (bst) the widget starts with. */
  defaultRay: Ray;
  defaultKey: number;
  /** Walks `layout` for a ray or a key, telling `probe` its reads and `trace` its steps. */
  walk(layout: TreeLayout, query: Ray | number, probe?: MemoryProbe, trace?: (e: WalkEvent) => void): void;
}

/** A step of any of the three walks, as far as this widget needs it. */
export interface WalkEvent {
  step: string;
  node: number;
  address: number;
  [k: string]: unknown;
}

export interface WalkStep {
  event: WalkEvent;
  /** The reads made since the previous step. */
  touches: { address: number; bytes: number }[];
}

/** Runs a walk with a recording probe and tracer: each step with the reads that came before it. */
export function recordWalk(scene: MemoryScene, layout: TreeLayout, query: Ray | number): WalkStep[] {
  const steps: WalkStep[] = [];
  let pending: { address: number; bytes: number }[] = [];
  scene.walk(layout, query, { touch: (address, bytes) => { pending.push({ address, bytes }); } }, (event) => {
    steps.push({ event, touches: pending });
    pending = [];
  });
  return steps;
}

export interface ReplayStep {
  /** Each line the step's reads touched, and whether it was in the cache (level 0) or missed (1). */
  lines: LineOutcome[];
  /** Misses and line accesses from the start up to this step. */
  misses: number;
  accesses: number;
  /** The lines in the cache after this step. */
  cached: Set<number>;
}

/** The reads of each step through a fresh cache, in order. */
export function replay(steps: WalkStep[], cache: CacheSimulator): ReplayStep[] {
  cache.reset();
  let misses = 0, accesses = 0;
  return steps.map((s) => {
    const lines = s.touches.flatMap((t) => cache.accessDetailed(t.address, t.bytes));
    misses += lines.filter((l) => l.level > 0).length;
    accesses += lines.length;
    return { lines, misses, accesses, cached: new Set(cache.levels[0].lines()) };
  });
}

/** A cache of `lines` 64-byte lines; ways 0 (or not dividing lines) means fully associative. */
export function widgetCache(lines: number, ways: number): CacheSimulator {
  const w = ways > 0 && lines % ways === 0 ? ways : lines;
  return new CacheSimulator([{ name: 'cache', sizeBytes: 64 * lines, lineBytes: 64, ways: w }]);
}

/** The slots the strip draws: every slot of the layout (the heap's chunks with their headers), then the leaves' data. */
export function stripSlots(layout: TreeLayout, label: (node: number) => string): StripSlot[] {
  const slots: StripSlot[] = [];
  const header = layout.link === 'pointers' ? 8 : 0;
  layout.slots.forEach((node, s) => {
    const at = s * layout.nodeBytes;
    if (node < 0) { slots.push({ address: at, bytes: layout.nodeBytes, node: -1, label: '', kind: 'empty' }); return; }
    if (header) slots.push({ address: at, bytes: header, node: -1, label: '', kind: 'header' });
    slots.push({ address: at + header, bytes: layout.payloadBytes, node, label: label(node), kind: 'node' });
    const rest = layout.nodeBytes - header - layout.payloadBytes;
    if (rest > 0) slots.push({ address: at + header + layout.payloadBytes, bytes: rest, node: -1, label: '', kind: 'empty' });
  });
  const data = dataBytes(layout);
  if (data > 0) slots.push({ address: layout.dataBase, bytes: data, node: -1, label: '', kind: 'data' });
  return slots;
}

/** The cache line of a node's first byte. */
export function lineOf(layout: TreeLayout, node: number): number {
  return Math.floor(layout.address[node] / 64);
}

function parentsOf(n: number, left: (i: number) => number, right: (i: number) => number, leaf: (i: number) => boolean): Int32Array {
  const parent = new Int32Array(n).fill(-1);
  for (let i = 0; i < n; i++) if (!leaf(i)) { parent[left(i)] = i; parent[right(i)] = i; }
  return parent;
}

/** A 2D box hit in the plane z = 0 (as the kd-tree's 2D scene tests its boxes). */
function boxTest(bounds: Float64Array): KdLeafTest {
  return (i, r, tMin, tMax, out) => {
    const t = slabEntry(r, bounds[6 * i], bounds[6 * i + 1], -1, bounds[6 * i + 3], bounds[6 * i + 4], 1, tMin, tMax);
    if (t === Infinity) return false;
    out.t = t; out.u = 0; out.v = 0;
    return true;
  };
}

function kdWalk(test: KdLeafTest) {
  const out = emptyKdHit();
  const prepared = emptyPreparedRay();
  return (layout: TreeLayout, query: Ray | number, probe?: MemoryProbe, trace?: (e: WalkEvent) => void) => {
    traverseKdLayout(layout, prepareRay(query as Ray, prepared), test, false, out, new KdLayoutScratch(layout), probe, trace as never);
  };
}

function bvhWalk(bvh: BVH) {
  return (layout: TreeLayout, query: Ray | number, probe?: MemoryProbe, trace?: (e: WalkEvent) => void) => {
    traverseBvhLayout(layout, bvh, query as Ray, false, new BvhLayoutScratch(layout), probe, trace as never);
  };
}

const UNIT: AABB = { min: [0, 0, 0], max: [1, 1, 0] };

/** The scene of the widget: the tree of the chosen kind, 2D (count primitives or keys, seeded) or 3D (a mesh). */
export function memoryScene(kind: TreeChoice, is3d: boolean, count: number, seed: number, meshName: MeshName): MemoryScene {
  const ray2: Ray = { origin: [-0.05, 0.18, 0], direction: [1, 0.55, 0] };
  if (kind === 'bst') {
    const random = mulberry32(seed);
    const keys = new Set<number>();
    const n = Math.min(count, 100);
    while (keys.size < n) keys.add(Math.floor(random() * 100));
    const tree = new SearchTree([...keys]);
    const sorted = [...tree.keys];
    return {
      kind, is3d: false, source: tree, parent: parentsOf(tree.nodeCount, (i) => tree.left[i], (i) => tree.right[i], (i) => tree.left[i] < 0),
      leaf: (i) => tree.left[i] < 0, bounds: UNIT, keys: sorted, defaultRay: ray2, defaultKey: sorted[Math.floor(sorted.length * 0.7)],
      walk: (layout, query, probe, trace) => { searchLayout(layout, query as number, probe, trace as never); },
    };
  }
  if (kind === 'kd') {
    if (is3d) {
      const mesh = sceneMesh(meshName);
      const acc = new KdTreeAccelerator(mesh, { strategy: 'sah' });
      const tree = acc.tree;
      return {
        kind, is3d, source: acc, mesh, parent: kdParents(tree), leaf: (i) => kdIsLeaf(tree, i), bounds: tree.bounds,
        defaultRay: rayThrough(tree.bounds), defaultKey: 0,
        walk: kdWalk((prim, r, tMin, tMax, out) => intersectTriangle(r, mesh.positions, mesh.indices, prim, tMin, tMax, out)),
      };
    }
    const boxes = randomBoxes2(count, seed);
    const scene = new KdScene2({ boxes }, { strategy: 'median', leafSize: 1 });
    return {
      kind, is3d, source: scene, boxes, parent: kdParents(scene.tree), leaf: (i) => kdIsLeaf(scene.tree, i), bounds: scene.tree.bounds,
      defaultRay: ray2, defaultKey: 0, walk: kdWalk(boxTest(scene.primitives.bounds)),
    };
  }
  if (is3d) {
    const mesh = sceneMesh(meshName);
    const bvh = new BVH(mesh, { builder: 'binned' });
    return {
      kind, is3d, source: bvh, mesh, parent: bvhParents(bvh), leaf: (i) => bvhIsLeaf(bvh.nodes, i), bounds: meshBoundsOf(bvh),
      defaultRay: rayThrough(meshBoundsOf(bvh)), defaultKey: 0, walk: bvhWalk(bvh),
    };
  }
  const walls = randomSegments2(count, seed, 0.25);
  // Two triangles a leaf: a leaf is one wall.
  const bvh = new BVH(extrudeWalls(walls), { builder: 'binned', leafSize: 2 });
  return {
    kind, is3d, source: bvh, walls, parent: bvhParents(bvh), leaf: (i) => bvhIsLeaf(bvh.nodes, i), bounds: UNIT,
    defaultRay: ray2, defaultKey: 0, walk: bvhWalk(bvh),
  };
}

function kdParents(tree: KdTree): Int32Array {
  return parentsOf(tree.nodeCount, (i) => kdLeftChild(tree, i), (i) => kdLeftChild(tree, i) + 1, (i) => kdIsLeaf(tree, i));
}

function bvhParents(bvh: BVH): Int32Array {
  return parentsOf(bvh.nodes.nodeCount, (i) => i + 1, (i) => bvhRightChild(bvh.nodes, i), (i) => bvhIsLeaf(bvh.nodes, i));
}

function meshBoundsOf(bvh: BVH): AABB {
  const b = bvh.nodes.bounds;
  return { min: [b[0], b[1], b[2]], max: [b[3], b[4], b[5]] };
}

/** A ray from above-left-front of the box through a point a little off its centre. */
function rayThrough(box: AABB): Ray {
  const c = [0, 1, 2].map((k) => (box.min[k] + box.max[k]) / 2);
  const size = Math.max(...[0, 1, 2].map((k) => box.max[k] - box.min[k]));
  const origin: [number, number, number] = [c[0] - 1.1 * size, c[1] + 0.35 * size, c[2] + 0.8 * size];
  const target = [c[0] + 0.05 * size, c[1] + 0.02 * size, c[2]];
  return { origin, direction: [target[0] - origin[0], target[1] - origin[1], target[2] - origin[2]] };
}

/** The queries the comparison table averages over: random rays across the scene (in its plane in 2D) or random keys. */
export function randomQueries(scene: MemoryScene, count: number, seed: number): (Ray | number)[] {
  const random = mulberry32(seed);
  if (scene.kind === 'bst') return Array.from({ length: count }, () => Math.floor(random() * 100));
  const b = scene.bounds;
  const size = [0, 1, 2].map((k) => b.max[k] - b.min[k]);
  return Array.from({ length: count }, (): Ray => {
    const from = [0, 1, 2].map((k) => (scene.is3d || k < 2 ? b.min[k] - 0.3 * size[k] + random() * 1.6 * size[k] : 0));
    const to = [0, 1, 2].map((k) => (scene.is3d || k < 2 ? b.min[k] + random() * size[k] : 0));
    const d = [0, 1, 2].map((k) => to[k] - from[k]);
    if (d[0] === 0 && d[1] === 0 && d[2] === 0) d[0] = 1;
    return { origin: from as [number, number, number], direction: d as [number, number, number] };
  });
}

export interface LayoutRow {
  name: LayoutName;
  nodeBytes: number;
  bytes: number;
  /** Lines the nodes span. */
  lines: number;
  /** Misses of the widget's own query, cold cache. */
  missesThis: number;
  /** Misses a query over the random batch, warm cache. */
  missesAverage: number;
}

/** Every layout of the scene's tree against the same cache: the widget's comparison table. */
export function compareLayouts(scene: MemoryScene, query: Ray | number, cache: CacheSimulator, batch: (Ray | number)[]): LayoutRow[] {
  return LAYOUT_NAMES.map((name) => {
    const layout = buildLayout(scene.source, name);
    cache.reset();
    scene.walk(layout, query, cache);
    const missesThis = cache.stats()[0].misses;
    cache.reset();
    for (const q of batch) scene.walk(layout, q, cache);
    cache.clearCounts();
    for (const q of batch) scene.walk(layout, q, cache);
    return {
      name, nodeBytes: layout.nodeBytes, bytes: layout.bytes, lines: Math.ceil(layout.spanBytes / 64),
      missesThis, missesAverage: cache.stats()[0].misses / Math.max(1, batch.length),
    };
  });
}

/**
 * One mesh and one tree for every worker of a frame. A SharedArrayBuffer is
 * memory that several threads read at once: the page copies the mesh into
 * one, a worker builds the BVH once and copies its arrays into others, and
 * every tile worker then traverses the same bytes (no copy a worker, no build
 * a worker). Where the page is not cross-origin isolated there is no
 * SharedArrayBuffer; the same functions then make plain ArrayBuffers, which
 * are posted as copies (one a worker): slower to start, the same answers.
 *
 * Only what the traversal reads is shared: the node buffer (layout.ts), the
 * leaf order of the triangles, their leaf-ordered vertex indices and the
 * vertices. Each worker keeps its own traversal stack (a stack is written to).
 */
import type { Hit, QueryCounters, Ray, RayAccelerator, StructureStats, TriangleMesh } from '../types';
import { BVH, copyCounters, zeroCounters, type BvhMeshData } from '../bvh/bvh';
import { BVH_SCHEMA } from '../bvh/schema';
import { viewNodes, type BvhNodes, type BvhPrecision } from '../bvh/layout';
import { traverseStack } from '../bvh/traverseStack';
import { traverseSkip } from '../bvh/traverseSkip';
import { traverseStackFast } from '../bvh/traverseFast';
import { RangeSafeAccelerator } from '../rangeSafe';
import { intersectTriangle, triangleTestOf, type TriangleTest, type TriangleTestName } from '../geometry/triangle';

/** Makes the memory a shared copy lives in: a SharedArrayBuffer where the page may share, an ArrayBuffer elsewhere. */
export type Allocate = (bytes: number) => ArrayBufferLike;

export const sharedMemory: Allocate = (bytes) => new SharedArrayBuffer(bytes);
export const privateMemory: Allocate = (bytes) => new ArrayBuffer(bytes);

/** Whether this thread may make SharedArrayBuffers that other threads see (a cross-origin isolated page, its workers, Node). */
export function canShareMemory(): boolean {
  const scope = globalThis as { crossOriginIsolated?: boolean };
  if (typeof SharedArrayBuffer === 'undefined') return false;
  // Node has no crossOriginIsolated and always shares; a browser shares only when isolated (COOP + COEP headers).
  return scope.crossOriginIsolated !== false;
}

/** A typed array's copy in memory from `allocate`. */
export function copyInto<T extends Float32Array | Float64Array | Uint32Array | Int32Array | Uint8Array>(array: T, allocate: Allocate): T {
  const Kind = array.constructor as new (buffer: ArrayBufferLike) => T;
  const copy = new Kind(allocate(array.byteLength));
  copy.set(array as never);
  return copy;
}

export function isShared(array: ArrayBufferView): boolean {
  return typeof SharedArrayBuffer !== 'undefined' && array.buffer instanceof SharedArrayBuffer;
}

/** The mesh with its two arrays copied into memory from `allocate`. */
export function shareMesh(mesh: TriangleMesh, allocate: Allocate): TriangleMesh {
  return { positions: copyInto(mesh.positions, allocate), indices: copyInto(mesh.indices, allocate) };
}

/** A BVH as plain data a worker receives: the arrays its traversal reads, and how to read them. */
export interface SharedBvhData {
  precision: BvhPrecision;
  nodeCount: number;
  nodeBuffer: ArrayBufferLike;
  triangles: Uint32Array;
  leafIndices: Uint32Array;
  depth: number;
  traversal: 'stack' | 'skip';
  triangleTest: TriangleTestName;
  /** The BVH's stats() on the thread that built it (bytes, nodes, SAH cost…). */
  stats: StructureStats;
}

/**
 * The options a SharedBvh repeats exactly. A BVH built with any other option
 * away from its default (an option added later, say a wider node or a
 * different triangle store) is not packed: its workers build their own.
 */
const REPEATED_OPTIONS = new Set(['builder', 'bins', 'binAxes', 'leafSize', 'precision', 'maxBytes', 'traversal', 'triangleTest']);

/**
 * The plain binary BVH inside an accelerator, when packBvh can hand it to
 * other workers; null otherwise. The registry wraps each structure in its
 * range guard (rangeSafe.ts), which leaves a scene in range as it is: then
 * the BVH inside is the one that answers.
 */
export function packableBvh(acc: RayAccelerator): BVH | null {
  const inner = acc instanceof RangeSafeAccelerator && acc.scale === 0 ? acc.inner : acc;
  if (!(inner instanceof BVH)) return null;
  const schema = BVH_SCHEMA as Record<string, { default?: unknown }>;
  const repeated = Object.entries(inner.options).every(([key, value]) => REPEATED_OPTIONS.has(key) || value === schema[key]?.default);
  return repeated ? inner : null;
}

/** A packed BVH as the registry would give it: in its range guard (which, the scene being in range, passes rays as they are). */
export function adoptBvh(data: SharedBvhData, mesh: TriangleMesh): RayAccelerator {
  return new RangeSafeAccelerator(mesh, () => new SharedBvh(data, mesh));
}

/** Copies the arrays a BVH's traversal reads into memory from `allocate` (the vertices are the shared mesh's). */
export function packBvh(bvh: BVH, allocate: Allocate): SharedBvhData {
  const stats = bvh.stats();
  const nodeBuffer = allocate(bvh.nodes.buffer.byteLength);
  new Uint8Array(nodeBuffer).set(new Uint8Array(bvh.nodes.buffer));
  return {
    precision: bvh.nodes.precision, nodeCount: bvh.nodes.nodeCount, nodeBuffer,
    triangles: copyInto(bvh.nodes.triangles, allocate), leafIndices: copyInto(bvh.leafIndices, allocate),
    depth: stats.maxDepth, traversal: bvh.traversal, triangleTest: bvh.options.triangleTest, stats,
  };
}

/**
 * A BVH that another thread built: the same walks as BVH.intersect
 * (traverseStackFast for the default tree, else traverseStack or
 * traverseSkip) over the shared arrays, so its answers are the builder's,
 * bit for bit. It counts its own work, as every accelerator does.
 */
export class SharedBvh implements RayAccelerator, BvhMeshData {
  readonly nodes: BvhNodes;
  readonly positions: Float32Array | Float64Array;
  readonly leafIndices: Uint32Array;
  readonly stack: Uint32Array;
  readonly triangleTest: TriangleTest;
  private readonly traversal: 'stack' | 'skip';
  /** The stack walk with the watertight test: traverseFast.ts, as BVH.intersect runs it. */
  private readonly fastWalk: boolean;
  private readonly built: StructureStats;
  private readonly shadowHit: Hit = { t: 0, triangle: -1, u: 0, v: 0 };
  private readonly queryCounters: QueryCounters = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };

  constructor(data: SharedBvhData, mesh: TriangleMesh) {
    // The views read a SharedArrayBuffer as they read an ArrayBuffer; only the type says ArrayBuffer.
    this.nodes = viewNodes(data.precision, data.nodeBuffer as ArrayBuffer, data.nodeCount, data.triangles);
    if (data.leafIndices.length !== 3 * data.triangles.length) throw new RangeError(`a shared BVH needs three leaf indices a triangle: ${data.leafIndices.length} for ${data.triangles.length} triangles`);
    this.positions = mesh.positions;
    this.leafIndices = data.leafIndices;
    this.stack = new Uint32Array(data.depth + 2);
    this.triangleTest = triangleTestOf(data.triangleTest);
    this.traversal = data.traversal;
    this.fastWalk = this.traversal === 'stack' && this.triangleTest === intersectTriangle;
    this.built = data.stats;
  }

  // The same dispatch as BVH.intersect/occluded, written out rather than shared: a helper
  // between the call and the walk cost the fast walk more than half its speed on the knot's primary
  // rays (0.37 -> 0.15 Mrays/s, npm run bench -- bvh --quick).
  intersect(ray: Ray, out?: Hit): Hit | null {
    const c = this.queryCounters;
    if (this.fastWalk) return traverseStackFast(this, ray, false, c, out);
    return this.traversal === 'stack' ? traverseStack(this, ray, false, undefined, c, out) : traverseSkip(this, ray, false, undefined, c, out);
  }

  occluded(ray: Ray): boolean {
    const out = this.shadowHit, c = this.queryCounters;
    if (this.fastWalk) return traverseStackFast(this, ray, true, c, out) !== null;
    return (this.traversal === 'stack' ? traverseStack(this, ray, true, undefined, c, out) : traverseSkip(this, ray, true, undefined, c, out)) !== null;
  }

  counters(): QueryCounters {
    return copyCounters(this.queryCounters);
  }

  resetCounters(): void {
    zeroCounters(this.queryCounters);
  }

  stats(): StructureStats {
    return { ...this.built };
  }
}

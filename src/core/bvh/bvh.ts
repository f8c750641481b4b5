/**
 * The BVH over a triangle mesh, as a RayAccelerator (registered as
 * `accelerators.bvh`). It owns the node arrays (layout.ts), the leaf order of
 * the triangles and a copy of their vertex indices in that order (so a leaf
 * reads its triangles' indices from consecutive memory), and a traversal stack
 * sized to the tree's depth, so a query allocates nothing per ray or per node.
 * (A copy of the vertices themselves in leaf order, nine numbers a triangle,
 * was measured too: no faster on the bench's meshes, three times the memory,
 * and a slower build.)
 *
 * Options (defaults in brackets; schema.ts says what each means, and
 * resolveOptions checks them against it):
 *   builder   'median' | 'binned' | 'sweep' | 'lbvh'   ['binned']
 *   bins      2..256, for 'binned'                     [16]
 *   binAxes   'all' | 'longest' | 'adaptive', 'binned' ['longest']
 *   leafSize  1..16, at most this many triangles a leaf [4]
 *   precision 'float32' | 'float64' node bounds         ['float32']
 *   traversal 'stack' | 'skip'                          ['stack']
 *   width     2 | 4 children a node                      [2]
 *   triangles 'indexed' | 'precomputed'                 ['indexed']
 *   maxBytes  the build's memory budget                 [256 MiB]
 *
 * width 4 collapses the built binary tree into a BVH4 (wide.ts) and the
 * queries walk that; the binary nodes stay (the views, stats and sahCost read
 * them). triangles 'precomputed' stores a Baldwin-Weber transform a triangle
 * in leaf order (geometry/precomputed.ts) and tests with it.
 *
 * The queries count their work (counters(): nodes entered, boxes tested,
 * triangles tested); the walks keep the counts in locals and add them here
 * once a ray.
 */
import type { Hit, QueryCounters, Ray, RayAccelerator, StructureStats, TriangleMesh } from '../types';
import type { Tracer } from '../trace';
import { validateMesh } from '../geometry/validate';
import { intersectTriangle, triangleTestOf, type TriangleTest, type TriangleTestName } from '../geometry/triangle';
import { FLOAT32_EXPONENT_LIMIT, requireRawRange } from '../geometry/range';
import { resolveOptions } from '../options';
import { buildBudget, buildNodes, buildOptionsOf, meshBoxes, type BvhBuildEvent, type BvhBuildOptions } from './build';
import { BYTES_PER_PRECOMPUTED_TRIANGLE, intersectPrecomputed, precomputeTriangles } from '../geometry/precomputed';
import { BVH_SCHEMA } from './schema';
import { maxDepthOf, sahCost, isLeaf, type BvhNodes } from './layout';
import { traverseStack } from './traverseStack';
import { traverseSkip } from './traverseSkip';
import { traverseStackFast } from './traverseFast';
import { BYTES_PER_WIDE_NODE_F32, BYTES_PER_WIDE_NODE_F64, collapseToWide, traverseWide, type WideMeshData, type WideNodes } from './wide';

export type BvhTraversal = 'stack' | 'skip';
export type BvhWidth = 2 | 4;
export type BvhTriangleStorage = 'indexed' | 'precomputed';

export interface BvhOptions extends BvhBuildOptions {
  traversal?: BvhTraversal;
  triangleTest?: TriangleTestName;
  width?: BvhWidth;
  triangles?: BvhTriangleStorage;
}

/** What a traversal needs: the nodes, the vertices, and the leaf-ordered vertex indices. */
export interface BvhMeshData {
  nodes: BvhNodes;
  positions: Float32Array | Float64Array;
  /** Three vertex indices a triangle, in leaf order: triangle `nodes.triangles[i]` is leafIndices[3i..3i+2]. */
  leafIndices: Uint32Array;
  /** Scratch for the stack traversals: depth + 2 entries is enough (one pending far child a level). */
  stack: Uint32Array;
  /** The ray/triangle test (options.triangleTest); the watertight one when not given. */
  triangleTest?: TriangleTest;
  /** What the test reads instead of `positions` when given: the precomputed transforms, in leaf order (options.triangles). */
  triangleData?: Float64Array;
}

/** The counters as a new object (what counters() returns), and back to zero: BVH and the workers' SharedBvh keep theirs alike. */
export function copyCounters(c: QueryCounters): QueryCounters {
  return { nodesVisited: c.nodesVisited, boxesTested: c.boxesTested, trianglesTested: c.trianglesTested };
}

export function zeroCounters(c: QueryCounters): void {
  c.nodesVisited = 0; c.boxesTested = 0; c.trianglesTested = 0;
}

export class BVH implements RayAccelerator, BvhMeshData {
  readonly nodes: BvhNodes;
  readonly positions: Float32Array | Float64Array;
  readonly leafIndices: Uint32Array;
  readonly stack: Uint32Array;
  readonly traversal: BvhTraversal;
  readonly triangleTest: TriangleTest;
  readonly triangleData: Float64Array | undefined;
  readonly width: BvhWidth;
  /** The 4-wide tree the queries walk (width 4), or null. */
  readonly wide: WideNodes | null;
  readonly options: Required<BvhOptions>;
  private readonly wideData: WideMeshData | null;
  /** Width 2 and the stack walk, with the watertight test or precomputed triangles: queries take traverseFast.ts. */
  private readonly fastWalk: boolean;
  private readonly depth: number;
  private cachedSah = NaN;

  constructor(mesh: TriangleMesh, options?: BvhOptions | null, trace?: Tracer<BvhBuildEvent>) {
    const largest = validateMesh(mesh);
    const checked = resolveOptions('bvh', BVH_SCHEMA, options);
    const resolved = buildOptionsOf(checked);
    const traversal = checked.traversal as BvhTraversal;
    const width = checked.width as BvhWidth, triangles = checked.triangles as BvhTriangleStorage;
    this.options = { ...resolved, traversal, triangleTest: checked.triangleTest as TriangleTestName, width, triangles };
    this.traversal = traversal;
    this.width = width;
    this.triangleTest = triangles === 'precomputed' ? intersectPrecomputed : triangleTestOf(checked.triangleTest);
    // float32 boxes of a scene below 2^-90 or above 2^90 would lose their bits (or round to zero).
    if (resolved.precision === 'float32') {
      requireRawRange(largest, 'bvh', FLOAT32_EXPONENT_LIMIT, "float32 node boxes (or use precision: 'float64')");
    }
    const budget = buildBudget(resolved);
    // The boxes live in the builder's reused scratch memory: the build permutes them and is done with them.
    this.nodes = buildNodes(meshBoxes(mesh, resolved.precision, true, budget), resolved, trace, budget);
    this.positions = mesh.positions;
    const tris = this.nodes.triangles, ix = mesh.indices;
    budget.take(12 * tris.length, `the leaf-ordered vertex indices of ${tris.length} triangles`);
    this.leafIndices = new Uint32Array(tris.length * 3);
    for (let i = 0; i < tris.length; i++) {
      const t = 3 * tris[i];
      this.leafIndices[3 * i] = ix[t]; this.leafIndices[3 * i + 1] = ix[t + 1]; this.leafIndices[3 * i + 2] = ix[t + 2];
    }
    budget.take(4 * this.nodes.nodeCount, 'measuring the depth of the tree');
    this.depth = maxDepthOf(this.nodes);
    budget.give(4 * this.nodes.nodeCount);
    this.stack = new Uint32Array(this.depth + 2);
    if (triangles === 'precomputed') {
      budget.take(BYTES_PER_PRECOMPUTED_TRIANGLE * tris.length, `the precomputed transforms of ${tris.length} triangles (${BYTES_PER_PRECOMPUTED_TRIANGLE} bytes each)`);
      this.triangleData = precomputeTriangles(mesh.positions, ix, tris);
    } else this.triangleData = undefined;
    if (width === 4) {
      // collapseToWide allocates one wide node a binary inner node, then trims to the nodes written.
      const bytesPerWide = resolved.precision === 'float32' ? BYTES_PER_WIDE_NODE_F32 : BYTES_PER_WIDE_NODE_F64;
      const room = bytesPerWide * Math.max(0, (this.nodes.nodeCount - 1) / 2);
      budget.take(room, 'the 4-wide nodes');
      this.wide = collapseToWide(this.nodes);
      budget.give(room - this.wide.buffer.byteLength);
      this.wideData = { wide: this.wide, positions: this.positions, leafIndices: this.leafIndices, triangles: tris, triangleTest: this.triangleTest, triangleData: this.triangleData };
    } else {
      this.wide = null;
      this.wideData = null;
    }
    this.fastWalk = width === 2 && traversal === 'stack'
      && (this.triangleData === undefined ? this.triangleTest === intersectTriangle : this.triangleTest === intersectPrecomputed);
  }

  /** The nearest hit; with `out`, written into it (no allocation a ray) and returned. */
  intersect(ray: Ray, out?: Hit): Hit | null {
    const c = this.queryCounters;
    if (this.fastWalk) return traverseStackFast(this, ray, false, c, out);
    if (this.wideData !== null) return traverseWide(this.wideData, ray, false, undefined, c, out);
    return this.traversal === 'stack' ? traverseStack(this, ray, false, undefined, c, out) : traverseSkip(this, ray, false, undefined, c, out);
  }

  occluded(ray: Ray): boolean {
    const out = this.shadowHit, c = this.queryCounters;
    if (this.fastWalk) return traverseStackFast(this, ray, true, c, out) !== null;
    if (this.wideData !== null) return traverseWide(this.wideData, ray, true, undefined, c, out) !== null;
    return (this.traversal === 'stack' ? traverseStack(this, ray, true, undefined, c, out) : traverseSkip(this, ray, true, undefined, c, out)) !== null;
  }

  /** The work of every query since the build or the last resetCounters(). */
  counters(): QueryCounters {
    return copyCounters(this.queryCounters);
  }

  resetCounters(): void {
    zeroCounters(this.queryCounters);
  }

  /** Scratch for occluded(): a shadow ray needs only whether, not where. */
  private readonly shadowHit: Hit = { t: 0, triangle: -1, u: 0, v: 0 };
  /** Added to by each query (the walks count in locals, and add once a ray). */
  private readonly queryCounters: QueryCounters = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };

  stats(): StructureStats {
    const n = this.nodes;
    let leaves = 0;
    for (let i = 0; i < n.nodeCount; i++) if (isLeaf(n, i)) leaves++;
    if (Number.isNaN(this.cachedSah)) this.cachedSah = sahCost(n);
    const wideBytes = this.wide ? this.wide.buffer.byteLength : 0;
    const triangleBytes = this.triangleData ? this.triangleData.byteLength : 0;
    return {
      bytes: n.buffer.byteLength + n.triangles.byteLength + this.leafIndices.byteLength + this.stack.byteLength + wideBytes + triangleBytes,
      /** Of `bytes`: the 4-wide nodes (width 4), and the precomputed triangles (triangles 'precomputed'). */
      wideNodeBytes: wideBytes,
      wideNodes: this.wide ? this.wide.nodeCount : 0,
      precomputedTriangleBytes: triangleBytes,
      nodes: n.nodeCount,
      leaves,
      maxDepth: this.depth,
      sahCost: this.cachedSah,
      triangles: n.triangles.length,
    };
  }
}

/** Builds a BVH over `mesh` (see the options above); `trace` records the build steps. */
export function buildBvh(mesh: TriangleMesh, options?: BvhOptions | null, trace?: Tracer<BvhBuildEvent>): BVH {
  return new BVH(mesh, options, trace);
}

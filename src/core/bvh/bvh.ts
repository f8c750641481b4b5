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
 * Options (defaults in brackets):
 *   builder   'median' | 'binned' | 'sweep' | 'lbvh'   ['binned']
 *   bins      2..256, for 'binned'                     [16]
 *   leafSize  1..16, at most this many triangles a leaf [4]
 *   precision 'float32' | 'float64' node bounds         ['float32']
 *   traversal 'stack' | 'skip'                          ['stack']
 */
import type { Hit, Ray, RayAccelerator, StructureStats, TriangleMesh } from '../types';
import type { Tracer } from '../trace';
import { validateMesh } from '../geometry/validate';
import { buildNodes, meshBoxes, resolveBuildOptions, type BvhBuildEvent, type BvhBuildOptions } from './build';
import { maxDepthOf, sahCost, isLeaf, type BvhNodes } from './layout';
import { traverseStack } from './traverseStack';
import { traverseSkip } from './traverseSkip';

export type BvhTraversal = 'stack' | 'skip';

export interface BvhOptions extends BvhBuildOptions {
  traversal?: BvhTraversal;
}

/** What a traversal needs: the nodes, the vertices, and the leaf-ordered vertex indices. */
export interface BvhMeshData {
  nodes: BvhNodes;
  positions: Float32Array | Float64Array;
  /** Three vertex indices a triangle, in leaf order: triangle `nodes.triangles[i]` is leafIndices[3i..3i+2]. */
  leafIndices: Uint32Array;
  /** Scratch for the stack traversals: depth + 2 entries is enough (one pending far child a level). */
  stack: Uint32Array;
}

export class BVH implements RayAccelerator, BvhMeshData {
  readonly nodes: BvhNodes;
  readonly positions: Float32Array | Float64Array;
  readonly leafIndices: Uint32Array;
  readonly stack: Uint32Array;
  readonly traversal: BvhTraversal;
  readonly options: Required<BvhOptions>;
  private readonly depth: number;
  private cachedSah = NaN;

  constructor(mesh: TriangleMesh, options: BvhOptions = {}, trace?: Tracer<BvhBuildEvent>) {
    validateMesh(mesh);
    const traversal = options?.traversal ?? 'stack';
    if (traversal !== 'stack' && traversal !== 'skip') {
      throw new RangeError(`options.traversal must be 'stack' or 'skip', got ${JSON.stringify(traversal)}`);
    }
    const resolved = resolveBuildOptions(options);
    this.options = { ...resolved, traversal };
    this.traversal = traversal;
    // The boxes live in the builder's reused scratch memory: the build permutes them and is done with them.
    this.nodes = buildNodes(meshBoxes(mesh, resolved.precision, true), resolved, trace);
    this.positions = mesh.positions;
    const tris = this.nodes.triangles, ix = mesh.indices;
    this.leafIndices = new Uint32Array(tris.length * 3);
    for (let i = 0; i < tris.length; i++) {
      const t = 3 * tris[i];
      this.leafIndices[3 * i] = ix[t]; this.leafIndices[3 * i + 1] = ix[t + 1]; this.leafIndices[3 * i + 2] = ix[t + 2];
    }
    this.depth = maxDepthOf(this.nodes);
    this.stack = new Uint32Array(this.depth + 2);
  }

  /** The nearest hit; with `out`, written into it (no allocation a ray) and returned. */
  intersect(ray: Ray, out?: Hit): Hit | null {
    return this.traversal === 'stack' ? traverseStack(this, ray, false, undefined, undefined, out) : traverseSkip(this, ray, false, undefined, undefined, out);
  }

  occluded(ray: Ray): boolean {
    const out = this.shadowHit;
    return (this.traversal === 'stack' ? traverseStack(this, ray, true, undefined, undefined, out) : traverseSkip(this, ray, true, undefined, undefined, out)) !== null;
  }

  /** Scratch for occluded(): a shadow ray needs only whether, not where. */
  private readonly shadowHit: Hit = { t: 0, triangle: -1, u: 0, v: 0 };

  stats(): StructureStats {
    const n = this.nodes;
    let leaves = 0;
    for (let i = 0; i < n.nodeCount; i++) if (isLeaf(n, i)) leaves++;
    if (Number.isNaN(this.cachedSah)) this.cachedSah = sahCost(n);
    return {
      bytes: n.buffer.byteLength + n.triangles.byteLength + this.leafIndices.byteLength + this.stack.byteLength,
      nodes: n.nodeCount,
      leaves,
      maxDepth: this.depth,
      sahCost: this.cachedSah,
      triangles: n.triangles.length,
    };
  }
}

/** Builds a BVH over `mesh` (see the options above); `trace` records the build steps. */
export function buildBvh(mesh: TriangleMesh, options: BvhOptions = {}, trace?: Tracer<BvhBuildEvent>): BVH {
  return new BVH(mesh, options, trace);
}

/**
 * The BVH over a triangle mesh, as a RayAccelerator (registered as
 * `accelerators.bvh`). It owns the node arrays (layout.ts), the leaf order of
 * the triangles and a copy of their vertices in that order (nine numbers a
 * triangle, so a leaf reads its triangles from one contiguous run of memory
 * instead of an index and three scattered vertices), and a traversal stack
 * sized to the tree's depth, so a query allocates nothing per ray or per node.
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

/** What a traversal needs: the nodes and the triangles' vertices in leaf order. */
export interface BvhMeshData {
  nodes: BvhNodes;
  /**
   * Nine numbers a triangle (x, y, z of its three vertices), in leaf order:
   * triangle `nodes.triangles[i]` is leafVertices[9i .. 9i + 8]. The same
   * number type as the mesh's positions.
   */
  leafVertices: Float32Array | Float64Array;
  /** Scratch for the stack traversals: depth + 2 entries is enough (one pending far child a level). */
  stack: Uint32Array;
}

export class BVH implements RayAccelerator, BvhMeshData {
  readonly nodes: BvhNodes;
  readonly leafVertices: Float32Array | Float64Array;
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
    this.nodes = buildNodes(meshBoxes(mesh, resolved.precision), resolved, trace);
    this.leafVertices = leafOrderVertices(mesh, this.nodes.triangles);
    this.depth = maxDepthOf(this.nodes);
    this.stack = new Uint32Array(this.depth + 2);
  }

  /** The nearest hit; with `out`, written into it (no allocation a ray) and returned. */
  intersect(ray: Ray, out?: Hit): Hit | null {
    return this.traversal === 'stack' ? traverseStack(this, ray, false, undefined, undefined, out) : traverseSkip(this, ray, false, undefined, undefined, out);
  }

  occluded(ray: Ray): boolean {
    return (this.traversal === 'stack' ? traverseStack(this, ray, true) : traverseSkip(this, ray, true)) !== null;
  }

  stats(): StructureStats {
    const n = this.nodes;
    let leaves = 0;
    for (let i = 0; i < n.nodeCount; i++) if (isLeaf(n, i)) leaves++;
    if (Number.isNaN(this.cachedSah)) this.cachedSah = sahCost(n);
    return {
      bytes: n.buffer.byteLength + n.triangles.byteLength + this.leafVertices.byteLength + this.stack.byteLength,
      nodes: n.nodeCount,
      leaves,
      maxDepth: this.depth,
      sahCost: this.cachedSah,
      triangles: n.triangles.length,
    };
  }
}

/** The vertices of each triangle in leaf order, nine numbers a triangle, in the positions' number type. */
export function leafOrderVertices(mesh: TriangleMesh, triangles: Uint32Array): Float32Array | Float64Array {
  const { positions: p, indices: ix } = mesh;
  const out = p instanceof Float32Array ? new Float32Array(9 * triangles.length) : new Float64Array(9 * triangles.length);
  for (let i = 0, o = 0; i < triangles.length; i++) {
    const t = 3 * triangles[i];
    for (let v = 0; v < 3; v++, o += 3) {
      const k = 3 * ix[t + v];
      out[o] = p[k]; out[o + 1] = p[k + 1]; out[o + 2] = p[k + 2];
    }
  }
  return out;
}

/** Builds a BVH over `mesh` (see the options above); `trace` records the build steps. */
export function buildBvh(mesh: TriangleMesh, options: BvhOptions = {}, trace?: Tracer<BvhBuildEvent>): BVH {
  return new BVH(mesh, options, trace);
}

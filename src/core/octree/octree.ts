/**
 * The octree as a ray accelerator (registered as `accelerators.octree`):
 * centre-split build (build.ts), parametric traversal (traverse.ts).
 */
import type { Hit, QueryCounters, Ray, RayAccelerator, StructureStats, TriangleMesh } from '../types';
import type { Tracer } from '../trace';
import { buildOctree, octreeStats, type OctreeData, type OctreeOptions } from './build';
import { createOctreeQuery, traverseOctree, type OctreeQuery, type OctreeTraversalEvent } from './traverse';
import { triangleTestOf } from '../geometry/triangle';

export class Octree implements RayAccelerator {
  readonly data: OctreeData;
  readonly mesh: TriangleMesh;
  /** Milliseconds the build took (for the panels; tests compare counters, never this). */
  readonly buildMs: number;
  private readonly query: OctreeQuery;

  /** Options are checked against OCTREE_SCHEMA (schema.ts): unknown keys, wrong types and values out of range throw. */
  constructor(mesh: TriangleMesh, options?: OctreeOptions | Record<string, unknown> | null) {
    const started = performance.now();
    this.data = buildOctree(mesh, options);
    this.buildMs = performance.now() - started;
    this.mesh = mesh;
    this.query = createOctreeQuery(this.data, triangleTestOf((options as { triangleTest?: unknown } | null | undefined)?.triangleTest));
  }

  /** The nearest hit; with `out`, written into it (no allocation a ray) and returned. */
  intersect(ray: Ray, out?: Hit): Hit | null {
    return traverseOctree(this.data, this.mesh, ray, this.query, false, undefined, out);
  }

  occluded(ray: Ray): boolean {
    return traverseOctree(this.data, this.mesh, ray, this.query, true, undefined, this.shadowHit) !== null;
  }

  /** The nearest hit (anyHit: the first found) with every step of the walk reported to `trace`: for the lab. */
  intersectTraced(ray: Ray, trace: Tracer<OctreeTraversalEvent>, anyHit = false): Hit | null {
    return traverseOctree(this.data, this.mesh, ray, this.query, anyHit, trace);
  }

  /** Scratch for occluded(): a shadow ray needs only whether, not where. */
  private readonly shadowHit: Hit = { t: 0, triangle: -1, u: 0, v: 0 };

  /** Since the build or resetCounters(): nodes entered, one box a ray (the root's), triangles tested (mailbox skips not counted). */
  counters(): QueryCounters {
    return { ...this.query.counters };
  }

  resetCounters(): void {
    const c = this.query.counters;
    c.nodesVisited = 0; c.boxesTested = 0; c.trianglesTested = 0;
  }

  stats(): StructureStats {
    return { ...octreeStats(this.data), mailboxBytes: this.query.mailbox.byteLength };
  }
}

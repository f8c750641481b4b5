/**
 * The shared vocabulary of the core: vectors, rays, hits, meshes and the
 * interface every ray accelerator implements. Plain data only, so events and
 * results can be copied, compared in tests and sent to a Web Worker.
 */

export type Vec3 = [number, number, number];
export type Vec2 = [number, number];

/** An axis-aligned box. In 2D scenes the z components are 0. */
export interface AABB {
  min: Vec3;
  max: Vec3;
}

/** An indexed triangle mesh: three indices a triangle into `positions` (xyz triples). */
export interface TriangleMesh {
  positions: Float32Array | Float64Array;
  indices: Uint32Array;
}

/** A ray `origin + t * direction`, valid for `tMin <= t <= tMax` (defaults 0 and Infinity). */
export interface Ray {
  origin: Vec3;
  direction: Vec3;
  tMin?: number;
  tMax?: number;
}

/** The nearest hit: point = (1-u-v)*p0 + u*p1 + v*p2 of triangle `triangle`. */
export interface Hit {
  t: number;
  triangle: number;
  u: number;
  v: number;
}

/** What every structure reports for the panels and the benchmarks. `bytes` counts the structure's own arrays. */
export interface StructureStats {
  bytes: number;
  nodes: number;
  leaves: number;
  maxDepth: number;
  [k: string]: number;
}

/**
 * The work the queries of one structure have done, counted alike in all of
 * them: nodesVisited (a tree node entered, or a grid cell stepped into),
 * boxesTested (a slab test against a node or cell box; a grid counts its one
 * box a ray), trianglesTested (ray/triangle tests run, a mailbox skip not
 * counted). Counters are for teaching and the lab: tests compare them, never
 * milliseconds.
 */
export interface QueryCounters {
  nodesVisited: number;
  boxesTested: number;
  trianglesTested: number;
}

/** A structure that answers ray queries over a triangle mesh. Triangles are two-sided. */
export interface RayAccelerator {
  /**
   * The nearest hit with tMin <= t <= tMax, or null. At equal t the lower
   * triangle index wins, in every structure. With `out`, the hit is written
   * into it (no allocation a ray) and `out` is returned.
   */
  intersect(ray: Ray, out?: Hit): Hit | null;
  /** Whether any triangle is hit with tMin <= t <= tMax (shadow rays: stops at the first). */
  occluded(ray: Ray): boolean;
  stats(): StructureStats;
  /** The work of every query since the build or the last resetCounters(). */
  counters(): QueryCounters;
  resetCounters(): void;
}

export type AcceleratorFactory = (mesh: TriangleMesh, options?: Record<string, unknown>) => RayAccelerator;

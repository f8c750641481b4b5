/**
 * The kd-tree as a RayAccelerator over a triangle mesh (registered as
 * accelerators.kdtree), and as a 2D scene of boxes or segments in the plane
 * z = 0. Both use the same build and the same traversal; only the leaf test
 * differs.
 */
import type { Hit, QueryCounters, Ray, RayAccelerator, StructureStats, TriangleMesh } from '../types';
import type { Tracer } from '../trace';
import { emptyPreparedRay, prepareRay, slabEntry, type PreparedRay } from '../geometry/ray';
import { triangleTestOf, type TriangleHit } from '../geometry/triangle';
import type { Box2, Segment2 } from '../scenes/scenes2d';
import type { KdTree } from './layout';
import { boxPrimitives2, meshPrimitives, segmentPrimitives2, type KdPrimitives } from './primitives';
import type { KdBuildOptions } from './options';
import type { KdBuildEvent } from './builder';
import { buildKdTree } from './build';
import { resolveOptions } from '../options';
import { KDTREE_SCHEMA } from './schema';
import { FLOAT32_EXPONENT_LIMIT, largestMagnitude, requireRawRange } from '../geometry/range';
import { KdTraversalScratch, emptyKdHit, traverseKd, type KdLeafTest, type KdTraversalEvent } from './traverse';

export class KdTreeAccelerator implements RayAccelerator {
  readonly tree: KdTree;
  readonly mesh: TriangleMesh;
  readonly scratch: KdTraversalScratch;
  private readonly prepared: PreparedRay = emptyPreparedRay();
  private readonly result = emptyKdHit();
  private readonly test: KdLeafTest;

  constructor(mesh: TriangleMesh, options?: KdBuildOptions | Record<string, unknown> | null, trace?: Tracer<KdBuildEvent>) {
    const prims = meshPrimitives(mesh);
    // float32 planes of a scene below 2^-90 or above 2^90 would lose their bits (or round to zero).
    if (((options as { precision?: unknown } | null | undefined)?.precision ?? 'float32') === 'float32') {
      requireRawRange(largestMagnitude(mesh.positions), 'kdtree', FLOAT32_EXPONENT_LIMIT, "float32 split planes (or use precision: 'float64')");
    }
    this.mesh = mesh;
    this.tree = buildKdTree(prims, options, trace);
    this.scratch = new KdTraversalScratch(this.tree);
    const { positions, indices } = mesh;
    const triangle = triangleTestOf((options as { triangleTest?: unknown } | null | undefined)?.triangleTest);
    this.test = (prim, r, tMin, tMax, out) => triangle(r, positions, indices, prim, tMin, tMax, out);
  }

  /** The nearest hit (ties at equal t: the lower triangle index); with `out`, written into it and returned. */
  intersect(ray: Ray, out?: Hit): Hit | null {
    return this.intersectTraced(ray, undefined, out);
  }

  /** intersect() with the walk's steps reported to `trace` (the traversal view). */
  intersectTraced(ray: Ray, trace: Tracer<KdTraversalEvent> | undefined, out?: Hit): Hit | null {
    const r = prepareRay(ray, this.prepared);
    if (!traverseKd(this.tree, r, this.test, false, this.result, this.scratch, trace)) return null;
    const hit = out ?? { t: 0, triangle: 0, u: 0, v: 0 };
    hit.t = this.result.t; hit.triangle = this.result.prim; hit.u = this.result.u; hit.v = this.result.v;
    return hit;
  }

  occluded(ray: Ray, trace?: Tracer<KdTraversalEvent>): boolean {
    const r = prepareRay(ray, this.prepared);
    return traverseKd(this.tree, r, this.test, true, this.result, this.scratch, trace);
  }

  stats(): StructureStats {
    return this.tree.stats();
  }

  /** The work of every query since the build or resetCounters(): the scratch counts it. */
  counters(): QueryCounters {
    const s = this.scratch;
    return { nodesVisited: s.nodesVisited, boxesTested: s.boxesTested, trianglesTested: s.trianglesTested };
  }

  resetCounters(): void {
    this.scratch.resetCounters();
  }
}

/** A 2D hit: the ray parameter and the index of the box or segment. */
export interface KdHit2 {
  t: number;
  index: number;
}

/**
 * A 2D scene (boxes or segments in z = 0) in a kd-tree built with dims = 2.
 * Rays must lie in the plane: origin z = 0 and direction z = 0.
 */
export class KdScene2 {
  readonly tree: KdTree;
  readonly kind: 'boxes' | 'segments';
  readonly primitives: KdPrimitives;
  readonly scratch: KdTraversalScratch;
  private readonly prepared: PreparedRay = emptyPreparedRay();
  private readonly result = emptyKdHit();
  private readonly test: KdLeafTest;

  constructor(scene: { boxes: Box2[] } | { segments: Segment2[] }, options?: KdBuildOptions | null, trace?: Tracer<KdBuildEvent>) {
    // Checked before the spread below, which would turn 5 or 'x' into {} without a word.
    resolveOptions('kdtree', KDTREE_SCHEMA, options);
    if ('boxes' in scene) {
      this.kind = 'boxes';
      this.primitives = boxPrimitives2(scene.boxes);
      const b = this.primitives.bounds;
      this.test = (prim, r, tMin, tMax, out) => boxHit(r, b, prim, tMin, tMax, out);
    } else {
      this.kind = 'segments';
      this.primitives = segmentPrimitives2(scene.segments);
      const s = scene.segments;
      this.test = (prim, r, tMin, tMax, out) => segmentHit(r, s[prim], tMin, tMax, out);
    }
    this.tree = buildKdTree(this.primitives, { dims: 2, ...options }, trace);
    this.scratch = new KdTraversalScratch(this.tree);
  }

  intersect(ray: Ray, trace?: Tracer<KdTraversalEvent>): KdHit2 | null {
    const r = prepare2(ray, this.prepared);
    if (!traverseKd(this.tree, r, this.test, false, this.result, this.scratch, trace)) return null;
    return { t: this.result.t, index: this.result.prim };
  }

  occluded(ray: Ray, trace?: Tracer<KdTraversalEvent>): boolean {
    return traverseKd(this.tree, prepare2(ray, this.prepared), this.test, true, this.result, this.scratch, trace);
  }

  /** The brute-force answer (every primitive tested): the oracle for tests. */
  intersectBrute(ray: Ray): KdHit2 | null {
    const r = prepare2(ray, emptyPreparedRay());
    const hit: TriangleHit = { t: Infinity, u: 0, v: 0 };
    let best: KdHit2 | null = null;
    for (let i = 0; i < this.primitives.count; i++) {
      if (this.test(i, r, r.tMin, best ? best.t : r.tMax, hit) && (best === null || hit.t < best.t)) best = { t: hit.t, index: i };
    }
    return best;
  }

  stats(): StructureStats {
    return this.tree.stats();
  }
}

function prepare2(ray: Ray, out: PreparedRay): PreparedRay {
  const r = prepareRay(ray, out);
  if (r.oz !== 0 || r.dz !== 0) throw new RangeError('ray must lie in the plane z = 0 for a 2D scene (origin[2] = 0, direction[2] = 0)');
  return r;
}

/** A 2D box hit: the entry t of the slab test (tMin when the origin is inside). */
function boxHit(r: PreparedRay, b: Float64Array, i: number, tMin: number, tMax: number, out: TriangleHit): boolean {
  const t = slabEntry(r, b[6 * i], b[6 * i + 1], -1, b[6 * i + 3], b[6 * i + 4], 1, tMin, tMax);
  if (t === Infinity) return false;
  out.t = t; out.u = 0; out.v = 0;
  return true;
}

/**
 * Ray o + t d against segment a + s (b - a), s in [0, 1]: two 2D cross
 * products (Cramer's rule). A ray parallel to the segment (cross product 0)
 * does not hit it, even when collinear: a segment has no area to hit.
 */
function segmentHit(r: PreparedRay, seg: Segment2, tMin: number, tMax: number, out: TriangleHit): boolean {
  const ex = seg.b[0] - seg.a[0], ey = seg.b[1] - seg.a[1];
  const denom = r.dx * ey - r.dy * ex;
  if (denom === 0) return false;
  const wx = seg.a[0] - r.ox, wy = seg.a[1] - r.oy;
  const t = (wx * ey - wy * ex) / denom;
  const s = (wx * r.dy - wy * r.dx) / denom;
  if (!(s >= 0 && s <= 1 && t >= tMin && t <= tMax)) return false;
  out.t = t; out.u = s; out.v = 0;
  return true;
}

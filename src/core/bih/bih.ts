/**
 * The BIH as a ray accelerator over a triangle mesh (accelerators.bih), and
 * its 2D twin over segments or boxes in z = 0 (splits on axes 0 and 1 only)
 * for the 2D views. Both build with build.ts and walk with traverse.ts; they
 * differ only in the primitive test at the leaves.
 */
import type { Box2, Segment2 } from '../scenes/scenes2d';
import type { Tracer } from '../trace';
import type { Hit, QueryCounters, Ray, RayAccelerator, TriangleMesh } from '../types';
import { resolveOptions } from '../options';
import { describe } from '../errors';
import { validateMesh, validateRay } from '../geometry/validate';
import { emptyPreparedRay, prepareRay, slabEntry, type PreparedRay } from '../geometry/ray';
import { emptyTriangleHit, triangleTestOf, type TriangleTest } from '../geometry/triangle';
import { triangleBounds } from '../geometry/mesh';
import { buildBih, type BihBuildEvent, type BihBuildOptions } from './build';
import { BIH_SCHEMA } from './schema';
import { BihStack, traverseBih, type BihHit, type BihItemTest, type BihTraverseEvent } from './traverse';
import type { BihStats, BihTree } from './tree';

/** Options of the registry entry (declared in schema.ts; defaults: leaves of 2, depth 64, empty-space ratio 0.25). */
export type BihOptions = Omit<BihBuildOptions, 'axes'>;

export class Bih implements RayAccelerator {
  readonly tree: BihTree;
  private readonly mesh: TriangleMesh;
  private readonly stack: BihStack;
  private readonly ray: PreparedRay = emptyPreparedRay();
  private readonly triangleHit = emptyTriangleHit();
  private readonly hit: BihHit = { item: -1, t: Infinity };
  private readonly test: BihItemTest;
  /** The ray/triangle test (options.triangleTest). */
  private readonly triangle: TriangleTest;

  constructor(mesh: TriangleMesh, options?: BihOptions | null, buildTrace?: Tracer<BihBuildEvent>) {
    validateMesh(mesh);
    this.mesh = mesh;
    // Checked against the registry's schema (no `axes`: a mesh is split on all three).
    const resolved = resolveOptions('bih', BIH_SCHEMA, options);
    this.tree = buildBih(triangleBounds(mesh), { ...resolved, axes: 3 }, buildTrace);
    this.stack = new BihStack(this.tree.maxDepth);
    const { positions, indices } = mesh, r = this.ray, scratch = this.triangleHit;
    const triangle = this.triangle = triangleTestOf(resolved.triangleTest);
    this.test = (tri, tMin, tMax) => (triangle(r, positions, indices, tri, tMin, tMax, scratch) ? scratch.t : Infinity);
  }

  /** The nearest hit (ties at equal t: the lower triangle index); with `out`, written into it and returned. */
  intersect(ray: Ray, out?: Hit): Hit | null {
    return this.intersectTraced(ray, undefined, out);
  }

  /** intersect() with the walk's steps reported to `trace` (the traversal view). */
  intersectTraced(ray: Ray, trace: Tracer<BihTraverseEvent> | undefined, out?: Hit): Hit | null {
    prepareRay(ray, this.ray);
    if (!traverseBih(this.tree, this.ray, this.test, false, this.stack, this.hit, trace)) return null;
    // A later equal-t test may have overwritten the scratch: redo the winner for its u, v (same inputs, same result;
    // not counted in trianglesTested, since it repeats a test already counted).
    const { item, t } = this.hit;
    this.triangle(this.ray, this.mesh.positions, this.mesh.indices, item, t, t, this.triangleHit);
    const hit = out ?? { t: 0, triangle: 0, u: 0, v: 0 };
    hit.t = t; hit.triangle = item; hit.u = this.triangleHit.u; hit.v = this.triangleHit.v;
    return hit;
  }

  occluded(ray: Ray, trace?: Tracer<BihTraverseEvent>): boolean {
    prepareRay(ray, this.ray);
    return traverseBih(this.tree, this.ray, this.test, true, this.stack, this.hit, trace);
  }

  stats(): BihStats {
    const s = this.tree.stats();
    return { ...s, bytes: s.bytes + stackBytes(this.stack), triangles: this.mesh.indices.length / 3 };
  }

  /** The work of every query since the build or resetCounters() (the stack counts it). */
  counters(): QueryCounters {
    const s = this.stack;
    return { nodesVisited: s.nodesVisited, boxesTested: s.boxesTested, trianglesTested: s.trianglesTested };
  }

  resetCounters(): void {
    this.stack.nodesVisited = 0; this.stack.boxesTested = 0; this.stack.trianglesTested = 0;
  }
}

/** A 2D hit: the segment or box index and the ray parameter. */
export interface Hit2 {
  item: number;
  t: number;
}

/** The 2D BIH over segments or boxes in z = 0; rays must lie in z = 0 too. */
export class Bih2 {
  readonly tree: BihTree;
  readonly kind: 'segments' | 'boxes';
  private readonly coords: Float64Array;
  private readonly stack: BihStack;
  private readonly ray: PreparedRay = emptyPreparedRay();
  private readonly hit: BihHit = { item: -1, t: Infinity };
  private readonly test: BihItemTest;

  constructor(scene: { segments: Segment2[] } | { boxes: Box2[] }, options?: BihOptions | null, buildTrace?: Tracer<BihBuildEvent>) {
    const resolved = resolveOptions('bih', BIH_SCHEMA, options);
    const list: (Segment2 | Box2)[] | undefined = 'segments' in scene ? scene.segments : 'boxes' in scene ? scene.boxes : undefined;
    if (!Array.isArray(list)) throw new TypeError('scene must be { segments } or { boxes }');
    this.kind = 'segments' in scene ? 'segments' : 'boxes';
    // 4 numbers an item: ax, ay, bx, by (segment ends) or minX, minY, maxX, maxY (box).
    this.coords = new Float64Array(4 * list.length);
    const bounds = new Float64Array(6 * list.length);
    list.forEach((p, i) => {
      const [a, b] = this.kind === 'segments' ? [(p as Segment2).a, (p as Segment2).b] : [(p as Box2).min, (p as Box2).max];
      const values = [a?.[0], a?.[1], b?.[0], b?.[1]];
      values.forEach((v, k) => {
        if (typeof v !== 'number' || !Number.isFinite(v)) throw new RangeError(`${this.kind}[${i}] has a non-finite coordinate ${k} (${describe(v)})`);
      });
      if (this.kind === 'boxes' && (values[0] > values[2] || values[1] > values[3])) throw new RangeError(`boxes[${i}] has min greater than max`);
      this.coords.set(values as number[], 4 * i);
      bounds.set([Math.min(values[0], values[2]), Math.min(values[1], values[3]), 0, Math.max(values[0], values[2]), Math.max(values[1], values[3]), 0], 6 * i);
    });
    this.tree = buildBih(bounds, { ...resolved, axes: 2 }, buildTrace);
    this.stack = new BihStack(this.tree.maxDepth);
    const c = this.coords, r = this.ray;
    this.test = this.kind === 'segments'
      ? (i, tMin, tMax) => raySegment2(r, c[4 * i], c[4 * i + 1], c[4 * i + 2], c[4 * i + 3], tMin, tMax)
      : (i, tMin, tMax) => slabEntry(r, c[4 * i], c[4 * i + 1], 0, c[4 * i + 2], c[4 * i + 3], 0, tMin, tMax);
  }

  /** The nearest segment or box hit by a ray in z = 0 (origin and direction with z = 0), or null. */
  intersect(ray: Ray, trace?: Tracer<BihTraverseEvent>): Hit2 | null {
    validateRay(ray);
    if (ray.origin[2] !== 0 || ray.direction[2] !== 0) throw new RangeError('ray must lie in z = 0 for a 2D BIH (origin[2] and direction[2] must be 0)');
    prepareRay(ray, this.ray);
    return traverseBih(this.tree, this.ray, this.test, false, this.stack, this.hit, trace) ? { item: this.hit.item, t: this.hit.t } : null;
  }

  stats(): BihStats {
    const s = this.tree.stats();
    return { ...s, bytes: s.bytes + this.coords.byteLength + stackBytes(this.stack) };
  }
}

/**
 * The 2D ray against segment a-b (ends included): t in [tMin, tMax], or
 * Infinity. Which side of the ray's line each end lies on is decided from the
 * ends' own offsets (one rounding each), not from an interpolated segment
 * parameter, so a ray passing just beyond an end is not rounded onto it.
 * Parallel segments are missed (seen edge-on).
 */
export function raySegment2(r: PreparedRay, ax: number, ay: number, bx: number, by: number, tMin: number, tMax: number): number {
  const sideA = r.dx * (ay - r.oy) - r.dy * (ax - r.ox);
  const sideB = r.dx * (by - r.oy) - r.dy * (bx - r.ox);
  if ((sideA > 0 && sideB > 0) || (sideA < 0 && sideB < 0)) return Infinity;
  const ex = bx - ax, ey = by - ay;
  const denom = r.dx * ey - r.dy * ex;
  if (denom === 0) return Infinity;
  const t = ((ax - r.ox) * ey - (ay - r.oy) * ex) / denom;
  return t >= tMin && t <= tMax ? t : Infinity;
}

function stackBytes(stack: BihStack): number {
  return stack.node.byteLength + stack.tNear.byteLength + stack.tFar.byteLength + stack.ray.byteLength;
}

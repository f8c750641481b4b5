/**
 * Rays through a layout, with or without a cache: the casters bind a layout
 * to the triangles its leaves test, and `simulateRays` counts what a ray set
 * costs each cache level. The bench and the widgets use these; the numbers
 * the lesson quotes come from here.
 */
import type { Hit, Ray, TriangleMesh } from '../types';
import type { Tracer } from '../trace';
import { emptyPreparedRay, prepareRay, type PreparedRay } from '../geometry/ray';
import { intersectTriangle } from '../geometry/triangle';
import { emptyKdHit, type KdLeafTest } from '../kdtree/traverse';
import { rayAt, type RaySet } from '../scenes/rays';
import { CacheSimulator, type CacheLevelStats, type MemoryProbe } from './cache';
import { buildLayout, type LayoutName, type LayoutOptions, type LayoutSource, type TreeLayout } from './layout';
import { KdLayoutScratch, traverseKdLayout, type LayoutKdEvent } from './traverseKd';
import { BvhLayoutScratch, traverseBvhLayout, type BvhTriangles, type LayoutBvhEvent } from './traverseBvh';
import { describe } from '../errors';

/** Anything that casts rays through a layout, probed. */
export interface LayoutCaster {
  readonly layout: TreeLayout;
  intersect(ray: Ray, probe?: MemoryProbe, out?: Hit): Hit | null;
}

/** A kd-tree layout over a triangle mesh (the mesh the tree was built over). */
export class KdLayoutRays implements LayoutCaster {
  readonly scratch: KdLayoutScratch;
  private readonly prepared: PreparedRay = emptyPreparedRay();
  private readonly result = emptyKdHit();
  private readonly test: KdLeafTest;

  constructor(readonly layout: TreeLayout, mesh: TriangleMesh) {
    if (layout.kind !== 'kd') throw new TypeError(`KdLayoutRays needs a layout of a kd-tree, got one of a ${layout.kind} tree`);
    this.scratch = new KdLayoutScratch(layout);
    const { positions, indices } = mesh;
    this.test = (prim, r, tMin, tMax, out) => intersectTriangle(r, positions, indices, prim, tMin, tMax, out);
  }

  intersect(ray: Ray, probe?: MemoryProbe, out?: Hit, trace?: Tracer<LayoutKdEvent>): Hit | null {
    const r = prepareRay(ray, this.prepared);
    if (!traverseKdLayout(this.layout, r, this.test, false, this.result, this.scratch, probe, trace)) return null;
    const hit = out ?? { t: 0, triangle: 0, u: 0, v: 0 };
    hit.t = this.result.t; hit.triangle = this.result.prim; hit.u = this.result.u; hit.v = this.result.v;
    return hit;
  }
}

/** A BVH layout; the BVH itself supplies the vertices and its leaf-ordered vertex indices. */
export class BvhLayoutRays implements LayoutCaster {
  readonly scratch: BvhLayoutScratch;

  constructor(readonly layout: TreeLayout, private readonly triangles: BvhTriangles) {
    if (layout.kind !== 'bvh') throw new TypeError(`BvhLayoutRays needs a layout of a BVH, got one of a ${layout.kind} tree`);
    this.scratch = new BvhLayoutScratch(layout);
  }

  intersect(ray: Ray, probe?: MemoryProbe, out?: Hit, trace?: Tracer<LayoutBvhEvent>): Hit | null {
    return traverseBvhLayout(this.layout, this.triangles, ray, false, this.scratch, probe, trace, out);
  }
}

/** A caster for `source` laid out as `name`: a kd accelerator (tree and mesh) or a BVH (nodes, vertices, leaf indices). */
export function layoutCaster(source: { tree: LayoutSource & object; mesh: TriangleMesh } | ({ nodes: object } & BvhTriangles), name: LayoutName, options?: LayoutOptions): LayoutCaster {
  if ('mesh' in source && 'tree' in source) return new KdLayoutRays(buildLayout(source.tree, name, options), source.mesh);
  if ('nodes' in source && 'leafIndices' in source) return new BvhLayoutRays(buildLayout(source as LayoutSource, name, options), source);
  throw new TypeError(`source must be a KdTreeAccelerator (tree and mesh) or a BVH, got ${describe(source)}`);
}

/** What a ray set cost a layout. */
export interface LayoutRunStats {
  rays: number;
  hits: number;
  /** Reads the traversal reported (node fields and leaf data). */
  reads: number;
  bytesRead: number;
  levels: CacheLevelStats[];
  /** Misses per ray at each level, in the order of `levels`. */
  missesPerRay: number[];
}

/** A probe that counts the reads and passes them on to a cache. */
class CountingProbe implements MemoryProbe {
  reads = 0;
  bytes = 0;
  constructor(private readonly next: MemoryProbe) {}
  touch(address: number, bytes: number): void {
    this.reads++;
    this.bytes += bytes;
    this.next.touch(address, bytes);
  }
}

export interface SimulateOptions {
  /** Cast the rays once before counting, so the counts are those of a warm cache (the steady state of many frames). Default false. */
  warm?: boolean;
  /** Puts a probe between the traversal and the cache (e.g. withPlaneReads). */
  wrap?: (probe: MemoryProbe) => MemoryProbe;
}

/**
 * Casts every ray of `rays` through `caster`, one after another with the
 * cache kept between them (as rays of one frame), and counts the misses. The
 * cache is emptied first; with `warm`, the rays are cast once more before
 * the counted pass.
 */
export function simulateRays(caster: LayoutCaster, rays: RaySet, cache: CacheSimulator, options: SimulateOptions = {}): LayoutRunStats {
  cache.reset();
  const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
  const hit: Hit = { t: 0, triangle: -1, u: 0, v: 0 };
  const wrap = options.wrap ?? ((p: MemoryProbe) => p);
  if (options.warm) {
    const warming = wrap(cache);
    for (let i = 0; i < rays.count; i++) caster.intersect(rayAt(rays, i, ray), warming, hit);
    cache.clearCounts();
  }
  const counting = new CountingProbe(cache);
  const probe = wrap(counting);
  let hits = 0;
  for (let i = 0; i < rays.count; i++) {
    if (caster.intersect(rayAt(rays, i, ray), probe, hit)) hits++;
  }
  const levels = cache.stats();
  return { rays: rays.count, hits, reads: counting.reads, bytesRead: counting.bytes, levels, missesPerRay: levels.map((l) => l.misses / Math.max(1, rays.count)) };
}

/**
 * The 8-byte BSP node of the lecture's question, on the same tree and the
 * same walk: `struct BSPNode { int poly_index; int front_index; }` is as small
 * as the kd node, but its plane is a general plane (a, b, c, d: 16 bytes as
 * float32) kept in an array of planes at `poly_index`, so every inner node
 * entered costs a second read there. The planes are put in the nodes' own
 * order (the best case for the BSP: its plane reads are as local as its node
 * reads). Wraps a probe: each read of an inner node of `layout` adds the read
 * of its plane, in an array placed after the layout's data.
 */
export function withPlaneReads(layout: TreeLayout, planeBytes = 16): (probe: MemoryProbe) => MemoryProbe {
  const planeBase = layout.dataBase + 64 * Math.ceil(dataBytes(layout) / 64);
  return (probe) => ({
    touch(address: number, bytes: number): void {
      probe.touch(address, bytes);
      if (address < layout.spanBytes && !layout.memory.isLeaf(address)) {
        probe.touch(planeBase + planeBytes * Math.floor(address / layout.nodeBytes), planeBytes);
      }
    },
  });
}

/** Bytes of the leaf data after the nodes (kd: leaf table and references; bvh: leaf-ordered vertex indices). */
export function dataBytes(layout: TreeLayout): number {
  const s = layout.source;
  if (s.kind === 'kd') return s.tree.leafTable.byteLength + s.tree.primIndices.byteLength;
  if (s.kind === 'bvh') return s.nodes.triangles.length * 12;
  return 0;
}

/**
 * Properties of the layouts, over seeded random scenes, rays and key sets:
 * every layout of a kd-tree, a BVH and a search tree answers exactly as the
 * tree it came from (same hit, same t, same u and v, and the same nodes
 * visited in the same order); every order is a permutation that keeps its
 * promise (pairs side by side, the left child next, no treelet across a
 * line); the cache counts what an LRU cache must; and the BIGMIN/LITMAX range
 * search finds what a filter finds.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Ray, TriangleMesh } from '../../src/core/types';
import { prepareRay } from '../../src/core/geometry/ray';
import { intersectTriangle } from '../../src/core/geometry/triangle';
import { randomSoup } from '../../src/core/scenes/soup';
import { record } from '../../src/core/trace';
import { KdTreeAccelerator } from '../../src/core/kdtree/accelerator';
import { traverseKd, KdTraversalScratch, emptyKdHit, type KdLeafTest, type KdTraversalEvent } from '../../src/core/kdtree/traverse';
import type { KdStrategy } from '../../src/core/kdtree/options';
import { BVH } from '../../src/core/bvh/bvh';
import { traverseStack, type BvhStackEvent } from '../../src/core/bvh/traverseStack';
import type { BvhBuilder } from '../../src/core/bvh/build';
import {
  BvhLayoutRays, CacheSimulator, KdLayoutRays, LAYOUT_NAMES, SearchTree, buildLayout, searchLayout,
  type LayoutBstEvent, type LayoutBvhEvent, type LayoutKdEvent, type LayoutName, type TreeLayout,
} from '../../src/core/layout';
import { mortonDecode2, zRangeSearch, zRangeSearchSplit, zSortPoints, litmax, mortonEncode2 } from '../../src/core/zorder';

const opts = { seed: 15, numRuns: 25 };
const coord = fc.double({ min: -2, max: 2, noNaN: true, noDefaultInfinity: true });
const vec = fc.tuple(coord, coord, coord);
const direction = vec.filter(([x, y, z]) => Math.max(Math.abs(x), Math.abs(y), Math.abs(z)) >= 2 ** -200);
/** Rays from anywhere, sometimes along an axis (zero components), sometimes reaching behind the origin. */
const ray = fc.record({ origin: vec, direction, axis: fc.integer({ min: -1, max: 2 }), tMin: fc.constantFrom(0, 0, -1) })
  .map(({ origin, direction: d, axis, tMin }): Ray => ({
    origin, tMin,
    direction: axis < 0 ? d : ([0, 1, 2].map((k) => (k === axis ? (Math.abs(d[k]) >= 2 ** -200 ? d[k] : 1) : 0)) as [number, number, number]),
  }));
/** Random soups, sometimes with every triangle twice (exact ties at equal t: the lower index must win in every layout). */
const scene = fc.record({ count: fc.integer({ min: 1, max: 120 }), seed: fc.integer({ min: 0, max: 10_000 }), size: fc.constantFrom(0.05, 0.3, 1), duplicate: fc.boolean() })
  .map(({ count, seed, size, duplicate }): TriangleMesh => {
    const mesh = randomSoup(count, seed, size);
    if (!duplicate) return mesh;
    const indices = new Uint32Array(mesh.indices.length * 2);
    indices.set(mesh.indices); indices.set(mesh.indices, mesh.indices.length);
    return { positions: mesh.positions, indices };
  });
const layoutOptions = fc.record({ seed: fc.integer({ min: 0, max: 1000 }), heapSpread: fc.integer({ min: 1, max: 4 }), treeletBytes: fc.constantFrom(64, 128, 256) });

const steps = <E extends { step: string; node: number }>(events: E[], keep: (e: E) => boolean) => events.filter(keep).map((e) => `${e.step}:${e.node}`);

describe('every layout answers exactly as the tree it came from', () => {
  it('kd-tree (centre, median, SAH builds): same hit and the same nodes in the same order as traverseKd', () => {
    fc.assert(fc.property(scene, fc.constantFrom<KdStrategy>('centre', 'median', 'sah'), fc.array(ray, { minLength: 1, maxLength: 6 }), layoutOptions,
      (mesh, strategy, rays, options) => {
        const kd = new KdTreeAccelerator(mesh, { strategy });
        const test: KdLeafTest = (prim, r, tMin, tMax, out) => intersectTriangle(r, mesh.positions, mesh.indices, prim, tMin, tMax, out);
        const scratch = new KdTraversalScratch(kd.tree);
        for (const name of LAYOUT_NAMES) {
          const caster = new KdLayoutRays(buildLayout(kd.tree, name, options), mesh);
          for (const r of rays) {
            const out = emptyKdHit();
            const expected = record<KdTraversalEvent, boolean>((trace) => traverseKd(kd.tree, prepareRay(r), test, false, out, scratch, trace));
            const got = record<LayoutKdEvent, unknown>((trace) => caster.intersect(r, undefined, undefined, trace));
            const hit = got.result as { t: number; triangle: number; u: number; v: number } | null;
            expect(hit ? [hit.t, hit.triangle, hit.u, hit.v] : null, name).toEqual(expected.result ? [out.t, out.prim, out.u, out.v] : null);
            expect(steps(got.events, () => true), name).toEqual(steps(expected.events, () => true));
          }
        }
      }), opts);
  });

  it('BVH (every builder): same hit and the same boxes tested, pushed and popped as traverseStack', () => {
    fc.assert(fc.property(scene, fc.constantFrom<BvhBuilder>('median', 'binned', 'sweep', 'lbvh'), fc.integer({ min: 1, max: 8 }), fc.array(ray, { minLength: 1, maxLength: 6 }), layoutOptions,
      (mesh, builder, leafSize, rays, options) => {
        const bvh = new BVH(mesh, { builder, leafSize });
        for (const name of LAYOUT_NAMES) {
          const caster = new BvhLayoutRays(buildLayout(bvh, name, options), bvh);
          for (const r of rays) {
            const expected = record<BvhStackEvent, unknown>((trace) => traverseStack(bvh, r, false, trace));
            const got = record<LayoutBvhEvent, unknown>((trace) => caster.intersect(r, undefined, undefined, trace));
            expect(got.result, name).toEqual(expected.result);
            const walk = (e: { step: string }) => e.step === 'visit' || e.step === 'push' || e.step === 'pop';
            expect(steps(got.events, walk), name).toEqual(steps(expected.events as { step: string; node: number }[], walk));
          }
        }
      }), opts);
  });

  it('search tree: same answer as find() and the same root-to-leaf path in every layout', () => {
    fc.assert(fc.property(fc.uniqueArray(fc.integer({ min: -1000, max: 1000 }), { minLength: 1, maxLength: 300 }), fc.array(fc.integer({ min: -1100, max: 1100 }), { maxLength: 20 }), layoutOptions,
      (keys, queries, options) => {
        const tree = new SearchTree(keys);
        const path = (q: number) => {
          const out: number[] = [];
          let n = 0;
          for (;;) { out.push(n); if (tree.left[n] < 0) return out; n = q < tree.key[n] ? tree.left[n] : tree.right[n]; }
        };
        for (const name of LAYOUT_NAMES) {
          const layout = buildLayout(tree, name, options);
          for (const q of [...queries, ...keys.slice(0, 5)]) {
            const { result, events } = record<LayoutBstEvent, number>((trace) => searchLayout(layout, q, undefined, trace));
            expect(result, `${name} ${q}`).toBe(tree.find(q));
            expect(events.map((e) => e.node), `${name} ${q}`).toEqual(path(q));
          }
        }
      }), { ...opts, numRuns: 60 });
  });
});

/** Checks what each order promises, on any tree. */
function checkOrder(layout: TreeLayout): void {
  const { shape, slots, address, nodeBytes, name } = layout;
  const placed = [...slots].filter((n) => n >= 0).sort((a, b) => a - b);
  expect(placed, `${name}: every node exactly once`).toEqual([...Array(shape.nodeCount).keys()]);
  const slot = (n: number) => (address[n] - (layout.link === 'pointers' ? 8 : 0)) / nodeBytes;
  const pairs = ['sibling', 'breadth-first', 'veb', 'treelet'] as LayoutName[];
  for (let n = 0; n < shape.nodeCount; n++) {
    const l = shape.left[n], r = shape.right[n];
    if (l < 0) continue;
    if (pairs.includes(name)) {
      expect(slot(r), `${name}: right = left + 1 at ${n}`).toBe(slot(l) + 1);
      expect(slot(l) % 2, `${name}: pairs start at even slots`).toBe(0);
    }
    if (name === 'depth-first' || name === 'two-index') expect(slot(l), `${name}: left child next at ${n}`).toBe(slot(n) + 1);
    if (name === 'breadth-first') expect(slot(l), `${name}: children after their parent`).toBeGreaterThan(slot(n));
  }
  if (name === 'treelet' && nodeBytes * 2 <= 64) {
    // Treelets of one 64-byte line: a pair never straddles a line, and a line's pairs hang from one treelet root.
    for (let n = 0; n < shape.nodeCount; n++) {
      if (shape.left[n] < 0) continue;
      expect(Math.floor(address[shape.left[n]] / 64)).toBe(Math.floor((address[shape.right[n]] + nodeBytes - 1) / 64));
    }
  }
}

describe('orders keep their promises', () => {
  it('on kd-trees, BVHs and search trees of random shapes', () => {
    fc.assert(fc.property(scene, fc.uniqueArray(fc.integer({ min: 0, max: 5000 }), { minLength: 1, maxLength: 200 }), layoutOptions, (mesh, keys, options) => {
      const sources = [new KdTreeAccelerator(mesh, { strategy: 'median' }).tree, new BVH(mesh, { leafSize: 1 }), new SearchTree(keys)];
      for (const source of sources) for (const name of LAYOUT_NAMES) checkOrder(buildLayout(source, name, options));
    }), opts);
  });
});

describe('the cache simulator', () => {
  it('a fully associative LRU cache misses exactly on the first touch of each line when every line fits', () => {
    fc.assert(fc.property(fc.array(fc.integer({ min: 0, max: 4095 }), { minLength: 1, maxLength: 300 }), fc.constantFrom(1, 4, 16, 64), (addresses, line) => {
      const lines = 4096 / line;
      const cache = new CacheSimulator([{ sizeBytes: 4096, lineBytes: line, ways: lines }]);
      for (const a of addresses) cache.access(a);
      expect(cache.stats()[0].misses).toBe(new Set(addresses.map((a) => Math.floor(a / line))).size);
    }), opts);
  });

  it('LRU with k lines misses exactly when more than k other lines were used since the line\'s last use (fully associative)', () => {
    fc.assert(fc.property(fc.array(fc.integer({ min: 0, max: 15 }), { minLength: 1, maxLength: 200 }), fc.integer({ min: 1, max: 8 }), (lines, k) => {
      const cache = new CacheSimulator([{ sizeBytes: 16 * k, lineBytes: 16, ways: k }]);
      lines.forEach((line, i) => {
        const last = i === 0 ? -1 : lines.lastIndexOf(line, i - 1);
        const between = last < 0 ? Infinity : new Set(lines.slice(last + 1, i)).size;
        expect(cache.access(16 * line), `access ${i}`).toBe(between >= k ? 1 : 0);
      });
    }), opts);
  });

  it('L2 is asked exactly for the lines L1 missed', () => {
    fc.assert(fc.property(fc.array(fc.integer({ min: 0, max: 1 << 16 }), { minLength: 1, maxLength: 400 }), (addresses) => {
      const cache = new CacheSimulator([{ sizeBytes: 256, lineBytes: 64, ways: 2 }, { sizeBytes: 1024, lineBytes: 64, ways: 4 }]);
      for (const a of addresses) cache.access(a, 8);
      const [l1, l2] = cache.stats();
      expect(l2.accesses).toBe(l1.misses);
      expect(l2.misses).toBeLessThanOrEqual(l1.misses);
    }), opts);
  });
});

describe('range search with BIGMIN and LITMAX', () => {
  const point = fc.tuple(fc.integer({ min: 0, max: 63 }), fc.integer({ min: 0, max: 63 }));
  it('the divide-and-conquer search, the BIGMIN scan and a filter find the same points', () => {
    fc.assert(fc.property(fc.array(point, { minLength: 1, maxLength: 300 }), point, point, (points, [ax, ay], [bx, by]) => {
      const [x0, x1] = ax <= bx ? [ax, bx] : [bx, ax], [y0, y1] = ay <= by ? [ay, by] : [by, ay];
      const sorted = zSortPoints(points);
      const filter = [...sorted.codes.keys()].filter((i) => {
        const [x, y] = mortonDecode2(sorted.codes[i]);
        return x >= x0 && x <= x1 && y >= y0 && y <= y1;
      });
      expect(zRangeSearchSplit(sorted, x0, y0, x1, y1)).toEqual(filter);
      expect(zRangeSearch(sorted, x0, y0, x1, y1)).toEqual(filter);
    }), { ...opts, numRuns: 300 });
  });

  it('LITMAX is the largest code below z inside the box', () => {
    fc.assert(fc.property(point, point, fc.integer({ min: 0, max: 4095 }), ([ax, ay], [bx, by], zz) => {
      const [x0, x1] = ax <= bx ? [ax, bx] : [bx, ax], [y0, y1] = ay <= by ? [ay, by] : [by, ay];
      const zMin = mortonEncode2(x0, y0), zMax = mortonEncode2(x1, y1);
      if (zMax - zMin < 2) return;
      const z = zMin + 1 + (zz % (zMax - zMin));
      const [x, y] = mortonDecode2(z);
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1) return;
      let expected = z - 1;
      for (; ; expected--) {
        const [px, py] = mortonDecode2(expected);
        if (px >= x0 && px <= x1 && py >= y0 && py <= y1) break;
      }
      expect(litmax(z, zMin, zMax)).toBe(expected);
    }), { ...opts, numRuns: 500 });
  });
});

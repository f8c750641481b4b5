import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Ray, TriangleMesh, Vec3 } from '../../src/core/types';
import { accelerators } from '../../src/core/accelerators';
import { Bih2, raySegment2 } from '../../src/core/bih/bih';
import { prepareRay, slabEntry } from '../../src/core/geometry/ray';

// Coarse-grid coordinates make shared edges, axis-aligned and coplanar triangles, and rays along clip planes common.
const coord = fc.oneof(fc.integer({ min: -4, max: 4 }).map((i) => i / 4), fc.double({ min: -1, max: 1, noNaN: true }));
const vec = fc.tuple(coord, coord, coord).map((v): Vec3 => v);
// Subnormal direction components are left to the 2D property and the extremes: with them 1 / d overflows inside the shared
// triangle test, and brute force itself reports hits at t = Infinity.
const dirCoord = coord.map((x) => (Math.abs(x) < 1e-200 ? 0 : x));
const direction = fc.tuple(
  fc.oneof(fc.constant(0), fc.constant(-0), dirCoord), fc.oneof(fc.constant(0), dirCoord), fc.oneof(fc.constant(0), dirCoord),
).filter(([x, y, z]) => x !== 0 || y !== 0 || z !== 0).map((v): Vec3 => v);
const mesh = fc.array(fc.tuple(vec, vec, vec), { minLength: 1, maxLength: 60 }).map((tris): TriangleMesh => ({
  positions: Float64Array.from(tris.flat(2)),
  indices: Uint32Array.from(tris.flatMap((_, t) => [3 * t, 3 * t + 1, 3 * t + 2])),
}));
const ray = fc.record({
  origin: fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), coord, coord).map((v): Vec3 => v),
  direction,
  tMin: fc.oneof(fc.constant(0), fc.double({ min: 0, max: 1, noNaN: true })),
  tMax: fc.oneof(fc.constant(Infinity), fc.double({ min: 1, max: 10, noNaN: true })),
});
const options = fc.record({
  maxLeafSize: fc.integer({ min: 1, max: 8 }),
  emptySpaceRatio: fc.oneof(fc.constant(0.25), fc.constant(Infinity), fc.double({ min: 0, max: 1, noNaN: true })),
});

describe('BIH against brute force (seeded fast-check)', () => {
  it('accelerators.bih: the same nearest hit (t, triangle, u, v) and the same occlusion answer', () => {
    fc.assert(fc.property(mesh, fc.array(ray, { minLength: 1, maxLength: 20 }), options, (m, rays, opts) => {
      // Both through the registry: it rescales a ray whose direction is outside 2^±200 alike for both.
      const bih = accelerators.bih(m, opts), brute = accelerators.brute(m);
      for (const r of rays as Ray[]) {
        expect(bih.intersect(r)).toEqual(brute.intersect(r));
        expect(bih.occluded(r)).toBe(brute.occluded(r));
      }
    }), { seed: 42, numRuns: 300 });
  });

  it('2D (segments and boxes in z = 0): the same nearest hit as testing every item', () => {
    // Magnitudes below 1e-6 are flushed to 0 here: near 0, rounding in the oracle's segment test (an end at x = -1e-100 is lost in b - a)
    // reports hits that the exact float64 boxes (rightly) exclude. Subnormal directions have their own extremes test.
    const c2 = coord.map((x) => (Math.abs(x) < 1e-6 ? 0 : x));
    const p2 = fc.tuple(c2, c2);
    const segments = fc.array(fc.record({ a: p2, b: p2 }), { minLength: 1, maxLength: 40 });
    const ray2 = fc.record({
      origin: fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }).map((x) => (Math.abs(x) < 1e-6 ? 0 : x)), c2).map(([x, y]): Vec3 => [x, y, 0]),
      direction: fc.tuple(fc.oneof(fc.constant(0), c2), fc.oneof(fc.constant(0), c2)).filter(([x, y]) => x !== 0 || y !== 0).map(([x, y]): Vec3 => [x, y, 0]),
    });
    fc.assert(fc.property(segments, fc.array(ray2, { minLength: 1, maxLength: 20 }), options, (segs, rays, opts) => {
      const bihS = new Bih2({ segments: segs }, opts);
      const boxes = segs.map((s) => ({ min: [Math.min(s.a[0], s.b[0]), Math.min(s.a[1], s.b[1])] as [number, number], max: [Math.max(s.a[0], s.b[0]), Math.max(s.a[1], s.b[1])] as [number, number] }));
      const bihB = new Bih2({ boxes }, opts);
      for (const r of rays) {
        const pr = prepareRay(r);
        let bestS: { item: number; t: number } | null = null, bestB: { item: number; t: number } | null = null;
        segs.forEach((s, i) => {
          const t = raySegment2(pr, s.a[0], s.a[1], s.b[0], s.b[1], 0, Infinity);
          if (t < Infinity && (bestS === null || t < bestS.t)) bestS = { item: i, t };
        });
        boxes.forEach((b, i) => {
          const t = slabEntry(pr, b.min[0], b.min[1], 0, b.max[0], b.max[1], 0, 0, Infinity);
          if (t < Infinity && (bestB === null || t < bestB.t)) bestB = { item: i, t };
        });
        expect(bihS.intersect(r)).toEqual(bestS);
        expect(bihB.intersect(r)).toEqual(bestB);
      }
    }), { seed: 42, numRuns: 300 });
  });
});

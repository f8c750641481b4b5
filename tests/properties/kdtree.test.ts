/**
 * The kd-tree against brute force: first hit, any hit, k nearest and radius
 * search, for every build strategy and both split precisions, on random
 * scenes and on adversarial ones (coordinates on a coarse grid, so triangles
 * lie in split planes, share vertices, repeat, and rays run along planes).
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { BruteForce } from '../../src/core/brute/brute';
import { bruteKNearest, bruteRadius } from '../../src/core/brute/points';
import { KD_STRATEGIES, KdTreeAccelerator, buildKdPointTree, kNearest, radiusSearch } from '../../src/core/kdtree';
import type { Ray, TriangleMesh, Vec3 } from '../../src/core/types';

const PRECISIONS = ['float32', 'float64'] as const;

/** A coordinate: on a grid of quarters (adversarial: ties, planar triangles, rays in planes) or anywhere. */
// Tiny coordinates (below 1e-6) become 0: at 1e-323 the triangle test's t rounds to -0 for a hit 4e-323 behind the origin,
// which the oracle reports and the kd root clip (rightly) does not; that is rounding, not a tree bug.
const coord = fc.oneof(fc.integer({ min: -4, max: 4 }).map((k) => k / 4),
  fc.double({ min: -1, max: 1, noNaN: true }).map((x) => (Math.abs(x) < 1e-6 ? 0 : x)));
const grid = fc.integer({ min: -4, max: 4 }).map((k) => k / 4);
const vec3 = (c: fc.Arbitrary<number>) => fc.tuple(c, c, c);
const triangle = fc.oneof(vec3(coord), vec3(grid)).chain(() => fc.array(fc.oneof(coord, grid), { minLength: 9, maxLength: 9 }));
const mesh = fc.array(triangle, { minLength: 1, maxLength: 40 }).chain((tris) =>
  // Repeat a few triangles exactly (duplicates are adversarial for the splitters).
  fc.integer({ min: 0, max: 3 }).map((copies) => {
    const all = [...tris, ...Array.from({ length: copies }, () => tris[0])];
    return { positions: new Float64Array(all.flat()), indices: new Uint32Array(all.flatMap((_, t) => [3 * t, 3 * t + 1, 3 * t + 2])) } as TriangleMesh;
  }));
// Direction components are 0 or at least 1e-9 in size: 1 / 5e-324 overflows to Infinity, which every slab test
// reads as a zero component while the triangle test does not; such rays are outside what either promises.
const component = fc.oneof(fc.constant(0), coord.filter((x) => x === 0 || Math.abs(x) >= 1e-9));
const direction = fc.tuple(component, component, component).filter((d) => d[0] !== 0 || d[1] !== 0 || d[2] !== 0);
const ray = fc.record({ origin: vec3(fc.oneof(coord, grid).map((x) => x * 1.5)), direction }).map((r) => r as Ray);

/** The kd hit must be the brute-force hit: same t and, at equal t, the same (lower-index) triangle. */
function sameHit(kd: ReturnType<KdTreeAccelerator['intersect']>, brute: ReturnType<BruteForce['intersect']>): boolean {
  if (kd === null || brute === null) return kd === brute;
  return kd.t === brute.t && kd.triangle === brute.triangle && kd.u === brute.u && kd.v === brute.v;
}

describe('kd-tree ray queries against brute force', () => {
  for (const strategy of KD_STRATEGIES) {
    for (const precision of PRECISIONS) {
      it(`${strategy}, ${precision}: first hit and any hit`, () => {
        fc.assert(fc.property(mesh, fc.array(ray, { minLength: 1, maxLength: 12 }), fc.integer({ min: 0, max: 4 }), (m, rays, leafSize) => {
          const kd = new KdTreeAccelerator(m, { strategy, precision, leafSize, bins: 8 });
          const brute = new BruteForce(m);
          for (const r of rays) {
            const b = brute.intersect(r);
            if (!sameHit(kd.intersect(r), b)) return false;
            if (kd.occluded(r) !== (b !== null)) return false;
            // A bounded ray: any hit up to just before the nearest.
            if (b !== null && b.t > 0) {
              const shorter = { ...r, tMax: b.t * 0.5 };
              if (kd.occluded(shorter) !== (brute.intersect(shorter) !== null)) return false;
            }
          }
          return true;
        }), { seed: 42, numRuns: 40 });
      });
    }
  }

  it('rays through the vertices of the scene and along its split planes', () => {
    fc.assert(fc.property(mesh, fc.nat(), (m, pick) => {
      for (const strategy of KD_STRATEGIES) {
        const kd = new KdTreeAccelerator(m, { strategy, leafSize: 1 });
        const brute = new BruteForce(m);
        const v = (pick % (m.positions.length / 3)) * 3;
        const target: Vec3 = [m.positions[v], m.positions[v + 1], m.positions[v + 2]];
        for (const d of [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0.3, -0.7, 0.2]] as Vec3[]) {
          const r: Ray = { origin: [target[0] - 3 * d[0], target[1] - 3 * d[1], target[2] - 3 * d[2]], direction: d };
          if (!sameHit(kd.intersect(r), brute.intersect(r))) return false;
        }
      }
      return true;
    }), { seed: 42, numRuns: 40 });
  });
});

describe('kd-tree point queries against brute force', () => {
  const pointCoord = fc.oneof(fc.integer({ min: 0, max: 6 }).map((k) => k / 6), fc.double({ min: 0, max: 1, noNaN: true }));
  const points = fc.oneof(
    fc.array(fc.tuple(pointCoord, pointCoord), { minLength: 1, maxLength: 80 }),
    fc.array(fc.tuple(pointCoord, pointCoord, pointCoord), { minLength: 1, maxLength: 80 }),
  );
  for (const strategy of KD_STRATEGIES) {
    for (const precision of PRECISIONS) {
      it(`${strategy}, ${precision}: k nearest and radius search`, () => {
        fc.assert(fc.property(points, fc.array(fc.tuple(pointCoord, pointCoord, pointCoord), { minLength: 1, maxLength: 6 }),
          fc.integer({ min: 1, max: 12 }), fc.oneof(fc.constant(0), fc.constant(1 / 6), fc.double({ min: 0, max: 0.6, noNaN: true })),
          (pts, queries, k, radius) => {
            const dims = pts[0].length as 2 | 3;
            const pt = buildKdPointTree(pts as [number, number][], { strategy, precision, radius: Math.max(radius, 0.01), bins: 8 });
            const xyz = new Float64Array(pts.flatMap((p) => [p[0], p[1], dims === 3 ? (p as number[])[2] : 0]));
            for (const q3 of queries) {
              const q = q3.slice(0, dims);
              const qq: [number, number, number] = [q3[0], q3[1], dims === 3 ? q3[2] : 0];
              expect(kNearest(pt, q, k)).toEqual(bruteKNearest(xyz, qq, k));
              expect(radiusSearch(pt, q, radius)).toEqual(bruteRadius(xyz, qq, radius));
            }
          }), { seed: 42, numRuns: 40 });
      });
    }
  }

  it('a point set scaled by 2^k (any k the float64 range allows) gives the same answers, distances scaled by 2^k', () => {
    // Coordinates on a grid of 1/64: scaled by 2^-1000 they are still normal numbers, so scaling is exact.
    const c = fc.integer({ min: -64, max: 64 }).map((i) => i / 64);
    fc.assert(fc.property(fc.array(fc.tuple(c, c, c), { minLength: 1, maxLength: 60 }), fc.tuple(c, c, c),
      fc.integer({ min: -1000, max: 1000 }), fc.constantFrom(...KD_STRATEGIES), fc.integer({ min: 1, max: 8 }),
      (pts, q, k, strategy, count) => {
        const s = 2 ** k;
        const base = buildKdPointTree(pts as Vec3[], { strategy }), scaled = buildKdPointTree(pts.map((p) => p.map((x) => x * s)) as Vec3[], { strategy });
        const near = kNearest(base, q, count), far = kNearest(scaled, q.map((x) => x * s), count);
        expect(far.indices).toEqual(near.indices);
        expect(far.distances).toEqual(near.distances.map((d) => d * s));
        const r = near.distances.at(-1)!;
        const inside = radiusSearch(base, q, r), scaledInside = radiusSearch(scaled, q.map((x) => x * s), r * s);
        expect(scaledInside.indices).toEqual(inside.indices);
        const xyz = new Float64Array(pts.flat().map((x) => x * s));
        expect(far).toEqual(bruteKNearest(xyz, q.map((x) => x * s) as Vec3, count));
      }), { seed: 42, numRuns: 200 });
  });
});

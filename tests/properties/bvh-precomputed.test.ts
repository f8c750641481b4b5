/**
 * The BVH's precomputed triangles (options.triangles 'precomputed', Baldwin &
 * Weber 2016) against brute force with the watertight test. The precomputed
 * test is not watertight, so it cannot answer bit for bit; docs/bvh.md states
 * the tolerance, and this file checks exactly that statement:
 * - a hit both find has t within a relative PRECOMPUTED_T_TOLERANCE (of the
 *   larger of |t| and the ray's distance scale) and the same triangle, unless
 *   the two triangles tie within that t (coplanar copies, a shared edge);
 * - where one finds a hit and the other does not, the ray passes within a
 *   relative EDGE_TOLERANCE of an edge of the triangle hit (barycentric margin),
 *   or meets it at an end of [tMin, tMax], or grazes its plane.
 * Every width and precision, both traversals, with the same seeded scenes as
 * the registry's property test.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Ray, TriangleMesh, Vec3 } from '../../src/core/types';
import { BVH, type BvhOptions } from '../../src/core/bvh/bvh';
import { BruteForce } from '../../src/core/brute/brute';
import { accelerators } from '../../src/core/accelerators';
import { randomSoup } from '../../src/core/scenes/soup';
import { mulberry32 } from '../../src/core/random';
import { agreeWithin } from '../core/bvh/tolerance';

const coord = fc.oneof(fc.integer({ min: -4, max: 4 }).map((i) => i / 4), fc.double({ min: -1, max: 1, noNaN: true }).map((x) => (Math.abs(x) < 1e-9 ? 0 : x)));
const vec = fc.tuple(coord, coord, coord).map((v): Vec3 => v);
const meshArb = fc.array(fc.tuple(vec, vec, vec), { minLength: 1, maxLength: 60 }).map((tris): TriangleMesh => ({
  positions: Float64Array.from(tris.flat(2)),
  indices: Uint32Array.from(tris.flatMap((_, t) => [3 * t, 3 * t + 1, 3 * t + 2])),
}));
const rayArb = fc.record({
  origin: fc.tuple(coord, coord, coord).map((v): Vec3 => [2 * v[0], 2 * v[1], 2 * v[2]]),
  direction: vec.map((d): Vec3 => d.map((x) => (Math.abs(x) < 1e-200 ? 0 : x)) as Vec3).filter((d) => d.some((x) => x !== 0)),
  tMin: fc.constantFrom(0, -3, 0.25), tMax: fc.constantFrom(Infinity, 1.5),
  aim: fc.option(fc.tuple(fc.nat(), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }))),
});
const optionsArb = fc.record({
  width: fc.constantFrom(2, 4), precision: fc.constantFrom('float32', 'float64'), traversal: fc.constantFrom('stack', 'skip'), leafSize: fc.integer({ min: 1, max: 6 }),
}).map((o) => ({ ...o, triangles: 'precomputed' }) as BvhOptions);

type RaySpec = { origin: Vec3; direction: Vec3; tMin: number; tMax: number; aim: [number, number, number] | null };

/** A ray from the spec; aimed ones go through a point inside a triangle (so most of them hit). */
function makeRay(mesh: TriangleMesh, r: RaySpec): Ray {
  if (!r.aim) return { origin: r.origin, direction: r.direction, tMin: r.tMin, tMax: r.tMax };
  const n = mesh.indices.length / 3, tri = r.aim[0] % n;
  let [, u, v] = r.aim;
  if (u + v > 1) { u = 1 - u; v = 1 - v; }
  const p = mesh.positions, ix = mesh.indices;
  const point = [0, 1, 2].map((k) => (1 - u - v) * p[3 * ix[3 * tri] + k] + u * p[3 * ix[3 * tri + 1] + k] + v * p[3 * ix[3 * tri + 2] + k]);
  const direction = point.map((x, k) => x - r.origin[k]) as Vec3;
  // A direction too small for a structure built directly (2^-700) keeps the spec's.
  if (direction.every((x) => Math.abs(x) < 1e-200)) return { origin: r.origin, direction: r.direction, tMin: r.tMin, tMax: r.tMax };
  return { origin: r.origin, direction, tMin: r.tMin, tMax: r.tMax };
}

describe("options.triangles 'precomputed' (Baldwin & Weber 2016) against brute force, within the documented tolerance", () => {
  it('nearest hit and occlusion on seeded random scenes, every width, precision and traversal', () => {
    let compared = 0, exactT = 0;
    fc.assert(fc.property(meshArb, fc.array(rayArb, { minLength: 1, maxLength: 16 }), optionsArb, (mesh, specs, options) => {
      const bvh = new BVH(mesh, options), brute = new BruteForce(mesh);
      for (const spec of specs) {
        const ray = makeRay(mesh, spec as RaySpec);
        const got = bvh.intersect(ray), want = brute.intersect(ray);
        const problem = agreeWithin(mesh, ray, got, want);
        expect(problem, `${JSON.stringify(options)} ray ${JSON.stringify(ray)}`).toBeNull();
        if (got && want) { compared++; if (got.t === want.t) exactT++; }
        // Occlusion: the same, unless the only hits are explained (edge, end, grazing).
        const occluded = bvh.occluded(ray);
        if (occluded !== brute.occluded(ray)) expect(agreeWithin(mesh, ray, occluded ? got : null, occluded ? null : want)).toBeNull();
      }
    }), { seed: 20261217, numRuns: 200 });
    // The comparison is not empty: most aimed rays hit, and most t are even bit for bit the same.
    expect(compared).toBeGreaterThan(500);
    expect(exactT / compared).toBeGreaterThan(0.3);
  });

  it('on a real scene (a soup of 5000 triangles, 20 000 rays): the same triangle for all but rays at edges', () => {
    const mesh = randomSoup(5000, 4, 0.05);
    const random = mulberry32(7);
    const brute = new BruteForce(mesh);
    for (const width of [2, 4] as const) {
      const bvh = new BVH(mesh, { width, triangles: 'precomputed' }), plain = new BVH(mesh, { width });
      let same = 0, hits = 0;
      for (let i = 0; i < 20_000; i++) {
        const ray: Ray = { origin: [random() * 3 - 1.5, random() * 3 - 1.5, 3], direction: [random() - 0.5, random() - 0.5, -1] };
        const got = bvh.intersect(ray), want = plain.intersect(ray);
        if (i < 500) expect(want).toEqual(brute.intersect(ray));
        expect(agreeWithin(mesh, ray, got, want)).toBeNull();
        if (want) { hits++; if (got?.triangle === want.triangle) same++; }
      }
      expect(hits).toBeGreaterThan(1000);
      expect(same / hits).toBeGreaterThan(0.999);
    }
  });

  it('through the registry, which rescales scenes at 1e+200 and 1e-200: still within the tolerance', () => {
    const base = randomSoup(300, 5, 0.2);
    const random = mulberry32(3);
    for (const scale of [1e200, 1e-200]) {
      const mesh: TriangleMesh = { positions: Float64Array.from(base.positions, (x) => x * scale), indices: base.indices };
      const ours = accelerators.bvh(mesh, { triangles: 'precomputed', width: 4 }), brute = accelerators.brute(mesh);
      let hits = 0;
      for (let i = 0; i < 2000; i++) {
        const ray: Ray = { origin: [(random() * 2 - 1) * scale, (random() * 2 - 1) * scale, 3 * scale], direction: [random() - 0.5, random() - 0.5, -1] };
        const got = ours.intersect(ray), want = brute.intersect(ray);
        expect(agreeWithin(mesh, ray, got, want)).toBeNull();
        if (want) hits++;
      }
      expect(hits).toBeGreaterThan(100);
    }
  });
});

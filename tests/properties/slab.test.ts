/**
 * The two box tests of src/core/geometry/ray.ts must agree exactly: slabEntry
 * (a box as six numbers, used by the kd-tree, BIH, grid and octree) and
 * boxEntry (a box read from a node array with the ray's precomputed near
 * planes, used by the BVH). The inputs lean on the hard cases: zero and
 * subnormal direction components (1/d = ±Infinity), origins exactly on a box
 * plane (0 * Infinity = NaN), flat boxes, and intervals [tMin, tMax] that end
 * before, inside or after the box, or start behind the origin (tMin < 0).
 * Seeded, so a failure reproduces.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { boxEntry, prepareRay, slabEntry } from '../../src/core/geometry/ray';

// Coordinates from a few planes, so that origins land on box planes often.
const coordinate = fc.oneof(fc.constantFrom(-2, -1, 0, 1, 2, 0.5), fc.double({ min: -4, max: 4, noNaN: true }));
const component = fc.oneof(fc.constantFrom(0, -0, 1, -1, 5e-324, -1e-300), fc.double({ min: -3, max: 3, noNaN: true }));
// A direction whose every component is below 2^-200 is refused by prepareRay (geometry/range.ts): the registry rescales it.
const direction = fc.tuple(component, component, component).filter((d) => Math.max(...d.map(Math.abs)) >= 2 ** -200);
const box = fc.tuple(coordinate, coordinate, coordinate, coordinate, coordinate, coordinate)
  .map(([a, b, c, d, e, f]) => [Math.min(a, d), Math.min(b, e), Math.min(c, f), Math.max(a, d), Math.max(b, e), Math.max(c, f)]);
const interval = fc.tuple(fc.constantFrom(-Infinity, -5, -0.5, 0, 0.5, 1, 3), fc.constantFrom(Infinity, -1, 0, 0.5, 1, 2, 10)).filter(([lo, hi]) => lo <= hi);
const SEED = 4242;

describe('slab tests agree', () => {
  it('boxEntry === slabEntry on every input, float32 and float64 boxes', () => {
    fc.assert(fc.property(fc.tuple(coordinate, coordinate, coordinate), direction, box, interval, (origin, dir, b, [tMin, tMax]) => {
      const r = prepareRay({ origin, direction: dir });
      for (const bounds of [Float64Array.from([9, 9, 9, ...b]), Float32Array.from([9, 9, 9, ...b])]) {
        // The box sits at offset 3, as a node's box sits inside a node array.
        const entry = boxEntry(bounds, 3, r.ox, r.oy, r.oz, r.invDx, r.invDy, r.invDz, r.nearX, r.nearY, r.nearZ, tMin, tMax);
        expect(entry).toBe(slabEntry(r, bounds[3], bounds[4], bounds[5], bounds[6], bounds[7], bounds[8], tMin, tMax));
      }
    }), { numRuns: 20_000, seed: SEED });
  });

  it('a box behind the origin is found with tMin < 0, exactly at its far face too', () => {
    // The box [-3, -2] x [0, 1] x [0, 1] seen from x = 0 looking along +x: entry at t = -3, exit at t = -2.
    const r = prepareRay({ origin: [0, 0.5, 0.5], direction: [1, 0, 0] });
    const b = Float64Array.from([-3, 0, 0, -2, 1, 1]);
    for (const tMin of [-10, -3, -2]) {
      expect(slabEntry(r, -3, 0, 0, -2, 1, 1, tMin, Infinity)).toBe(Math.max(-3, tMin));
      expect(boxEntry(b, 0, r.ox, r.oy, r.oz, r.invDx, r.invDy, r.invDz, r.nearX, r.nearY, r.nearZ, tMin, Infinity)).toBe(Math.max(-3, tMin));
    }
    // Scaling a negative far bound up (-2 -> -2.0000000000000004) would lose tMin = -2 exactly.
    expect(slabEntry(r, -3, 0, 0, -2, 1, 1, -2, 0)).toBe(-2);
    expect(slabEntry(r, -3, 0, 0, -2, 1, 1, -1.9, 0)).toBe(Infinity);
  });

  it('a ray along a box face counts as a hit', () => {
    // Origin on the plane x = 0 of the box [0, 1]^3, moving along +y: 0 * Infinity on the x slab.
    const r = prepareRay({ origin: [0, -1, 0.5], direction: [0, 1, 0] });
    const b = Float64Array.from([0, 0, 0, 1, 1, 1]);
    expect(boxEntry(b, 0, r.ox, r.oy, r.oz, r.invDx, r.invDy, r.invDz, r.nearX, r.nearY, r.nearZ, 0, Infinity)).toBe(1);
    expect(slabEntry(r, 0, 0, 0, 1, 1, 1, 0, Infinity)).toBe(1);
  });
});

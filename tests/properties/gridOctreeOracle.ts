/**
 * Properties shared by the grid and octree suites: on random and adversarial
 * scenes and rays, an accelerator from the registry answers exactly as brute
 * force from the registry does (same triangle, same t: both use the one
 * triangle test and the same tie rule, and the registry scales a ray with
 * subnormal components alike for both).
 */
import fc from 'fast-check';
import { expect } from 'vitest';
import { accelerators } from '../../src/core/accelerators';
import { rayInRawRange } from '../../src/core/geometry/range';
import { randomSoup } from '../../src/core/scenes/soup';
import { mulberry32 } from '../../src/core/random';
import type { Ray, TriangleMesh, Vec3 } from '../../src/core/types';

/** Triangles with small integer (or half-integer) vertices: shared edges, faces on cell planes, exact ties. */
export function latticeScene(seed: number, count: number): TriangleMesh {
  const random = mulberry32(seed);
  const positions = new Float32Array(9 * count);
  for (let i = 0; i < positions.length; i++) positions[i] = Math.floor(random() * 9) / 2;
  return { positions, indices: Uint32Array.from({ length: 3 * count }, (_, i) => i) };
}

const coordinate = fc.oneof(
  fc.double({ min: -3, max: 6, noNaN: true }),
  fc.integer({ min: -2, max: 10 }).map((x) => x / 2),
);
const component = fc.oneof(
  fc.double({ min: -1, max: 1, noNaN: true }),
  fc.constantFrom(0, -0, 1, -1, 0.5, -0.5),
);
export const rayArb: fc.Arbitrary<Ray> = fc
  .record({ origin: fc.tuple(coordinate, coordinate, coordinate), direction: fc.tuple(component, component, component), tMin: fc.constantFrom(0, 0, 0.5, -2, -Infinity), far: fc.constantFrom(Infinity, Infinity, 3) })
  .filter((r) => r.direction.some((x) => x !== 0))
  .map((r) => ({ origin: r.origin as Vec3, direction: r.direction as Vec3, tMin: r.tMin, tMax: r.far }));

/** Rays a structure built directly takes (geometry/range.ts: no all-subnormal direction); the registry scales the others. */
export const rawRayArb: fc.Arbitrary<Ray> = rayArb.filter((r) => rayInRawRange(r.origin[0], r.origin[1], r.origin[2], r.direction[0], r.direction[1], r.direction[2]));

export const sceneArb = fc.oneof(
  fc.record({ seed: fc.integer({ min: 1, max: 1000 }), count: fc.integer({ min: 1, max: 300 }), size: fc.constantFrom(0.05, 0.3, 2) })
    .map(({ seed, count, size }) => randomSoup(count, seed, size)),
  fc.record({ seed: fc.integer({ min: 1, max: 1000 }), count: fc.integer({ min: 1, max: 60 }) }).map(({ seed, count }) => latticeScene(seed, count)),
);

export function agreesWithBrute(name: string, optionsArb: fc.Arbitrary<Record<string, unknown>>, numRuns: number): void {
  fc.assert(
    fc.property(sceneArb, optionsArb, fc.array(rayArb, { minLength: 20, maxLength: 20 }), (mesh, options, rays) => {
      const acc = accelerators[name](mesh, options);
      const brute = accelerators.brute(mesh);
      for (const ray of rays) {
        expect(acc.intersect(ray)).toEqual(brute.intersect(ray));
        expect(acc.occluded(ray)).toBe(brute.occluded(ray));
      }
    }),
    { seed: 42, numRuns },
  );
}

/** The closed box [-1, 1]^3: twelve triangles, two a face. A ray from inside with tMin < 0 hits a face behind its origin. */
export function closedBox(): TriangleMesh {
  const positions = new Float64Array(24);
  for (let c = 0; c < 8; c++) {
    positions[3 * c] = c & 4 ? 1 : -1;
    positions[3 * c + 1] = c & 2 ? 1 : -1;
    positions[3 * c + 2] = c & 1 ? 1 : -1;
  }
  const quads = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]];
  return { positions, indices: Uint32Array.from(quads.flatMap(([a, b, c, d]) => [a, b, c, a, c, d])) };
}

/**
 * A finite scene whose extent overflows float64: a large triangle in the plane x = -1.6e308 and one in
 * x = +1.6e308 (max - min along x is Infinity), both spanning [-5e307, 5e307] in y and z.
 */
export function farApart(): TriangleMesh {
  const h = 5e307;
  return {
    positions: Float64Array.from([-1.6e308, -h, -h, -1.6e308, h, -h, -1.6e308, -h, h, 1.6e308, -h, -h, 1.6e308, h, -h, 1.6e308, -h, h]),
    indices: Uint32Array.from([0, 1, 2, 3, 4, 5]),
  };
}

/** `count` triangles with the very same three corners (each its own vertices). */
export function identicalTriangles(count: number): TriangleMesh {
  const positions = new Float32Array(9 * count);
  for (let t = 0; t < count; t++) positions.set([0, 0, 0, 1, 0.25, 0, 0.25, 1, 0.5], 9 * t);
  return { positions, indices: Uint32Array.from({ length: 3 * count }, (_, i) => i) };
}

/**
 * Ties at equal t: the same triangle at indices 1, 3 and 6 (among others), and
 * two triangles sharing the edge x = y at z = 0; rays through the shared
 * triangle and through the edge hit several triangles at exactly the same t.
 */
export function tieScene(): TriangleMesh {
  const same = [0, 0, 2, 2, 0, 2, 0, 2, 2];
  const other = (k: number) => [3 + k, 3, 0, 4 + k, 3, 0, 3 + k, 4, 0.5];
  const tris = [other(0), same, other(1), same, [0, 0, 0, 2, 0, 0, 2, 2, 0], [0, 0, 0, 2, 2, 0, 0, 2, 0], same, other(2)];
  return { positions: Float64Array.from(tris.flat()), indices: Uint32Array.from({ length: 3 * tris.length }, (_, i) => i) };
}

/**
 * The registry drives this test: every structure in `acceleratorEntries`, with
 * options drawn from its own schema (every value of every choice, precision
 * included), is compared with brute force on seeded random scenes, with rays
 * aimed at triangles (so most rays hit), random rays, and rays that start
 * inside the scene with tMin < 0. Adding a structure to the registry gets it
 * checked here, with nothing to write.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Hit, Ray, TriangleMesh, Vec3 } from '../../src/core/types';
import { acceleratorEntries, acceleratorNames, accelerators } from '../../src/core/accelerators';
import { BruteForce } from '../../src/core/brute/brute';
import type { OptionSchema } from '../../src/core/options';

const SEED = 20261217;

// Coarse coordinates make shared edges, axis-aligned and coplanar triangles and rays along planes common.
// Coordinates within 1e-9 of zero are snapped to it: an origin a hair off a triangle's plane has a true t of a hair below 0,
// which the float triangle test (brute force too) rounds to -0 and counts as a hit while the box tests do not.
const coord = fc.oneof(fc.integer({ min: -4, max: 4 }).map((i) => i / 4), fc.double({ min: -1, max: 1, noNaN: true }).map((x) => (Math.abs(x) < 1e-9 ? 0 : x)));
const vec = fc.tuple(coord, coord, coord).map((v): Vec3 => v);
const meshArb = fc.array(fc.tuple(vec, vec, vec), { minLength: 1, maxLength: 50 }).map((tris): TriangleMesh => ({
  positions: Float64Array.from(tris.flat(2)),
  indices: Uint32Array.from(tris.flatMap((_, t) => [3 * t, 3 * t + 1, 3 * t + 2])),
}));

/** A ray description, turned into a ray once the mesh is known (aimed rays need its triangles). */
const rayArb = fc.record({
  kind: fc.constantFrom('aimed', 'aimed', 'random', 'inside'),
  origin: fc.tuple(coord, coord, coord).map((v): Vec3 => [2 * v[0], v[1], 2 * v[2]]),
  target: fc.tuple(fc.nat(), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true })).map(([i, u, v]): [number, number, number] => [i, u < 1e-9 ? 0 : u, v < 1e-9 ? 0 : v]),
  // Subnormal direction components are left to tests/extremes/range.test.ts: with them the shear of the
  // shared triangle test loses its precision, and brute force itself is not exact.
  direction: vec.map((d): Vec3 => d.map((x) => (Math.abs(x) < 1e-200 ? 0 : x)) as Vec3).filter(([x, y, z]) => x !== 0 || y !== 0 || z !== 0),
  tMax: fc.oneof(fc.constant(Infinity), fc.double({ min: 0.5, max: 10, noNaN: true })),
});

interface RaySpec { kind: string; origin: Vec3; target: [number, number, number]; direction: Vec3; tMax: number }

function makeRay(mesh: TriangleMesh, r: RaySpec): Ray {
  if (r.kind === 'random') return { origin: r.origin, direction: r.direction, tMax: r.tMax };
  if (r.kind === 'inside') return { origin: [r.origin[0] / 2, r.origin[1] / 2, r.origin[2] / 2], direction: r.direction, tMin: -5, tMax: r.tMax };
  // Aimed: through a point inside a triangle (barycentrics folded into the triangle).
  const n = mesh.indices.length / 3, tri = r.target[0] % n;
  let [, u, v] = r.target;
  if (u + v > 1) { u = 1 - u; v = 1 - v; }
  const p = mesh.positions, ix = mesh.indices;
  const point = [0, 1, 2].map((k) => (1 - u - v) * p[3 * ix[3 * tri] + k] + u * p[3 * ix[3 * tri + 1] + k] + v * p[3 * ix[3 * tri + 2] + k]);
  const direction = point.map((x, k) => x - r.origin[k]) as Vec3;
  if (direction.every((x) => x === 0)) return { origin: r.origin, direction: r.direction };
  return { origin: r.origin, direction };
}

/** Options drawn from a schema: every choice of every enum and boolean, small integers, defaults for the rest. */
function optionsArb(schema: OptionSchema): fc.Arbitrary<Record<string, unknown>> {
  const fields: Record<string, fc.Arbitrary<unknown>> = {};
  for (const [name, spec] of Object.entries(schema)) {
    // The BVH's precomputed triangles are not watertight: they agree with brute force within a tolerance,
    // checked in tests/properties/bvh-precomputed.test.ts, not exactly as here.
    if (name === 'triangles') continue;
    if (spec.type === 'enum') fields[name] = fc.constantFrom(...spec.values);
    else if (spec.type === 'integer' && spec.values) fields[name] = fc.constantFrom(...spec.values);
    else if (spec.type === 'boolean') fields[name] = fc.boolean();
    else if (spec.type === 'integer' && (name === 'leafSize' || name === 'maxDepth' || name === 'bins')) {
      fields[name] = fc.integer({ min: Math.max(spec.min, name === 'maxDepth' ? 1 : spec.min), max: Math.min(spec.max, spec.min + 8) });
    }
  }
  return fc.record(fields, { requiredKeys: [] });
}

function agree(name: string, got: Hit | null, want: Hit | null, ray: Ray, options: unknown): void {
  expect(got, `${name} ${JSON.stringify(options)} ray ${JSON.stringify(ray)}`).toEqual(want);
}

describe('every registered structure against brute force (seeded fast-check)', () => {
  const structures = acceleratorNames.filter((name) => name !== 'brute');

  it('the registry holds the six structures of the lecture and brute force', () => {
    expect(new Set(acceleratorNames)).toEqual(new Set(['brute', 'bvh', 'bih', 'grid', 'octree', 'kdtree']));
  });

  for (const name of structures) {
    it(`${name}: the same nearest hit (t, triangle, u, v), occlusion and out-parameter answer, for options from its schema`, () => {
      fc.assert(fc.property(meshArb, fc.array(rayArb, { minLength: 1, maxLength: 16 }), optionsArb(acceleratorEntries[name].schema), (mesh, specs, options) => {
        // The reference uses the same triangle test: 'fast' is compared with brute force's 'fast'.
        const structure = accelerators[name](mesh, options), brute = new BruteForce(mesh, { triangleTest: options.triangleTest });
        const out: Hit = { t: -1, triangle: -1, u: -1, v: -1 };
        for (const spec of specs) {
          const ray = makeRay(mesh, spec);
          const want = brute.intersect(ray);
          agree(name, structure.intersect(ray), want, ray, options);
          const written = structure.intersect(ray, out);
          if (want === null) expect(written).toBeNull();
          else { expect(written).toBe(out); expect({ ...out }).toEqual(want); }
          expect(structure.occluded(ray), `${name} occluded ${JSON.stringify(ray)}`).toBe(brute.occluded(ray));
        }
      }), { seed: SEED, numRuns: 60 });
    });
  }

  for (const name of structures) {
    it(`${name}: counters count the work of the queries, and resetCounters starts them again`, () => {
      const mesh: TriangleMesh = { positions: Float64Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1]), indices: Uint32Array.from([0, 1, 2, 3, 4, 5]) };
      const structure = accelerators[name](mesh);
      expect(structure.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
      const hit = structure.intersect({ origin: [0.2, 0.2, -1], direction: [0, 0, 1] });
      expect(hit?.triangle).toBe(0);
      const c = structure.counters();
      expect(Object.keys(c).sort()).toEqual(['boxesTested', 'nodesVisited', 'trianglesTested']);
      expect(c.trianglesTested).toBeGreaterThanOrEqual(1);
      expect(c.boxesTested + c.nodesVisited).toBeGreaterThanOrEqual(1);
      structure.resetCounters();
      expect(structure.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
    });
  }
});

/**
 * The whole float64 range: every structure of the registry answers a scene
 * scaled by 2^k exactly as it answers the scene itself, for k from -960 to
 * 1000, and agrees there with an exact (BigInt) oracle; a structure built
 * directly refuses what it cannot answer exactly, with a message that names
 * the extent and the supported range.
 */
import { describe, expect, it } from 'vitest';
import type { Hit, Ray, TriangleMesh, Vec3 } from '../../src/core/types';
import { acceleratorEntries, acceleratorNames, accelerators } from '../../src/core/accelerators';
import { BruteForce } from '../../src/core/brute/brute';
import { BVH } from '../../src/core/bvh/bvh';
import { KdTreeAccelerator } from '../../src/core/kdtree/accelerator';
import { Bih } from '../../src/core/bih/bih';
import { UniformGrid } from '../../src/core/grid/grid';
import { Octree } from '../../src/core/octree/octree';
import { randomSoup } from '../../src/core/scenes/soup';
import { mulberry32 } from '../../src/core/random';
import { exponentOf, powerOfTwo } from '../../src/core/geometry/range';
import { prepareRay } from '../../src/core/geometry/ray';
import { emptyTriangleHit, intersectTriangle } from '../../src/core/geometry/triangle';
import { exactHits, exactTriangle } from '../helpers/exact';

/** The mesh with every coordinate times 2^k (exact: no coordinate of the soup is near zero's subnormals). */
function scaled(mesh: TriangleMesh, k: number): TriangleMesh {
  const f = powerOfTwo(k);
  return { positions: Float64Array.from(mesh.positions, (x) => x * f), indices: mesh.indices };
}

function scaleRay(ray: Ray, k: number, direction = true): Ray {
  const f = powerOfTwo(k);
  return { origin: ray.origin.map((x) => x * f) as Vec3, direction: (direction ? ray.direction.map((x) => x * f) : ray.direction) as Vec3 };
}

/** A soup whose coordinates are all at least 2^-20 from zero (so 2^-960 scales them without subnormals). */
function soup(): TriangleMesh {
  const m = randomSoup(150, 7, 0.35);
  return { positions: Float64Array.from(m.positions, (x) => (Math.abs(x) < 2 ** -20 ? 2 ** -20 : x)), indices: m.indices };
}

/** Rays through triangle interiors (most hit) and random rays, from outside the soup. */
function rays(mesh: TriangleMesh, count: number): Ray[] {
  const random = mulberry32(3), out: Ray[] = [];
  const p = mesh.positions, ix = mesh.indices, n = ix.length / 3;
  for (let i = 0; i < count; i++) {
    const origin: Vec3 = [random() * 6 - 3, random() * 6 - 3, 2.5 + random()];
    if (i % 4 === 3) { out.push({ origin, direction: [random() - 0.5, random() - 0.5, -1] }); continue; }
    const tri = Math.floor(random() * n), u = random() / 3 + 0.1, v = random() / 3 + 0.1;
    const point = [0, 1, 2].map((k) => (1 - u - v) * p[3 * ix[3 * tri] + k] + u * p[3 * ix[3 * tri + 1] + k] + v * p[3 * ix[3 * tri + 2] + k]);
    out.push({ origin, direction: point.map((x, k) => x - origin[k]) as Vec3 });
  }
  return out;
}

/** Each structure with each of its precisions (if it has the option). */
const configurations: { name: string; options: Record<string, unknown> }[] = acceleratorNames.flatMap((name) => {
  const precision = acceleratorEntries[name].schema.precision;
  return precision && precision.type === 'enum' ? precision.values.map((p) => ({ name, options: { precision: p } })) : [{ name, options: {} }];
});

describe('exponentOf and powerOfTwo (the exact binary exponent)', () => {
  it('reads the exponent from the bits, for normal and subnormal numbers', () => {
    for (const e of [-1074, -1073, -1040, -1023, -1022, -1, 0, 1, 52, 1023]) {
      expect(exponentOf(powerOfTwo(e))).toBe(e);
      expect(exponentOf(-powerOfTwo(e))).toBe(e);
    }
    expect(exponentOf(Number.MAX_VALUE)).toBe(1023);
    expect(exponentOf(3)).toBe(1);
    // Just below and at a power of two.
    expect(exponentOf(1 - Number.EPSILON / 2)).toBe(-1);
    expect(exponentOf(2 ** 600 * (1 - Number.EPSILON / 2))).toBe(599);
    expect(exponentOf(2 ** 600)).toBe(600);
  });
});

describe('the registry is exact across the float64 range (scene and rays scaled by 2^k)', () => {
  const base = soup();
  const baseRays = rays(base, 48);
  const ks = [-960, -700, -400, -150, -40, 40, 150, 400, 700, 1000];

  for (const { name, options } of configurations) {
    it(`${name} ${JSON.stringify(options)}: the same triangles, u, v and t at every scale`, () => {
      const reference = accelerators[name](base, options);
      const want = baseRays.map((r) => reference.intersect(r));
      expect(want.filter((h) => h !== null).length).toBeGreaterThan(baseRays.length / 2);
      for (const k of ks) {
        const structure = accelerators[name](scaled(base, k), options);
        baseRays.forEach((ray, i) => {
          // Origin and direction scaled alike: the same t.
          expect(structure.intersect(scaleRay(ray, k)), `k=${k} ray ${i}`).toEqual(want[i]);
          // Only the origin scaled: t scales by 2^k.
          const hit = structure.intersect(scaleRay(ray, k, false));
          expect(hit === null ? null : { ...hit, t: hit.t * powerOfTwo(-k) }, `k=${k} ray ${i}, unscaled direction`).toEqual(want[i]);
          expect(structure.occluded(scaleRay(ray, k))).toBe(want[i] !== null);
        });
      }
    });
  }

  it('agrees with the exact oracle at 2^1000 and 2^-960 wherever the nearest hit is unambiguous', () => {
    for (const k of [1000, -960]) {
      const mesh = scaled(base, k);
      const structures = configurations.map(({ name, options }) => accelerators[name](mesh, options));
      let judged = 0;
      for (const ray of baseRays.map((r) => scaleRay(r, k))) {
        const hits = exactHits(mesh, ray);
        // Two hits within a millionth of each other cannot be ordered by float64 arithmetic: no verdict.
        if (hits.length > 1 && hits[1].t - hits[0].t <= 1e-6 * Math.abs(hits[0].t)) continue;
        judged++;
        for (const s of structures) {
          const got = s.intersect(ray);
          if (hits.length === 0) expect(got).toBeNull();
          else {
            expect(got?.triangle).toBe(hits[0].triangle);
            expect(Math.abs((got as Hit).t - hits[0].t)).toBeLessThanOrEqual(1e-12 * hits[0].t);
          }
        }
      }
      expect(judged).toBeGreaterThan(baseRays.length / 2);
    }
  });

  it('a direction with subnormal components (1e-310) answers like the same direction at unit length', () => {
    const unit: Ray = { origin: [0.1, 0.2, 3], direction: [0.01, -0.02, -1] };
    const tiny: Ray = { origin: unit.origin, direction: unit.direction.map((x) => x * 2 ** -1040) as Vec3 };
    for (const { name, options } of configurations) {
      const s = accelerators[name](base, options);
      const want = s.intersect(unit);
      const got = s.intersect(tiny);
      expect(got === null ? null : { ...got, t: got.t * 2 ** -1040 }).toEqual(want);
    }
  });
});

describe('what the float64 range cannot hold is refused with a clear message', () => {
  const base = soup();

  it('a structure built directly refuses a scene at 2^600 or 2^-600, naming the extent and the registry', () => {
    for (const k of [600, -600]) {
      const mesh = scaled(base, k);
      for (const build of [() => new BruteForce(mesh), () => new BVH(mesh), () => new KdTreeAccelerator(mesh), () => new Bih(mesh), () => new UniformGrid(mesh), () => new Octree(mesh)]) {
        expect(build).toThrow(RangeError);
        expect(build).toThrow(/largest coordinate is 2\^-?\d+ .* outside 2\^-100 \.\. 2\^100.*accelerators/);
      }
    }
  });

  it('float32 storage refuses a scene whose boxes would lose their precision (2^-95), and says to use float64', () => {
    const mesh = scaled(base, -95);
    for (const build of [() => new BVH(mesh, { precision: 'float32' }), () => new KdTreeAccelerator(mesh, { precision: 'float32' })]) {
      expect(build).toThrow(RangeError);
      expect(build).toThrow(/float32.*float64/);
    }
    expect(() => new BVH(mesh, { precision: 'float64' })).not.toThrow();
  });

  it('the exact oracle sees the hits that float64 loses at 2^600, where products overflow', () => {
    const mesh = scaled(base, 600);
    const ray = scaleRay(rays(base, 1)[0], 600);
    const hits = exactHits(mesh, ray);
    expect(hits.length).toBeGreaterThan(0);
    // The float test on that ray, prepared at scale 1 and moved to 2^600 by hand (validation would refuse it):
    // the edge functions overflow and the hit is lost.
    const r = prepareRay(rays(base, 1)[0]);
    const f = 2 ** 600;
    r.ox *= f; r.oy *= f; r.oz *= f; r.okx *= f; r.oky *= f; r.okz *= f;
    expect(intersectTriangle(r, mesh.positions, mesh.indices, hits[0].triangle, 0, Infinity, emptyTriangleHit())).toBe(false);
    expect(exactTriangle(mesh, hits[0].triangle, ray)).not.toBeNull();
  });

  it('a ray that starts 2^250 scene extents away is refused by the registry with what to do', () => {
    const s = accelerators.bvh(base);
    expect(() => s.intersect({ origin: [2 ** 250, 0, 0], direction: [-1, 0, 0] })).toThrow(/move the origin closer/);
    expect(() => new BruteForce(base).intersect({ origin: [2 ** 250, 0, 0], direction: [-1, 0, 0] })).toThrow(RangeError);
  });

  it('tMin or tMax given as a string is a TypeError, not a comparison of text', () => {
    for (const name of acceleratorNames) {
      const s = accelerators[name](base);
      expect(() => s.intersect({ origin: [0, 0, 3], direction: [0, 0, -1], tMin: '10' as unknown as number })).toThrow(TypeError);
      expect(() => s.occluded({ origin: [0, 0, 3], direction: [0, 0, -1], tMax: '1' as unknown as number })).toThrow(/tMax must be a number/);
    }
  });
});

describe('options: one validator for every structure', () => {
  const mesh = soup();
  it('null and undefined are all defaults; a number, a string or an array is a TypeError', () => {
    for (const name of acceleratorNames) {
      expect(() => accelerators[name](mesh, null as unknown as undefined)).not.toThrow();
      expect(() => accelerators[name](mesh, undefined)).not.toThrow();
      for (const bad of [5, 'x', [1]]) expect(() => accelerators[name](mesh, bad as unknown as Record<string, unknown>)).toThrow(TypeError);
    }
  });

  it('an unknown key is refused by name, with the nearest name for a typo and the owner for another structure\'s option', () => {
    expect(() => accelerators.bvh(mesh, { leafsize: 4 })).toThrow(/options\.leafsize is not a bvh option\. Did you mean leafSize\?/);
    expect(() => accelerators.bvh(mesh, { resolution: 4 })).toThrow(/options\.resolution is not a bvh option \(it is an option of grid\)/);
    expect(() => accelerators.brute(mesh, { leafSize: 4 })).toThrow(/not a brute option/);
    expect(() => accelerators.kdtree(mesh, { triangleTest: 'exact' })).toThrow(/one of 'watertight', 'fast'/);
  });

  it('the same concept has the same name everywhere: leafSize, maxDepth, maxBytes, precision', () => {
    for (const name of ['bvh', 'bih', 'octree', 'kdtree']) expect(acceleratorEntries[name as 'bvh'].schema.leafSize, name).toBeDefined();
    for (const name of ['bvh', 'bih', 'grid', 'octree', 'kdtree']) expect(acceleratorEntries[name as 'bvh'].schema.maxBytes, name).toBeDefined();
    for (const name of ['bih', 'octree', 'kdtree']) expect(acceleratorEntries[name as 'bvh'].schema.maxDepth, name).toBeDefined();
    expect(acceleratorEntries.bih.schema.maxLeafSize).toMatchObject({ type: 'alias', of: 'leafSize' });
  });
});

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { BVH } from '../../../src/core/bvh/bvh';
import { collapseToWide, traverseWide, WIDE_EMPTY, type WideMeshData } from '../../../src/core/bvh/wide';
import { isLeaf } from '../../../src/core/bvh/layout';
import { BruteForce } from '../../../src/core/brute/brute';
import { randomSoup } from '../../../src/core/scenes/soup';
import { mulberry32 } from '../../../src/core/random';
import type { Ray, TriangleMesh, Vec3 } from '../../../src/core/types';

function wideOf(bvh: BVH): WideMeshData {
  return { wide: collapseToWide(bvh.nodes), positions: bvh.positions, leafIndices: bvh.leafIndices, triangles: bvh.nodes.triangles };
}

describe('the 4-wide BVH (collapsed from the binary SAH tree)', () => {
  it('has every binary leaf exactly once and about half the depth', () => {
    const mesh = randomSoup(3000, 4, 0.05);
    for (const precision of ['float32', 'float64'] as const) {
      const bvh = new BVH(mesh, { precision });
      const { wide } = wideOf(bvh);
      const leaves = new Set<number>();
      let inner = 0, filled = 0;
      for (let n = 0; n < wide.nodeCount; n++) {
        for (let s = 0; s < 4; s++) {
          const word = wide.words[n * wide.wordStride + wide.wordOffset + s];
          if (word === WIDE_EMPTY) continue;
          filled++;
          if (word & 0x80000000) leaves.add(word); else inner++;
        }
      }
      let binaryLeaves = 0;
      for (let n = 0; n < bvh.nodes.nodeCount; n++) if (isLeaf(bvh.nodes, n)) binaryLeaves++;
      expect(leaves.size).toBe(binaryLeaves);
      expect(inner).toBe(wide.nodeCount - 1);
      // Most nodes are full: the average fan-out is well above the binary 2.
      expect(filled / wide.nodeCount).toBeGreaterThan(3);
      expect(wide.maxDepth).toBeLessThan(bvh.stats().maxDepth * 0.7);
    }
  });

  it('answers exactly as brute force: nearest hit, ties, tMin < 0, shadow rays (seeded)', () => {
    // Coordinates within 1e-9 of zero are snapped to it: an origin a hair off a triangle's plane has a true t of a hair below 0,
// which the float triangle test (brute force too) rounds to -0 and counts as a hit while the box tests do not.
const coord = fc.oneof(fc.integer({ min: -4, max: 4 }).map((i) => i / 4), fc.double({ min: -1, max: 1, noNaN: true }).map((x) => (Math.abs(x) < 1e-9 ? 0 : x)));
    const vec = fc.tuple(coord, coord, coord).map((v): Vec3 => v);
    const meshArb = fc.array(fc.tuple(vec, vec, vec), { minLength: 1, maxLength: 80 }).map((tris): TriangleMesh => ({
      positions: Float64Array.from(tris.flat(2)), indices: Uint32Array.from(tris.flatMap((_, t) => [3 * t, 3 * t + 1, 3 * t + 2])),
    }));
    const rayArb = fc.record({
      origin: fc.tuple(coord, coord, coord).map((v): Vec3 => [v[0] * 2, v[1] * 2, v[2] * 2]),
      // Subnormal direction components are left out (as in the binary BVH's property): with them the
      // shear of the shared triangle test loses its precision and brute force itself is not exact.
      direction: vec.map((d): Vec3 => d.map((x) => (Math.abs(x) < 1e-200 ? 0 : x)) as Vec3).filter((d) => d.some((x) => x !== 0)),
      tMin: fc.constantFrom(0, -3, 0.5), tMax: fc.constantFrom(Infinity, 1.5),
    });
    fc.assert(fc.property(meshArb, fc.array(rayArb, { minLength: 1, maxLength: 20 }), fc.constantFrom('float32', 'float64'), fc.integer({ min: 1, max: 4 }), (mesh, rays, precision, leafSize) => {
      const bvh = new BVH(mesh, { precision: precision as 'float32', leafSize });
      const data = wideOf(bvh), brute = new BruteForce(mesh);
      for (const ray of rays as Ray[]) {
        expect(traverseWide(data, ray)).toEqual(brute.intersect(ray));
        expect(traverseWide(data, ray, true) !== null).toBe(brute.occluded(ray));
      }
    }), { seed: 1217, numRuns: 150 });
  });

  it('takes fewer steps a ray than the binary walk on a real scene, and tests more boxes a step', () => {
    const mesh = randomSoup(20000, 9, 0.03);
    const bvh = new BVH(mesh);
    const data = wideOf(bvh);
    const random = mulberry32(2);
    const wideWork = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };
    bvh.resetCounters();
    for (let i = 0; i < 2000; i++) {
      const ray: Ray = { origin: [random() * 4 - 2, random() * 4 - 2, 3], direction: [random() - 0.5, random() - 0.5, -1] };
      expect(traverseWide(data, ray, false, undefined, wideWork)).toEqual(bvh.intersect(ray));
    }
    const binary = bvh.counters();
    expect(wideWork.nodesVisited).toBeLessThan(binary.nodesVisited * 0.75);
    expect(wideWork.trianglesTested).toBe(binary.trianglesTested);
  });

  it("options.width 4: the BVH's own intersect and occluded walk the wide tree, with the binary tree's answers and fewer steps", () => {
    const mesh = randomSoup(20000, 9, 0.03);
    const binary = new BVH(mesh), wide = new BVH(mesh, { width: 4 }), brute = new BruteForce(mesh);
    expect(binary.width).toBe(2);
    expect(binary.wide).toBeNull();
    expect(wide.width).toBe(4);
    expect(wide.options.width).toBe(4);
    const random = mulberry32(5);
    for (let i = 0; i < 3000; i++) {
      const ray: Ray = { origin: [random() * 4 - 2, random() * 4 - 2, 3], direction: [random() - 0.5, random() - 0.5, -1] };
      const want = binary.intersect(ray);
      expect(wide.intersect(ray)).toEqual(want);
      expect(wide.occluded(ray)).toBe(want !== null);
      if (i < 200) expect(want).toEqual(brute.intersect(ray));
    }
    binary.resetCounters(); wide.resetCounters();
    for (let i = 0; i < 1000; i++) {
      const ray: Ray = { origin: [random() * 4 - 2, random() * 4 - 2, 3], direction: [random() - 0.5, random() - 0.5, -1] };
      binary.intersect(ray); wide.intersect(ray);
    }
    expect(wide.counters().nodesVisited).toBeLessThan(binary.counters().nodesVisited * 0.75);
    expect(wide.counters().trianglesTested).toBe(binary.counters().trianglesTested);
  });

  it("width 4 with triangleTest 'fast' uses the fast test, as width 2 does", () => {
    const mesh = randomSoup(3000, 4, 0.05);
    const a = new BVH(mesh, { triangleTest: 'fast' }), b = new BVH(mesh, { triangleTest: 'fast', width: 4 });
    const brute = new BruteForce(mesh, { triangleTest: 'fast' });
    const random = mulberry32(9);
    for (let i = 0; i < 500; i++) {
      const ray: Ray = { origin: [random() * 4 - 2, random() * 4 - 2, 3], direction: [random() - 0.5, random() - 0.5, -1] };
      expect(b.intersect(ray)).toEqual(a.intersect(ray));
      expect(b.intersect(ray)).toEqual(brute.intersect(ray));
    }
  });
});

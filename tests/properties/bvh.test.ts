/**
 * Properties of the BVH against brute force, over seeded random scenes and
 * rays: every builder x traversal x precision finds exactly BruteForce's
 * nearest hit (same triangle, same t) and the same any-hit answer; the stack
 * and skip traversals and the sphere tree agree; frustum culling returns
 * exactly the triangles whose boxes meet the frustum by the same test.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Ray, TriangleMesh } from '../../src/core/types';
import { BruteForce } from '../../src/core/brute/brute';
import { BVH } from '../../src/core/bvh/bvh';
import type { BvhBuilder } from '../../src/core/bvh/build';
import { BIN_SAMPLE } from '../../src/core/bvh/buildBinned';
import { traverseStack } from '../../src/core/bvh/traverseStack';
import { traverseSkip } from '../../src/core/bvh/traverseSkip';
import { buildSphereTree, traverseSphereTree } from '../../src/core/bvh/sphereTree';
import { classifyBox, cullFrustum, frustumFromCamera, packPlanes, OUTSIDE } from '../../src/core/bvh/frustum';
import { triangleBounds } from '../../src/core/geometry/mesh';
import { randomSoup } from '../../src/core/scenes/soup';

const BUILDERS: BvhBuilder[] = ['median', 'binned', 'sweep', 'lbvh'];
const coord = fc.double({ min: -2, max: 2, noNaN: true, noDefaultInfinity: true });
const vec = fc.tuple(coord, coord, coord);
/** A structure built directly takes directions whose largest component is at least 2^-200 (geometry/range.ts). */
const TINY = 2 ** -200;
const direction = vec.filter(([x, y, z]) => Math.max(Math.abs(x), Math.abs(y), Math.abs(z)) >= TINY);

/** A soup of random triangles, sometimes with shared vertices, duplicates and axis-aligned ones. */
const scene = fc.record({
  count: fc.integer({ min: 1, max: 60 }),
  seed: fc.integer({ min: 0, max: 1000 }),
  size: fc.constantFrom(0.05, 0.4, 1.5),
  flat: fc.boolean(),
  duplicate: fc.boolean(),
}).map(({ count, seed, size, flat, duplicate }): TriangleMesh => {
  const mesh = randomSoup(count, seed, size);
  if (flat) for (let i = 2; i < mesh.positions.length; i += 3) mesh.positions[i] = 0.25;
  if (duplicate) {
    const indices = new Uint32Array(mesh.indices.length * 2);
    indices.set(mesh.indices); indices.set(mesh.indices, mesh.indices.length);
    return { positions: mesh.positions, indices };
  }
  return mesh;
});

/** Rays from a random origin: towards a random point, or along an axis (zero components). */
const ray = fc.record({ origin: vec, direction, axis: fc.integer({ min: -1, max: 2 }), tMax: fc.constantFrom(Infinity, 1, 3) })
  .map(({ origin, direction: d, axis, tMax }): Ray => ({
    origin,
    direction: axis < 0 ? d : ([0, 1, 2].map((k) => (k === axis ? (Math.abs(d[k]) >= TINY ? d[k] : 1) : 0)) as [number, number, number]),
    tMax,
  }));

describe('BVH vs BruteForce', () => {
  for (const builder of BUILDERS) {
    for (const precision of ['float32', 'float64'] as const) {
      for (const traversal of ['stack', 'skip'] as const) {
        it(`${builder} / ${precision} / ${traversal}: same nearest hit and same any-hit`, () => {
          fc.assert(fc.property(scene, fc.array(ray, { minLength: 1, maxLength: 12 }), fc.integer({ min: 1, max: 16 }), (mesh, rays, leafSize) => {
            const bvh = new BVH(mesh, { builder, precision, traversal, leafSize });
            const brute = new BruteForce(mesh);
            for (const r of rays) {
              expect(bvh.intersect(r)).toEqual(brute.intersect(r));
              expect(bvh.occluded(r)).toBe(brute.occluded(r));
            }
          }), { seed: 42, numRuns: 40 });
        });
      }
    }
  }

  it("binned on the longest axis only, or on it first (binAxes 'longest', 'adaptive'): same nearest hit and any-hit", () => {
    fc.assert(fc.property(scene, fc.array(ray, { minLength: 1, maxLength: 12 }), fc.integer({ min: 1, max: 16 }), fc.constantFrom('longest', 'adaptive' as const), (mesh, rays, leafSize, binAxes) => {
      const bvh = new BVH(mesh, { builder: 'binned', binAxes, leafSize });
      const brute = new BruteForce(mesh);
      for (const r of rays) {
        expect(bvh.intersect(r)).toEqual(brute.intersect(r));
        expect(bvh.occluded(r)).toBe(brute.occluded(r));
      }
    }), { seed: 43, numRuns: 40 });
  });

  it(`nodes above BIN_SAMPLE primitives bin a sample, and the tree is still exact (${BIN_SAMPLE * 4} triangles)`, () => {
    const mesh = randomSoup(BIN_SAMPLE * 4, 5, 0.1);
    const brute = new BruteForce(mesh);
    const out = { t: 0, triangle: -1, u: 0, v: 0 };
    for (const binAxes of ['all', 'longest', 'adaptive'] as const) {
      const bvh = new BVH(mesh, { builder: 'binned', binAxes });
      fc.assert(fc.property(ray, (r) => {
        const expected = brute.intersect(r);
        // The caller's Hit object is filled and returned (no allocation a ray).
        const hit = bvh.intersect(r, out);
        expect(hit).toEqual(expected);
        if (hit) expect(hit).toBe(out);
      }), { seed: 44, numRuns: 200 });
    }
  });
});

describe('traversals agree', () => {
  it('stack, skip and sphere-tree traversals return identical hits', () => {
    fc.assert(fc.property(scene, fc.array(ray, { minLength: 1, maxLength: 10 }), fc.constantFrom(...BUILDERS), (mesh, rays, builder) => {
      const bvh = new BVH(mesh, { builder });
      const spheres = buildSphereTree(bvh);
      for (const r of rays) {
        const hit = traverseStack(bvh, r);
        expect(traverseSkip(bvh, r)).toEqual(hit);
        expect(traverseSphereTree(spheres, bvh, r)).toEqual(hit);
        expect(traverseSphereTree(spheres, bvh, r, true) !== null).toBe(hit !== null);
      }
    }), { seed: 42, numRuns: 60 });
  });
});

describe('frustum culling', () => {
  const camera = fc.record({
    position: fc.tuple(fc.double({ min: -4, max: 4, noNaN: true }), fc.double({ min: -4, max: 4, noNaN: true }), fc.double({ min: -4, max: 4, noNaN: true })),
    target: vec,
    fov: fc.double({ min: 5, max: 150, noNaN: true }),
    aspect: fc.double({ min: 0.3, max: 3, noNaN: true }),
    near: fc.double({ min: 0.01, max: 1, noNaN: true }),
    depth: fc.double({ min: 0.1, max: 10, noNaN: true }),
  }).filter((c) => Math.hypot(c.target[0] - c.position[0], c.target[1] - c.position[1], c.target[2] - c.position[2]) > 1e-3
    && Math.abs(c.target[1] - c.position[1]) < 0.99 * Math.hypot(c.target[0] - c.position[0], c.target[1] - c.position[1], c.target[2] - c.position[2]));

  it('returns exactly the triangles whose boxes meet the frustum (the same conservative box test, by brute force)', () => {
    fc.assert(fc.property(scene, camera, fc.constantFrom(...BUILDERS), fc.constantFrom('float32' as const, 'float64' as const), (mesh, c, builder, precision) => {
      const planes = frustumFromCamera({ position: c.position, target: c.target, up: [0, 1, 0], fov: c.fov, aspect: c.aspect, near: c.near, far: c.near + c.depth });
      const bvh = new BVH(mesh, { builder, precision });
      const result = cullFrustum(bvh, planes);
      const packed = packPlanes(planes), boxes = triangleBounds(mesh), where = { plane: -1 };
      const expected: number[] = [];
      for (let t = 0; t < boxes.length / 6; t++) {
        const b = 6 * t;
        if (classifyBox(packed, 6, boxes[b], boxes[b + 1], boxes[b + 2], boxes[b + 3], boxes[b + 4], boxes[b + 5], where) !== OUTSIDE) expected.push(t);
      }
      expect(Array.from(result.triangles)).toEqual(expected);
      expect(result.nodesCulled + result.nodesAccepted).toBeLessThanOrEqual(result.nodesTested);
    }), { seed: 42, numRuns: 80 });
  });
});

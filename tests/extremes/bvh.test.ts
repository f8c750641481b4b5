/**
 * The BVH on degenerate and extreme input: builds terminate (identical
 * centroids, zero extent on an axis, a million triangles in one plane), huge
 * and tiny coordinates still give BruteForce's hits, and bad input throws a
 * RangeError or TypeError that names the problem.
 */
import { describe, expect, it } from 'vitest';
import type { Ray, TriangleMesh } from '../../src/core/types';
import { BruteForce } from '../../src/core/brute/brute';
import { BVH } from '../../src/core/bvh/bvh';
import type { BvhBuilder } from '../../src/core/bvh/build';
import { isLeaf, leafCount } from '../../src/core/bvh/layout';
import { cullFrustum, frustumFromCamera } from '../../src/core/bvh/frustum';
import { buildBvh2D } from '../../src/core/bvh/bvh2d';
import { mulberry32 } from '../../src/core/random';
import { randomSoup } from '../../src/core/scenes/soup';

const BUILDERS: BvhBuilder[] = ['median', 'binned', 'sweep', 'lbvh'];

function maxLeaf(bvh: BVH): number {
  let max = 0;
  for (let n = 0; n < bvh.nodes.nodeCount; n++) if (isLeaf(bvh.nodes, n)) max = Math.max(max, leafCount(bvh.nodes, n));
  return max;
}

function copies(count: number): TriangleMesh {
  return { positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array(3 * count).map((_, i) => i % 3) };
}

function expectSameHits(mesh: TriangleMesh, bvh: BVH, rays: Ray[]): void {
  const brute = new BruteForce(mesh);
  for (const r of rays) {
    expect(bvh.intersect(r)).toEqual(brute.intersect(r));
    expect(bvh.occluded(r)).toBe(brute.occluded(r));
  }
}

describe('degenerate scenes terminate with leaves of at most leafSize', () => {
  for (const builder of BUILDERS) {
    it(`${builder}: 5000 identical triangles (one centroid)`, () => {
      const mesh = copies(5000);
      const bvh = new BVH(mesh, { builder, leafSize: 4 });
      expect(maxLeaf(bvh)).toBeLessThanOrEqual(4);
      expect(bvh.stats().maxDepth).toBeLessThanOrEqual(Math.ceil(Math.log2(5000)) + 1);
      // Every copy is hit at the same t: the lowest index wins, as in BruteForce.
      expectSameHits(mesh, bvh, [{ origin: [0.2, 0.2, -1], direction: [0, 0, 1] }, { origin: [0.2, 0.2, 1], direction: [0, 0, -1] }]);
    });

    it(`${builder}: centroids on one line (zero extent on two axes)`, () => {
      const positions: number[] = [];
      for (let i = 0; i < 500; i++) positions.push(-1, -1, i * 0.01, 1, -1, i * 0.01, 0, 2, i * 0.01);
      const mesh = { positions: new Float64Array(positions), indices: Uint32Array.from({ length: 1500 }, (_, i) => i) };
      const bvh = new BVH(mesh, { builder, leafSize: 3 });
      expect(maxLeaf(bvh)).toBeLessThanOrEqual(3);
      expectSameHits(mesh, bvh, [{ origin: [0, 0, -1], direction: [0, 0, 1] }, { origin: [0, 0, 2.345], direction: [0, 0, -1] }, { origin: [5, 0, 1.234], direction: [-1, 0, 0] }]);
    });
  }

  it('a million triangles in one plane build (binned SAH) and answer like brute force', () => {
    const n = 1_000_000, random = mulberry32(3);
    const positions = new Float32Array(9 * n);
    for (let t = 0; t < n; t++) {
      const x = random() * 100, y = random() * 100;
      positions.set([x, y, 0, x + 0.1, y, 0, x, y + 0.1, 0], 9 * t);
    }
    const mesh = { positions, indices: Uint32Array.from({ length: 3 * n }, (_, i) => i) };
    const bvh = new BVH(mesh, { builder: 'binned' });
    expect(maxLeaf(bvh)).toBeLessThanOrEqual(4);
    expect(bvh.stats().maxDepth).toBeLessThan(64);
    const a = 9 * 123_456;
    expectSameHits(mesh, bvh, [
      { origin: [positions[a] + 0.02, positions[a + 1] + 0.02, 5], direction: [0, 0, -1] },
      { origin: [50, 50, -5], direction: [0.01, 0.02, 1] },
      { origin: [-1, 50, 0], direction: [1, 0, 0] }, // in the plane: no hit (the test skips rays in a triangle's plane)
    ]);
  });
});

describe('extreme coordinates', () => {
  for (const scale of [1e-30, 1e-6, 1e6, 1e30]) {
    for (const precision of ['float32', 'float64'] as const) {
      it(`scale ${scale}, ${precision}: same hits as brute force`, () => {
        const soup = randomSoup(400, 5, 0.3);
        const positions = new Float64Array(soup.positions.length);
        for (let i = 0; i < positions.length; i++) positions[i] = soup.positions[i] * scale;
        const mesh = { positions, indices: soup.indices };
        const random = mulberry32(11);
        const rays: Ray[] = [];
        for (let i = 0; i < 60; i++) {
          const o: [number, number, number] = [(random() * 4 - 2) * scale, (random() * 4 - 2) * scale, (random() * 4 - 2) * scale];
          const d: [number, number, number] = [random() - 0.5 - o[0] / scale / 4, random() - 0.5 - o[1] / scale / 4, random() - 0.5 - o[2] / scale / 4];
          rays.push({ origin: o, direction: d });
        }
        for (const builder of BUILDERS) expectSameHits(mesh, new BVH(mesh, { builder, precision }), rays);
      });
    }
  }

  it('axis-parallel rays through flat boxes (0 * Infinity in the slab test) are not lost', () => {
    const mesh = randomSoup(300, 8, 0.2);
    for (let i = 1; i < mesh.positions.length; i += 3) mesh.positions[i] = 0.5; // every triangle in y = 0.5
    const bvh = new BVH(mesh, {});
    const rays: Ray[] = [];
    for (let i = 0; i < 50; i++) rays.push({ origin: [i / 25 - 1, 2, (i * 7 % 50) / 25 - 1], direction: [0, -1, 0] });
    for (let i = 0; i < 20; i++) rays.push({ origin: [-2, 0.5, i / 10 - 1], direction: [1, 0, 0] }); // in the plane
    expectSameHits(mesh, bvh, rays);
    expectSameHits(mesh, new BVH(mesh, { traversal: 'skip', precision: 'float64' }), rays);
  });

  it('an empty mesh builds an empty tree that nothing hits', () => {
    const mesh = { positions: new Float32Array(0), indices: new Uint32Array(0) };
    const bvh = new BVH(mesh, {});
    expect(bvh.stats()).toMatchObject({ nodes: 0, leaves: 0 });
    expect(bvh.intersect({ origin: [0, 0, 0], direction: [1, 0, 0] })).toBeNull();
    expect(new BVH(mesh, { traversal: 'skip' }).occluded({ origin: [0, 0, 0], direction: [1, 0, 0] })).toBe(false);
    expect(cullFrustum(bvh, frustumFromCamera({ position: [0, 0, 0], target: [1, 0, 0], up: [0, 1, 0], fov: 60, aspect: 1, near: 0.1, far: 10 })).triangles.length).toBe(0);
  });
});

describe('bad input throws, naming the problem', () => {
  const good = randomSoup(10, 1);

  it('non-finite coordinates', () => {
    const positions = good.positions.slice();
    positions[7] = NaN;
    expect(() => new BVH({ positions, indices: good.indices })).toThrow(RangeError);
    expect(() => new BVH({ positions, indices: good.indices })).toThrow(/vertex 2 has a non-finite y/);
    positions[7] = Infinity;
    expect(() => new BVH({ positions, indices: good.indices })).toThrow(/non-finite/);
  });

  it('an index past the vertex array', () => {
    const indices = good.indices.slice();
    indices[4] = 999;
    expect(() => new BVH({ positions: good.positions, indices })).toThrow(/vertex index 999, past the 30 vertices/);
  });

  it('a zero ray direction, a NaN origin, tMin > tMax', () => {
    const bvh = new BVH(good, {});
    expect(() => bvh.intersect({ origin: [0, 0, 0], direction: [0, 0, 0] })).toThrow(/direction is the zero vector/);
    expect(() => bvh.occluded({ origin: [0, 0, 0], direction: [0, 0, 0] })).toThrow(RangeError);
    expect(() => new BVH(good, { traversal: 'skip' }).intersect({ origin: [NaN, 0, 0], direction: [1, 0, 0] })).toThrow(/origin\[0\]/);
    expect(() => bvh.intersect({ origin: [0, 0, 0], direction: [1, 0, 0], tMin: 2, tMax: 1 })).toThrow(/tMin/);
  });

  it('bad options', () => {
    expect(() => new BVH(good, { builder: 'octree' as unknown as BvhBuilder })).toThrow(/options.builder must be/);
    expect(() => new BVH(good, { bins: 1 })).toThrow(/options.bins must be an integer from 2 to 256/);
    expect(() => new BVH(good, { leafSize: 17 })).toThrow(/options.leafSize must be an integer from 1 to 16/);
    expect(() => new BVH(good, { binAxes: 'diagonal' as never })).toThrow(/options.binAxes must be 'all' or 'longest'/);
    expect(() => new BVH(good, { leafSize: '4' as unknown as number })).toThrow(TypeError);
    expect(() => new BVH(good, { precision: 'float16' as 'float32' })).toThrow(/options.precision/);
    expect(() => new BVH(good, { traversal: 'queue' as 'stack' })).toThrow(/options.traversal/);
    expect(() => new BVH(null as unknown as TriangleMesh)).toThrow(TypeError);
  });

  it('bad cameras and planes', () => {
    const camera = { position: [0, 0, 0] as [number, number, number], target: [1, 0, 0] as [number, number, number], up: [0, 1, 0] as [number, number, number], fov: 60, aspect: 1, near: 0.1, far: 10 };
    expect(() => frustumFromCamera({ ...camera, fov: 180 })).toThrow(/camera.fov/);
    expect(() => frustumFromCamera({ ...camera, near: 0 })).toThrow(/camera.near/);
    expect(() => frustumFromCamera({ ...camera, far: 0.05 })).toThrow(/camera.far/);
    expect(() => frustumFromCamera({ ...camera, target: [0, 0, 0] })).toThrow(/zero length/);
    expect(() => frustumFromCamera({ ...camera, up: [1, 0, 0] })).toThrow(/parallel/);
    expect(() => frustumFromCamera({ ...camera, position: [NaN, 0, 0] })).toThrow(/camera.position\[0\]/);
    const bvh = new BVH(good, {});
    expect(() => cullFrustum(bvh, [])).toThrow(TypeError);
    expect(() => cullFrustum(bvh, [[0, 0, 0, 1]])).toThrow(/zero normal/);
    expect(() => cullFrustum(bvh, [[1, 0, NaN, 1]])).toThrow(/planes\[0\]\[2\]/);
  });

  it('bad 2D items', () => {
    expect(() => buildBvh2D([{ min: [0, 0], max: [-1, 1] }])).toThrow(/min must not exceed max/);
    expect(() => buildBvh2D([{ centre: [0, 0], radius: -1 }])).toThrow(/radius/);
    expect(() => buildBvh2D([{ min: [0, NaN], max: [1, 1] }])).toThrow(/items\[0\].min\[1\]/);
    expect(() => buildBvh2D('boxes' as unknown as [])).toThrow(TypeError);
  });
});

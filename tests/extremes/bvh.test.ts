/**
 * The BVH on degenerate and extreme input: builds terminate (identical
 * centroids, zero extent on an axis, a million triangles in one plane), huge
 * and tiny coordinates still give BruteForce's hits, and bad input throws a
 * RangeError or TypeError that names the problem. Then the contract of
 * issue 11: hits behind the origin (tMin < 0), the tie rule at equal t, the
 * build budget (options.maxBytes, worst scenes in a child process), the
 * options schema, and the query counters.
 */
import { describe, expect, it } from 'vitest';
import type { Hit, Ray, TriangleMesh, Vec3 } from '../../src/core/types';
import { BruteForce } from '../../src/core/brute/brute';
import { BVH, type BvhOptions } from '../../src/core/bvh/bvh';
import type { BvhBuilder } from '../../src/core/bvh/build';
import { isLeaf, leafCount } from '../../src/core/bvh/layout';
import { BVH_SCHEMA } from '../../src/core/bvh/schema';
import { traverseStack } from '../../src/core/bvh/traverseStack';
import { buildSphereTree, traverseSphereTree } from '../../src/core/bvh/sphereTree';
import { cullFrustum, frustumFromCamera } from '../../src/core/bvh/frustum';
import { buildBvh2D } from '../../src/core/bvh/bvh2d';
import { mulberry32 } from '../../src/core/random';
import { mergeMeshes, randomSoup } from '../../src/core/scenes/soup';
import { catchToReport, runIsolated } from '../helpers/isolated';
import { agreeWithin } from '../core/bvh/tolerance';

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
  // Within the range a BVH built directly takes (geometry/range.ts: beyond it the registry rescales, tests/extremes/range.test.ts).
  for (const scale of [1e-24, 1e-6, 1e6, 1e24]) {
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
    expect(() => new BVH(good, { builder: 'octree' as unknown as BvhBuilder })).toThrow(/options.builder of the bvh must be one of 'median', 'binned', 'sweep', 'lbvh', got "octree"/);
    expect(() => new BVH(good, { bins: 1 })).toThrow(/options.bins of the bvh must be an integer from 2 to 256, got 1/);
    expect(() => new BVH(good, { leafSize: 17 })).toThrow(/options.leafSize of the bvh must be an integer from 1 to 16, got 17/);
    expect(() => new BVH(good, { binAxes: 'diagonal' as never })).toThrow(/options.binAxes of the bvh must be one of 'all', 'longest', 'adaptive'/);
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

// ---- Issue 11 ----

const PRECISIONS = ['float32', 'float64'] as const;
const TRAVERSALS = ['stack', 'skip'] as const;

/** Every builder x precision x traversal, with the given leaf size. */
function everyConfig(leafSize = 4): BvhOptions[] {
  const out: BvhOptions[] = [];
  for (const builder of BUILDERS) for (const precision of PRECISIONS) for (const traversal of TRAVERSALS) out.push({ builder, precision, traversal, leafSize });
  return out;
}

/** The six walls of a box, two triangles a wall; `flip` cuts each wall along its other diagonal. */
function room(min: Vec3, max: Vec3, flip = false): TriangleMesh {
  const positions = new Float64Array(24);
  for (let c = 0; c < 8; c++) {
    positions[3 * c] = c & 4 ? max[0] : min[0];
    positions[3 * c + 1] = c & 2 ? max[1] : min[1];
    positions[3 * c + 2] = c & 1 ? max[2] : min[2];
  }
  const walls = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]];
  const indices: number[] = [];
  for (const [a, b, c, d] of walls) indices.push(...(flip ? [a, b, d, b, c, d] : [a, b, c, a, c, d]));
  return { positions, indices: Uint32Array.from(indices) };
}

/** Rays from random points of [-r, r]^3 in random directions, with the given tMin. */
function raysFrom(count: number, seed: number, r: number, tMin?: number): Ray[] {
  const random = mulberry32(seed), rays: Ray[] = [];
  while (rays.length < count) {
    const direction: Vec3 = [random() - 0.5, random() - 0.5, random() - 0.5];
    const origin: Vec3 = [(random() * 2 - 1) * r, (random() * 2 - 1) * r, (random() * 2 - 1) * r];
    if (direction.some((d) => d !== 0)) rays.push(tMin === undefined ? { origin, direction } : { origin, direction, tMin });
  }
  return rays;
}

/** Brute force's answers to `rays`: the nearest hit (as JSON, to compare) and the any-hit. */
function bruteAnswers(mesh: TriangleMesh, rays: Ray[]): { hit: string; occluded: boolean }[] {
  const brute = new BruteForce(mesh);
  return rays.map((r) => ({ hit: JSON.stringify(brute.intersect(r)), occluded: brute.occluded(r) }));
}

/** For each configuration, how many rays the BVH answers differently from brute force (nearest hit, or any-hit): all zero. */
function expectAgreement(mesh: TriangleMesh, configs: BvhOptions[], rays: Ray[]): void {
  const expected = bruteAnswers(mesh, rays);
  for (const options of configs) {
    const bvh = new BVH(mesh, options);
    let wrong = 0;
    rays.forEach((r, i) => { if (JSON.stringify(bvh.intersect(r)) !== expected[i].hit || bvh.occluded(r) !== expected[i].occluded) wrong++; });
    expect(wrong, JSON.stringify(options)).toBe(0);
  }
}

describe('rays with tMin < 0 find the hits behind the origin, as brute force does', () => {
  it('a closed box seen from inside with tMin = -1e6: every ray hits the wall behind it', () => {
    const box = room([-3, -2, -4], [5, 6, 3]);
    const rays = raysFrom(200, 21, 1.5, -1e6);
    const brute = new BruteForce(box);
    // The oracle itself: behind the origin, so the nearest hit at t >= tMin is at a negative t.
    for (const r of rays) expect(brute.intersect(r)!.t).toBeLessThan(0);
    expectAgreement(box, everyConfig(1), rays);
  });

  it('a single triangle at t = -1 (a flat root box behind the origin)', () => {
    const mesh = { positions: new Float64Array([-1, -1, -1, 1, -1, -1, 0, 1, -1]), indices: new Uint32Array([0, 1, 2]) };
    const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1], tMin: -10 };
    for (const options of everyConfig()) {
      const bvh = new BVH(mesh, options);
      expect(bvh.intersect(ray), JSON.stringify(options)).toEqual({ t: -1, triangle: 0, u: expect.any(Number), v: expect.any(Number) });
      expect(bvh.intersect(ray)).toEqual(new BruteForce(mesh).intersect(ray));
      expect(bvh.occluded(ray)).toBe(true);
      expect(bvh.occluded({ ...ray, tMin: -0.5 })).toBe(false);
    }
    const bvh = new BVH(mesh, {});
    expect(traverseSphereTree(buildSphereTree(bvh), bvh, ray)).toMatchObject({ t: -1, triangle: 0 });
  });

  it('random rays with tMin in [-4, 0) through a soup of flat and tilted triangles agree with brute force (and the sphere tree with the box tree)', () => {
    const mesh = randomSoup(300, 8, 0.4);
    // Every other triangle lies in a plane z = const: flat boxes, whose entry and exit are one t.
    for (let t = 0; t < 300; t += 2) mesh.positions[9 * t + 5] = mesh.positions[9 * t + 8] = mesh.positions[9 * t + 2];
    // Each ray starts a little past a point of a random triangle and looks away from it:
    // that triangle is behind the origin, at t between -2 and -0.5.
    const random = mulberry32(5), p = mesh.positions, rays: Ray[] = [];
    for (let i = 0; i < 150; i++) {
      const tri = Math.floor(random() * 300), u = random() * 0.5, v = random() * 0.5, s = 0.5 + 1.5 * random();
      const d: Vec3 = [random() - 0.5, random() - 0.5, random() - 0.5];
      const o = [0, 1, 2].map((k) => p[9 * tri + k] * (1 - u - v) + p[9 * tri + 3 + k] * u + p[9 * tri + 6 + k] * v + s * d[k]) as Vec3;
      rays.push({ origin: o, direction: d, tMin: -4 * random() });
    }
    // One triangle a leaf, so that the flat triangles have flat leaf boxes.
    expectAgreement(mesh, everyConfig(1), rays);
    const bvh = new BVH(mesh, {});
    const spheres = buildSphereTree(bvh);
    for (const r of rays) expect(traverseSphereTree(spheres, bvh, r)).toEqual(bvh.intersect(r));
  });
});

describe('ties at equal t go to the lower triangle index, in both traversals', () => {
  it('duplicate triangles with different indices in different leaves (a room twice, a soup between)', () => {
    const walls = room([-7.3, -1.1, -9.7], [13.1, 5.9, 4.3]);
    const mesh = mergeMeshes([walls, randomSoup(200, 1, 0.5), walls]);
    const rays = raysFrom(300, 5, 1);
    const brute = new BruteForce(mesh);
    // Every ray from inside ends on a wall or the soup; a wall's two copies tie, and brute force gives
    // the first copy (0..11), never the second (212..223).
    for (const r of rays) expect(brute.intersect(r)!.triangle).toBeLessThan(212);
    expectAgreement(mesh, [...everyConfig(1), ...everyConfig(4)], rays);
    // The sphere tree on the same partition keeps the same rule.
    const bvh = new BVH(mesh, { leafSize: 1 });
    const spheres = buildSphereTree(bvh);
    for (const r of rays) expect(traverseSphereTree(spheres, bvh, r)).toEqual(brute.intersect(r));
  });

  it('a stadium of coincident walls: the same room three times, once cut along the other diagonals, a teapot-sized soup inside', () => {
    const min: Vec3 = [-50, -1, -50], max: Vec3 = [50, 99, 50];
    const mesh = mergeMeshes([room(min, max, true), randomSoup(300, 3, 0.3), room(min, max), room(min, max, true)]);
    const rays = raysFrom(300, 17, 1.2);
    expectAgreement(mesh, [...everyConfig(1), ...everyConfig(4)], rays);
  });

});

describe('the build budget: options.maxBytes counts nodes, leaf order, leaf indices and every builder\'s scratch', () => {
  const n = 2000;
  const mesh = randomSoup(n, 4, 0.1);

  /** The least options.maxBytes with which the build succeeds (bisection: builds of 2000 triangles are quick). */
  function leastBudget(options: BvhOptions): number {
    let lo = 0, hi = 1 << 26;
    while (hi - lo > 1) {
      const mid = Math.floor((lo + hi) / 2);
      try { new BVH(mesh, { ...options, maxBytes: mid }); hi = mid; } catch (e) { expect(e).toBeInstanceOf(RangeError); lo = mid; }
    }
    return hi;
  }

  it('a budget below what the build needs is refused, naming maxBytes, what grew and what to change', () => {
    expect(() => new BVH(mesh, { maxBytes: 1000 })).toThrow(/^the bvh build needs more than options\.maxBytes = 1000 bytes \(0\.0 MiB\): the boxes of 2000 triangles brought it to 0\.0 MiB\..*precision 'float32'.*or raise options\.maxBytes$/);
    expect(() => new BVH(mesh, { maxBytes: 6 * 4 * n + 1000 })).toThrow(/room for 3999 nodes \(2 x 2000 triangles - 1\)/);
  });

  it('every builder counts its scratch: the least budget that builds is the finished arrays plus what the build keeps meanwhile', () => {
    for (const precision of PRECISIONS) {
      const box = precision === 'float32' ? 4 : 8, node = precision === 'float32' ? 32 : 56;
      // Every build holds the triangles' boxes (6 numbers each) and room for 2n - 1 nodes while it runs.
      const scratch = 6 * box * n + node * (2 * n - 1);
      for (const builder of BUILDERS) {
        const least = leastBudget({ builder, precision });
        const finished = new BVH(mesh, { builder, precision }).stats().bytes;
        expect(least, `${builder} ${precision}`).toBeGreaterThan(scratch + finished);
        // Within the small extras counted by hand (the build's stack of ranges, the depth pass) for median and binned.
        if (builder === 'median' || builder === 'binned') expect(least).toBeLessThan(scratch + finished + 8 * 16 * 64 + 8 * n);
      }
      // The sweep keeps three sorted lists (4 bytes a triangle each), a copy of the boxes, a cost per
      // position (8), a side flag (1) and a partition buffer (4), and sorts with a key (8) and a plain
      // array with the sort's own buffer (2 x 8): all of that is in its least budget.
      expect(leastBudget({ builder: 'sweep', precision })).toBeGreaterThanOrEqual(scratch + 4 * n + (12 + 6 * box + 8 + 1 + 4 + 8 + 16) * n);
      // The LBVH keeps a Morton code a triangle (4) and radix-sorts with a second code and two orders
      // (3 x 4), a histogram of 1024 counts, and copies of the boxes and of the leaf order.
      expect(leastBudget({ builder: 'lbvh', precision })).toBeGreaterThanOrEqual(scratch + 4 * n + 4 * n + 12 * n + 4096 + 6 * box * n + 4 * n);
    }
  });

  it('the worst scenes build in a child process with a 256 MB heap: 10^5 identical triangles and 10^5 slivers through one point', () => {
    const result = runIsolated<{ ok: boolean; value?: unknown[]; name?: string; message?: string }[]>(`
      import { BVH } from '@src/core/bvh/bvh';
      import { BruteForce } from '@src/core/brute/brute';
      import { mulberry32 } from '@src/core/random';
      ${catchToReportMany}
      const n = 100_000;
      // 10^5 copies of one triangle: one centroid, no plane separates anything.
      const same = { positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array(3 * n).map((_, i) => i % 3) };
      // 10^5 long thin triangles in random directions, each with the origin inside it.
      const random = mulberry32(7), p = new Float64Array(9 * n);
      for (let t = 0; t < n; t++) {
        let ux = random() - 0.5, uy = random() - 0.5, uz = random() - 0.5; const l = Math.hypot(ux, uy, uz); ux /= l; uy /= l; uz /= l;
        // w: a short vector across the sliver (perpendicular to u).
        let wx = uy, wy = -ux, wz = 0; if (Math.abs(uz) > 0.9) { wx = 0; wy = uz; wz = -uy; }
        const m = 1e-3 / Math.hypot(wx, wy, wz); wx *= m; wy *= m; wz *= m;
        p.set([-10 * ux - wx, -10 * uy - wy, -10 * uz - wz, 10 * ux - wx, 10 * uy - wy, 10 * uz - wz, wx, wy, wz], 9 * t);
      }
      const slivers = { positions: p, indices: Uint32Array.from({ length: 3 * n }, (_, i) => i) };
      const rays = [
        { origin: [0.2, 0.2, -1], direction: [0, 0, 1] }, { origin: [-0.5, -0.5, -0.5], direction: [1, 1, 1] },
        { origin: [3, -2, 1], direction: [-3, 2, -1] }, { origin: [5, 5, 5], direction: [1, 0, 0] },
      ];
      for (const [name, mesh] of [['identical', same], ['slivers', slivers]]) {
        const brute = new BruteForce(mesh), expected = rays.map((r) => brute.intersect(r));
        for (const builder of ['median', 'binned', 'sweep', 'lbvh']) {
          attempt(() => {
            const bvh = new BVH(mesh, { builder });
            const s = bvh.stats();
            return [name, builder, s.maxDepth, rays.every((r, i) => JSON.stringify(bvh.intersect(r)) === JSON.stringify(expected[i]))];
          });
          // A small budget is refused at once, with a message, instead of growing the heap.
          attempt(() => new BVH(mesh, { builder, maxBytes: 4 << 20 }));
        }
      }
      done();
    `, { heapMb: 256, timeoutMs: 60_000 });
    expect(result.outcome, result.stderr).toBe('ok');
    const reports = result.value!;
    expect(reports).toHaveLength(16);
    for (let i = 0; i < 16; i += 2) {
      const built = reports[i], refused = reports[i + 1];
      expect(built.ok, JSON.stringify(built)).toBe(true);
      const [, , depth, same] = built.value as [string, string, number, boolean];
      expect(depth).toBeLessThanOrEqual(64);
      expect(same).toBe(true);
      expect(refused).toMatchObject({ ok: false, name: 'RangeError', message: expect.stringMatching(/options\.maxBytes = 4194304 bytes/) });
    }
  });
});

/** Like catchToReport, but collects every attempt and reports them all at the end (one child process for many builds). */
const catchToReportMany = `
const reports: unknown[] = [];
function attempt(f: () => unknown) {
  try { reports.push({ ok: true, value: f() }); }
  catch (e) { const err = e as Error; reports.push({ ok: false, name: err.name, message: err.message }); }
}
function done() { report(reports); }
`;
void catchToReport;

describe('options are declared once, as BVH_SCHEMA, and checked against it', () => {
  const good = randomSoup(10, 1);

  it('the schema lists every option, with the defaults the BVH uses', () => {
    const bvh = new BVH(good);
    expect(Object.keys(BVH_SCHEMA).sort()).toEqual(Object.keys(bvh.options).sort());
    expect(Object.keys(BVH_SCHEMA).sort()).toEqual(['binAxes', 'bins', 'builder', 'leafSize', 'maxBytes', 'precision', 'traversal', 'triangleTest', 'triangles', 'width']);
    for (const [name, spec] of Object.entries(BVH_SCHEMA)) {
      expect(bvh.options[name as keyof typeof bvh.options], name).toBe(spec.default);
      expect(spec.doc.length, name).toBeGreaterThan(20);
    }
    expect(bvh.options.maxBytes).toBe(256 * 1024 * 1024);
  });

  it('an unknown key is refused by name, with the nearest name for a typo', () => {
    expect(() => new BVH(good, { leafsize: 8 } as BvhOptions)).toThrow(TypeError);
    expect(() => new BVH(good, { leafsize: 8 } as BvhOptions)).toThrow(/options\.leafsize is not a bvh option\. Did you mean leafSize\?/);
    expect(() => new BVH(good, { maxLeafSize: 8 } as BvhOptions)).toThrow(/options\.maxLeafSize is not a bvh option/);
    expect(() => buildBvh2D([{ min: [0, 0], max: [1, 1] }], { leafsize: 2 } as BvhOptions)).toThrow(/options\.leafsize is not a bvh option/);
  });

  it('null and undefined mean all defaults; a number or a string is a TypeError', () => {
    const ray: Ray = { origin: [-2, 0.1, 0.05], direction: [1, 0.02, 0.01] };
    const reference = new BVH(good, {});
    for (const options of [null, undefined]) {
      const bvh = new BVH(good, options);
      expect(bvh.options).toEqual(reference.options);
      expect(bvh.intersect(ray)).toEqual(reference.intersect(ray));
    }
    for (const bad of [5, 'x', [1], true]) {
      expect(() => new BVH(good, bad as unknown as BvhOptions), String(bad)).toThrow(TypeError);
      expect(() => new BVH(good, bad as unknown as BvhOptions)).toThrow(/options of the bvh must be a plain object/);
    }
  });

  it('wrong kinds are TypeErrors and values out of range RangeErrors, naming the option and the range', () => {
    expect(() => new BVH(good, { bins: '16' as unknown as number })).toThrow(/options\.bins of the bvh must be a number, got "16"/);
    expect(() => new BVH(good, { leafSize: 2.5 })).toThrow(RangeError);
    expect(() => new BVH(good, { maxBytes: 0 })).toThrow(/options\.maxBytes of the bvh must be a number greater than 0/);
    expect(() => new BVH(good, { maxBytes: NaN })).toThrow(RangeError);
    expect(() => new BVH(good, { traversal: 5 as unknown as 'stack' })).toThrow(TypeError);
    // { key: undefined } is the default, as in a spread of optional fields.
    expect(new BVH(good, { leafSize: undefined }).options.leafSize).toBe(4);
  });
});

describe('counters(): nodes entered, boxes tested, triangles tested, added up over every query', () => {
  /** Four triangles facing the x axis at x = 0, 2, 4, 6 (the unit tests' row). */
  const row: TriangleMesh = {
    positions: new Float64Array([0, 0, 0, 0, 1, 0, 0, 0, 1, 2, 0, 0, 2, 1, 0, 2, 0, 1, 4, 0, 0, 4, 1, 0, 4, 0, 1, 6, 0, 0, 6, 1, 0, 6, 0, 1]),
    indices: Uint32Array.from({ length: 12 }, (_, i) => i),
  };
  const along: Ray = { origin: [-1, 0.25, 0.25], direction: [1, 0, 0] };

  for (const traversal of TRAVERSALS) {
    it(`${traversal}: one ray along the row enters nodes 0, 1 and the first leaf, tests 5 boxes and 1 triangle`, () => {
      const bvh = new BVH(row, { builder: 'median', leafSize: 1, traversal });
      expect(bvh.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
      expect(bvh.intersect(along)).toMatchObject({ t: 1, triangle: 0 });
      // Stack: the root's box, then both children of node 0 and of node 1; nodes 3 and 4 are culled.
      // Skip: nodes 0, 1, 2 hit, 3 and 4 missed (their boxes start beyond the hit).
      expect(bvh.counters()).toEqual({ nodesVisited: 3, boxesTested: 5, trianglesTested: 1 });
      // A ray that misses the root's box tests one box and enters nothing.
      bvh.intersect({ origin: [-1, 5, 5], direction: [1, 0, 0] });
      expect(bvh.counters()).toEqual({ nodesVisited: 3, boxesTested: 6, trianglesTested: 1 });
      // occluded() counts too; intersect(ray, out) fills out.
      expect(bvh.occluded(along)).toBe(true);
      const out: Hit = { t: 0, triangle: -1, u: 0, v: 0 };
      expect(bvh.intersect(along, out)).toBe(out);
      // occluded() stops at the first hit: the stack walk has tested the root's box and both children
      // of nodes 0 and 1 (5) by then, the skip walk only the boxes of nodes 0, 1 and 2 (3).
      expect(bvh.counters()).toEqual({ nodesVisited: 9, boxesTested: traversal === 'stack' ? 16 : 14, trianglesTested: 3 });
      // counters() is a copy; resetCounters() starts again from zero.
      const copy = bvh.counters();
      copy.nodesVisited = 1000;
      expect(bvh.counters().nodesVisited).toBe(9);
      bvh.resetCounters();
      expect(bvh.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
    });
  }

  it('over many rays, the counters are the sums of the walks\' own counts, and an empty tree counts nothing', () => {
    const mesh = randomSoup(500, 3, 0.2);
    const bvh = new BVH(mesh, {});
    const sum = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };
    const rays = raysFrom(100, 4, 2);
    for (const r of rays) { bvh.intersect(r); traverseStack(bvh, r, false, undefined, sum); }
    expect(bvh.counters()).toEqual(sum);
    // Every inner node entered tests two boxes, and the root's box is tested once a ray.
    expect(sum.boxesTested).toBeGreaterThan(sum.nodesVisited);
    expect(sum.trianglesTested).toBeGreaterThan(0);
    const empty = new BVH({ positions: new Float32Array(0), indices: new Uint32Array(0) });
    empty.intersect(rays[0]);
    expect(empty.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
  });
});

describe("width 4 and precomputed triangles at the extremes, and their bad options", () => {
  // The largest and smallest scales a BVH built directly takes (2^±100, geometry/range.ts), and between.
  const scales = [2 ** -88, 1e-24, 1e-6, 1, 1e6, 1e24, 2 ** 88];
  function scaled(scale: number): { mesh: TriangleMesh; rays: Ray[] } {
    const soup = randomSoup(400, 5, 0.3);
    const positions = Float64Array.from(soup.positions, (x) => x * scale);
    const random = mulberry32(11);
    const rays: Ray[] = [];
    for (let i = 0; i < 200; i++) {
      const o: Vec3 = [(random() * 4 - 2) * scale, (random() * 4 - 2) * scale, (random() * 4 - 2) * scale];
      rays.push({ origin: o, direction: [random() - 0.5 - o[0] / scale / 4, random() - 0.5 - o[1] / scale / 4, random() - 0.5 - o[2] / scale / 4] });
    }
    return { mesh: { positions, indices: soup.indices }, rays };
  }

  for (const scale of scales) {
    it(`scale ${scale}: width 4 gives brute force's hits exactly; precomputed within the documented tolerance`, () => {
      const { mesh, rays } = scaled(scale);
      for (const precision of ['float32', 'float64'] as const) {
        if (precision === 'float32' && Math.abs(Math.log2(scale)) > 85) continue; // float32 boxes refuse 2^±90 (tested above)
        expectSameHits(mesh, new BVH(mesh, { width: 4, precision }), rays);
        const pre = new BVH(mesh, { width: 4, precision, triangles: 'precomputed' }), pre2 = new BVH(mesh, { precision, triangles: 'precomputed' });
        const brute = new BruteForce(mesh);
        let hits = 0;
        for (const ray of rays) {
          const want = brute.intersect(ray);
          if (want) hits++;
          expect(agreeWithin(mesh, ray, pre.intersect(ray), want), JSON.stringify(ray)).toBeNull();
          expect(agreeWithin(mesh, ray, pre2.intersect(ray), want), JSON.stringify(ray)).toBeNull();
        }
        expect(hits).toBeGreaterThan(20);
      }
    });
  }

  it('an empty mesh and a one-leaf mesh: width 4 and precomputed answer as brute force', () => {
    const empty = { positions: new Float32Array(0), indices: new Uint32Array(0) };
    expect(new BVH(empty, { width: 4, triangles: 'precomputed' }).intersect({ origin: [0, 0, 0], direction: [1, 0, 0] })).toBeNull();
    const one: TriangleMesh = { positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array([0, 1, 2]) };
    const ray: Ray = { origin: [0.25, 0.25, -1], direction: [0, 0, 1] };
    expect(new BVH(one, { width: 4 }).intersect(ray)).toEqual(new BruteForce(one).intersect(ray));
    expect(new BVH(one, { width: 4, triangles: 'precomputed' }).intersect(ray)).toEqual({ t: 1, triangle: 0, u: 0.25, v: 0.25 });
  });

  it('degenerate triangles (zero area) are never hit by the precomputed test, as by the watertight one', () => {
    const mesh: TriangleMesh = { positions: new Float64Array([0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), indices: new Uint32Array([0, 1, 2, 3, 4, 5]) };
    const bvh = new BVH(mesh, { triangles: 'precomputed', width: 4 });
    expect(bvh.intersect({ origin: [0.5, 0, -1], direction: [0, 0, 1] })).toBeNull();
    expect(bvh.intersect({ origin: [-1, 0, 0], direction: [1, 0, 0] })).toBeNull();
  });

  it('a bad width is a RangeError naming 2 or 4; a bad triangles a RangeError naming its values; wrong kinds TypeErrors', () => {
    for (const width of [3, 1, 8, 2.5, 0, -4]) expect(() => new BVH(randomSoup(10), { width: width as 2 })).toThrow(RangeError);
    expect(() => new BVH(randomSoup(10), { width: 3 as 2 })).toThrow(/^options\.width of the bvh must be 2 or 4, got 3$/);
    expect(() => new BVH(randomSoup(10), { width: '4' as unknown as 4 })).toThrow(TypeError);
    expect(() => new BVH(randomSoup(10), { triangles: 'baked' as 'indexed' })).toThrow(/^options\.triangles of the bvh must be one of 'indexed', 'precomputed', got "baked"$/);
    expect(() => new BVH(randomSoup(10), { triangles: 1 as unknown as 'indexed' })).toThrow(TypeError);
  });

  it('stats() and the budget count the wide nodes and the precomputed triangles', () => {
    const mesh = randomSoup(2000, 4, 0.1);
    const plain = new BVH(mesh), wide = new BVH(mesh, { width: 4 }), pre = new BVH(mesh, { triangles: 'precomputed' });
    const w = wide.stats(), p = pre.stats();
    expect(w.wideNodeBytes).toBe(wide.wide!.nodeCount * 112);
    expect(w.bytes).toBe(plain.stats().bytes + w.wideNodeBytes);
    expect(p.precomputedTriangleBytes).toBe(2000 * 96);
    expect(p.bytes).toBe(plain.stats().bytes + 2000 * 96);
    expect(plain.stats()).toMatchObject({ wideNodeBytes: 0, precomputedTriangleBytes: 0 });
    // A budget that fits the plain tree but not the extra arrays is refused, naming them.
    const least = (options: BvhOptions) => {
      let lo = 0, hi = 1 << 26;
      while (hi - lo > 1) { const mid = Math.floor((lo + hi) / 2); try { new BVH(mesh, { ...options, maxBytes: mid }); hi = mid; } catch { lo = mid; } }
      return hi;
    };
    const base = least({});
    // The transforms and wide nodes are counted after the build's scratch is given back: they raise the least budget, by less than their size.
    expect(least({ triangles: 'precomputed' })).toBeGreaterThan(base);
    expect(least({ width: 4 })).toBeGreaterThan(base);
    expect(() => new BVH(mesh, { triangles: 'precomputed', maxBytes: base })).toThrow(/precomputed transforms of 2000 triangles/);
    expect(() => new BVH(mesh, { width: 4, maxBytes: base })).toThrow(/the 4-wide nodes/);
  });
});

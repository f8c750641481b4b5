/**
 * The kd-tree on degenerate and hostile input: builds terminate (and stay
 * small) when nothing can be separated, or stop at options.maxBytes with a
 * RangeError when references multiply; rays in split planes and rays with
 * tMin < 0 find their hits; k nearest and radius search answer at 1e±300 as
 * at scale 1; options are checked by the one schema validator; and bad input
 * throws an error that names the problem.
 */
import { describe, expect, it } from 'vitest';
import { BruteForce } from '../../src/core/brute/brute';
import { bruteKNearest, bruteRadius } from '../../src/core/brute/points';
import { accelerators } from '../../src/core/accelerators';
import {
  KD_STRATEGIES, KdScene2, KdTreeAccelerator, buildKdPointTree, kNearest, radiusSearch,
} from '../../src/core/kdtree';
import { KDTREE_SCHEMA } from '../../src/core/kdtree/schema';
import { runIsolated } from '../helpers/isolated';
import { SLIVERS_SCRIPT, type Attempt } from '../helpers/worst-scenes';
import { randomSoup, transformMesh } from '../../src/core/scenes/soup';
import { randomRays, rayAt } from '../../src/core/scenes/rays';
import { meshBounds } from '../../src/core/geometry/mesh';
import type { Hit, Ray, TriangleMesh, Vec3 } from '../../src/core/types';

function copies(tri: number[], n: number): TriangleMesh {
  const positions = new Float32Array(9 * n), indices = new Uint32Array(3 * n);
  for (let t = 0; t < n; t++) { positions.set(tri, 9 * t); indices.set([3 * t, 3 * t + 1, 3 * t + 2], 3 * t); }
  return { positions, indices };
}

function agreesWithBrute(mesh: TriangleMesh, rays: Ray[], options: Record<string, unknown>): void {
  const kd = new KdTreeAccelerator(mesh, options), brute = new BruteForce(mesh);
  for (const r of rays) {
    const a = kd.intersect(r), b = brute.intersect(r);
    expect(a?.t, JSON.stringify({ r, options })).toBe(b?.t);
    expect(kd.occluded(r)).toBe(b !== null);
  }
}

describe('kd-tree builds terminate on degenerate input', () => {
  it('10^5 copies of one triangle: every strategy makes a single leaf, no reference blow-up', () => {
    const mesh = copies([0, 0, 0, 1, 0, 0, 0, 1, 0.5], 100_000);
    for (const strategy of KD_STRATEGIES) {
      const s = new KdTreeAccelerator(mesh, { strategy }).stats();
      expect(s.references, strategy).toBe(100_000);
      expect(s.nodes, strategy).toBeLessThanOrEqual(3);
    }
  });

  it('all primitives at one point (zero-area triangles, and points)', () => {
    const mesh = copies([0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5], 2000);
    for (const strategy of KD_STRATEGIES) {
      const s = new KdTreeAccelerator(mesh, { strategy }).stats();
      expect([s.nodes, s.references], strategy).toEqual([1, 2000]);
    }
    const pts: [number, number][] = Array.from({ length: 500 }, () => [0.25, 0.75]);
    for (const strategy of KD_STRATEGIES) {
      const pt = buildKdPointTree(pts, { strategy });
      expect(pt.tree.nodeCount, strategy).toBe(1);
      expect(kNearest(pt, [0, 0], 3).indices).toEqual([0, 1, 2]);
      expect(radiusSearch(pt, [0.25, 0.75], 0).indices.length).toBe(500);
    }
  });

  it('a flat scene (every triangle in z = 0) and triangles lying in the split planes', () => {
    const flat = randomSoup(400, 5, 0.2);
    for (let i = 2; i < flat.positions.length; i += 3) flat.positions[i] = 0;
    // A lattice of axis-aligned triangles in the planes x, y, z = k / 4: the planes the centre build splits at.
    const lattice: number[] = [];
    for (let k = 0; k <= 4; k++) {
      const c = k / 4;
      lattice.push(c, 0, 0, c, 1, 0, c, 0, 1); // in x = c
      lattice.push(0, c, 0, 1, c, 0, 0, c, 1); // in y = c
      lattice.push(0, 0, c, 1, 0, c, 0, 1, c); // in z = c
    }
    const planes: TriangleMesh = { positions: new Float64Array(lattice), indices: new Uint32Array(lattice.length / 3).map((_, i) => i) };
    const rays: Ray[] = [];
    for (let i = 0; i < 25; i++) {
      const a = (i % 5) / 4, b = ((i * 3) % 5) / 4;
      rays.push({ origin: [a, b, -1], direction: [0, 0, 1] }); // along the lattice lines: in two split planes at once
      rays.push({ origin: [-1, a, b], direction: [1, 0, 0] });
      rays.push({ origin: [a, -1, 0], direction: [0, 1, 0] }); // in the flat scene's plane
      rays.push({ origin: [-1, -0.5 + i / 25, 2], direction: [1, 0.02 * i, -1] });
    }
    for (const strategy of KD_STRATEGIES) {
      for (const precision of ['float32', 'float64']) {
        agreesWithBrute(flat, rays, { strategy, precision });
        agreesWithBrute(planes, rays, { strategy, precision, leafSize: 1 });
      }
    }
  });

  it('a depth limit of 0 gives one leaf; a huge and a tiny scene still agree with brute force', () => {
    const soup = randomSoup(300, 8, 0.1);
    expect(new KdTreeAccelerator(soup, { maxDepth: 0 }).stats().nodes).toBe(1);
    for (const scale of [1e20, 1e-20]) {
      const mesh = transformMesh(soup, scale, [scale, -scale, 0]);
      const set = randomRays(meshBounds(mesh), 100, 3);
      const rays: Ray[] = Array.from({ length: set.count }, (_, i) => rayAt(set, i, { origin: [0, 0, 0], direction: [0, 0, 0] }));
      for (const strategy of KD_STRATEGIES) agreesWithBrute(mesh, rays, { strategy });
    }
  });

  it('2D scenes: rays along segment lines and box edges', () => {
    const segments = Array.from({ length: 20 }, (_, i) => ({ a: [i / 20, 0] as [number, number], b: [i / 20, 1] as [number, number] }));
    const boxes = Array.from({ length: 20 }, (_, i) => ({ min: [i / 20, 0] as [number, number], max: [i / 20 + 0.05, 0.5] as [number, number] }));
    for (const strategy of KD_STRATEGIES) {
      const s = new KdScene2({ segments }, { strategy }), b = new KdScene2({ boxes }, { strategy });
      for (let i = 0; i < 20; i++) {
        for (const ray of [{ origin: [i / 20, -1, 0], direction: [0, 1, 0] }, { origin: [-1, i / 40, 0], direction: [1, 0, 0] }, { origin: [-1, 0.5, 0], direction: [1, 0, 0] }] as Ray[]) {
          expect(s.intersect(ray)?.t, strategy).toBe(s.intersectBrute(ray)?.t);
          expect(b.intersect(ray)?.t, strategy).toBe(b.intersectBrute(ray)?.t);
        }
      }
    }
  });
});

describe('kd-tree bad input', () => {
  const good = randomSoup(10, 1);
  it('rejects NaN and infinite coordinates, and an index past the vertex array', () => {
    const nan = { positions: good.positions.slice(), indices: good.indices };
    nan.positions[4] = NaN;
    expect(() => new KdTreeAccelerator(nan)).toThrow(RangeError);
    expect(() => new KdTreeAccelerator(nan)).toThrow(/vertex 1 has a non-finite y coordinate \(NaN\)/);
    const inf = { positions: good.positions.slice(), indices: good.indices };
    inf.positions[0] = Infinity;
    expect(() => new KdTreeAccelerator(inf)).toThrow(/non-finite x coordinate \(Infinity\)/);
    const past = { positions: good.positions, indices: good.indices.slice() };
    past.indices[5] = 1000;
    expect(() => new KdTreeAccelerator(past)).toThrow(/vertex index 1000, past the 30 vertices/);
    expect(() => new KdScene2({ boxes: [{ min: [0, NaN], max: [1, 1] }] })).toThrow(/boxes\[0\]\.min\[1\] must be a finite number, got NaN/);
    expect(() => buildKdPointTree([[0, 0], [Infinity, 1]])).toThrow(/points\[1\]\[0\] must be a finite number, got Infinity/);
  });

  it('rejects a zero ray direction and a NaN origin', () => {
    const kd = new KdTreeAccelerator(good);
    expect(() => kd.intersect({ origin: [0, 0, 0], direction: [0, 0, 0] })).toThrow(/ray.direction is the zero vector/);
    expect(() => kd.occluded({ origin: [NaN, 0, 0], direction: [1, 0, 0] })).toThrow(/ray.origin\[0\] must be a finite number/);
  });

  it('rejects k <= 0, a negative or NaN radius and a query of the wrong dimension', () => {
    const pt = buildKdPointTree([[0, 0], [1, 1]]);
    expect(() => kNearest(pt, [0, 0], 0)).toThrow(/k must be an integer from 1/);
    expect(() => kNearest(pt, [0, 0], -3)).toThrow(RangeError);
    expect(() => kNearest(pt, [0, 0], 1.5)).toThrow(RangeError);
    expect(() => radiusSearch(pt, [0, 0], -1)).toThrow(/radius must be at least 0, got -1/);
    expect(() => radiusSearch(pt, [0, 0], NaN)).toThrow(/radius must be a finite number, got NaN/);
    expect(() => kNearest(pt, [0, 0, 0], 1)).toThrow(/query must be an array of 2 numbers/);
    expect(() => kNearest(pt, [0, NaN], 1)).toThrow(/query\[1\] must be a finite number/);
  });

  it('rejects unknown options and out-of-range option values', () => {
    expect(() => new KdTreeAccelerator(good, { strategy: 'octree' })).toThrow(/options.strategy of the kdtree must be one of 'centre', 'median', 'sah', 'binned', 'vvh', got "octree"/);
    expect(() => new KdTreeAccelerator(good, { bins: 1 })).toThrow(/options.bins of the kdtree must be an integer from 2 to 1024, got 1/);
    expect(() => new KdTreeAccelerator(good, { maxDepth: -1 })).toThrow(/options.maxDepth/);
    expect(() => new KdTreeAccelerator(good, { precision: 'float16' })).toThrow(/options.precision/);
    expect(() => new KdTreeAccelerator(good, { leafsize: 3 })).toThrow(TypeError);
    expect(() => new KdTreeAccelerator(good, { traversalCost: NaN })).toThrow(/options.traversalCost of the kdtree must be a number from 0 to 1000000, got NaN/);
    expect(() => new KdTreeAccelerator(good, { strategy: 'vvh', radius: 0 })).toThrow(/options.radius of the kdtree must be a number greater than 0/);
  });
});

describe('kd-tree build budgets (options.maxBytes) hold on slivers through one point', () => {
  it.each([500, 2000])('%i slivers: centre, median and vvh stop with a RangeError naming maxBytes; sah and binned answer right', (n) => {
    const run = runIsolated<{ refused: Attempt[]; answered: Attempt[] }>(`
      import { KdTreeAccelerator } from '@src/core/kdtree';
      import { BruteForce } from '@src/core/brute/brute';
      ${SLIVERS_SCRIPT}
      const mesh = slivers(${n});
      const attempt = (f: () => unknown): { ok: boolean; name?: string; message?: string; value?: unknown } => {
        try { return { ok: true, value: f() }; } catch (e) { return { ok: false, name: (e as Error).name, message: (e as Error).message }; }
      };
      // A small budget, so the refusal comes fast; the default (256 MiB) ends the same way, only later.
      const refused = ${n === 500 ? "['centre', 'median', 'vvh']" : "['centre']"}.map((strategy) =>
        attempt(() => new KdTreeAccelerator(mesh, { strategy, maxBytes: 4 * 2 ** 20 }).stats().references));
      const brute = new BruteForce(mesh);
      const answered = ['sah', 'binned'].map((strategy) => attempt(() => {
        const kd = new KdTreeAccelerator(mesh, { strategy });
        let wrong = 0;
        for (let i = 0; i < 100; i++) {
          const ray = { origin: [Math.sin(i) * 2, Math.cos(i * 1.7) * 2, 2] as [number, number, number], direction: [-Math.sin(i), -Math.cos(i * 1.7), -1] as [number, number, number] };
          const a = kd.intersect(ray), b = brute.intersect(ray);
          if (a?.t !== b?.t || a?.triangle !== b?.triangle) wrong++;
        }
        return wrong;
      }));
      report({ refused, answered });
    `, { heapMb: 256, timeoutMs: 60_000 });
    expect(run.outcome, run.stderr.slice(-2000)).toBe('ok');
    for (const r of run.value!.refused) {
      expect(r.ok, JSON.stringify(r)).toBe(false);
      expect(r.name).toBe('RangeError');
      expect(r.message).toMatch(/the kd-tree build needs more than options\.maxBytes = 4194304 bytes \(4\.0 MiB\): .* raise options\.maxBytes/);
    }
    for (const a of run.value!.answered) expect(a).toEqual({ ok: true, value: 0 });
  });

  it('the budget counts the finished tree and the work list: a tiny budget is refused, the default is plenty for a small scene', () => {
    const soup = randomSoup(2000, 3);
    for (const strategy of KD_STRATEGIES) {
      expect(() => new KdTreeAccelerator(soup, { strategy, maxBytes: 10_000 }), strategy).toThrow(RangeError);
      expect(() => new KdTreeAccelerator(soup, { strategy, maxBytes: 10_000 }), strategy).toThrow(/options\.maxBytes = 10000 bytes/);
      const s = new KdTreeAccelerator(soup, { strategy }).stats();
      // Enough for the tree's own buffer, refused a little below what the build needs on top of it.
      expect(() => new KdTreeAccelerator(soup, { strategy, maxBytes: s.bytes })).toThrow(RangeError);
    }
    expect(() => new KdTreeAccelerator(soup, { maxBytes: 0 })).toThrow(/options.maxBytes of the kdtree must be a number greater than 0, got 0/);
    expect(() => new KdTreeAccelerator(soup, { maxBytes: '1e9' })).toThrow(TypeError);
  });
});

describe('kd-tree rays with tMin < 0 find the hits behind the origin, as brute force does', () => {
  const one: TriangleMesh = { positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array([0, 1, 2]) };

  it('a single triangle at t = -1 (a flat root cell), every strategy and precision', () => {
    const ray: Ray = { origin: [0.2, 0.2, 1], direction: [0, 0, 1], tMin: -10 };
    const expected = new BruteForce(one).intersect(ray);
    expect(expected).toMatchObject({ t: -1, triangle: 0 });
    for (const strategy of KD_STRATEGIES) {
      for (const precision of ['float32', 'float64']) {
        const kd = new KdTreeAccelerator(one, { strategy, precision });
        expect(kd.intersect(ray), `${strategy} ${precision}`).toEqual(expected);
        expect(kd.occluded(ray)).toBe(true);
        expect(kd.occluded({ ...ray, tMin: -0.5 })).toBe(false);
      }
    }
  });

  it('a closed box seen from inside with tMin = -1e6: the hit behind the origin, the same as brute force for every ray', () => {
    const p = [-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1];
    const f = [0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6, 0, 5, 1, 0, 4, 5, 3, 2, 6, 3, 6, 7, 0, 3, 7, 0, 7, 4, 1, 5, 6, 1, 6, 2];
    const box: TriangleMesh = { positions: new Float64Array(p), indices: new Uint32Array(f) };
    const brute = new BruteForce(box);
    const kds = KD_STRATEGIES.flatMap((strategy) => ['float32', 'float64'].map((precision) => new KdTreeAccelerator(box, { strategy, precision, leafSize: 1 })));
    let behind = 0;
    for (let i = 0; i < 400; i++) {
      const ray: Ray = { origin: [0.5 * Math.sin(i), 0.3 * Math.cos(2 * i), 0.1], direction: [Math.sin(1.1 * i), Math.cos(0.7 * i), Math.sin(0.3 * i + 1)], tMin: -1e6 };
      const expected = brute.intersect(ray);
      if (expected && expected.t < 0) behind++;
      for (const kd of kds) expect(kd.intersect(ray)).toEqual(expected);
    }
    expect(behind).toBe(400);
  });

  it('random soups and tMin from -1e9 to -0.5, tMax finite or not', () => {
    const mesh = randomSoup(600, 11, 0.2), brute = new BruteForce(mesh);
    const set = randomRays(meshBounds(mesh), 300, 5);
    const kds = KD_STRATEGIES.map((strategy) => new KdTreeAccelerator(mesh, { strategy }));
    for (let i = 0; i < set.count; i++) {
      const r = rayAt(set, i, { origin: [0, 0, 0], direction: [0, 0, 0] });
      const ray: Ray = { origin: [...r.origin], direction: [...r.direction], tMin: i % 2 ? -1e9 : -0.5, tMax: i % 3 ? Infinity : 0.3 };
      const expected = brute.intersect(ray);
      for (const kd of kds) {
        expect(kd.intersect(ray)).toEqual(expected);
        expect(kd.occluded(ray)).toBe(expected !== null);
      }
    }
  });
});

describe('kd-tree k nearest and radius search at the ends of the float64 range', () => {
  // Points and queries on a grid of 1/64 in [-1, 1]: scaled by any power of two from 2^-1000 to 2^1000 they stay
  // normal numbers, so the scaled scene is exactly the scene at scale 1, and so must every answer be.
  const lattice = (seed: number, n: number): Vec3[] => {
    let x = seed;
    const next = () => { x = (x * 69069 + 1) % 4294967296; return Math.floor((x / 4294967296) * 129) - 64; };
    return Array.from({ length: n }, () => [next() / 64, next() / 64, next() / 64]);
  };
  const points = lattice(3, 400), queries = lattice(9, 30);
  // 2^532 ~ 1.4e160, 2^-565 ~ 1.5e-170, 2^997 ~ 1.3e300, 2^-997 ~ 7.5e-301: the scales, as powers of two.
  const scales = [2 ** 532, 2 ** -565, 2 ** 997, 2 ** -997];

  it.each(scales)('scale %d: the same indices as at scale 1 and the distances times the scale, for every strategy', (scale) => {
    for (const strategy of KD_STRATEGIES) {
      const base = buildKdPointTree(points, { strategy, leafSize: 2 });
      const scaled = buildKdPointTree(points.map((p) => p.map((c) => c * scale) as Vec3), { strategy, leafSize: 2 });
      for (const q of queries) {
        const qs = q.map((c) => c * scale);
        const near = kNearest(base, q, 7), far = kNearest(scaled, qs, 7);
        expect(far.indices, strategy).toEqual(near.indices);
        expect(far.distances).toEqual(near.distances.map((d) => d * scale));
        const r = near.distances[3];
        const inside = radiusSearch(base, q, r), farInside = radiusSearch(scaled, qs, r * scale);
        expect(farInside.indices).toEqual(inside.indices);
        expect(farInside.distances).toEqual(inside.distances.map((d) => d * scale));
        expect(inside.indices.length).toBeGreaterThanOrEqual(3); // sqrt and square may round the fourth out, alike at both scales
      }
    }
  });

  it.each(scales)('scale %d: the brute-force oracle answers as at scale 1 too (it shared the fault)', (scale) => {
    const xyz = new Float64Array(points.flat()), xyzScaled = xyz.map((c) => c * scale);
    const tree = buildKdPointTree(xyzScaled);
    for (const q of queries) {
      const qs = q.map((c) => c * scale) as Vec3;
      const near = bruteKNearest(xyz, q, 7), far = bruteKNearest(xyzScaled, qs, 7);
      expect(far.indices).toEqual(near.indices);
      expect(far.distances).toEqual(near.distances.map((d) => d * scale));
      const r = near.distances[5];
      expect(bruteRadius(xyzScaled, qs, r * scale).indices).toEqual(bruteRadius(xyz, q, r).indices);
      // And the kd-tree and the oracle agree there.
      expect(kNearest(tree, qs, 7)).toEqual(far);
    }
  });

  it('a tree built far out is built in a frame: float32 splits do not overflow, and the tree has real splits', () => {
    const big = buildKdPointTree(points.map((p) => p.map((c) => c * 2 ** 997) as Vec3), { strategy: 'median', leafSize: 2 });
    const small = buildKdPointTree(points, { strategy: 'median', leafSize: 2 });
    expect(big.tree.nodeCount).toBe(small.tree.nodeCount);
    expect(big.frame).toBe(-997);
    expect(small.frame).toBe(0);
  });

  it('a query far beyond the points: all at about the same distance, nothing overflows to Infinity', () => {
    const pt = buildKdPointTree(points);
    const result = kNearest(pt, [1e300, 0, 0], 3);
    expect(result.distances.every(Number.isFinite)).toBe(true);
    expect(result).toEqual(bruteKNearest(new Float64Array(points.flat()), [1e300, 0, 0], 3));
  });
});

describe('kd-tree options: one schema, one validator', () => {
  const good = randomSoup(50, 2);

  it('KDTREE_SCHEMA declares every option with its default; null means all defaults', () => {
    expect(Object.keys(KDTREE_SCHEMA).sort()).toEqual(['bins', 'costModel', 'dims', 'emptyBonus', 'emptyCost', 'intersectionCost', 'leafSize',
      'maxBytes', 'maxDepth', 'precision', 'radius', 'strategy', 'traversalCost', 'triangleTest'].sort());
    expect(KDTREE_SCHEMA.strategy.values).toEqual(KD_STRATEGIES);
    expect(KDTREE_SCHEMA.maxBytes.default).toBe(256 * 2 ** 20);
    const fromNull = new KdTreeAccelerator(good, null).stats(), fromNothing = new KdTreeAccelerator(good).stats();
    expect(fromNull).toEqual(fromNothing);
    expect(accelerators.kdtree(good, null as unknown as undefined).stats()).toMatchObject(fromNothing);
    expect(buildKdPointTree([[0, 0], [1, 1]], null).tree.nodeCount).toBe(buildKdPointTree([[0, 0], [1, 1]]).tree.nodeCount);
  });

  it('5, a string or an array instead of an options object is a TypeError, in every entry point', () => {
    const pts: [number, number][] = [[0, 0], [1, 1]];
    for (const bad of [5, 'x', [1]] as unknown[]) {
      const o = bad as Record<string, unknown>;
      expect(() => new KdTreeAccelerator(good, o)).toThrow(/options of the kdtree must be a plain object/);
      expect(() => accelerators.kdtree(good, o)).toThrow(TypeError);
      expect(() => new KdScene2({ boxes: [{ min: [0, 0], max: [1, 1] }] }, o)).toThrow(TypeError);
      expect(() => buildKdPointTree(pts, o)).toThrow(TypeError);
    }
  });

  it('unknown keys are refused by name in every entry point (the point tree and 2D scenes once took them silently)', () => {
    expect(() => new KdScene2({ boxes: [{ min: [0, 0], max: [1, 1] }] }, { leafsize: 2 } as never)).toThrow(/options.leafsize is not a kdtree option. Did you mean leafSize\?/);
    expect(() => buildKdPointTree([[0, 0]], { strategi: 'median' } as never)).toThrow(/options.strategi is not a kdtree option/);
    expect(() => accelerators.kdtree(good, { maxLeafSize: 4 })).toThrow(/options.maxLeafSize is not a kdtree option/);
  });
});

describe('kd-tree: the one accelerator contract (ties, out, counters)', () => {
  it('at equal t the lower triangle index wins: copies of one triangle at many indices, spread over cells', () => {
    // Triangle 2k+1 is a copy of 2k shifted... no: every odd index repeats the even one before it, and a large
    // second layer repeats them all, so every hit is a tie between two or more indices in different leaves.
    const soup = randomSoup(300, 4, 0.15);
    const positions = new Float64Array([...soup.positions, ...soup.positions]);
    const n = soup.indices.length / 3;
    // Reversed order in the first half: the copy with the lower index is the later one in the soup.
    const indices = new Uint32Array(6 * n);
    for (let t = 0; t < n; t++) {
      indices.set(soup.indices.subarray(3 * (n - 1 - t), 3 * (n - t)).map((v) => v + soup.positions.length / 3), 3 * t);
      indices.set(soup.indices.subarray(3 * t, 3 * t + 3), 3 * (n + t));
    }
    const mesh: TriangleMesh = { positions, indices };
    const brute = new BruteForce(mesh);
    const set = randomRays(meshBounds(mesh), 400, 2);
    let hits = 0;
    for (const strategy of KD_STRATEGIES) {
      const kd = new KdTreeAccelerator(mesh, { strategy, leafSize: 1 });
      for (let i = 0; i < set.count; i++) {
        const ray = rayAt(set, i, { origin: [0, 0, 0], direction: [0, 0, 0] });
        const expected = brute.intersect(ray);
        if (expected) { hits++; expect(expected.triangle).toBeLessThan(n); }
        expect(kd.intersect(ray)).toEqual(expected);
      }
    }
    expect(hits).toBeGreaterThan(100);
  });

  it('intersect(ray, out) writes the hit into out and returns it; a miss returns null and leaves out alone', () => {
    const kd = new KdTreeAccelerator({ positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array([0, 1, 2]) });
    const out: Hit = { t: -7, triangle: -7, u: -7, v: -7 };
    const hit = kd.intersect({ origin: [0.25, 0.25, 1], direction: [0, 0, -1] }, out);
    expect(hit).toBe(out);
    expect(out).toEqual({ t: 1, triangle: 0, u: 0.25, v: 0.25 });
    expect(kd.intersect({ origin: [5, 5, 1], direction: [0, 0, -1] }, out)).toBeNull();
    expect(out.t).toBe(1);
  });

  it('counters(): nodes visited, boxes tested (the root cell, one a ray), triangles tested; resetCounters() zeroes them', () => {
    const mesh = randomSoup(500, 6, 0.1);
    const kd = new KdTreeAccelerator(mesh, { strategy: 'sah' });
    expect(kd.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
    const set = randomRays(meshBounds(mesh), 50, 8);
    for (let i = 0; i < set.count; i++) kd.intersect(rayAt(set, i, { origin: [0, 0, 0], direction: [0, 0, 0] }));
    const c = kd.counters();
    expect(c.boxesTested).toBe(50);
    expect(c.nodesVisited).toBeGreaterThanOrEqual(50);
    expect(c.trianglesTested).toBeGreaterThan(0);
    // Far fewer tests than brute force's 500 a ray: the tree works.
    expect(c.trianglesTested).toBeLessThan(50 * 500 / 4);
    kd.resetCounters();
    expect(kd.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
  });
});

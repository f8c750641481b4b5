/**
 * The BIH on degenerate and hostile input: builds terminate fast and within
 * options.maxBytes (identical triangles, slivers through a point), rays at
 * the numerical edges and with tMin < 0 agree with brute force, options go
 * through the one schema validator, and the accelerator contract holds.
 */
import { describe, expect, it } from 'vitest';
import type { Hit, Ray, TriangleMesh, Vec3 } from '../../src/core/types';
import { Bih, Bih2 } from '../../src/core/bih/bih';
import { buildBih } from '../../src/core/bih/build';
import { BIH_SCHEMA } from '../../src/core/bih/schema';
import type { BihTree } from '../../src/core/bih/tree';
import { accelerators } from '../../src/core/accelerators';
import type { RangeSafeAccelerator } from '../../src/core/rangeSafe';
import { runIsolated } from '../helpers/isolated';
import { SLIVERS_SCRIPT, type Attempt } from '../helpers/worst-scenes';
import { BruteForce } from '../../src/core/brute/brute';
import { randomSoup, transformMesh } from '../../src/core/scenes/soup';
import { randomRays, rayAt } from '../../src/core/scenes/rays';
import { meshBounds } from '../../src/core/geometry/mesh';

function agree(mesh: TriangleMesh, rays: Ray[], options = {}): number {
  const bih = new Bih(mesh, options), brute = new BruteForce(mesh);
  let hits = 0;
  for (const r of rays) {
    const expected = brute.intersect(r);
    expect(bih.intersect(r)).toEqual(expected);
    expect(bih.occluded(r)).toBe(brute.occluded(r));
    if (expected) hits++;
  }
  return hits;
}

function copies(n: number, tri: number[]): TriangleMesh {
  const positions = new Float32Array(9 * n), indices = new Uint32Array(3 * n);
  for (let i = 0; i < n; i++) { positions.set(tri, 9 * i); indices.set([3 * i, 3 * i + 1, 3 * i + 2], 3 * i); }
  return { positions, indices };
}

describe('BIH builds terminate on degenerate input', () => {
  it('200,000 identical triangles: one leaf (the candidate box cannot be halved), nearest = lowest index', () => {
    const mesh = copies(200_000, [0, 0, 0, 1, 0, 0, 0, 1, 0]);
    const bih = new Bih(mesh);
    expect(bih.stats()).toMatchObject({ nodes: 1, leaves: 1, maxDepth: 0 });
    expect(bih.intersect({ origin: [0.2, 0.2, 1], direction: [0, 0, -1] })).toMatchObject({ t: 1, triangle: 0 });
  });

  it('all items at one point, and boxes of zero width on every axis', () => {
    const point = new Float64Array(6 * 1000).fill(0.5);
    expect(buildBih(point).nodeCount).toBe(1);
    // Flat boxes spread on x only.
    const flat = new Float64Array(6 * 1000);
    for (let i = 0; i < 1000; i++) flat.set([i / 1000, 0, 0, i / 1000, 0, 0], 6 * i);
    const tree = buildBih(flat);
    for (let n = 0; n < tree.nodeCount; n++) if (!tree.isLeaf(n)) expect(tree.axis(n)).toBe(0);
    expect(tree.stats().items).toBe(1000);
  });

  it('clusters of duplicates mixed with spread triangles', () => {
    const dup = copies(500, [0.1, 0.1, 0.1, 0.2, 0.1, 0.1, 0.1, 0.2, 0.1]);
    const soup = randomSoup(500, 3, 0.3);
    const positions = new Float32Array([...dup.positions, ...soup.positions]);
    const indices = new Uint32Array([...dup.indices, ...Array.from(soup.indices, (i) => i + 1500)]);
    const mesh = { positions, indices };
    const rays = randomRays(meshBounds(mesh), 300, 4), r: Ray = { origin: [0, 0, 0], direction: [1, 0, 0] };
    const list = Array.from({ length: rays.count }, (_, i) => { rayAt(rays, i, r); return { origin: [...r.origin] as Vec3, direction: [...r.direction] as Vec3 }; });
    expect(agree(mesh, list)).toBeGreaterThan(50);
  });
});

describe('numerical extremes of the traversal', () => {
  const grid: TriangleMesh = (() => {
    // A 10 x 10 grid of unit squares in z = 0 (two triangles each): shared edges and vertices everywhere, and clip planes on them.
    const positions: number[] = [], indices: number[] = [];
    for (let y = 0; y <= 10; y++) for (let x = 0; x <= 10; x++) positions.push(x, y, 0);
    for (let y = 0; y < 10; y++) for (let x = 0; x < 10; x++) {
      const a = y * 11 + x;
      indices.push(a, a + 1, a + 12, a, a + 12, a + 11);
    }
    return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices) };
  })();

  it('rays along the axes, with zero and negative-zero components, through edges and vertices', () => {
    const rays: Ray[] = [];
    for (const x of [0, 0.5, 1, 3, 9.999, 10]) for (const y of [0, 0.25, 5, 10]) {
      rays.push({ origin: [x, y, 5], direction: [0, 0, -1] }, { origin: [x, y, 5], direction: [-0, -0, -2] });
      rays.push({ origin: [x, y, 0], direction: [1, 0, 0] }, { origin: [x, y, 0], direction: [0, -1, -0] }); // in the plane: edge-on
      rays.push({ origin: [x, y, -3], direction: [0.5, -0.25, 1] });
    }
    expect(agree(grid, rays)).toBeGreaterThan(40);
    // A closed grid is watertight: every vertical ray onto it hits.
    const bih = new Bih(grid);
    for (const x of [0, 1, 2.5, 7, 10]) for (const y of [0, 3, 3.5, 10]) expect(bih.intersect({ origin: [x, y, 1], direction: [0, 0, -1] })).not.toBeNull();
  });

  it('a ray lying exactly in a clip plane', () => {
    const mesh = randomSoup(400, 6);
    const bih = new Bih(mesh);
    const tree = bih.tree;
    const rays: Ray[] = [];
    for (let n = 0; n < tree.nodeCount && rays.length < 60; n++) {
      if (tree.isLeaf(n)) continue;
      const axis = tree.axis(n);
      for (const clip of [tree.clipL(n), tree.clipR(n)]) {
        if (!Number.isFinite(clip)) continue;
        const origin: Vec3 = [-2, -2, -2], direction: Vec3 = [1, 0.7, 0.4];
        origin[axis] = clip; direction[axis] = 0;
        rays.push({ origin, direction });
      }
    }
    agree(mesh, rays);
  });

  it('subnormal direction components: the BIH never reports a non-finite t and agrees with every finite brute-force hit', () => {
    const mesh = randomSoup(300, 2, 0.3);
    const bih = new Bih(mesh), brute = new BruteForce(mesh);
    for (const tiny of [5e-324, -5e-324, 1e-310, 1e-300]) {
      for (let i = 0; i < 40; i++) {
        const r: Ray = { origin: [-2, -1 + i / 20, -0.5 + (i % 7) / 7], direction: [1, tiny, -tiny] };
        const got = bih.intersect(r), expected = brute.intersect(r);
        if (got) expect(Number.isFinite(got.t)).toBe(true);
        if (expected && Number.isFinite(expected.t)) expect(got).toEqual(expected);
      }
    }
  });

  it('huge and tiny coordinates: float32 planes rounded outwards keep every hit', () => {
    const soup = transformMesh(randomSoup(300, 9, 0.2), 1, [0, 0, 0]);
    const scaledRays = (scaled: TriangleMesh) => {
      const rays = randomRays(meshBounds(scaled), 200, 8), r: Ray = { origin: [0, 0, 0], direction: [1, 0, 0] };
      return Array.from({ length: rays.count }, (_, i) => { rayAt(rays, i, r); return { origin: [...r.origin] as Vec3, direction: [...r.direction] as Vec3 }; });
    };
    // Built directly, within the range a raw structure takes (geometry/range.ts).
    for (const scale of [1e20, 1e-20]) {
      const scaled = { positions: Float64Array.from(soup.positions, (p) => p * scale), indices: soup.indices };
      agree(scaled, scaledRays(scaled));
    }
    // Beyond, through the registry, which rescales scene and rays alike.
    for (const scale of [1e30, 3e38, 1e-42, 1e300, 1e-300]) {
      const scaled = { positions: Float64Array.from(soup.positions, (p) => p * scale), indices: soup.indices };
      const bih = accelerators.bih(scaled), brute = accelerators.brute(scaled);
      for (const r of scaledRays(scaled)) expect(bih.intersect(r)).toEqual(brute.intersect(r));
    }
  });

  it('an empty mesh and a single triangle; rays starting inside; tMin and tMax', () => {
    const empty = new Bih({ positions: new Float32Array(0), indices: new Uint32Array(0) });
    expect(empty.intersect({ origin: [0, 0, 0], direction: [1, 0, 0] })).toBeNull();
    expect(empty.stats()).toMatchObject({ nodes: 1, leaves: 1 });
    const one = { positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array([0, 1, 2]) };
    agree(one, [
      { origin: [0.2, 0.2, 1], direction: [0, 0, -1] }, { origin: [0.2, 0.2, 1], direction: [0, 0, -1], tMax: 0.5 },
      { origin: [0.2, 0.2, 1], direction: [0, 0, -1], tMin: 1, tMax: 1 }, { origin: [0.2, 0.2, 0], direction: [0, 0, 1] },
      { origin: [2, 2, 1], direction: [0, 0, -1] },
    ]);
    const soup = randomSoup(800, 5);
    const inside: Ray[] = [];
    for (let i = 0; i < 100; i++) inside.push({ origin: [Math.sin(i) * 0.5, Math.cos(i * 1.3) * 0.5, Math.sin(i * 2.1) * 0.5], direction: [Math.cos(i), Math.sin(i * 0.7), 0.3], tMin: (i % 3) * 0.1, tMax: 0.5 + (i % 4) });
    agree(soup, inside);
  });

  it('bad item boxes are refused, naming the item', () => {
    expect(() => buildBih(new Float64Array([0, 0, 0, 1, 1, 1, 0, NaN, 0, 1, 1, 1]))).toThrow(/item 1 has a non-finite or inverted y range/);
    expect(() => buildBih(new Float64Array([2, 0, 0, 1, 1, 1]))).toThrow(/item 0 has a non-finite or inverted x range/);
    expect(() => buildBih(new Float64Array(5))).toThrow(/6 numbers an item/);
  });

  it('bad rays are refused', () => {
    const bih = new Bih(randomSoup(10, 1));
    expect(() => bih.intersect({ origin: [0, 0, NaN], direction: [1, 0, 0] })).toThrow(/ray.origin\[2\]/);
    expect(() => bih.intersect({ origin: [0, 0, 0], direction: [0, 0, 0] })).toThrow(/zero vector/);
  });
});

describe('BIH builds on the worst scenes: bounded time and memory (a child process with a 256 MB heap)', () => {
  it('3 x 10^5 copies of a triangle centred at 0, and 10^5 slivers through one point: built and right; a small maxBytes is refused', () => {
    const run = runIsolated<{ copies: Attempt; slivers: Attempt; refused: Attempt }>(`
      import { Bih } from '@src/core/bih/bih';
      import { BruteForce } from '@src/core/brute/brute';
      ${SLIVERS_SCRIPT}
      const attempt = (f: () => unknown): { ok: boolean; name?: string; message?: string; value?: unknown } => {
        try { return { ok: true, value: f() }; } catch (e) { return { ok: false, name: (e as Error).name, message: (e as Error).message }; }
      };
      // Centre (0, 0, 0): halving the candidate box towards 0 takes ~1075 steps an axis before it gives up,
      // each of which once swept all the items again (10^5 copies: 16 s; 3 x 10^5: most of a minute).
      const n = 300_000, tri = [-1, -1, -1, 1, 0, 0, 0, 1, 1];
      const positions = new Float32Array(9 * n);
      for (let i = 0; i < n; i++) positions.set(tri, 9 * i);
      const copies = { positions, indices: Uint32Array.from({ length: 3 * n }, (_, i) => i) };
      const copiesResult = attempt(() => {
        const bih = new Bih(copies);
        const hit = bih.intersect({ origin: [0, 0.25, 5], direction: [0, 0, -1] });
        return { nodes: bih.stats().nodes, triangle: hit?.triangle };
      });
      const mesh = slivers(100_000), brute = new BruteForce(mesh);
      const sliversResult = attempt(() => {
        const bih = new Bih(mesh);
        let wrong = 0, hits = 0;
        for (let i = 0; i < 40; i++) {
          const ray = { origin: [Math.sin(i) * 2, Math.cos(i * 1.7) * 2, 2] as [number, number, number], direction: [-Math.sin(i), -Math.cos(i * 1.7), -1] as [number, number, number] };
          const a = bih.intersect(ray), b = brute.intersect(ray);
          if (b) hits++;
          if (a?.t !== b?.t || a?.triangle !== b?.triangle) wrong++;
        }
        return { wrong, hits };
      });
      const refused = attempt(() => new Bih(mesh, { maxBytes: 2 * 2 ** 20 }).stats().nodes);
      report({ copies: copiesResult, slivers: sliversResult, refused });
    `, { heapMb: 256, timeoutMs: 20_000 });
    expect(run.outcome, run.stderr.slice(-2000)).toBe('ok');
    const { copies, slivers, refused } = run.value!;
    expect(copies).toEqual({ ok: true, value: { nodes: 1, triangle: 0 } });
    expect(slivers.ok, JSON.stringify(slivers)).toBe(true);
    expect((slivers.value as { wrong: number }).wrong).toBe(0);
    expect((slivers.value as { hits: number }).hits).toBeGreaterThan(10);
    expect(refused).toMatchObject({ ok: false, name: 'RangeError' });
    expect(refused.message).toMatch(/the bih build needs more than options\.maxBytes = 2097152 bytes \(2\.0 MiB\): the items, their boxes and centres brought it to .* raise options\.maxBytes/);
  });

  it('maxBytes counts the nodes and the finished tree too', () => {
    const mesh = randomSoup(3000, 5);
    const bytes = new Bih(mesh).stats().bytes;
    // Enough for the items (about 76 bytes an item), not for the nodes on top.
    expect(() => new Bih(mesh, { maxBytes: 3000 * 80 })).toThrow(/options\.maxBytes = 240000 bytes .*: the (nodes|finished tree) brought it/);
    expect(() => new Bih(mesh, { maxBytes: bytes })).toThrow(RangeError);
    expect(new Bih(mesh, { maxBytes: 10 * 2 ** 20 }).stats().nodes).toBe(new Bih(mesh).stats().nodes);
  });
});

describe('BIH rays with tMin < 0 find the hits behind the origin, as brute force does', () => {
  it('a single triangle at t = -1 (a flat scene box)', () => {
    const one: TriangleMesh = { positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array([0, 1, 2]) };
    const ray: Ray = { origin: [0.2, 0.2, 1], direction: [0, 0, 1], tMin: -10 };
    const expected = new BruteForce(one).intersect(ray);
    expect(expected).toMatchObject({ t: -1, triangle: 0 });
    expect(new Bih(one).intersect(ray)).toEqual(expected);
    expect(new Bih(one).occluded(ray)).toBe(true);
    expect(accelerators.bih(one).intersect(ray)).toEqual(expected);
  });

  it('a closed box seen from inside with tMin = -1e6, and random soups with tMin < 0', () => {
    const p = [-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1];
    const f = [0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6, 0, 5, 1, 0, 4, 5, 3, 2, 6, 3, 6, 7, 0, 3, 7, 0, 7, 4, 1, 5, 6, 1, 6, 2];
    const box: TriangleMesh = { positions: new Float64Array(p), indices: new Uint32Array(f) };
    const rays: Ray[] = [];
    for (let i = 0; i < 300; i++) {
      rays.push({ origin: [0.5 * Math.sin(i), 0.3 * Math.cos(2 * i), 0.1], direction: [Math.sin(1.1 * i), Math.cos(0.7 * i), Math.sin(0.3 * i + 1)], tMin: -1e6 });
    }
    expect(agree(box, rays, { leafSize: 1 })).toBe(300);
    const soup = randomSoup(600, 11, 0.2), set = randomRays(meshBounds(soup), 300, 5);
    const soupRays = Array.from({ length: set.count }, (_, i) => {
      const r = rayAt(set, i, { origin: [0, 0, 0], direction: [0, 0, 0] });
      return { origin: [...r.origin], direction: [...r.direction], tMin: i % 2 ? -1e9 : -0.5, tMax: i % 3 ? Infinity : 0.3 } as Ray;
    });
    expect(agree(soup, soupRays)).toBeGreaterThan(50);
  });
});

describe('BIH options: one schema, one validator; leafSize is the name, maxLeafSize its alias', () => {
  const mesh = randomSoup(2000, 3);
  const leafCounts = (tree: BihTree) => {
    const counts: number[] = [];
    for (let n = 0; n < tree.nodeCount; n++) if (tree.isLeaf(n)) counts.push(tree.leafCount(n));
    return counts;
  };

  it('accelerators.bih(mesh, { leafSize: 8 }) really builds leaves of up to 8 (it was silently the default of 2)', () => {
    const eight = accelerators.bih(mesh, { leafSize: 8 }), two = accelerators.bih(mesh);
    expect(eight.stats().leaves).toBeLessThan(two.stats().leaves);
    const tree = ((eight as RangeSafeAccelerator).inner as Bih).tree;
    const counts = leafCounts(tree);
    expect(Math.max(...counts)).toBeLessThanOrEqual(8);
    expect(Math.max(...counts)).toBeGreaterThan(2);
    // The alias builds the very same tree; both names at once is an error.
    expect(new Bih(mesh, { maxLeafSize: 8 }).stats()).toEqual(new Bih(mesh, { leafSize: 8 }).stats());
    expect(accelerators.bih(mesh, { maxLeafSize: 8 }).stats()).toEqual(eight.stats());
    expect(() => new Bih(mesh, { leafSize: 8, maxLeafSize: 8 })).toThrow(/options.maxLeafSize and options.leafSize of the bih are the same option: give one/);
    expect(BIH_SCHEMA.maxLeafSize).toMatchObject({ type: 'alias', of: 'leafSize' });
    expect(Object.keys(BIH_SCHEMA).sort()).toEqual(['emptySpaceRatio', 'leafSize', 'maxBytes', 'maxDepth', 'maxLeafSize', 'triangleTest']);
    expect(BIH_SCHEMA.maxBytes.default).toBe(256 * 2 ** 20);
  });

  it('null means all defaults; 5, a string or an array is a TypeError; unknown keys are refused by name', () => {
    const defaults = new Bih(mesh).stats();
    expect(new Bih(mesh, null).stats()).toEqual(defaults);
    expect(accelerators.bih(mesh, null as unknown as undefined).stats()).toMatchObject(defaults);
    expect(buildBih(new Float64Array([0, 0, 0, 1, 1, 1]), null).nodeCount).toBe(1);
    for (const bad of [5, 'x', [1]] as unknown[]) {
      const o = bad as Record<string, unknown>;
      expect(() => new Bih(mesh, o)).toThrow(/options of the bih must be a plain object/);
      expect(() => accelerators.bih(mesh, o)).toThrow(TypeError);
      expect(() => new Bih2({ boxes: [{ min: [0, 0], max: [1, 1] }] }, o)).toThrow(TypeError);
      expect(() => buildBih(new Float64Array(6), o)).toThrow(TypeError);
    }
    expect(() => accelerators.bih(mesh, { leafsize: 8 })).toThrow(/options.leafsize is not a bih option. Did you mean leafSize\?/);
    expect(() => new Bih(mesh, { strategy: 'sah' } as never)).toThrow(/options.strategy is not a bih option/);
    expect(() => new Bih(mesh, { axes: 2 } as never)).toThrow(/options.axes is not a bih option/);
    expect(() => new Bih(mesh, { leafSize: 0 })).toThrow(/options.leafSize of the bih must be an integer from 1 to/);
    expect(() => new Bih(mesh, { emptySpaceRatio: -1 })).toThrow(RangeError);
    expect(() => new Bih(mesh, { maxDepth: '3' } as never)).toThrow(TypeError);
  });
});

describe('BIH: the one accelerator contract (ties, out, counters)', () => {
  it('at equal t the lower triangle index wins: every triangle twice, the lower-index copy listed later', () => {
    const soup = randomSoup(300, 4, 0.15);
    const n = soup.indices.length / 3, shift = soup.positions.length / 3;
    const positions = new Float64Array([...soup.positions, ...soup.positions]);
    const indices = new Uint32Array(6 * n);
    for (let t = 0; t < n; t++) {
      indices.set(soup.indices.subarray(3 * (n - 1 - t), 3 * (n - t)).map((v) => v + shift), 3 * t);
      indices.set(soup.indices.subarray(3 * t, 3 * t + 3), 3 * (n + t));
    }
    const mesh: TriangleMesh = { positions, indices };
    const set = randomRays(meshBounds(mesh), 400, 2);
    const rays = Array.from({ length: set.count }, (_, i) => { const r = rayAt(set, i, { origin: [0, 0, 0], direction: [0, 0, 0] }); return { origin: [...r.origin] as Vec3, direction: [...r.direction] as Vec3 }; });
    for (const leafSize of [1, 2, 8]) expect(agree(mesh, rays, { leafSize })).toBeGreaterThan(20);
    const brute = new BruteForce(mesh);
    for (const r of rays) { const h = brute.intersect(r); if (h) expect(h.triangle).toBeLessThan(n); }
  });

  it('intersect(ray, out) writes the hit into out and returns it; a miss returns null', () => {
    const bih = new Bih({ positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array([0, 1, 2]) });
    const out: Hit = { t: -7, triangle: -7, u: -7, v: -7 };
    expect(bih.intersect({ origin: [0.25, 0.25, 1], direction: [0, 0, -1] }, out)).toBe(out);
    expect(out).toEqual({ t: 1, triangle: 0, u: 0.25, v: 0.25 });
    expect(bih.intersect({ origin: [5, 5, 1], direction: [0, 0, -1] }, out)).toBeNull();
  });

  it('counters(): nodes visited, boxes tested (the scene box, one a ray), triangles tested; resetCounters() zeroes them', () => {
    const mesh = randomSoup(500, 6, 0.1);
    const bih = new Bih(mesh);
    expect(bih.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
    const set = randomRays(meshBounds(mesh), 50, 8);
    for (let i = 0; i < set.count; i++) bih.intersect(rayAt(set, i, { origin: [0, 0, 0], direction: [0, 0, 0] }));
    const c = bih.counters();
    expect(c.boxesTested).toBe(50);
    expect(c.nodesVisited).toBeGreaterThanOrEqual(50);
    expect(c.trianglesTested).toBeGreaterThan(0);
    expect(c.trianglesTested).toBeLessThan(50 * 500 / 4);
    bih.occluded(rayAt(set, 0, { origin: [0, 0, 0], direction: [0, 0, 0] }));
    expect(bih.counters().boxesTested).toBe(51);
    bih.resetCounters();
    expect(bih.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
  });
});

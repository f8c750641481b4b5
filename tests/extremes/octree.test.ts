import { describe, expect, it } from 'vitest';
import { Octree } from '../../src/core/octree/octree';
import { rootCube } from '../../src/core/octree/build';
import { OCTREE_SCHEMA } from '../../src/core/octree/schema';
import { createOctreeQuery, traverseOctree } from '../../src/core/octree/traverse';
import { BruteForce } from '../../src/core/brute/brute';
import { accelerators } from '../../src/core/accelerators';
import { resolveOptions } from '../../src/core/options';
import { randomSoup, transformMesh } from '../../src/core/scenes/soup';
import { mulberry32 } from '../../src/core/random';
import type { Hit, Ray, TriangleMesh, Vec3 } from '../../src/core/types';
import { closedBox, farApart, identicalTriangles, latticeScene, tieScene } from '../properties/gridOctreeOracle';
import { catchToReport, runIsolated } from '../helpers/isolated';

function agree(mesh: TriangleMesh, tree: Octree, rays: Ray[]): void {
  const brute = new BruteForce(mesh);
  for (const ray of rays) {
    expect(tree.intersect(ray), JSON.stringify(ray)).toEqual(brute.intersect(ray));
    expect(tree.occluded(ray)).toBe(brute.occluded(ray));
  }
}

describe('octree extremes', () => {
  it('rays in the split planes, with zero and -0 components, through the centre and along root faces', () => {
    const mesh = latticeScene(11, 120);
    const tree = new Octree(mesh, { leafSize: 2, maxDepth: 6 });
    const { min, max } = tree.data.bounds;
    const side = max[0] - min[0];
    const rays: Ray[] = [];
    // Positions on the middle planes of the first three levels (and the root faces).
    const at = (f: number, a: number) => min[a] + f * side;
    for (const f of [0, 0.125, 0.25, 0.5, 0.75, 1]) for (const g of [0, 0.25, 0.5, 0.625, 1]) {
      rays.push({ origin: [at(f, 0), at(g, 1), min[2] - 1], direction: [0, 0, 1] });
      rays.push({ origin: [at(f, 0), max[1] + 1, at(g, 2)], direction: [-0, -1, -0] });
      rays.push({ origin: [min[0] - 1, at(f, 1), at(g, 2)], direction: [1, 0.5, -0] });
      rays.push({ origin: [at(0.5, 0), at(0.5, 1), at(0.5, 2)], direction: [f - 0.5, g - 0.5, 0.3] }); // from the centre
      rays.push({ origin: [at(f, 0), at(g, 1), at(0.5, 2)], direction: [-1, 1, 0] }); // diagonal in a middle plane
    }
    agree(mesh, tree, rays);
  });

  it('origins inside the octree, tMin beyond nodes, short tMax', () => {
    const mesh = randomSoup(800, 6, 0.15);
    const tree = new Octree(mesh, { leafSize: 4 });
    const random = mulberry32(8);
    const rays: Ray[] = [];
    for (let k = 0; k < 300; k++) {
      rays.push({
        origin: [random() * 2 - 1, random() * 2 - 1, random() * 2 - 1],
        direction: [random() - 0.5, random() - 0.5, random() - 0.5],
        tMin: k % 3 === 0 ? random() : 0,
        tMax: k % 4 === 0 ? 1 + random() * 2 : Infinity,
      });
    }
    agree(mesh, tree, rays);
  });

  it('far from the origin, at tiny scale, and with subnormal direction components', () => {
    const base = randomSoup(300, 2, 0.2);
    const random = mulberry32(1);
    for (const [scale, offset] of [[1, [-1e6, 2e6, 3e5]], [1e-6, [0, 0, 0]]] as [number, Vec3][]) {
      const mesh = transformMesh(base, scale, offset);
      const tree = new Octree(mesh);
      const rays: Ray[] = [];
      for (let k = 0; k < 150; k++) {
        const o: Vec3 = [0, 1, 2].map((a) => offset[a] + scale * (random() * 6 - 3)) as Vec3;
        const t: Vec3 = [0, 1, 2].map((a) => offset[a] + scale * (random() * 2 - 1)) as Vec3;
        rays.push({ origin: o, direction: [t[0] - o[0], t[1] - o[1], t[2] - o[2]] });
      }
      agree(mesh, tree, rays);
    }
    const mesh = randomSoup(300, 3, 0.2);
    agree(mesh, new Octree(mesh), [
      { origin: [0.1, -3, 0.3], direction: [5e-324, 1, 0] },
      { origin: [0.3, 0.2, -3], direction: [-1e-310, 1e-300, 1] },
    ]);
    // Every component subnormal: a structure built directly refuses the ray (geometry/range.ts); the registry scales it.
    const tiny: Ray = { origin: [0.1, 0.2, 0.3], direction: [0, -7.4e-323, -6e-323] };
    expect(() => new Octree(mesh).intersect(tiny)).toThrow(/direction.*outside 2\^-\d+/);
    expect(accelerators.octree(mesh).intersect(tiny)).toEqual(accelerators.brute(mesh).intersect(tiny));
  });

  it('deep trees (maxDepth 20) over a tiny cluster in a big box', () => {
    const cluster = transformMesh(randomSoup(400, 4, 0.1), 1e-4, [0.5, 0.5, 0.5]);
    const corners: TriangleMesh = { positions: new Float32Array([-100, -100, -100, -99, -100, -100, -100, -99, -100, 100, 100, 100, 99, 100, 100, 100, 99, 100]), indices: new Uint32Array([0, 1, 2, 3, 4, 5]) };
    const positions = new Float32Array(cluster.positions.length + 18);
    positions.set(cluster.positions);
    positions.set(corners.positions, cluster.positions.length);
    const indices = new Uint32Array(cluster.indices.length + 6);
    indices.set(cluster.indices);
    for (let i = 0; i < 6; i++) indices[cluster.indices.length + i] = cluster.positions.length / 3 + i;
    const mesh = { positions, indices };
    const tree = new Octree(mesh, { maxDepth: 20, leafSize: 4 });
    expect(tree.stats().maxDepth).toBeGreaterThan(12);
    const random = mulberry32(4);
    const rays: Ray[] = [];
    for (let k = 0; k < 100; k++) {
      const t: Vec3 = [0.5 + (random() - 0.5) * 1e-4, 0.5 + (random() - 0.5) * 1e-4, 0.5 + (random() - 0.5) * 1e-4];
      const o: Vec3 = [random() * 200 - 100, random() * 200 - 100, 150];
      rays.push({ origin: o, direction: [t[0] - o[0], t[1] - o[1], t[2] - o[2]] });
    }
    agree(mesh, tree, rays);
  });

  it('degenerate scenes: one point, a flat scene with rays in its plane, no triangles', () => {
    const point = { positions: new Float32Array(9).fill(0.5), indices: new Uint32Array([0, 1, 2]) };
    agree(point, new Octree(point), [{ origin: [0, 0.5, 0.5], direction: [1, 0, 0] }, { origin: [0.5, 0.5, -1], direction: [0, 0, 1] }]);
    const flat = transformMesh(randomSoup(200, 2, 0.3), 1, [0, 0, 0]);
    for (let i = 2; i < flat.positions.length; i += 3) flat.positions[i] = 0;
    const tree = new Octree(flat);
    agree(flat, tree, [
      { origin: [-2, 0.1, 0], direction: [1, 0.05, 0] },
      { origin: [0.2, 0.3, 1], direction: [0, 0, -1] },
      { origin: [0.2, 0.3, -1], direction: [0.01, -0, 1] },
    ]);
    const empty = { positions: new Float32Array(0), indices: new Uint32Array(0) };
    expect(new Octree(empty).intersect({ origin: [0, 0, 0], direction: [1, 0, 0] })).toBeNull();
  });

  it('bad input: a clear error', () => {
    const tree = new Octree(randomSoup(50, 1));
    expect(() => tree.intersect({ origin: [0, 0, 0], direction: [0, -0, 0] })).toThrow(/zero vector/);
    expect(() => tree.intersect({ origin: [0, NaN, 0], direction: [1, 0, 0] })).toThrow(RangeError);
    expect(() => tree.intersect({ origin: [0, 0, 0], direction: [1, 0, 0], tMin: NaN })).toThrow(RangeError);
    expect(() => new Octree(randomSoup(50, 1), { maxDepth: -1 })).toThrow(/maxDepth/);
    expect(() => new Octree(randomSoup(50, 1), { maxBytes: NaN })).toThrow(/maxBytes/);
  });
});

describe('octree: a right answer or a clear error, in bounded time and memory (issue 11)', () => {
  it('a finite scene whose extent overflows float64 (±1.6e308) is refused with its extent and the supported range', () => {
    const mesh = farApart();
    expect(() => new Octree(mesh)).toThrow(RangeError);
    // The octree's own check, where its root cube is made.
    expect(() => rootCube(mesh)).toThrow(/extent along x is Infinity \(from -1\.6e\+308 to 1\.6e\+308\).*2\^1020/);
    // Through the registry: rescaled by a power of two, answered as brute force answers it.
    const tree = accelerators.octree(mesh), brute = accelerators.brute(mesh);
    for (const ray of [
      { origin: [1e308, -1e306, -2e306], direction: [1, 0, 0] },
      { origin: [-1e308, -1e306, -2e306], direction: [-1, 0, 0] },
    ] as Ray[]) {
      expect(tree.intersect(ray)).toEqual(brute.intersect(ray));
      expect(tree.intersect(ray)).not.toBeNull();
    }
  });

  it('a broken tree (a child index that loops back) stops the walk with a RangeError, never a spin', () => {
    const mesh: TriangleMesh = { positions: Float64Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: Uint32Array.from([0, 1, 2]) };
    const data = { bounds: { min: [0, 0, 0] as Vec3, max: [1, 1, 1] as Vec3 }, nodes: Uint32Array.from([0, 0]), nodeCount: 1, refs: new Uint32Array(0), triangleCount: 1, maxDepth: 0 };
    expect(() => traverseOctree(data, mesh, { origin: [0.1, 0.1, -1], direction: [0, 0, 1] }, createOctreeQuery(data))).toThrow(/entered more than its 1 nodes/);
    // NaN in the root cube: the root's slab test fails, a miss (no walk at all).
    const nan = { ...data, bounds: { min: [NaN, 0, 0] as Vec3, max: [NaN, 1, 1] as Vec3 }, nodes: Uint32Array.from([0, 0x80000000]) };
    expect(traverseOctree(nan, mesh, { origin: [0.1, 0.1, -1], direction: [0, 0, 1] }, createOctreeQuery(nan))).toBeNull();
  });

  it('the teapot in a stadium at leafSize 1, maxDepth 20: a RangeError within maxBytes, in a 256 MB heap', () => {
    // The budget counts the build's queue and temporaries, not only nodes and references: the old build ran a
    // 256 MB heap out (the default budget of 256 MiB let it reach ~4 GB).
    const r = runIsolated<{ ok: boolean; name?: string; message?: string; value?: { nodes: number } }>(`
      import { teapotInStadium } from '@src/scenes/stadium';
      import { Octree } from '@src/core/octree/octree';
      ${catchToReport}
      const scene = teapotInStadium();
      attempt(() => new Octree(scene.mesh, { leafSize: 1, maxDepth: 20, maxBytes: 32 * 1024 * 1024 }).stats());
    `, { heapMb: 256, timeoutMs: 30_000 });
    expect(r.outcome, r.stderr.slice(-2000)).toBe('ok');
    expect(r.value).toMatchObject({ ok: false, name: 'RangeError' });
    expect(r.value?.message).toMatch(/octree build needs more than options\.maxBytes = 33554432 bytes \(32\.0 MiB\).*Raise options\.leafSize or lower options\.maxDepth/);
  });

  it('identical triangles: a cut that separates nothing is not made (a dozen, and 10^5), and the answers are brute force\'s', () => {
    // In a child process with a time limit: the old rule cut a dozen identical triangles into ~2 M nodes (10 s) and
    // ran a minute on 10^5 of them.
    const r = runIsolated<{ ok: boolean; value?: { nodes: number; refs: number; hits: (number | null)[]; want: (number | null)[] }[] }>(`
      import { Octree } from '@src/core/octree/octree';
      import { BruteForce } from '@src/core/brute/brute';
      ${catchToReport}
      function identical(count: number) {
        const positions = new Float32Array(9 * count);
        for (let t = 0; t < count; t++) positions.set([0, 0, 0, 1, 0.25, 0, 0.25, 1, 0.5], 9 * t);
        return { positions, indices: Uint32Array.from({ length: 3 * count }, (_, i) => i) };
      }
      attempt(() => [12, 100_000].map((count) => {
        const mesh = identical(count);
        const tree = new Octree(mesh, { leafSize: 1, maxDepth: 20 }), brute = new BruteForce(mesh);
        const rays = [[0.3, 0.3], [0.5, 0.4], [0.9, 0.1], [0.2, 0.9]].map(([x, y]) => ({ origin: [x, y, -2], direction: [0, 0, 1] }));
        return {
          nodes: tree.stats().nodes, refs: tree.stats().references,
          hits: rays.map((ray) => tree.intersect(ray)?.triangle ?? null), want: rays.map((ray) => brute.intersect(ray)?.triangle ?? null),
        };
      }));
    `, { heapMb: 256, timeoutMs: 20_000 });
    expect(r.outcome, r.stderr.slice(-2000)).toBe('ok');
    expect(r.value?.ok).toBe(true);
    for (const [k, count] of [12, 100_000].entries()) {
      const built = r.value!.value![k];
      // The triangle crosses the root's middle planes: every child it touches would hold all of them. One leaf.
      expect(built.nodes).toBe(1);
      expect(built.refs).toBe(count);
      expect(built.hits).toEqual(built.want);
      expect(built.want.filter((t) => t === 0).length).toBeGreaterThan(0); // ties: the lowest index, triangle 0
    }
    // In process too, small: identical triangles with other triangles around still build a small tree.
    const mixed = identicalTriangles(12);
    const soup = randomSoup(50, 3, 0.2);
    const positions = Float32Array.from([...mixed.positions, ...soup.positions]);
    const indices = Uint32Array.from({ length: positions.length / 3 }, (_, i) => i);
    const tree = new Octree({ positions, indices }, { leafSize: 1, maxDepth: 20 });
    expect(tree.stats().nodes).toBeLessThan(20_000);
    agree({ positions, indices }, tree, [0.1, 0.3, 0.5, 0.7].map((x) => ({ origin: [x, x / 2, -3], direction: [0, 0, 1] })));
  });

  it('a cluster in one child is still cut (the box shrinks): adaptivity is kept', () => {
    // Four tiny triangles near one corner of the root, and one far away: the cluster sits alone in one child
    // for many levels, each cut then gives one non-empty child with all of them.
    const cluster = transformMesh(randomSoup(40, 6, 0.2), 1e-3, [0.25, 0.25, 0.25]);
    const positions = Float32Array.from([...cluster.positions, 9, 9, 9, 9.5, 9, 9, 9, 9.5, 9]);
    const indices = Uint32Array.from({ length: positions.length / 3 }, (_, i) => i);
    const tree = new Octree({ positions, indices }, { leafSize: 4, maxDepth: 16 });
    expect(tree.stats().maxDepth).toBeGreaterThan(10);
    expect(tree.stats().nodes).toBeLessThan(4000);
  });

  it('options are a schema: unknown keys refused by name, null is the defaults, a non-object is a TypeError', () => {
    const mesh = randomSoup(100, 1);
    expect(Object.keys(OCTREE_SCHEMA).sort()).toEqual(['leafSize', 'maxBytes', 'maxDepth', 'triangleTest']);
    expect(resolveOptions('octree', OCTREE_SCHEMA, null)).toEqual({ maxDepth: 10, leafSize: 8, maxBytes: 256 * 1024 * 1024, triangleTest: 'watertight' });
    expect(new Octree(mesh, null).stats()).toEqual(new Octree(mesh).stats());
    expect(() => new Octree(mesh, { leafsize: 2 })).toThrow(/options\.leafsize is not a octree option\. Did you mean leafSize\?/);
    expect(() => new Octree(mesh, { lambda: 2 })).toThrow(TypeError);
    expect(() => new Octree(mesh, 5 as never)).toThrow(TypeError);
    expect(() => new Octree(mesh, 'x' as never)).toThrow(TypeError);
    expect(() => new Octree(mesh, { maxDepth: '3' })).toThrow(TypeError);
    expect(() => new Octree(mesh, { maxDepth: 21 })).toThrow(/options\.maxDepth of the octree must be an integer from 0 to 20, got 21/);
    expect(() => new Octree(mesh, { leafSize: 0 })).toThrow(/options\.leafSize/);
    expect(() => new Octree(mesh, { maxBytes: -1 })).toThrow(/options\.maxBytes/);
    // maxBytes counts the build's temporaries too: the boxes of the triangles alone pass a budget of 1000 bytes.
    expect(() => new Octree(mesh, { maxBytes: 1000 })).toThrow(/bounding boxes of 100 triangles/);
  });

  it('rays with tMin < 0 find the hits behind the origin, as brute force does', () => {
    const box = closedBox();
    const brute = new BruteForce(box);
    const random = mulberry32(12);
    for (const options of [{}, { leafSize: 1, maxDepth: 4 }]) {
      const tree = new Octree(box, options);
      let behind = 0;
      for (let k = 0; k < 300; k++) {
        const ray: Ray = {
          origin: [random() * 1.6 - 0.8, random() * 1.6 - 0.8, random() * 1.6 - 0.8],
          direction: [random() - 0.5, random() - 0.5, random() - 0.5],
          tMin: k % 2 ? -Infinity : -3 * random(), tMax: k % 3 ? Infinity : random(),
        };
        const want = brute.intersect(ray);
        if (want && want.t < 0) behind++;
        expect(tree.intersect(ray), JSON.stringify(ray)).toEqual(want);
        expect(tree.occluded(ray)).toBe(want !== null);
      }
      expect(behind).toBeGreaterThan(100);
    }
    const one: TriangleMesh = { positions: Float64Array.from([-1, -1, -1, 2, -1, -1, -1, 2, -1]), indices: Uint32Array.from([0, 1, 2]) };
    const ray: Ray = { origin: [0.1, 0.1, 0], direction: [0, 0, 1], tMin: -5 };
    expect(new Octree(one).intersect(ray)).toEqual(new BruteForce(one).intersect(ray));
    expect(new Octree(one).intersect(ray)?.t).toBe(-1);
  });

  it('ties at equal t go to the lower triangle index', () => {
    const mesh = tieScene(), brute = new BruteForce(mesh);
    for (const options of [{}, { leafSize: 1, maxDepth: 6 }, { leafSize: 2, maxDepth: 2 }]) {
      const tree = new Octree(mesh, options);
      for (const ray of [
        { origin: [0.5, 0.5, 5], direction: [0, 0, -1] },
        { origin: [1.5, 0.5, 5], direction: [0, 0, -1] },
        { origin: [1, 1, -2], direction: [0, 0, 1] },
        { origin: [0.5, 0.5, 9], direction: [0, 0, -1], tMin: -20 },
      ] as Ray[]) {
        expect(tree.intersect(ray), JSON.stringify({ options, ray })).toEqual(brute.intersect(ray));
      }
      expect(tree.intersect({ origin: [0.5, 0.5, 5], direction: [0, 0, -1] })?.triangle).toBe(1);
      expect(tree.intersect({ origin: [1, 1, -2], direction: [0, 0, 1] })?.triangle).toBe(4);
    }
  });

  it('counters are { nodesVisited, boxesTested, trianglesTested }; intersect(ray, out) writes into out', () => {
    const mesh = latticeScene(5, 100);
    const tree = new Octree(mesh, { leafSize: 2, maxDepth: 5 });
    expect(tree.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
    const p = mesh.positions, centroid = [0, 1, 2].map((a) => (p[a] + p[3 + a] + p[6 + a]) / 3);
    const ray: Ray = { origin: [-1, 0.3, 0.7], direction: [centroid[0] + 1, centroid[1] - 0.3, centroid[2] - 0.7] };
    const want = new BruteForce(mesh).intersect(ray);
    expect(want).not.toBeNull();
    const out: Hit = { t: -1, triangle: -1, u: -1, v: -1 };
    expect(tree.intersect(ray, out)).toBe(out);
    expect({ ...out }).toEqual(want);
    const c = tree.counters();
    expect(c.boxesTested).toBe(1); // the root's slab test; children's parameters are derived, no box is tested again
    expect(c.nodesVisited).toBeGreaterThan(1);
    expect(c.nodesVisited).toBeLessThanOrEqual(tree.stats().nodes);
    expect(c.trianglesTested).toBeGreaterThanOrEqual(1);
    tree.occluded(ray);
    expect(tree.counters().boxesTested).toBe(2);
    tree.resetCounters();
    expect(tree.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
    expect(tree.intersect({ origin: [-9, -9, -9], direction: [-1, 0, 0] }, out)).toBeNull();
    expect(tree.counters()).toEqual({ nodesVisited: 0, boxesTested: 1, trianglesTested: 0 });
  });
});

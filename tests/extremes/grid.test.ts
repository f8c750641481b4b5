import { describe, expect, it } from 'vitest';
import { UniformGrid } from '../../src/core/grid/grid';
import { buildGrid, gridBounds } from '../../src/core/grid/build';
import { GRID_SCHEMA } from '../../src/core/grid/schema';
import { voxelWalk } from '../../src/core/grid/voxelWalk';
import { firstDivergence, latticeWalkExact, latticeWalkFloat } from '../../src/core/grid/precision';
import { BruteForce } from '../../src/core/brute/brute';
import { accelerators } from '../../src/core/accelerators';
import { resolveOptions } from '../../src/core/options';
import { randomSoup, transformMesh } from '../../src/core/scenes/soup';
import { mulberry32 } from '../../src/core/random';
import type { Hit, Ray, TriangleMesh, Vec3 } from '../../src/core/types';
import { catchToReport, runIsolated } from '../helpers/isolated';
import { closedBox, farApart, latticeScene, tieScene } from '../properties/gridOctreeOracle';

function agree(mesh: TriangleMesh, grid: UniformGrid, rays: Ray[]): void {
  const brute = new BruteForce(mesh);
  for (const ray of rays) {
    expect(grid.intersect(ray), JSON.stringify(ray)).toEqual(brute.intersect(ray));
    expect(grid.occluded(ray)).toBe(brute.occluded(ray));
  }
}

describe('grid extremes', () => {
  it('rays along cell planes, with zero and -0 components, from origins on cell boundaries', () => {
    // Triangles on a half-integer lattice in [0, 4]^3 and a grid whose faces are the integer planes.
    const mesh = latticeScene(3, 80);
    const grid = new UniformGrid(mesh, { nx: 4, ny: 4, nz: 4 });
    const rays: Ray[] = [];
    for (let a = 0; a <= 8; a++) for (let b = 0; b <= 8; b++) {
      rays.push({ origin: [-1, a / 2, b / 2], direction: [1, 0, 0] });
      rays.push({ origin: [a / 2, 5, b / 2], direction: [-0, -1, 0] });
      rays.push({ origin: [a / 2, b / 2, -1], direction: [0, -0, 1] });
      rays.push({ origin: [a / 2, b / 2, 2], direction: [1, 1, 0] }); // diagonal through cell edges
      rays.push({ origin: [2, a / 2, b / 2], direction: [-1, 0.5, -0.25] }); // from a cell face, inside the grid
    }
    agree(mesh, grid, rays);
  });

  it('-0 and +0 components give the same answers', () => {
    const mesh = randomSoup(500, 4, 0.2);
    const grid = new UniformGrid(mesh);
    const random = mulberry32(2);
    for (let k = 0; k < 200; k++) {
      const origin: Vec3 = [random() * 2 - 1, random() * 2 - 1, -3];
      expect(grid.intersect({ origin, direction: [-0, -0, 1] })).toEqual(grid.intersect({ origin, direction: [0, 0, 1] }));
    }
  });

  it('far from the origin and at tiny scale', () => {
    const base = randomSoup(300, 9, 0.2);
    const random = mulberry32(5);
    for (const [scale, offset] of [[1, [1e6, -1e6, 5e5]], [1e-6, [0, 0, 0]], [1e4, [0, 0, 0]]] as [number, Vec3][]) {
      const mesh = transformMesh(base, scale, offset);
      const grid = new UniformGrid(mesh);
      const rays: Ray[] = [];
      for (let k = 0; k < 150; k++) {
        const o: Vec3 = [0, 1, 2].map((a) => offset[a] + scale * (random() * 6 - 3)) as Vec3;
        const t: Vec3 = [0, 1, 2].map((a) => offset[a] + scale * (random() * 2 - 1)) as Vec3;
        rays.push({ origin: o, direction: [t[0] - o[0], t[1] - o[1], t[2] - o[2]] });
      }
      agree(mesh, grid, rays);
    }
  });

  it('a traversal across 2 * 10^4 cells finds the triangle at the far end', () => {
    const mesh: TriangleMesh = {
      positions: new Float32Array([0, 0, 0, 0, 1, 0, 0, 0, 1, 100, 0, 0, 100, 1, 0, 100, 0, 1]),
      indices: new Uint32Array([0, 1, 2, 3, 4, 5]),
    };
    const grid = new UniformGrid(mesh, { nx: 20_000, ny: 1, nz: 1 });
    const ray: Ray = { origin: [0.5, 0.2, 0.2], direction: [1, 0.001, 0.001] };
    agree(mesh, grid, [ray]);
    expect(grid.intersect(ray)?.triangle).toBe(1);
    expect(grid.counters().nodesVisited).toBeGreaterThanOrEqual(19_900);
  });

  it('walks of 10^6 cells: float64 on an integer-friendly ray stays on the exact path', () => {
    const n: Vec3 = [1 << 20, 1 << 20, 1 << 20];
    const origin: Vec3 = [0.1875, 0.6875, 0.3125], direction: Vec3 = [1, 0.25, 0.125];
    const exact = latticeWalkExact(origin, direction, n, 1_000_000);
    expect(exact.length / 3).toBe(1_000_000);
    expect(firstDivergence(latticeWalkFloat(origin, direction, n, 1_000_000, 'float64'), exact)).toBe(-1);
    // voxelWalk through 10^5 cells of a grid with 2^20 cells an axis.
    const walk = voxelWalk({ min: [0, 0, 0], max: n }, n, { origin, direction, tMax: 80_000 });
    expect(walk.length).toBeGreaterThan(100_000);
    expect(Int32Array.from(walk.flat())).toEqual(exact.subarray(0, 3 * walk.length));
  });

  it('subnormal direction components neither hang nor lie', () => {
    const mesh = randomSoup(200, 3, 0.2);
    const grid = new UniformGrid(mesh);
    agree(mesh, grid, [
      { origin: [0.1, -3, 0.3], direction: [5e-324, 1, 0] },
      { origin: [0.3, 0.2, -3], direction: [-1e-310, 1e-300, 1] },
    ]);
    // Every component subnormal: the grid built directly refuses the ray (geometry/range.ts); the registry scales it.
    const tiny: Ray = { origin: [0.1, 0.2, 0.3], direction: [0, -7.4e-323, -6e-323] };
    expect(() => grid.intersect(tiny)).toThrow(/direction.*outside 2\^-\d+/);
    expect(accelerators.grid(mesh).intersect(tiny)).toEqual(accelerators.brute(mesh).intersect(tiny));
    expect(() => voxelWalk({ min: [0, 0, 0], max: [4, 4, 4] }, [4, 4, 4], tiny)).toThrow(RangeError);
  });

  it('bad input: a clear error, never a hang', () => {
    const mesh = randomSoup(100, 1);
    const grid = new UniformGrid(mesh);
    expect(() => grid.intersect({ origin: [NaN, 0, 0], direction: [1, 0, 0] })).toThrow(RangeError);
    expect(() => grid.intersect({ origin: [0, 0, 0], direction: [0, 0, 0] })).toThrow(/zero vector/);
    expect(() => grid.intersect({ origin: [0, 0, 0], direction: [1, Infinity, 0] })).toThrow(RangeError);
    expect(() => grid.intersect({ origin: [0, 0, 0], direction: [1, 0, 0], tMin: 2, tMax: 1 })).toThrow(/tMin/);
    expect(() => new UniformGrid(mesh, { nx: 1, ny: 0, nz: 1 })).toThrow(RangeError);
    expect(() => new UniformGrid(mesh, { nx: 1, ny: 1, nz: 1.25 })).toThrow(RangeError);
    expect(() => new UniformGrid(mesh, { nx: 2 ** 25, ny: 1, nz: 1 })).toThrow(RangeError);
    expect(() => new UniformGrid(mesh, { lambda: 1e6 })).toThrow(/maxBytes/);
    expect(() => buildGrid(mesh, { maxBytes: 1000 })).toThrow(/maxBytes/);
    expect(() => new UniformGrid({ positions: new Float32Array([0, 0, NaN]), indices: new Uint32Array(0) })).toThrow(RangeError);
  });
});

describe('grid: a right answer or a clear error, in bounded time and memory (issue 11)', () => {
  it('a finite scene whose extent overflows float64 (±1.6e308) is refused with its extent and the supported range', () => {
    const mesh = farApart();
    // Built directly: a RangeError, not a grid with NaN bounds and resolution.
    expect(() => new UniformGrid(mesh)).toThrow(RangeError);
    // The grid's own check, where its bounds are made (it holds even for a caller that skips the mesh's range check).
    expect(() => gridBounds(mesh)).toThrow(/extent along x is Infinity \(from -1\.6e\+308 to 1\.6e\+308\).*2\^1020/);
    // Through the registry the scene is rescaled by a power of two and answered as brute force answers it.
    const grid = accelerators.grid(mesh), brute = accelerators.brute(mesh);
    for (const ray of [
      { origin: [1e308, -1e306, -2e306], direction: [1, 0, 0] },
      { origin: [-1e308, -1e306, -2e306], direction: [-1, 0, 0] },
      { origin: [0, -1e306, -1e306], direction: [1, 1e-300, 0] },
    ] as Ray[]) {
      expect(grid.intersect(ray)).toEqual(brute.intersect(ray));
      expect(grid.intersect(ray)).not.toBeNull();
    }
  });

  it('a walk over NaN bounds and resolution (what the old build made of that scene) stops, never spins', () => {
    // In a child process with a time limit: an endless loop there is an outcome, not a frozen test runner.
    const r = runIsolated<{ ok: boolean; name?: string; message?: string }>(`
      import { traverseGrid, createGridQuery } from '@src/core/grid/traverse';
      ${catchToReport}
      const mesh = { positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array([0, 1, 2]) };
      // The old build at ±1.6e308: the padding (1e-6 of an infinite extent) made every bound infinite, the resolution NaN.
      const data = {
        bounds: { min: [-Infinity, -Infinity, -Infinity], max: [Infinity, Infinity, Infinity] },
        resolution: [NaN, NaN, NaN], cellSize: [NaN, NaN, NaN], k: [NaN, NaN, NaN],
        cellStart: new Uint32Array(0), refs: new Uint32Array(0), triangleCount: 1,
      };
      attempt(() => traverseGrid(data as never, mesh, { origin: [0, 0.5, 0.5], direction: [1, 0.5, 0.25] }, createGridQuery(data as never)));
    `, { timeoutMs: 15_000 });
    expect(r.outcome, r.stderr).toBe('ok');
    expect(r.value?.ok).toBe(false);
    expect(r.value?.name).toBe('RangeError');
    expect(r.value?.message).toMatch(/nx \+ ny \+ nz/);
  });

  it("voxelWalk's default limit is the most cells a ray can cross, not 10^7 cells of heap", () => {
    // A 2^24-cell axis: a ray along it crosses 2^24 cells. The old default (10^7) filled ~1 GB of [i, j, k] arrays first.
    const r = runIsolated<{ ok: boolean; name?: string; message?: string }>(`
      import { voxelWalk } from '@src/core/grid/voxelWalk';
      ${catchToReport}
      const n = 2 ** 24;
      attempt(() => voxelWalk({ min: [0, 0, 0], max: [n, 1, 1] }, [n, 1, 1], { origin: [0.5, 0.5, 0.5], direction: [1, 0, 0] }).length);
    `, { heapMb: 256, timeoutMs: 20_000 });
    expect(r.outcome, r.stderr).toBe('ok');
    expect(r.value).toMatchObject({ ok: false, name: 'RangeError' });
    expect(r.value?.message).toMatch(/default limit of 1048576 cells \(nx \+ ny \+ nz = 16777218, capped at 2\^20/);
    // Small grids: the default never stops a real walk (a ray crosses at most nx + ny + nz - 2 cells).
    const diagonal = voxelWalk({ min: [0, 0, 0], max: [8, 8, 8] }, [8, 8, 8], { origin: [-1, -0.5, -0.25], direction: [1, 1, 1] });
    expect(diagonal.length).toBeLessThanOrEqual(8 + 8 + 8 - 2);
    expect(diagonal.length).toBeGreaterThan(8);
    expect(() => voxelWalk({ min: [0, 0, 0], max: [8, 8, 8] }, [8, 8, 8], { origin: [0.5, 0.5, 0.5], direction: [1, 1, 1] }, { maxCells: 3 })).toThrow(/options\.maxCells = 3/);
    expect(() => voxelWalk({ min: [0, 0, 0], max: [8, 8, 8] }, [8, 8, 8], { origin: [0.5, 0.5, 0.5], direction: [1, 0, 0] }, { maxCells: 0 })).toThrow(/maxCells/);
    expect(() => voxelWalk({ min: [-1.6e308, 0, 0], max: [1.6e308, 1, 1] }, [4, 1, 1], { origin: [0, 0.5, 0.5], direction: [1, 0, 0] })).toThrow(/overflows float64/);
  });

  it('options are a schema: unknown keys refused by name, null is the defaults, a non-object is a TypeError', () => {
    const mesh = randomSoup(100, 1);
    expect(Object.keys(GRID_SCHEMA).sort()).toEqual(['lambda', 'maxBytes', 'nx', 'ny', 'nz', 'resolution', 'triangleTest']);
    expect(resolveOptions('grid', GRID_SCHEMA, null)).toEqual({ lambda: 4, resolution: undefined, nx: undefined, ny: undefined, nz: undefined, maxBytes: 256 * 1024 * 1024, triangleTest: 'watertight' });
    const plain = new UniformGrid(mesh);
    expect(new UniformGrid(mesh, null).stats()).toEqual(plain.stats());
    expect(() => new UniformGrid(mesh, { lamda: 2 })).toThrow(/options\.lamda is not a grid option\. Did you mean lambda\?/);
    expect(() => new UniformGrid(mesh, { leafSize: 8 })).toThrow(TypeError);
    expect(() => new UniformGrid(mesh, 5 as never)).toThrow(TypeError);
    expect(() => new UniformGrid(mesh, 'x' as never)).toThrow(TypeError);
    expect(() => new UniformGrid(mesh, { nx: '8' })).toThrow(TypeError);
    expect(() => new UniformGrid(mesh, { nx: 0 })).toThrow(/options\.nx of the grid must be an integer from 1 to 16777216, got 0/);
    expect(() => new UniformGrid(mesh, { maxBytes: 0 })).toThrow(/options\.maxBytes/);
    // maxBytes counts the build's temporaries too: the boxes of the triangles alone pass a budget of 1000 bytes.
    expect(() => new UniformGrid(mesh, { maxBytes: 1000 })).toThrow(/bounding boxes of 100 triangles/);
    // resolution: the same number of cells on every axis; an axis given replaces the rule on that axis only.
    expect(new UniformGrid(mesh, { resolution: 5 }).data.resolution).toEqual([5, 5, 5]);
    expect(new UniformGrid(mesh, { resolution: 5, nz: 1 }).data.resolution).toEqual([5, 5, 1]);
    expect(new UniformGrid(mesh, { nx: 3 }).data.resolution[0]).toBe(3);
    expect(() => new UniformGrid(mesh, { resolution: [4, 4, 4] })).toThrow(/options\.resolution of the grid must be a number/);
  });

  it('rays with tMin < 0 find the hits behind the origin, as brute force does', () => {
    const box = closedBox();
    const grid = new UniformGrid(box), brute = new BruteForce(box);
    const random = mulberry32(11);
    const rays: Ray[] = [];
    for (let k = 0; k < 300; k++) {
      rays.push({
        origin: [random() * 1.6 - 0.8, random() * 1.6 - 0.8, random() * 1.6 - 0.8],
        direction: [random() - 0.5, random() - 0.5, random() - 0.5],
        tMin: k % 2 ? -Infinity : -3 * random(), tMax: k % 3 ? Infinity : random(),
      });
    }
    for (const ray of rays) {
      const want = brute.intersect(ray);
      expect(grid.intersect(ray), JSON.stringify(ray)).toEqual(want);
      expect(grid.occluded(ray)).toBe(want !== null);
    }
    expect(rays.filter((ray) => (brute.intersect(ray)?.t ?? 0) < 0).length).toBeGreaterThan(100);
    // A single triangle at t = -1.
    const one: TriangleMesh = { positions: Float64Array.from([-1, -1, -1, 2, -1, -1, -1, 2, -1]), indices: Uint32Array.from([0, 1, 2]) };
    const behind: Ray = { origin: [0.1, 0.1, 0], direction: [0, 0, 1], tMin: -5 };
    expect(new UniformGrid(one).intersect(behind)).toEqual(new BruteForce(one).intersect(behind));
    expect(new UniformGrid(one).intersect(behind)?.t).toBe(-1);
  });

  it('ties at equal t go to the lower triangle index', () => {
    const mesh = tieScene();
    for (const options of [{}, { nx: 1, ny: 1, nz: 1 }, { nx: 7, ny: 5, nz: 3 }, { lambda: 64 }]) {
      const grid = new UniformGrid(mesh, options), brute = new BruteForce(mesh);
      for (const ray of [
        { origin: [0.5, 0.5, 5], direction: [0, 0, -1] }, // the triangle at 1, 3, 6
        { origin: [1.5, 0.5, 5], direction: [0, 0, -1] },
        { origin: [1, 1, -2], direction: [0, 0, 1] }, // the edge x = y shared by 4 and 5, and 1, 3, 6 behind it
        { origin: [0.5, 0.5, 9], direction: [0, 0, -1], tMin: -20 },
      ] as Ray[]) {
        expect(grid.intersect(ray), JSON.stringify({ options, ray })).toEqual(brute.intersect(ray));
      }
      expect(grid.intersect({ origin: [0.5, 0.5, 5], direction: [0, 0, -1] })?.triangle).toBe(1);
      expect(grid.intersect({ origin: [1, 1, -2], direction: [0, 0, 1] })?.triangle).toBe(4);
    }
  });

  it('counters are { nodesVisited, boxesTested, trianglesTested }; intersect(ray, out) writes into out', () => {
    const mesh = randomSoup(300, 4, 0.2);
    const grid = new UniformGrid(mesh, { nx: 8, ny: 8, nz: 8 });
    expect(grid.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
    // Aimed at the centroid of triangle 0, so the ray hits.
    const p = mesh.positions, centroid = [0, 1, 2].map((a) => (p[a] + p[3 + a] + p[6 + a]) / 3);
    const ray: Ray = { origin: [-3, 0.1, 0.2], direction: [centroid[0] + 3, centroid[1] - 0.1, centroid[2] - 0.2] };
    const out: Hit = { t: -1, triangle: -1, u: -1, v: -1 };
    const hit = grid.intersect(ray, out);
    expect(hit).toBe(out);
    expect({ ...out }).toEqual(new BruteForce(mesh).intersect(ray));
    const c = grid.counters();
    expect(c.boxesTested).toBe(1); // one box a ray: the grid's
    expect(c.nodesVisited).toBeGreaterThanOrEqual(1); // cells stepped into
    expect(c.nodesVisited).toBeLessThanOrEqual(8 + 8 + 8 - 2);
    expect(c.trianglesTested).toBeGreaterThanOrEqual(1);
    grid.intersect({ origin: [9, 9, 9], direction: [1, 0, 0] }); // misses the grid's box: one box, no cell
    expect(grid.counters()).toEqual({ ...c, boxesTested: 2 });
    grid.occluded(ray);
    expect(grid.counters().boxesTested).toBe(3);
    grid.resetCounters();
    expect(grid.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
    // A miss leaves out untouched.
    expect(grid.intersect({ origin: [9, 9, 9], direction: [1, 0, 0] }, out)).toBeNull();
  });

  it('the grid build counts its temporaries in maxBytes', () => {
    // 4 bytes of offsets a cell, and the fill cursors (another 4 a cell) while the references are written.
    const mesh = randomSoup(10, 1, 0.1);
    const cells = 100 * 100 * 100;
    expect(() => buildGrid(mesh, { nx: 100, ny: 100, nz: 100, maxBytes: 4 * (cells + 1) + 480 + 4 * cells - 1 })).toThrow(/fill cursors/);
  });
});

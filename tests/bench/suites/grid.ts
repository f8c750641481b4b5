/**
 * The regular grid beside every other registered accelerator (whichever keys
 * accelerators holds: brute, grid, octree, and kdtree / bvh / bih when they are
 * there) on the shared scenes and on the teapot in a stadium: build time,
 * bytes, first-hit Mrays/s. Then the stadium's collapse in detail (the grid's
 * resolution against its memory and speed), and the precision table of the
 * three DDA walks (float32, float64, integer).
 */
import type { BenchSuite, BenchTable } from '../harness';
import { stanfordBunny, teapot, torusKnot } from '../../../src/scenes/meshes';
import { teapotInStadium } from '../../../src/scenes/stadium';
import { randomSoup } from '../../../src/core/scenes/soup';
import { primaryRays, randomRays, type RaySet } from '../../../src/core/scenes/rays';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { accelerators } from '../../../src/core/accelerators';
import { UniformGrid } from '../../../src/core/grid/grid';
import { measureWalkPrecision } from '../../../src/core/grid/precision';
import { firstHitRate } from '../../../src/core/measure/workloads';
import { timeOnce } from '../../../src/core/measure/stats';
import type { AABB, RayAccelerator, TriangleMesh } from '../../../src/core/types';

export interface BenchScene { name: string; mesh: TriangleMesh; rays: RaySet }

/** The shared scenes with their rays; the stadium's rays look at the teapot from close by. */
export function benchScenes(quick: boolean): BenchScene[] {
  const side = quick ? 64 : 256;
  const scenes: BenchScene[] = [];
  const add = (name: string, mesh: TriangleMesh, view: AABB = meshBounds(mesh)) => scenes.push({ name, mesh, rays: primaryRays(view, side, side) });
  add(`torus knot ${quick ? '10k' : '50k'}`, torusKnot(quick ? 10_000 : 50_000));
  add('teapot', teapot());
  add('bunny', stanfordBunny());
  const soup = randomSoup(quick ? 10_000 : 50_000, 1);
  scenes.push({ name: `random soup ${quick ? '10k' : '50k'} (random rays)`, mesh: soup, rays: randomRays(meshBounds(soup), side * side) });
  const stadium = teapotInStadium();
  add('teapot in a stadium', stadium.mesh, stadium.teapotBounds);
  return scenes;
}

/**
 * First-hit rays per second (millions, the median pass) and the hit count of one pass, with one
 * reused Ray object: core/measure's firstHitRate, the same passes the stadium widget times live.
 */
export function measureRate(acc: RayAccelerator, rays: RaySet, minMs: number): { mrays: number; hits: number } {
  const rate = firstHitRate(acc, rays, { minMs, runs: minMs > 0 ? 3 : 1 });
  return { mrays: rate.mrays.median, hits: rate.hits };
}

/** Every k-th ray of a set: a sample spread over the whole image. */
function everyKth(rays: RaySet, k: number): RaySet {
  const count = Math.ceil(rays.count / k);
  const data = new Float64Array(6 * count);
  for (let i = 0; i < count; i++) data.set(rays.data.subarray(6 * i * k, 6 * i * k + 6), 6 * i);
  return { count, data };
}

function build(name: string, mesh: TriangleMesh, options?: Record<string, unknown>): { acc: RayAccelerator; ms: number } {
  const { value: acc, ms } = timeOnce(() => accelerators[name](mesh, options));
  return { acc, ms };
}

export const gridSuite: BenchSuite = {
  name: 'grid',
  description: 'Regular grid beside every registered accelerator (build, bytes, Mrays/s), the teapot in a stadium, and the DDA precision table',
  run(ctx) {
    const tables: BenchTable[] = [];
    const minMs = ctx.quick ? 50 : 400;
    const names = Object.keys(accelerators);
    // 1. Every accelerator on every scene.
    const rows: (string | number)[][] = [];
    for (const scene of benchScenes(ctx.quick)) {
      const triangles = scene.mesh.indices.length / 3;
      // Brute force on a slice of the rays only: it is slow, and its rate barely depends on which rays.
      for (const name of names) {
        ctx.log(`${scene.name}: ${name}`);
        const { acc, ms } = build(name, scene.mesh);
        // (An odd stride, so the sample does not fall into one column of the image.)
        const rays = name === 'brute' ? everyKth(scene.rays, Math.ceil(scene.rays.count / 256) | 1) : scene.rays;
        const { mrays, hits } = measureRate(acc, rays, name === 'brute' ? 0 : minMs);
        const s = acc.stats();
        rows.push([scene.name, triangles, name, ms, s.bytes / 1024, mrays, `${hits}/${rays.count}`]);
      }
    }
    tables.push({
      title: 'Every registered accelerator, first hit',
      columns: ['scene', 'triangles', 'structure', 'build ms', 'KiB', 'Mrays/s', 'hits'],
      rows,
      notes: [
        `Structures: the keys of accelerators (${names.join(', ')}), default options. Primary rays ${ctx.quick ? '64x64' : '256x256'} of a camera on the diagonal of the scene (the stadium: of the teapot); random soup: random rays.`,
        'KiB: stats().bytes, the structure\'s own typed arrays. Brute force runs every k-th ray only (about 256).',
      ],
    });

    // 2. The stadium: the grid's resolution against memory and speed.
    const stadium = teapotInStadium();
    const rays = primaryRays(stadium.teapotBounds, ctx.quick ? 48 : 128, ctx.quick ? 48 : 128);
    const stadiumRows: (string | number)[][] = [];
    for (const lambda of ctx.quick ? [4, 64, 1024] : [1, 4, 16, 64, 256, 1024, 4096]) {
      ctx.log(`stadium grid lambda ${lambda}`);
      let grid: UniformGrid, ms: number;
      try {
        ({ value: grid, ms } = timeOnce(() => new UniformGrid(stadium.mesh, { lambda })));
      } catch (e) {
        stadiumRows.push([`grid, lambda ${lambda}`, '-', '-', '-', '-', '-', (e as Error).message.slice(0, 60)]);
        continue;
      }
      const s = grid.stats();
      // Triangle tests a ray come from the counters of one separate pass (mailboxed repeats are not tests).
      const rate = firstHitRate(grid, rays, { runs: 1 });
      // Cells that hold at least one teapot triangle (the teapot's triangles come first in the mesh).
      let teapotCells = 0;
      const { cellStart, refs } = grid.data;
      for (let c = 0; c + 1 < cellStart.length; c++) {
        for (let r = cellStart[c]; r < cellStart[c + 1]; r++) if (refs[r] < stadium.teapotTriangles) { teapotCells++; break; }
      }
      stadiumRows.push([
        `grid, lambda ${lambda}`, `${s.nx}x${s.ny}x${s.nz}`, ms, s.bytes / 1024, teapotCells,
        rate.trianglesPerRay, rate.mrays.median,
      ]);
    }
    for (const name of names.filter((n) => n !== 'grid' && n !== 'brute')) {
      const { acc, ms } = build(name, stadium.mesh);
      const { mrays } = measureRate(acc, rays, 0);
      stadiumRows.push([name, '-', ms, acc.stats().bytes / 1024, '-', '-', mrays]);
    }
    tables.push({
      title: 'The teapot in a stadium: grid resolution vs memory and speed',
      columns: ['structure', 'cells', 'build ms', 'KiB', 'cells holding the teapot', 'triangle tests / ray', 'Mrays/s'],
      rows: stadiumRows,
      notes: [
        `${stadium.teapotTriangles} teapot triangles and ${stadium.roomTriangles} room triangles; the room's edge is 100 teapot lengths. Rays: ${rays.count} primary rays looking at the teapot.`,
        'With lambda * N cells spread over the room, the teapot falls into a few cells, so rays that reach it test hundreds of triangles; resolving the teapot takes a lambda (and memory) far beyond the scene\'s size.',
      ],
    });

    // 3. The precision table.
    ctx.log('precision');
    const cells = ctx.quick ? 20_000 : 1_000_000;
    const report = measureWalkPrecision({ rays: ctx.quick ? 8 : 12, cells, seed: 3 });
    tables.push({
      title: `DDA precision: first cell where a walk leaves the exact path (walks of ${cells.toLocaleString('en-US')} cells)`,
      columns: ['walk', 'rays diverged', 'earliest divergence (cell)', 'median divergence (cell)'],
      rows: report.rows.map((r) => [r.walk, `${r.diverged}/${r.rays}`, r.min, r.median]),
      notes: [
        'Exact path: the integer walk on the exact dyadic values of the ray (BigInt). Origins and directions are float32 numbers, so float32 starts on the same ray and only its arithmetic is measured.',
        'A median equal to the walk length means most rays never left the path. The integer walk is exact for its fixed-point ray; it leaves the float ray\'s path only because the ray was rounded to that many bits.',
      ],
    });
    return tables;
  },
};

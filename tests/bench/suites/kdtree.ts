/**
 * The kd-tree, strategy by strategy, on the shared scenes: build time, the
 * tree's SAH cost (full formula, C_trav 15, C_isect 20, areas relative to the
 * root), its size, and what a first-hit ray costs (nodes visited, triangles
 * tested, Mrays/s over primary rays). Then build time against N on seeded
 * soups whose triangles shrink with N (so every scene looks alike), with the
 * fitted exponent and time / (N log2 N): the event sweep of Wald & Havran
 * 2006 should show N log N, i.e. a flat last column.
 */
import type { BenchSuite, BenchTable } from '../harness';
import { blackhole, fittedExponent } from '../harness';
import { stanfordBunny, teapot, torusKnot } from '../../../src/scenes/meshes';
import { randomSoup } from '../../../src/core/scenes/soup';
import { primaryRays, rayAt } from '../../../src/core/scenes/rays';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { KD_STRATEGIES, KdTreeAccelerator, type KdStrategy } from '../../../src/core/kdtree';
import type { Ray, TriangleMesh } from '../../../src/core/types';

interface Scene { name: string; mesh: TriangleMesh }

/** A soup of n triangles in [-1, 1]^3 whose edge is about half the mean spacing, so its look does not change with n. */
function soup(n: number, seed = 1): TriangleMesh {
  return randomSoup(n, seed, 1 / Math.cbrt(n));
}

function strategyTable(ctx: { quick: boolean; log(m: string): void }): BenchTable {
  const scenes: Scene[] = [
    { name: `torusKnot ${ctx.quick ? '10k' : '100k'}`, mesh: torusKnot(ctx.quick ? 10_000 : 100_000) },
    { name: 'bunny', mesh: stanfordBunny() },
    { name: 'teapot', mesh: teapot() },
    { name: `soup ${ctx.quick ? '5k' : '50k'}`, mesh: soup(ctx.quick ? 5_000 : 50_000) },
  ];
  const side = ctx.quick ? 64 : 160;
  // Warm the builders and the traversal up on a small scene, so the first row is not the JIT's.
  for (const strategy of KD_STRATEGIES) new KdTreeAccelerator(soup(2000, 9), { strategy }).intersect({ origin: [0, 0, -5], direction: [0, 0, 1] });
  const rows: (string | number)[][] = [];
  for (const { name, mesh } of scenes) {
    const rays = primaryRays(meshBounds(mesh), side, side);
    const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
    for (const strategy of KD_STRATEGIES) {
      ctx.log(`${name}: ${strategy}`);
      const t0 = performance.now(), cpu0 = process.cpuUsage();
      const kd = new KdTreeAccelerator(mesh, { strategy });
      const buildMs = performance.now() - t0, buildCpuMs = process.cpuUsage(cpu0).user / 1000;
      const s = kd.stats();
      // One untimed pass (JIT, caches), then the timed one; counters come from the timed pass.
      for (let i = 0; i < rays.count; i++) kd.intersect(rayAt(rays, i, ray));
      kd.scratch.nodesVisited = 0; kd.scratch.trianglesTested = 0;
      let hits = 0;
      const t1 = performance.now(), cpu1 = process.cpuUsage();
      for (let i = 0; i < rays.count; i++) {
        const hit = kd.intersect(rayAt(rays, i, ray));
        if (hit) { hits++; blackhole.value += hit.triangle; }
      }
      const rayMs = performance.now() - t1, rayCpuMs = process.cpuUsage(cpu1).user / 1000;
      rows.push([
        name, strategy, Math.round(buildMs), Math.round(buildCpuMs), s.sahCost, s.nodes, s.references / s.primitives, (s.bytes / 1024 / 1024).toFixed(2),
        kd.scratch.nodesVisited / rays.count, kd.scratch.trianglesTested / rays.count, rays.count / rayMs / 1000, rays.count / rayCpuMs / 1000, hits / rays.count,
      ]);
    }
  }
  return {
    title: 'kd-tree strategies on the shared scenes (first hit, primary rays)',
    columns: ['scene', 'strategy', 'build ms', 'build CPU ms', 'SAH cost', 'nodes', 'refs/triangle', 'MiB', 'nodes/ray', 'triangles/ray', 'Mrays/s', 'Mrays/s (CPU)', 'hit rate'],
    rows,
    notes: [
      `${side}x${side} primary rays a scene; default options (float32 splits; leafSize 4 for centre/median, cost-driven otherwise; maxDepth 8 + 1.3 log2 N).`,
      'SAH cost by the full formula for every tree, so the strategies compare; centre and median are not cost-driven and show it.',
      'Build and ray times are one run each on a shared machine: compare within a scene, not across runs. "CPU" columns use the ' +
        'process\'s user CPU time instead of wall time (less sensitive to other processes on the machine; includes GC threads).',
    ],
  };
}

function scalingTable(ctx: { quick: boolean; log(m: string): void }): BenchTable {
  const strategies: KdStrategy[] = ['sah', 'binned'];
  const maxLog = ctx.quick ? 15 : 20;
  const rows: (string | number)[][] = [];
  const series = new Map<KdStrategy, { n: number[]; ms: number[] }>(strategies.map((s) => [s, { n: [], ms: [] }]));
  for (let log = 12; log <= maxLog; log++) {
    const n = 2 ** log;
    const mesh = soup(n, log);
    for (const strategy of strategies) {
      ctx.log(`N = 2^${log}: ${strategy}`);
      // Small N: best of a few builds; large N: one build (seconds each).
      const repeats = log <= 14 ? 3 : 1;
      let best = Infinity, bestCpu = Infinity, stats = new KdTreeAccelerator(mesh, { strategy }).stats();
      for (let r = 0; r < repeats; r++) {
        const t0 = performance.now(), cpu0 = process.cpuUsage();
        stats = new KdTreeAccelerator(mesh, { strategy }).stats();
        best = Math.min(best, performance.now() - t0);
        bestCpu = Math.min(bestCpu, process.cpuUsage(cpu0).user / 1000);
      }
      series.get(strategy)!.n.push(n);
      series.get(strategy)!.ms.push(bestCpu);
      rows.push([`2^${log}`, strategy, Math.round(best), Math.round(bestCpu), (bestCpu * 1e6) / (n * Math.log2(n)), stats.nodes, stats.references / n]);
    }
  }
  return {
    title: 'kd-tree build time against N (soups of N triangles, default options)',
    columns: ['N', 'strategy', 'build ms', 'build CPU ms', 'CPU ns / (N log2 N)', 'nodes', 'refs/triangle'],
    rows,
    notes: strategies.map((s) => {
      const { n, ms } = series.get(s)!;
      const big = n.map((x, i) => [x, ms[i]]).filter(([x]) => x >= 2 ** 14);
      const xs = big.map(([x]) => x);
      const exponent = fittedExponent(xs, big.map(([, y]) => y));
      // The exponent a pure N log2 N curve shows over the same N, for comparison.
      const nLogN = fittedExponent(xs, xs.map((x) => x * Math.log2(x)));
      return `${s}: fitted exponent of build CPU time ~ N^b over N >= 2^14: b = ${exponent.toFixed(2)} (N log2 N itself fits b = ${nLogN.toFixed(2)} over these N).`;
    }),
  };
}

export const kdtreeSuite: BenchSuite = {
  name: 'kdtree',
  description: 'kd-tree build strategies (centre, median, exact SAH sweep, binned SAH, VVH): build time, SAH cost, nodes and triangles a ray, Mrays/s; build time against N',
  run(ctx) {
    return [strategyTable(ctx), scalingTable(ctx)];
  },
};

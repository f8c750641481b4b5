/**
 * Tree layouts against the cache (the lecture's section 9), simulated and
 * measured in one run: for each layout of a kd-tree and a BVH, over a scene
 * whose trees fit in the caches and one whose trees do not (1M triangles),
 * the simulated L1 and L2 misses per ray (a warm cache: the rays are cast
 * once before the counted pass) beside the real Mrays/s of the same
 * traversal code on this machine. Then the lecture's question (an 8-byte kd
 * node against an 8-byte BSP node, whose plane lives elsewhere), and the
 * "time to work" tasks: an image and a matrix product, row by row against
 * Z-order, simulated and timed.
 *
 * The simulator has L1 and L2 only, no prefetcher and no L3; the real machine
 * has all three (`lscpu`: 32 KiB L1d and 1 MiB L2 a core, 35.8 MiB L3 shared),
 * so where the two disagree is part of the result.
 */
import { BVH } from '../../../src/core/bvh';
import { KdTreeAccelerator } from '../../../src/core/kdtree';
import {
  BvhLayoutRays, CacheSimulator, KdLayoutRays, LAYOUT_NAMES, StoredImage, StoredMatrix, buildLayout, multiply, placeMatrices, readImage,
  simulateRays, withPlaneReads, type LayoutCaster, type LayoutName, type PlanarLayoutName,
} from '../../../src/core/layout';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { primaryRays, randomRays, rayAt, type RaySet } from '../../../src/core/scenes/rays';
import type { Hit, Ray, TriangleMesh } from '../../../src/core/types';
import { torusKnot } from '../../../src/scenes/meshes';
import { blackhole, timeIt, type BenchContext, type BenchSuite, type BenchTable } from '../harness';

interface Scene { name: string; mesh: TriangleMesh }

/** Every `step`-th ray of a set (a sample for the simulator, which is slower than the traversal). */
function sample(set: RaySet, count: number): RaySet {
  const step = Math.max(1, Math.floor(set.count / count));
  const n = Math.min(count, Math.floor(set.count / step));
  const data = new Float64Array(6 * n);
  for (let i = 0; i < n; i++) data.set(set.data.subarray(6 * i * step, 6 * i * step + 6), 6 * i);
  return { count: n, data };
}

function castAll(caster: LayoutCaster, rays: RaySet): number {
  const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
  const hit: Hit = { t: 0, triangle: -1, u: 0, v: 0 };
  let hits = 0;
  for (let i = 0; i < rays.count; i++) if (caster.intersect(rayAt(rays, i, ray), undefined, hit)) hits++;
  return hits;
}

/** Spearman's rank correlation of two lists (1: the same order, -1: reversed). */
function rankCorrelation(a: number[], b: number[]): number {
  const ranks = (x: number[]) => { const order = [...x.keys()].sort((i, j) => x[i] - x[j]); const r = new Array<number>(x.length); order.forEach((i, k) => { r[i] = k; }); return r; };
  const ra = ranks(a), rb = ranks(b), n = a.length;
  const d2 = ra.reduce((s, r, i) => s + (r - rb[i]) ** 2, 0);
  return 1 - (6 * d2) / (n * (n * n - 1));
}

interface Row { layout: LayoutName; nodeBytes: number; mb: number; sim: { primary: number[]; random: number[] }; mrays: { primary: number; random: number } }

function treeTable(ctx: BenchContext, kind: 'kd' | 'bvh', scene: Scene, make: (name: LayoutName) => LayoutCaster, rays: { primary: RaySet; random: RaySet; simPrimary: RaySet; simRandom: RaySet }): BenchTable {
  const rows: Row[] = [];
  let hitsCheck = -1;
  for (const name of LAYOUT_NAMES) {
    ctx.log(`${kind} ${scene.name}: ${name}`);
    const caster = make(name);
    const hits = castAll(caster, rays.simRandom);
    if (hitsCheck >= 0 && hits !== hitsCheck) throw new Error(`${kind} ${name} hits ${hits} rays, the first layout ${hitsCheck}: the layouts disagree`);
    hitsCheck = hits;
    const sim = (set: RaySet) => simulateRays(caster, set, new CacheSimulator('L1+L2'), { warm: true }).missesPerRay;
    const time = (set: RaySet) => set.count / timeIt(() => { blackhole.value ^= castAll(caster, set); }, ctx.quick ? 60 : 400, ctx.quick ? 5 : 12) / 1000;
    rows.push({
      layout: name, nodeBytes: caster.layout.nodeBytes, mb: caster.layout.bytes / 2 ** 20,
      sim: { primary: sim(rays.simPrimary), random: sim(rays.simRandom) },
      mrays: { primary: time(rays.primary), random: time(rays.random) },
    });
  }
  const notes: string[] = [];
  for (const which of ['primary', 'random'] as const) {
    const l1 = rows.map((r) => r.sim[which][0]), l2 = rows.map((r) => r.sim[which][1]), timeARay = rows.map((r) => 1 / r.mrays[which]);
    const least = (xs: number[]) => rows.filter((_, i) => xs[i] === Math.min(...xs)).map((r) => r.layout).join(', ');
    const fastest = rows[timeARay.indexOf(Math.min(...timeARay))].layout, slowest = rows[timeARay.indexOf(Math.max(...timeARay))].layout;
    const l2Text = Math.max(...l2) === 0 ? 'no layout misses L2 (the tree fits)' : `fewest L2 misses: ${least(l2)}`;
    notes.push(`${which} rays: fewest L1 misses: ${least(l1)}; ${l2Text}; fastest on this machine: ${fastest}, slowest: ${slowest}. Rank correlation of time a ray with L1 misses ${rankCorrelation(l1, timeARay).toFixed(2)}${Math.max(...l2) > 0 ? `, with L2 misses ${rankCorrelation(l2, timeARay).toFixed(2)}` : ''} (1: the simulator orders the layouts as the clock does).`);
  }
  const tree = rows.find((r) => r.layout === 'sibling')!;
  notes.push(`Tree: ${tree.mb.toFixed(2)} MiB of nodes in the sibling layout (the caches: L1 0.03 MiB, L2 1 MiB; this machine's L3: 35.8 MiB). Misses: a warm cache, ${rays.simPrimary.count} primary and ${rays.simRandom.count} random rays; Mrays/s: ${rays.primary.count} primary and ${rays.random.count} random rays, best of several runs, no probe.`);
  return {
    title: `${kind === 'kd' ? 'kd-tree (binned SAH)' : 'BVH (binned SAH, 4 a leaf)'}, ${scene.name}: layouts, simulated misses per ray and real Mrays/s`,
    columns: ['layout', 'node bytes', 'nodes MiB', 'L1 miss/ray primary', 'L2 miss/ray primary', 'Mrays/s primary', 'L1 miss/ray random', 'L2 miss/ray random', 'Mrays/s random'],
    rows: rows.map((r) => [r.layout, r.nodeBytes, r.mb, r.sim.primary[0], r.sim.primary[1], r.mrays.primary, r.sim.random[0], r.sim.random[1], r.mrays.random]),
    notes,
  };
}

function bspTable(ctx: BenchContext, scenes: { scene: Scene; kd: KdTreeAccelerator; rays: RaySet }[]): BenchTable {
  const rows: (string | number)[][] = [];
  for (const { scene, kd, rays } of scenes) {
    for (const name of ['sibling', 'breadth-first'] as const) {
      ctx.log(`bsp vs kd ${scene.name}: ${name}`);
      const caster = new KdLayoutRays(buildLayout(kd.tree, name), scene.mesh);
      const kdRun = simulateRays(caster, rays, new CacheSimulator('L1+L2'), { warm: true });
      const bspRun = simulateRays(caster, rays, new CacheSimulator('L1+L2'), { warm: true, wrap: withPlaneReads(caster.layout) });
      rows.push([scene.name, name, kdRun.bytesRead / rays.count, kdRun.missesPerRay[0], kdRun.missesPerRay[1], bspRun.bytesRead / rays.count, bspRun.missesPerRay[0], bspRun.missesPerRay[1]]);
    }
  }
  return {
    title: 'The lecture\'s question: an 8-byte kd node against an 8-byte BSP node (plane_index == poly_index), same tree, same walk, random rays',
    columns: ['scene', 'layout', 'kd bytes read/ray', 'kd L1 miss/ray', 'kd L2 miss/ray', 'BSP bytes read/ray', 'BSP L1 miss/ray', 'BSP L2 miss/ray'],
    rows,
    notes: [
      'The BSP node is as small (poly_index, front_index), but its plane (a, b, c, d: 16 bytes) sits in an array of planes: each inner node entered is a second read there. The planes are stored in the nodes\' own order, the best case for the BSP.',
      'Not simulated: the arithmetic. The kd node needs one subtraction and one multiplication to find t_split; a general plane needs a dot product with the direction and one with the origin.',
    ],
  };
}

function imageTable(ctx: BenchContext): BenchTable {
  const side = ctx.quick ? 256 : 2048;
  const layouts: PlanarLayoutName[] = ['row-major', 'z-order', 'tiled'];
  const rows: (string | number)[][] = [];
  // Warm the JIT on every layout and walk first, so the first variant timed is not the one that pays for compiling.
  for (let k = 0; k < 3; k++) for (const layout of layouts) for (const walk of ['rows', 'columns', 'blocks'] as const) blackhole.value += readImage(new StoredImage(layout, 64, 64, 2), walk);
  for (const walk of ['rows', 'columns', 'blocks'] as const) {
    for (const layout of layouts) {
      ctx.log(`image ${walk} ${layout}`);
      const image = new StoredImage(layout, side, side, 2).fill((x, y) => (x ^ y) & 255);
      const cache = new CacheSimulator('L1+L2');
      readImage(image, walk, cache);
      const reads = cache.stats()[0].accesses;
      const ms = timeIt(() => { blackhole.value += readImage(image, walk); }, ctx.quick ? 60 : 400, ctx.quick ? 4 : 8);
      rows.push([walk, layout, (1000 * cache.stats()[0].misses) / reads, (1000 * cache.stats()[1].misses) / reads, ms, (ms * 1e6) / reads]);
    }
  }
  return {
    title: `class Image, float32, ${side} x ${side} (${(side * side * 4) / 2 ** 20} MiB): simulated misses (one cold pass) and time a pass`,
    columns: ['walk', 'layout', 'L1 miss / 1000 reads', 'L2 miss / 1000 reads', 'ms a pass', 'ns a read'],
    rows,
    notes: [
      'rows: each row left to right; columns: each column top to bottom; blocks: a 3 x 3 box filter (each pixel\'s clamped neighbourhood, in row order). Tiled: 4 x 4 tiles (64 bytes, one line) row by row, Z-order inside.',
      'A line holds 16 pixels: 16 of one row in row-major, a 4 x 4 block in Z-order. The same function reads, counts and times (readImage), with and without its probe.',
    ],
  };
}

function matrixTable(ctx: BenchContext): BenchTable {
  const n = ctx.quick ? 64 : 256, bigN = 2 * n;
  const rows: (string | number)[][] = [];
  for (let k = 0; k < 3; k++) {
    for (const order of ['ijk', 'recursive'] as const) for (const layout of ['row-major', 'z-order'] as const) {
      const m = [0, 1, 2].map(() => new StoredMatrix(layout, 32).fill((i, j) => i + j));
      multiply(m[0], m[1], m[2], order);
    }
  }
  for (const order of ['ijk', 'recursive'] as const) {
    for (const layout of ['row-major', 'z-order'] as const) {
      ctx.log(`matrix ${order} ${layout}`);
      const make = (n: number, f: (i: number, j: number) => number) => new StoredMatrix(layout, n).fill(f);
      const [a, b, c] = [make(n, (i, j) => (i - j) % 7), make(n, (i, j) => (i + j) % 5), make(n, () => 0)];
      placeMatrices(a, b, c);
      const cache = new CacheSimulator('L1+L2');
      multiply(a, b, c, order, cache);
      const ms = timeIt(() => { multiply(a, b, c, order); blackhole.value += c.get(1, 2); }, ctx.quick ? 60 : 600, ctx.quick ? 3 : 5);
      const [ba, bb, bc] = [make(bigN, (i, j) => (i - j) % 7), make(bigN, (i, j) => (i + j) % 5), make(bigN, () => 0)];
      const bigMs = timeIt(() => { multiply(ba, bb, bc, order); blackhole.value += bc.get(1, 2); }, ctx.quick ? 60 : 600, ctx.quick ? 2 : 3);
      rows.push([order, layout, (1000 * cache.stats()[0].misses) / n ** 3, (1000 * cache.stats()[1].misses) / n ** 3, ms, (ms * 1e6) / n ** 3, (bigMs * 1e6) / bigN ** 3]);
    }
  }
  return {
    title: `template <class T> class Matrix, float64, C = A * B, n = ${n} (${(n * n * 8) / 1024} KiB a matrix, three of them): simulated misses (one cold product) and time; the time for n = ${bigN} beside`,
    columns: ['loop', 'layout', 'L1 miss / 1000 multiply-adds', 'L2 miss / 1000 multiply-adds', 'ms a product', 'ns a multiply-add', `ns a multiply-add, n = ${bigN}`],
    rows,
    notes: [
      'ijk: the textbook loop (B read down a column); recursive: halve the largest extent down to 8 x 8 x 8 blocks (cache-oblivious). Both layouts find (i, j) as rowPart[i] + colPart[j], so they differ only in where elements are.',
    ],
  };
}

export const layoutsSuite: BenchSuite = {
  name: 'layouts',
  description: 'tree layouts against the cache (simulated misses beside real Mrays/s), the 8-byte kd vs BSP node, and the Z-ordered image and matrix',
  run(ctx) {
    const scenes: Scene[] = ctx.quick
      ? [{ name: 'TorusKnot 2k', mesh: torusKnot(2_000) }, { name: 'TorusKnot 100k', mesh: torusKnot(100_000) }]
      : [{ name: 'TorusKnot 2k', mesh: torusKnot(2_000) }, { name: 'TorusKnot 1M', mesh: torusKnot(1_000_000) }];
    const tables: BenchTable[] = [];
    const bspScenes: { scene: Scene; kd: KdTreeAccelerator; rays: RaySet }[] = [];
    for (const scene of scenes) {
      const bounds = meshBounds(scene.mesh);
      const side = ctx.quick ? 96 : 256;
      const primary = primaryRays(bounds, side, side), random = randomRays(bounds, side * side, 5);
      const simCount = ctx.quick ? 1000 : 4000;
      const rays = { primary, random, simPrimary: sample(primary, simCount), simRandom: sample(random, simCount) };
      ctx.log(`${scene.name}: building the BVH`);
      const bvh = new BVH(scene.mesh, { builder: 'binned' });
      tables.push(treeTable(ctx, 'bvh', scene, (name) => new BvhLayoutRays(buildLayout(bvh, name), bvh), rays));
      ctx.log(`${scene.name}: building the kd-tree`);
      // The 1M-triangle tree takes about 270 MiB, past the default build budget of 256 MiB.
      const kd = new KdTreeAccelerator(scene.mesh, { strategy: 'binned', maxBytes: 2 ** 30 });
      tables.push(treeTable(ctx, 'kd', scene, (name) => new KdLayoutRays(buildLayout(kd.tree, name), scene.mesh), rays));
      bspScenes.push({ scene, kd, rays: rays.simRandom });
    }
    tables.push(bspTable(ctx, bspScenes));
    tables.push(imageTable(ctx));
    tables.push(matrixTable(ctx));
    return tables;
  },
};

/**
 * The BVH against three-mesh-bvh 0.9.17, in one process, on the same meshes
 * and the same rays: first-hit Mrays/s, SAH build time, and the SAH cost of
 * both trees by one formula (layout.ts: C_trav = 1 an inner node, C_isect = 1
 * a triangle, areas relative to the root). Their fastest first-hit path is
 * MeshBVH.raycastFirst(ray, DoubleSide) (our triangles are two-sided), with
 * one reused three.js Ray, as ours reuses one Ray object.
 *
 * The first table is issue 16's honest ray sets (src/core/measure/rays.ts):
 * primary rays of which at least a third hit, shadow rays from those hits,
 * random rays from inside the box, each reported on its own row with its hit
 * rate, for four of ours (width 2 and 4, indexed and precomputed triangles)
 * and theirs. `--quick` (a 20k knot and a 20k soup, fewer rays) is for
 * development; the full run is for an idle machine.
 */
import { BufferAttribute, BufferGeometry, DoubleSide, Ray as ThreeRay, Vector3 } from 'three';
import { MeshBVH, SAH } from 'three-mesh-bvh';
import type { BenchSuite, BenchTable } from '../harness';
import { blackhole, timeIt } from '../harness';
import { median } from '../../../src/core/measure/stats';
import { torusKnot } from '../../../src/scenes/meshes';
import { randomSoup } from '../../../src/core/scenes/soup';
import { primaryRays, randomRays, rayAt, type RaySet } from '../../../src/core/scenes/rays';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { BVH, type BvhOptions } from '../../../src/core/bvh/bvh';
import { releaseBuildScratch } from '../../../src/core/bvh/build';
import { traverseStack } from '../../../src/core/bvh/traverseStack';
import { boxEntry, emptyPreparedRay, prepareRay } from '../../../src/core/geometry/ray';
import { emptyTriangleHit, intersectTriangle } from '../../../src/core/geometry/triangle';
import { buildSphereTree, sphereTreeTightness, traverseSphereTree } from '../../../src/core/bvh/sphereTree';
import type { Hit, Ray, TriangleMesh } from '../../../src/core/types';
import { batchRay, cameraRays, defaultLight, emptyRay, fitCamera, randomInsideRays, shadowRays, everyKth, type RayBatch } from '../../../src/core/measure/rays';

interface Scene { name: string; mesh: TriangleMesh }

function toGeometry(mesh: TriangleMesh): BufferGeometry {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(new Float32Array(mesh.positions), 3));
  // three-mesh-bvh reorders the index in place: give it its own copy.
  geometry.setIndex(new BufferAttribute(mesh.indices.slice(), 1));
  return geometry;
}

/** The SAH cost of three-mesh-bvh's tree by our formula, walking its node buffer (32 bytes a node, see its buildTree.js). */
function theirSahCost(bvh: MeshBVH): number {
  const buffer = (bvh as unknown as { _roots: ArrayBuffer[] })._roots[0];
  const f32 = new Float32Array(buffer), u16 = new Uint16Array(buffer);
  const area = (o: number) => {
    const w = f32[o + 3] - f32[o], h = f32[o + 4] - f32[o + 1], d = f32[o + 5] - f32[o + 2];
    return 2 * (w * h + w * d + h * d);
  };
  let cost = 0;
  for (let n32 = 0; n32 < f32.length; n32 += 8) {
    const leaf = u16[2 * n32 + 15] === 0xffff;
    cost += leaf ? u16[2 * n32 + 14] * area(n32) : area(n32);
  }
  return cost / area(0);
}

/** Casts rays [from, to) of the set with our BVH (one reused Ray and Hit); returns milliseconds and hits. */
function ourRun(bvh: BVH, rays: RaySet, from: number, to: number, ray: Ray): { ms: number; hits: number } {
  let hits = 0;
  const out: Hit = { t: 0, triangle: 0, u: 0, v: 0 };
  const t0 = performance.now();
  for (let i = from; i < to; i++) {
    const hit = bvh.intersect(rayAt(rays, i, ray), out);
    if (hit) { hits++; blackhole.value += hit.triangle; }
  }
  return { ms: performance.now() - t0, hits };
}

/** The same rays through three-mesh-bvh's raycastFirst (one reused three.js Ray). */
function theirRun(bvh: MeshBVH, rays: RaySet, from: number, to: number, ray: ThreeRay): { ms: number; hits: number } {
  const d = rays.data;
  let hits = 0;
  const t0 = performance.now();
  for (let i = from; i < to; i++) {
    const k = 6 * i;
    ray.origin.set(d[k], d[k + 1], d[k + 2]);
    ray.direction.set(d[k + 3], d[k + 4], d[k + 5]);
    const hit = bvh.raycastFirst(ray, DoubleSide);
    if (hit) { hits++; blackhole.value += hit.faceIndex ?? 0; }
  }
  return { ms: performance.now() - t0, hits };
}

function ourRate(bvh: BVH, rays: RaySet): number {
  const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
  return rays.count / ourRun(bvh, rays, 0, rays.count, ray).ms / 1000;
}

/**
 * Ours and theirs on the same rays, alternating chunk by chunk (so a busy spell of the
 * machine slows both alike); Mrays/s of each.
 */
function raceSets(ours: BVH, theirs: MeshBVH, rays: RaySet, chunk = 10_000): { ours: number; theirs: number } {
  const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] }, tray = new ThreeRay(new Vector3(), new Vector3());
  let ourMs = 0, theirMs = 0;
  for (let from = 0; from < rays.count; from += chunk) {
    const to = Math.min(rays.count, from + chunk);
    ourMs += ourRun(ours, rays, from, to, ray).ms;
    theirMs += theirRun(theirs, rays, from, to, tray).ms;
  }
  return { ours: rays.count / ourMs / 1000, theirs: rays.count / theirMs / 1000 };
}

/** Every k-th ray, so a sample covers the whole image rather than its top rows. */
function strided(rays: RaySet, count: number): RaySet {
  const n = Math.min(count, rays.count), step = rays.count / n;
  const data = new Float64Array(6 * n);
  for (let i = 0; i < n; i++) data.set(rays.data.subarray(6 * Math.floor(i * step), 6 * Math.floor(i * step) + 6), 6 * i);
  return { count: n, data };
}

// ---- Honest ray sets (issue 16): primary rays of which at least a third hit, shadow rays, random rays inside ----

/** One contender of the ray-set race: casts rays [from, to) of a batch through its public call; returns ms and hits. */
interface Runner { name: string; run(batch: RayBatch, from: number, to: number, shadow: boolean): { ms: number; hits: number } }

/** Ours through the public calls: intersect(ray, out) for first hits, occluded(ray) for shadow rays; one reused Ray and Hit. */
function ourRunner(name: string, bvh: BVH): Runner {
  const ray = emptyRay(), out: Hit = { t: 0, triangle: 0, u: 0, v: 0 };
  return {
    name,
    run(batch, from, to, shadow) {
      let hits = 0;
      const t0 = performance.now();
      if (shadow) { for (let i = from; i < to; i++) if (bvh.occluded(batchRay(batch, i, ray))) hits++; }
      else for (let i = from; i < to; i++) { const hit = bvh.intersect(batchRay(batch, i, ray), out); if (hit) { hits++; blackhole.value += hit.triangle; } }
      return { ms: performance.now() - t0, hits };
    },
  };
}

/**
 * three-mesh-bvh's raycastFirst(ray, DoubleSide, near, far), one reused three.js Ray. It has no any-hit
 * query, so shadow rays are first-hit queries up to the light (near and far are distances: t times |d|).
 */
function theirRunner(bvh: MeshBVH): Runner {
  const ray = new ThreeRay(new Vector3(), new Vector3());
  return {
    name: 'three-mesh-bvh',
    run(batch, from, to, shadow) {
      const d = batch.data;
      let hits = 0;
      const t0 = performance.now();
      for (let i = from; i < to; i++) {
        const k = 6 * i;
        ray.origin.set(d[k], d[k + 1], d[k + 2]);
        ray.direction.set(d[k + 3], d[k + 4], d[k + 5]);
        let near = 0, far = Infinity;
        if (shadow) { const length = Math.hypot(d[k + 3], d[k + 4], d[k + 5]); near = batch.tMin * length; far = batch.tMax * length; }
        const hit = bvh.raycastFirst(ray, DoubleSide, near, far);
        if (hit) { hits++; blackhole.value += hit.faceIndex ?? 0; }
      }
      return { ms: performance.now() - t0, hits };
    },
  };
}

/** Every runner over the whole batch, alternating chunk by chunk (a burst of load hits all alike), after a warm-up. */
function raceAll(runners: Runner[], batch: RayBatch, shadow: boolean, chunk: number): { mrays: number[]; hits: number[] } {
  const warm = everyKth(batch, Math.max(1, Math.floor(batch.count / 5000)) | 1);
  for (const runner of runners) runner.run(warm, 0, warm.count, shadow);
  const ms = runners.map(() => 0), hits = runners.map(() => 0);
  for (let from = 0; from < batch.count; from += chunk) {
    const to = Math.min(batch.count, from + chunk);
    runners.forEach((runner, j) => { const res = runner.run(batch, from, to, shadow); ms[j] += res.ms; hits[j] += res.hits; });
  }
  return { mrays: ms.map((m) => batch.count / m / 1000), hits };
}

/**
 * The three sets of one scene (src/core/measure/rays.ts): primary rays from a
 * camera moved closer until at least a third hit, shadow rays from those hits
 * towards the light, random rays from inside the scene's box.
 */
function honestSets(bvh: BVH, bounds: ReturnType<typeof meshBounds>, side: number, randomCount: number): [string, RayBatch, boolean][] {
  const ray = emptyRay(), out: Hit = { t: 0, triangle: 0, u: 0, v: 0 };
  const fraction = (batch: RayBatch) => { let h = 0; for (let i = 0; i < batch.count; i++) if (bvh.intersect(batchRay(batch, i, ray), out)) h++; return h / batch.count; };
  const { camera } = fitCamera(bounds, (c) => fraction(cameraRays(c, 48, 48)));
  const primary = cameraRays(camera, side, side);
  const points: number[] = [];
  for (let i = 0; i < primary.count; i++) {
    const hit = bvh.intersect(batchRay(primary, i, ray), out);
    if (hit) for (let a = 0; a < 3; a++) points.push(ray.origin[a] + hit.t * ray.direction[a]);
  }
  return [['primary', primary, false], ['shadow', shadowRays(Float64Array.from(points), defaultLight(bounds)), true], ['random inside', randomInsideRays(bounds, randomCount), false]];
}

/**
 * What the public call costs with a plain ray, the way users write it (a fresh
 * { origin, direction } literal each call, no `out`: a new Hit a hit), against
 * the bench's prepared path (one reused Ray and Hit), on the same rays.
 */
function plainCall(bvh: BVH, batch: RayBatch, runs: number): { prepared: number; plain: number; plainOut: number } {
  const ray = emptyRay(), out: Hit = { t: 0, triangle: 0, u: 0, v: 0 };
  const d = batch.data;
  const prepared = () => { let s = 0; for (let i = 0; i < batch.count; i++) { const h = bvh.intersect(batchRay(batch, i, ray), out); if (h) s += h.triangle; } blackhole.value += s; };
  const plain = () => {
    let s = 0;
    for (let i = 0; i < batch.count; i++) {
      const k = 6 * i;
      const h = bvh.intersect({ origin: [d[k], d[k + 1], d[k + 2]], direction: [d[k + 3], d[k + 4], d[k + 5]] });
      if (h) s += h.triangle;
    }
    blackhole.value += s;
  };
  // The same literal, with an out Hit: what is left is the user's own allocation of the literal.
  const plainOut = () => {
    let s = 0;
    for (let i = 0; i < batch.count; i++) {
      const k = 6 * i;
      const h = bvh.intersect({ origin: [d[k], d[k + 1], d[k + 2]], direction: [d[k + 3], d[k + 4], d[k + 5]] }, out);
      if (h) s += h.triangle;
    }
    blackhole.value += s;
  };
  // Alternate the three, best of `runs` each.
  const best = [Infinity, Infinity, Infinity], fns = [prepared, plain, plainOut];
  for (const f of fns) f();
  for (let run = 0; run < runs; run++) {
    fns.forEach((f, j) => { const t0 = performance.now(); f(); best[j] = Math.min(best[j], performance.now() - t0); });
  }
  const rate = (ms: number) => batch.count / ms / 1000;
  return { prepared: rate(best[0]), plain: rate(best[1]), plainOut: rate(best[2]) };
}

/**
 * Where a ray's time goes, on a mesh small enough that its whole tree stays
 * in the caches: the whole walk, the ray's setup alone, one triangle test,
 * and one box test run over every node in a plain loop (no walk deciding
 * what to load next). The walk's time less its setup and triangles, divided
 * by its box tests, against the plain loop's box: the price of the walk's
 * control flow.
 */
function rayAnatomy(quick: boolean): BenchTable {
  const mesh = torusKnot(2_000);
  const bvh = new BVH(mesh);
  const bounds = meshBounds(mesh);
  const table: BenchTable = {
    title: `Where a ray's time goes: TorusKnot 2k (${bvh.nodes.nodeCount} nodes, ${bvh.stats().bytes} bytes, all in cache), ordered stack walk`,
    columns: ['rays', 'boxes / ray', 'triangles / ray', 'walk ns / ray', 'setup ns / ray', 'triangle ns', 'box ns in the walk', 'box ns in a plain loop'],
    rows: [],
    notes: ['setup = reading, validating and preparing the ray; box ns in the walk = (walk - setup - triangles x triangle ns) / boxes; the plain loop tests every node\'s box for each ray, in node order'],
  };
  const count = quick ? 5_000 : 50_000;
  const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
  const out: Hit = { t: 0, triangle: 0, u: 0, v: 0 };
  const prepared = emptyPreparedRay(), triHit = emptyTriangleHit();
  const { bounds: b, nodeCount, floatStride } = bvh.nodes;
  const triangleCount = mesh.indices.length / 3;
  for (const [name, rays] of [['primary', strided(primaryRays(bounds, 300, 300), count)], ['random', randomRays(bounds, count)]] as const) {
    const counters = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };
    for (let i = 0; i < rays.count; i++) traverseStack(bvh, rayAt(rays, i, ray), false, undefined, counters);
    const perRay = (ms: number) => (ms * 1e6) / rays.count;
    const walk = perRay(timeIt(() => { for (let i = 0; i < rays.count; i++) bvh.intersect(rayAt(rays, i, ray), out); }));
    const setup = perRay(timeIt(() => { let s = 0; for (let i = 0; i < rays.count; i++) s += prepareRay(rayAt(rays, i, ray), prepared).invDx; blackhole.value += s; }));
    // Eight triangles a ray, spread over the mesh, in the walk's leaf order.
    const eight = perRay(timeIt(() => {
      let s = 0;
      for (let i = 0; i < rays.count; i++) {
        const r = prepareRay(rayAt(rays, i, ray), prepared);
        for (let k = 0; k < 8; k++) if (intersectTriangle(r, bvh.positions, bvh.leafIndices, (i * 7 + k * 131) % triangleCount, 0, Infinity, triHit)) s++;
      }
      blackhole.value += s;
    }));
    const triangle = (eight - setup) / 8;
    const sweepRays = strided(rays, quick ? 500 : 5_000);
    const plain = timeIt(() => {
      let s = 0;
      for (let i = 0; i < sweepRays.count; i++) {
        const r = prepareRay(rayAt(sweepRays, i, ray), prepared);
        for (let n = 0; n < nodeCount; n++) {
          if (boxEntry(b, n * floatStride, r.ox, r.oy, r.oz, r.invDx, r.invDy, r.invDz, r.nearX, r.nearY, r.nearZ, 0, Infinity) !== Infinity) s++;
        }
      }
      blackhole.value += s;
    }) * 1e6 / (sweepRays.count * nodeCount);
    const boxes = counters.boxesTested / rays.count, triangles = counters.trianglesTested / rays.count;
    table.rows.push([name, boxes, triangles, walk, setup, triangle, (walk - setup - triangles * triangle) / boxes, plain]);
  }
  return table;
}

export const bvhSuite: BenchSuite = {
  name: 'bvh',
  description: 'BVH (binned SAH, ordered stack) vs three-mesh-bvh 0.9.17 (SAH, raycastFirst): first-hit Mrays/s, build time, SAH cost',
  run(ctx) {
    const quick = ctx.quick;
    // BVH_BENCH=build: the build rows and the trade table only (no ray-set race, no builder x traversal tables).
    const buildOnly = process.env.BVH_BENCH === 'build';
    const scenes: Scene[] = quick
      ? [{ name: 'TorusKnot 20k', mesh: torusKnot(20_000) }, { name: 'soup 20k', mesh: randomSoup(20_000) }]
      : [
        { name: 'TorusKnot 100k', mesh: torusKnot(100_000) },
        { name: 'TorusKnot 1M', mesh: torusKnot(1_000_000) },
        { name: 'soup 1M', mesh: randomSoup(1_000_000) },
      ];
    const side = quick ? 224 : 1000; // the trade table's primary rays (50k or 1M, every k-th taken)
    const ours: BvhOptions = { builder: 'binned', bins: 16, leafSize: 4, precision: 'float32', traversal: 'stack' };

    const setSide = quick ? 160 : 500, setRandom = quick ? 20_000 : 250_000;
    const versus: BenchTable = {
      title: `Three ray sets, ours (width 2, width 4, each with indexed and precomputed triangles) vs three-mesh-bvh, through the public calls (${setSide}x${setSide} primary, their shadow rays, ${setRandom} random rays inside the box)`,
      columns: ['scene', 'set', 'rays', 'hit rate', 'theirs Mrays/s', 'w2 Mrays/s', 'w4 Mrays/s', 'w2 pre Mrays/s', 'w4 pre Mrays/s', 'w2 / theirs', 'w4 / theirs', 'w2 pre / theirs', 'w4 pre / theirs', 'hits w2 / w4 / w2 pre / w4 pre / theirs'],
      rows: [],
      notes: [],
    };
    const calls: BenchTable = {
      title: 'The public call: a plain ray literal each call (no out) vs the prepared path (one reused Ray and Hit), width 2, primary rays',
      columns: ['scene', 'rays', 'prepared Mrays/s', 'plain Mrays/s', 'plain + out Mrays/s', 'plain / prepared', 'plain + out / prepared'],
      rows: [],
      notes: ['goal: the plain call within 10% of the prepared one (issue 16); best of 5 alternating runs each (--quick: 3, on every 5th ray)',
        'plain: bvh.intersect({ origin: [x, y, z], direction: [x, y, z] }), a new Hit a hit; plain + out: the same literal with a reused Hit (what remains is the caller\'s own literal)'],
    };
    const build: BenchTable = {
      title: 'SAH build, ours vs three-mesh-bvh (best of runs; SAH cost by one formula, C_trav = C_isect = 1)',
      columns: ['scene', 'ours first build ms', 'ours rebuild ms', 'theirs build ms', 'ratio (first)', 'ratio (rebuild)', 'ours SAH cost', 'theirs SAH cost', 'ours nodes', 'theirs nodes', 'ours bytes'],
      rows: [],
      notes: [],
    };
    const ratios: number[][] = [[], [], [], []], buildRatios: number[] = [], rebuildRatios: number[] = [];
    // Warm both builders up on a small mesh, so no "first build" below also pays for compiling the code
    // (three builds each: after one, the first 100k build still took mostly 1.3x-1.6x the time of the rebuilds).
    { const warm = torusKnot(20_000); for (let k = 0; k < 3; k++) { new BVH(warm, ours); new MeshBVH(toGeometry(warm), { strategy: SAH }); } }
    for (const scene of scenes) {
      ctx.log(`${scene.name}: building`);
      // Builds alternate (ours, theirs, ours, theirs). Ours: the first build after letting
      // the builder's scratch memory go (it pays the page faults of fresh memory), and the
      // best rebuild (reusing it, as a scene rebuilt every frame does). Theirs: best of the runs.
      // Their constructor reorders the geometry's index, so each run gets a fresh copy (made outside the clock).
      let bvh: BVH | null = null, theirs: MeshBVH | null = null;
      let firstMs = Infinity, oursMs = Infinity, theirsMs = Infinity;
      releaseBuildScratch();
      for (let run = 0; run < (quick ? 3 : 3); run++) {
        let t0 = performance.now();
        bvh = new BVH(scene.mesh, ours);
        if (run === 0) firstMs = performance.now() - t0; else oursMs = Math.min(oursMs, performance.now() - t0);
        const geometry = toGeometry(scene.mesh);
        t0 = performance.now();
        theirs = new MeshBVH(geometry, { strategy: SAH });
        theirsMs = Math.min(theirsMs, performance.now() - t0);
      }
      const our = bvh as unknown as BVH, their = theirs as unknown as MeshBVH;
      const stats = our.stats();
      const theirNodes = (their as unknown as { _roots: ArrayBuffer[] })._roots[0].byteLength / 32;
      const theirCost = theirSahCost(their);
      buildRatios.push(theirsMs / firstMs);
      rebuildRatios.push(theirsMs / oursMs);
      build.rows.push([scene.name, firstMs, oursMs, theirsMs, `${(theirsMs / firstMs).toFixed(2)}x`, `${(theirsMs / oursMs).toFixed(2)}x`, stats.sahCost, theirCost, stats.nodes, theirNodes, stats.bytes]);
      if (buildOnly) continue;

      const bounds = meshBounds(scene.mesh);
      const variants = [
        ourRunner('w2', our),
        ourRunner('w4', new BVH(scene.mesh, { ...ours, width: 4 })),
        ourRunner('w2 pre', new BVH(scene.mesh, { ...ours, triangles: 'precomputed' })),
        ourRunner('w4 pre', new BVH(scene.mesh, { ...ours, width: 4, triangles: 'precomputed' })),
      ];
      const theirs1 = theirRunner(their);
      for (const [label, batch, shadow] of honestSets(our, bounds, setSide, setRandom)) {
        ctx.log(`${scene.name}: ${label} rays`);
        // Each of ours races theirs on its own, two trees in the caches at a time: in one race of
        // all five, every chunk found the caches full of the other four trees, a cost of the race
        // rather than of either library, and the larger share of a faster walk's time.
        const races = variants.map((v) => raceAll([theirs1, v], batch, shadow, 10_000));
        const theirRate = races[0].mrays[0], rates = races.map((r) => r.mrays[1]), ratio = races.map((r) => r.mrays[1] / r.mrays[0]);
        ratio.forEach((r, j) => ratios[j].push(r));
        versus.rows.push([scene.name, label, batch.count, `${((100 * races[0].hits[1]) / batch.count).toFixed(1)}%`, theirRate, ...rates,
          ...ratio.map((m) => `${m.toFixed(2)}x`), [...races.map((r) => r.hits[1]), races[0].hits[0]].join(' / ')]);
        if (label === 'primary') {
          const sample = quick ? everyKth(batch, 5) : batch, c = plainCall(our, sample, quick ? 3 : 5);
          calls.rows.push([scene.name, sample.count, c.prepared, c.plain, c.plainOut, (c.plain / c.prepared).toFixed(2), (c.plainOut / c.prepared).toFixed(2)]);
        }
      }
    }
    const min = (xs: number[]) => Math.min(...xs).toFixed(2);
    versus.notes!.push(`speed ratio ours/theirs, the lowest over every scene and set (goal: 2x on each, 3x the aim): ${['w2', 'w4', 'w2 pre', 'w4 pre'].map((name, j) => `${name} ${ratios[j].length ? min(ratios[j]) : '-'}x`).join(', ')}`);
    versus.notes!.push('primary: a pinhole camera moved closer (measure/rays.ts fitCamera) until at least a third of the rays hit; shadow: from each primary hit towards the light (ours: occluded(), any hit; theirs: raycastFirst up to the light, it has no any-hit query); random: from uniform points inside the box, uniform directions');
    versus.notes!.push('hit rate: ours, width 2. Hit counts differ only where the triangle tests disagree on edge-grazing rays (ours is watertight, Woop et al. 2013; precomputed and theirs are not)');
    versus.notes!.push('w2 / w4: options.width; pre: options.triangles \'precomputed\' (Baldwin & Weber 2016, 96 bytes a triangle)');
    build.notes!.push(`SAH build speed ratio theirs/ours: min ${min(buildRatios)}x for a first build, ${min(rebuildRatios)}x for a rebuild (goal: 1.5x, issue 16, with an SAH cost no worse)`);
    build.notes!.push('ours: binned SAH on the longest axis of each node\'s centroid bounds (binAxes \'longest\', the default), 16 bins (fewer on small nodes), leaves of at most 4; theirs: strategy SAH (8 bins), targetLeafSize 10 (its default). Our build time includes validating the mesh (theirs does not validate).');
    versus.notes!.push('each of ours races theirs on its own (two trees in the caches): the two run the same rays alternately in chunks of 10k after a warm-up on every 5000th ray; Mrays/s = rays / summed time; theirs Mrays/s: its race with w2; each ratio is against theirs in the same race');

    // The trade: build time against tree quality against query speed, for the
    // binned builder's two knobs that matter (axes binned, leaf size), beside
    // theirs, on the largest mesh of the run; the same rays for every tree.
    const big = scenes[scenes.length > 1 ? 1 : 0];
    const bigBounds = meshBounds(big.mesh);
    const tradePrimary = strided(primaryRays(bigBounds, side, side), quick ? 20_000 : 200_000);
    const tradeRandom = randomRays(bigBounds, quick ? 20_000 : 200_000, 11);
    const trade: BenchTable = {
      title: `Build time vs SAH cost vs first-hit speed on ${big.name} (binned SAH with 16 bins, and LBVH; ${tradePrimary.count} primary, ${tradeRandom.count} random rays)`,
      columns: ['tree', 'first build ms', 'rebuild ms', 'SAH cost', 'nodes', 'primary Mrays/s', 'random Mrays/s', 'build speed vs theirs (first / rebuild)', 'primary vs theirs', 'random vs theirs'],
      rows: [],
      notes: ['ours: first build after releasing the scratch memory, then one rebuild; theirs: best of 2. Every ratio is ours against theirs in this run (build: theirs ms / ours ms)',
        'rays: each tree races theirs on the same rays, alternating in chunks of 10k; each ratio is against theirs in the same race, and their row gives the median of their races'],
    };
    {
      let theirsMs = Infinity, theirs: MeshBVH | null = null;
      for (let run = 0; run < 2; run++) {
        const geometry = toGeometry(big.mesh);
        const t0 = performance.now();
        theirs = new MeshBVH(geometry, { strategy: SAH });
        theirsMs = Math.min(theirsMs, performance.now() - t0);
      }
      const their = theirs as unknown as MeshBVH;
      theirRun(their, strided(tradePrimary, 10_000), 0, 10_000, new ThreeRay(new Vector3(), new Vector3()));
      const theirNodes = (their as unknown as { _roots: ArrayBuffer[] })._roots[0].byteLength / 32;
      // Their row's rates: the median of its races with each of ours (each ratio below is against its own race).
      const theirRow: (string | number)[] = ['three-mesh-bvh SAH, leaves <= 10', theirsMs, theirsMs, theirSahCost(their), theirNodes, 0, 0, '1.00x', '1.00x', '1.00x'];
      trade.rows.push(theirRow);
      const theirPrimaries: number[] = [], theirRandoms: number[] = [];
      // The binned builder's knobs, then LBVH (no SAH at all): the fastest build there is, and its price in tree quality.
      const configs: [string, BvhOptions][] = [];
      for (const binAxes of ['all', 'adaptive', 'longest'] as const) {
        for (const leafSize of [4, 8]) configs.push([`ours, binAxes ${binAxes}, leaves <= ${leafSize}`, { builder: 'binned', bins: 16, binAxes, leafSize }]);
      }
      for (const leafSize of [4, 8]) configs.push([`ours, LBVH (Morton order, no SAH), leaves <= ${leafSize}`, { builder: 'lbvh', leafSize }]);
      for (const [label, options] of configs) {
        releaseBuildScratch();
        let t0 = performance.now();
        const first = new BVH(big.mesh, options);
        const ms = performance.now() - t0;
        t0 = performance.now();
        const t = new BVH(big.mesh, options); // the rebuild, reusing the scratch memory
        const rebuildMs = performance.now() - t0;
        blackhole.value += first.nodes.nodeCount;
        ourRate(t, strided(tradePrimary, 10_000));
        const primary = raceSets(t, their, tradePrimary), random = raceSets(t, their, tradeRandom);
        theirPrimaries.push(primary.theirs); theirRandoms.push(random.theirs);
        const st = t.stats();
        trade.rows.push([label, ms, rebuildMs, st.sahCost, st.nodes, primary.ours, random.ours,
          `${(theirsMs / ms).toFixed(2)}x / ${(theirsMs / rebuildMs).toFixed(2)}x`, `${(primary.ours / primary.theirs).toFixed(2)}x`, `${(random.ours / random.theirs).toFixed(2)}x`]);
      }
      theirRow[5] = median(theirPrimaries); theirRow[6] = median(theirRandoms);
    }

    if (buildOnly) return [build, trade];
    // Our builders and traversals side by side, on the first scene.
    const scene = scenes[0];
    const rays = primaryRays(meshBounds(scene.mesh), quick ? 160 : 500, quick ? 160 : 500);
    const table: BenchTable = {
      title: `Our builders x traversals on ${scene.name} (${rays.count} primary rays)`,
      columns: ['builder', 'precision', 'build ms', 'SAH cost', 'nodes', 'bytes', 'stack Mrays/s', 'skip Mrays/s'],
      rows: [],
    };
    for (const builder of ['median', 'binned', 'sweep', 'lbvh'] as const) {
      for (const precision of ['float32', 'float64'] as const) {
        let stack: BVH | null = null;
        const ms = timeIt(() => { stack = new BVH(scene.mesh, { builder, precision }); }, 0, 2);
        const s = stack as unknown as BVH;
        const skip = new BVH(scene.mesh, { builder, precision, traversal: 'skip' });
        ourRate(s, strided(rays, 10_000)); ourRate(skip, strided(rays, 10_000));
        const st = s.stats();
        table.rows.push([builder, precision, ms, st.sahCost, st.nodes, st.bytes, ourRate(s, rays), ourRate(skip, rays)]);
      }
    }
    // Boxes vs spheres on the same partition: how tight, and how many nodes a ray visits.
    const boxTree = new BVH(scene.mesh, ours);
    const sphereTree = buildSphereTree(boxTree);
    const few = strided(rays, quick ? 5_000 : 50_000);
    const boxCount = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 }, sphereCount = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };
    const probe: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
    let t0 = performance.now();
    for (let i = 0; i < few.count; i++) traverseStack(boxTree, rayAt(few, i, probe), false, undefined, boxCount);
    const boxMs = performance.now() - t0;
    t0 = performance.now();
    for (let i = 0; i < few.count; i++) traverseSphereTree(sphereTree, boxTree, rayAt(few, i, probe), false, undefined, sphereCount);
    const sphereMs = performance.now() - t0;
    const tight = sphereTreeTightness(sphereTree);
    const spheres: BenchTable = {
      title: `AABB tree vs sphere tree, same partition, ${scene.name} (${few.count} primary rays)`,
      columns: ['volume', 'sum of surface areas', 'sum of volumes', 'nodes visited / ray', 'triangles tested / ray', 'Mrays/s'],
      rows: [
        ['boxes', tight.boxArea, tight.boxVolume, boxCount.boxesTested / few.count, boxCount.trianglesTested / few.count, few.count / boxMs / 1000],
        ['spheres', tight.sphereArea, tight.sphereVolume, sphereCount.boxesTested / few.count, sphereCount.trianglesTested / few.count, few.count / sphereMs / 1000],
      ],
    };
    return [versus, calls, build, trade, table, spheres, rayAnatomy(quick)];
  },
};

/**
 * `npm run bench:walk -- --rev <git revision> [--scene knot100k|knot1m|soup100k|soup1m] [--reps 3] [--random 100000] [--options '{"binAxes":"all"}']`
 *
 * An A/B race of the BVH's hot walk (src/core/bvh/traverseFast.ts) against
 * the same file at another git revision, and both against three-mesh-bvh, in
 * one process: how docs/bvh.md measured each change to the walk. The old
 * file is taken from git, its imports pointed at today's src/core (so only the
 * walk differs), and the three race the same rays in alternating chunks of 10k
 * (the order reversed every other pass), each chunk timed by the thread's own
 * CPU clock (/proc/thread-self/schedstat, where Linux has it), so that a busy
 * machine slows all three alike. Ray sets as in the bench: primary rays from a
 * camera moved closer until a third hit, and random rays from inside the box.
 * The two walks must answer alike: the hit counts are printed side by side.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { BufferAttribute, BufferGeometry, DoubleSide, Ray as ThreeRay, Vector3 } from 'three';
import { MeshBVH, SAH } from 'three-mesh-bvh';
import { torusKnot } from '../../src/scenes/meshes';
import { randomSoup } from '../../src/core/scenes/soup';
import { meshBounds } from '../../src/core/geometry/mesh';
import { BVH, type BvhOptions } from '../../src/core/bvh/bvh';
import { traverseStackFast } from '../../src/core/bvh/traverseFast';
import type { Hit, TriangleMesh } from '../../src/core/types';
import { batchRay, cameraRays, emptyRay, fitCamera, randomInsideRays, type RayBatch } from '../../src/core/measure/rays';

const args = process.argv.slice(2);
const arg = (name: string, fallback: string) => { const i = args.indexOf(`--${name}`); return i >= 0 && args[i + 1] ? args[i + 1] : fallback; };
const rev = arg('rev', 'HEAD~1'), sceneName = arg('scene', 'knot100k'), reps = Number(arg('reps', '3')), randomCount = Number(arg('random', '100000'));
// The tree's options (BvhOptions as JSON); the default tree when not given.
const options = JSON.parse(arg('options', '{}')) as BvhOptions;
const scenes: Record<string, () => TriangleMesh> = {
  knot100k: () => torusKnot(100_000), knot1m: () => torusKnot(1_000_000), soup100k: () => randomSoup(100_000), soup1m: () => randomSoup(1_000_000),
};
if (!scenes[sceneName]) throw new RangeError(`unknown scene ${sceneName}; the scenes are ${Object.keys(scenes).join(', ')}`);

// The old walk: its source at `rev`, its relative imports made absolute into today's src/core.
// The folder gets a package.json of type module: a .ts file outside it would load as CommonJS,
// and every binding it imports would become a getter (docs/bvh.md: that skews an A/B race).
const core = resolve('src/core');
const source = execFileSync('git', ['show', `${rev}:src/core/bvh/traverseFast.ts`], { encoding: 'utf8' })
  .replace(/from '\.\.\//g, `from '${core}/`).replace(/from '\.\//g, `from '${core}/bvh/`);
const dir = mkdtempSync(join(tmpdir(), 'walk-ab-'));
writeFileSync(join(dir, 'package.json'), '{"type":"module"}');
writeFileSync(join(dir, 'walk.ts'), source);
const old = (await import(join(dir, 'walk.ts'))) as { traverseStackFast: typeof traverseStackFast };

const schedstat = '/proc/thread-self/schedstat';
const cpuMs = existsSync(schedstat) ? () => Number(readFileSync(schedstat, 'utf8').split(' ')[0]) / 1e6 : () => performance.now();

const mesh = scenes[sceneName]();
const bvh = new BVH(mesh, options);
const geometry = new BufferGeometry();
geometry.setAttribute('position', new BufferAttribute(new Float32Array(mesh.positions), 3));
geometry.setIndex(new BufferAttribute(mesh.indices.slice(), 1));
const theirs = new MeshBVH(geometry, { strategy: SAH });
const bounds = meshBounds(mesh);
const ray = emptyRay(), out: Hit = { t: 0, triangle: 0, u: 0, v: 0 };
const hitFraction = (batch: RayBatch) => { let h = 0; for (let i = 0; i < batch.count; i++) if (bvh.intersect(batchRay(batch, i, ray), out)) h++; return h / batch.count; };
const { camera } = fitCamera(bounds, (c) => hitFraction(cameraRays(c, 48, 48)));
const sets: [string, RayBatch][] = [['primary', cameraRays(camera, 300, 300)], ['random inside', randomInsideRays(bounds, randomCount)]];

let sink = 0;
type Run = (batch: RayBatch, from: number, to: number) => number;
const threeRay = new ThreeRay(new Vector3(), new Vector3());
const ourRun = (walk: typeof traverseStackFast): Run => (batch, from, to) => {
  let hits = 0;
  for (let i = from; i < to; i++) { const hit = walk(bvh, batchRay(batch, i, ray), false, undefined, out); if (hit) { hits++; sink += hit.triangle; } }
  return hits;
};
const runners: [string, Run][] = [
  ['three-mesh-bvh', (batch, from, to) => {
    const d = batch.data;
    let hits = 0;
    for (let i = from; i < to; i++) {
      const k = 6 * i;
      threeRay.origin.set(d[k], d[k + 1], d[k + 2]); threeRay.direction.set(d[k + 3], d[k + 4], d[k + 5]);
      const hit = theirs.raycastFirst(threeRay, DoubleSide, 0, Infinity);
      if (hit) { hits++; sink += hit.faceIndex ?? 0; }
    }
    return hits;
  }],
  ['today', ourRun(traverseStackFast)],
  [rev, ourRun(old.traverseStackFast)],
];

console.log(`${sceneName}, ${mesh.indices.length / 3} triangles, options ${JSON.stringify(options)}; walk of today vs ${rev}; ${reps} passes; CPU ms ${existsSync(schedstat) ? 'of the thread' : '(wall clock)'}`);
console.log('| set | rays | hit rate | theirs Mrays/s | today Mrays/s | old Mrays/s | today / theirs | old / theirs | today / old | hits today / old / theirs |');
console.log('| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |');
for (const [name, batch] of sets) {
  for (const [, run] of runners) run(batch, 0, Math.min(batch.count, 5000));
  const ms = runners.map(() => 0), hits = runners.map(() => 0);
  for (let pass = 0; pass < reps; pass++) {
    for (let from = 0; from < batch.count; from += 10_000) {
      const to = Math.min(batch.count, from + 10_000);
      const order = pass % 2 ? [2, 1, 0] : [0, 1, 2];
      for (const j of order) { const t0 = cpuMs(); hits[j] += runners[j][1](batch, from, to); ms[j] += cpuMs() - t0; }
    }
  }
  const rate = ms.map((m) => (batch.count * reps) / m / 1000);
  const f = (x: number) => x.toFixed(3);
  console.log(`| ${name} | ${batch.count} | ${((100 * hits[1]) / (batch.count * reps)).toFixed(1)}% | ${f(rate[0])} | ${f(rate[1])} | ${f(rate[2])} | ${(rate[1] / rate[0]).toFixed(2)}x | ${(rate[2] / rate[0]).toFixed(2)}x | ${(rate[1] / rate[2]).toFixed(2)}x | ${hits[1] / reps} / ${hits[2] / reps} / ${hits[0] / reps} |`);
}
if (sink < 0) console.log(sink);

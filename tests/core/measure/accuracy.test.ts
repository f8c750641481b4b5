/**
 * The accuracy numbers on scenes with known faults. A configuration is made
 * from the exact reference itself with faults put in on purpose (every 7th ray
 * missed, every 11th a hit out of nothing, every 13th the wrong triangle,
 * every 17th t off by 1e-5, every 5th shadow ray flipped), so each count the
 * lab reports can be derived by hand from the reference's answers. Then the
 * real thing: on a closed mesh whose triangles do not even share vertices (a
 * crack along every edge, closed only by position), the fast triangle test
 * must leak and the watertight one must not.
 */
import { describe, expect, it } from 'vitest';
import { ExactReference } from '../../../src/core/measure/reference';
import { prepareScene, measureConfig, wrongAnswers, type LabScene } from '../../../src/core/measure/measure';
import { closedSphere } from '../../../src/core/measure/scenes';
import { compareNearest, countHoles } from '../../../src/core/measure/accuracy';
import { OnDemandBvh } from '../../../src/core/lazy/onDemandBvh';
import type { Hit, QueryCounters, Ray, RayAccelerator, StructureStats, TriangleMesh } from '../../../src/core/types';

const keyOf = (r: Ray) => `${r.origin.join(',')};${r.direction.join(',')}`;

/** Every ray of the scene's sets by its numbers, so the faulty configuration knows which ray it is asked. */
function indexRays(scene: LabScene): Map<string, number> {
  const map = new Map<string, number>();
  for (const batch of [scene.primary, scene.random, scene.shadow]) {
    for (let i = 0; i < batch.count; i++) {
      const d = batch.data.subarray(6 * i, 6 * i + 6);
      map.set(`${d[0]},${d[1]},${d[2]};${d[3]},${d[4]},${d[5]}`, i);
    }
  }
  return map;
}

class Faulty implements RayAccelerator {
  constructor(private readonly ref: ExactReference, private readonly index: Map<string, number>, private readonly triangles: number) {}
  intersect(ray: Ray, out?: Hit): Hit | null {
    const i = this.index.get(keyOf(ray))!;
    const exact = this.ref.nearest(ray);
    let hit: Hit | null = exact ? { t: exact.t, triangle: exact.triangle, u: 0, v: 0 } : null;
    if (i % 7 === 0) hit = null;
    else if (i % 11 === 0 && !exact) hit = { t: 0.5, triangle: 0, u: 0, v: 0 };
    else if (i % 13 === 0 && hit) hit = { ...hit, triangle: (hit.triangle + 1) % this.triangles };
    else if (i % 17 === 0 && hit) hit = { ...hit, t: hit.t * (1 + 1e-5) };
    if (hit && out) { Object.assign(out, hit); return out; }
    return hit;
  }
  occluded(ray: Ray): boolean {
    const i = this.index.get(keyOf(ray))!;
    return this.ref.occluded(ray) !== (i % 5 === 0);
  }
  stats(): StructureStats { return { bytes: 1000, nodes: 1, leaves: 1, maxDepth: 0 }; }
  counters(): QueryCounters { return { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 }; }
  resetCounters(): void {}
}

/** What the faults must produce on answers `tri` (-1: the reference misses). */
function expected(tri: Int32Array) {
  let missed = 0, extra = 0, wrong = 0, shifted = 0;
  for (let i = 0; i < tri.length; i++) {
    if (i % 7 === 0) { if (tri[i] >= 0) missed++; }
    else if (i % 11 === 0 && tri[i] < 0) extra++;
    else if (i % 13 === 0 && tri[i] >= 0) wrong++;
    else if (i % 17 === 0 && tri[i] >= 0) shifted++;
  }
  return { missed, extra, wrong, shifted };
}

describe('accuracy against the exact reference', () => {
  const mesh = closedSphere(2);
  const scene = prepareScene('sphere', mesh, { width: 40, height: 30, randomCount: 600 });

  it('counts exactly the faults put in: missed, extra, wrong triangle, t error, occlusion', () => {
    const faulty = new Faulty(scene.reference, indexRays(scene), mesh.indices.length / 3);
    const row = measureConfig(scene, { id: 'faulty', label: 'faulty', structure: 'test', options: {} }, () => faulty, { minMs: 0, maxPassMs: 1e9 });
    const a = row.accuracy!;
    for (const [set, answers] of [['primary', scene.answers.primary], ['random', scene.answers.random]] as const) {
      const want = expected(answers.triangle);
      expect(a[set].missed, set).toBe(want.missed);
      expect(a[set].extra, set).toBe(want.extra);
      expect(a[set].wrongTriangle, set).toBe(want.wrong);
      expect(want.missed * want.wrong * want.shifted).toBeGreaterThan(0); // the scene exercises every fault
      // The shifted t: relative error 1e-5 (to rounding), and most rays exact, so the median is 0.
      expect(a[set].maxRelT).toBeCloseTo(1e-5, 10);
      expect(a[set].medianRelT).toBe(0);
    }
    expect(a.occlusionMismatches).toBe(Math.ceil(scene.shadow.count / 5));
    expect(a.shadowRays).toBe(scene.shadow.count);
    expect(wrongAnswers(row)).toBeGreaterThan(0);
  });

  it('ties count as right: another triangle at exactly the nearest t is not a wrong triangle', () => {
    const answers = { triangle: new Int32Array([4, 4, -1]), t: new Float64Array([2, 2, NaN]), ties: new Map([[1, [9]]]) };
    const got = compareNearest(new Int32Array([4, 9, -1]), new Float64Array([2, 2, NaN]), answers);
    expect(got).toMatchObject({ missed: 0, extra: 0, wrongTriangle: 0, bothHit: 2, maxRelT: 0 });
    expect(compareNearest(new Int32Array([9, 4, -1]), new Float64Array([2, 2, NaN]), answers).wrongTriangle).toBe(1);
  });

  it('a hole is a ray that must hit and stops nowhere near the surface, or nowhere', () => {
    const answers = { triangle: new Int32Array([1, 1, 1, -1]), t: new Float64Array([1, 1, 1, NaN]), ties: new Map() };
    const hits = { triangle: new Int32Array([2, -1, 3, -1]), t: new Float64Array([1 + 1e-9, NaN, 1.5, NaN]) };
    expect(countHoles(hits, answers)).toEqual({ mustHit: 3, holes: 2 });
  });

  it('a mesh cracked along every edge (no shared vertices, closed by position): the fast test leaks, the watertight does not', () => {
    // Every triangle gets its own three vertices: the same positions, no shared indices.
    const sphere = closedSphere(3);
    const positions = new Float64Array(sphere.indices.length * 3);
    sphere.indices.forEach((v, i) => positions.set(sphere.positions.subarray(3 * v, 3 * v + 3), 3 * i));
    const cracked: TriangleMesh = { positions, indices: Uint32Array.from({ length: sphere.indices.length }, (_, i) => i) };
    const s = prepareScene('cracked sphere', cracked, { width: 16, height: 12, edgeCount: 3000 });
    expect(s.closed).toBe(true);
    const measure = (triangleTest: string) => measureConfig(s, { id: triangleTest, label: triangleTest, structure: 'bvh-lazy', options: { triangleTest } },
      (m, o) => new OnDemandBvh(m, o), { minMs: 0, maxPassMs: Infinity }).accuracy!;
    // maxPassMs: Infinity: no pass thinned to a time budget, so both tests trace every edge ray (a slow
    // spell of the machine once thinned one of the two, and their counts differed).
    const watertight = measure('watertight'), fast = measure('fast');
    expect(watertight.holeRays).toBeGreaterThan(1000);
    expect(watertight.holes).toBe(0);
    expect(fast.holeRays).toBe(watertight.holeRays);
    expect(fast.holes).toBeGreaterThan(0);
  });
});

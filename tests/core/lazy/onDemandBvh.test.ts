/**
 * The BVH built on demand answers exactly as the full tree (the same class with
 * eager: true, which splits every node before the first ray) and as brute
 * force; a view of part of the scene builds part of the tree; the budget holds.
 */
import { describe, expect, it } from 'vitest';
import { OnDemandBvh } from '../../../src/core/lazy/onDemandBvh';
import { BruteForce } from '../../../src/core/brute/brute';
import { closedSphere, identicalTriangles, sliversThroughPoint } from '../../../src/core/measure/scenes';
import { batchRay, cameraRays, defaultCamera, emptyRay, randomInsideRays, zoomCamera, type RayBatch } from '../../../src/core/measure/rays';
import { randomSoup } from '../../../src/core/scenes/soup';
import { meshBounds } from '../../../src/core/geometry/mesh';
import type { Hit, TriangleMesh } from '../../../src/core/types';

function allRays(mesh: TriangleMesh): RayBatch[] {
  const b = meshBounds(mesh);
  return [cameraRays(defaultCamera(b), 24, 18), randomInsideRays(b, 400, 8)];
}

const key = (h: Hit | null) => (h ? `${h.triangle} ${h.t} ${h.u} ${h.v}` : 'none');

const scenes: [string, TriangleMesh][] = [
  ['closed sphere', closedSphere(3)],
  ['soup', randomSoup(3000, 2)],
  ['slivers through a point', sliversThroughPoint(300)],
  ['identical triangles', identicalTriangles(300)],
];

describe('OnDemandBvh', () => {
  for (const [name, mesh] of scenes) {
    for (const leafSize of [1, 4]) {
      it(`${name}, leafSize ${leafSize}: every hit and every occlusion equal the full tree's and brute force's`, () => {
        const lazy = new OnDemandBvh(mesh, { leafSize });
        const full = new OnDemandBvh(mesh, { leafSize, eager: true });
        const brute = new BruteForce(mesh);
        expect(lazy.stats().nodes).toBe(1); // nothing but the root before the first ray
        const ray = emptyRay();
        let hits = 0;
        for (const batch of allRays(mesh)) {
          for (let i = 0; i < batch.count; i++) {
            batchRay(batch, i, ray);
            const want = brute.intersect(ray);
            expect(key(lazy.intersect(ray)), `ray ${i}`).toBe(key(want));
            expect(key(full.intersect(ray))).toBe(key(want));
            ray.tMax = want ? want.t * 0.999 : 1;
            expect(lazy.occluded(ray)).toBe(brute.occluded(ray));
            if (want) hits++;
          }
        }
        expect(hits).toBeGreaterThan(0);
        // The lazily grown tree is part of the full one, never more.
        expect(lazy.stats().nodes).toBeLessThanOrEqual(full.stats().nodes);
        lazy.buildAll();
        expect(lazy.stats().nodes).toBe(full.stats().nodes);
        expect(lazy.stats().leaves).toBe(full.stats().leaves);
        expect(lazy.stats().maxDepth).toBe(full.stats().maxDepth);
      });
    }
  }

  it('a close-up view builds a small part of the tree; the whole view more; the full tree all of it', () => {
    const mesh = randomSoup(20000, 5);
    const b = meshBounds(mesh);
    const trace = (tree: OnDemandBvh, camera: ReturnType<typeof defaultCamera>) => {
      const batch = cameraRays(camera, 32, 24), ray = emptyRay();
      for (let i = 0; i < batch.count; i++) tree.intersect(batchRay(batch, i, ray));
      return tree.stats();
    };
    const full = new OnDemandBvh(mesh, { eager: true }).stats();
    // Close up: the camera moved to a tenth of its distance, looking at the centre.
    const near = trace(new OnDemandBvh(mesh), zoomCamera(defaultCamera(b), 0.1));
    const whole = trace(new OnDemandBvh(mesh), defaultCamera(b));
    expect(near.nodes).toBeLessThan(whole.nodes);
    expect(whole.nodes).toBeLessThan(full.nodes);
    expect(near.unbuilt).toBeGreaterThan(0);
    expect(full.unbuilt).toBe(0);
    // What the view did not build, it did not sort either.
    expect(near.trianglesSorted).toBeLessThan(full.trianglesSorted);
  });

  it('counts its work: every ray enters the root, every triangle test is counted', () => {
    const mesh = closedSphere(2);
    const tree = new OnDemandBvh(mesh);
    const ray = { origin: [0, 0, 5] as [number, number, number], direction: [0, 0, -1] as [number, number, number] };
    tree.intersect(ray);
    const c = tree.counters();
    expect(c.nodesVisited).toBeGreaterThan(0);
    expect(c.boxesTested).toBeGreaterThanOrEqual(c.nodesVisited);
    expect(c.trianglesTested).toBeGreaterThan(0);
    tree.resetCounters();
    expect(tree.counters()).toEqual({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });
  });

  it('triangleTest fast gives the fast test\'s own answers (checked against a brute force with that test)', async () => {
    const { intersectTriangleFast } = await import('../../../src/core/geometry/triangle');
    const { prepareRay } = await import('../../../src/core/geometry/ray');
    const mesh = randomSoup(2000, 9);
    const tree = new OnDemandBvh(mesh, { triangleTest: 'fast' });
    const batch = randomInsideRays(meshBounds(mesh), 300, 4), ray = emptyRay();
    const scratch = { t: 0, u: 0, v: 0 };
    for (let i = 0; i < batch.count; i++) {
      batchRay(batch, i, ray);
      const r = prepareRay(ray);
      let best = -1, bestT = Infinity;
      for (let tri = 0; tri < mesh.indices.length / 3; tri++) {
        if (intersectTriangleFast(r, mesh.positions, mesh.indices, tri, 0, bestT, scratch) && (best < 0 || scratch.t < bestT)) { best = tri; bestT = scratch.t; }
      }
      const got = tree.intersect(ray);
      expect(got?.triangle ?? -1).toBe(best);
      if (got) expect(got.t).toBe(bestT);
    }
  });

  it('refuses options outside the schema and a budget too small, saying which option to change', () => {
    const mesh = closedSphere(2);
    expect(() => new OnDemandBvh(mesh, { leafSize: 0 })).toThrow(/options\.leafSize of the bvh-lazy must be an integer from 1 to 64, got 0/);
    expect(() => new OnDemandBvh(mesh, { leafsize: 4 })).toThrow(/Did you mean leafSize\?/);
    expect(() => new OnDemandBvh(mesh, { maxBytes: 1000 })).toThrow(/options\.maxBytes/);
    // Within a budget the root fits in, the build on demand stops when the rays ask for more than the budget.
    const tree = new OnDemandBvh(mesh, { maxBytes: 76 * 320 + 16 * 65 + 100 });
    const ray = emptyRay(), batch = randomInsideRays(meshBounds(mesh), 200, 1);
    expect(() => { for (let i = 0; i < batch.count; i++) tree.intersect(batchRay(batch, i, ray)); }).toThrow(RangeError);
  });
});

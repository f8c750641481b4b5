/**
 * The lab's exact reference against the BigInt oracle of the tests
 * (tests/helpers/exact.ts, every triangle tested exactly): the same nearest
 * triangle and the same t on scenes where float64 is comfortable and where it
 * is not (1e150, 1e-150, far from the origin), and the same occlusion.
 */
import { describe, expect, it } from 'vitest';
import { ExactReference } from '../../../src/core/measure/reference';
import { closedSphere, identicalTriangles, offsetMesh, scaledMesh, sliversThroughPoint } from '../../../src/core/measure/scenes';
import { batchRay, emptyRay, randomInsideRays, cameraRays, defaultCamera, type RayBatch } from '../../../src/core/measure/rays';
import { randomSoup } from '../../../src/core/scenes/soup';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { exactHits, exactNearest } from '../../helpers/exact';
import type { Ray, TriangleMesh } from '../../../src/core/types';

function plain(ray: Ray): Ray {
  return { origin: [...ray.origin], direction: [...ray.direction], tMin: ray.tMin, tMax: ray.tMax };
}

function batches(mesh: TriangleMesh): RayBatch[] {
  const b = meshBounds(mesh);
  return [randomInsideRays(b, 60, 3), cameraRays(defaultCamera(b), 8, 6)];
}

const scenes: [string, TriangleMesh][] = [
  ['closed sphere', closedSphere(2)],
  ['soup', randomSoup(150, 4, 0.3)],
  ['slivers through a point', sliversThroughPoint(60)],
  ['sphere at 1e150', scaledMesh(closedSphere(1), 1e150)],
  ['sphere at 1e-150', scaledMesh(closedSphere(1), 1e-150)],
  ['sphere moved by 1e7', offsetMesh(closedSphere(1), 1e7)],
];

describe('ExactReference', () => {
  for (const [name, mesh] of scenes) {
    it(`${name}: the nearest hit and its t are the BigInt oracle's`, () => {
      const ref = new ExactReference(mesh);
      const ray = emptyRay();
      let hits = 0;
      for (const batch of batches(mesh)) {
        for (let i = 0; i < batch.count; i++) {
          batchRay(batch, i, ray);
          const got = ref.nearest(ray);
          const want = exactNearest(mesh, plain(ray));
          expect(got === null, `ray ${i}`).toBe(want === null);
          if (got && want) {
            expect(got.triangle).toBe(want.triangle);
            expect(got.t).toBe(want.tNumber);
            hits++;
          }
        }
      }
      expect(hits).toBeGreaterThan(0);
    });
  }

  it('occluded() is true exactly when the oracle finds a hit in [tMin, tMax]', () => {
    const mesh = closedSphere(2);
    const ref = new ExactReference(mesh);
    const batch = randomInsideRays(meshBounds(mesh), 80, 9);
    const ray = emptyRay();
    let blocked = 0;
    for (let i = 0; i < batch.count; i++) {
      batchRay(batch, i, ray);
      // A short interval: some rays reach the sphere within it, some do not.
      ray.tMax = 0.6;
      const want = exactHits(mesh, plain(ray)).length > 0;
      expect(ref.occluded(ray), `ray ${i}`).toBe(want);
      if (want) blocked++;
    }
    expect(blocked).toBeGreaterThan(0);
    expect(blocked).toBeLessThan(batch.count);
  });

  it('identical triangles tie at one t: the lowest index is the answer and the others are its ties', () => {
    const mesh = identicalTriangles(5);
    const ref = new ExactReference(mesh);
    const hit = ref.nearest({ origin: [0, 0, 5], direction: [0, 0.02, -1] });
    expect(hit?.triangle).toBe(0);
    expect(hit?.ties).toEqual([1, 2, 3, 4]);
  });

  it('the float64 filter decides most tests; BigInt is asked only at the edges and for the answer', () => {
    const mesh = closedSphere(3);
    const ref = new ExactReference(mesh);
    const batch = randomInsideRays(meshBounds(mesh), 200, 2);
    const ray = emptyRay();
    let hits = 0;
    for (let i = 0; i < batch.count; i++) if (ref.nearest(batchRay(batch, i, ray))) hits++;
    // One exact test for the t of each answer; a generic scene needs few more.
    expect(ref.exact).toBeGreaterThanOrEqual(hits);
    expect(ref.exact).toBeLessThan(ref.filtered / 5);
  });
});

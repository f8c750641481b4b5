/**
 * The brute-force oracle: test every triangle. Every structure is checked
 * against it, so it is written to be obviously right rather than fast.
 */
import type { Hit, QueryCounters, Ray, RayAccelerator, StructureStats, TriangleMesh } from '../types';
import { validateMesh } from '../geometry/validate';
import { prepareRay } from '../geometry/ray';
import { emptyTriangleHit, triangleTestOf, type TriangleTest } from '../geometry/triangle';
import { TRIANGLE_TEST_SPEC, resolveOptions, type OptionSchema } from '../options';

/** Brute force takes one option: which triangle test it is the reference for. */
export const BRUTE_SCHEMA: OptionSchema = { triangleTest: TRIANGLE_TEST_SPEC };

export class BruteForce implements RayAccelerator {
  private readonly mesh: TriangleMesh;
  private readonly work: QueryCounters = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };

  private readonly test: TriangleTest;

  constructor(mesh: TriangleMesh, options?: { triangleTest?: 'watertight' | 'fast' } | Record<string, unknown> | null) {
    validateMesh(mesh);
    this.mesh = mesh;
    this.test = triangleTestOf(resolveOptions('brute', BRUTE_SCHEMA, options).triangleTest);
  }

  intersect(ray: Ray, out?: Hit): Hit | null {
    const r = prepareRay(ray);
    const scratch = emptyTriangleHit();
    let found = false, best = -1, bestT = r.tMax, bestU = 0, bestV = 0;
    const n = this.mesh.indices.length / 3;
    for (let tri = 0; tri < n; tri++) {
      // Only a strictly nearer t replaces the best: ties at equal t go to the lower triangle index,
      // the rule every structure follows, so all of them can agree exactly.
      if (this.test(r, this.mesh.positions, this.mesh.indices, tri, r.tMin, bestT, scratch) && (!found || scratch.t < bestT)) {
        found = true; best = tri; bestT = scratch.t; bestU = scratch.u; bestV = scratch.v;
      }
    }
    this.work.trianglesTested += n;
    if (!found) return null;
    const hit = out ?? { t: 0, triangle: 0, u: 0, v: 0 };
    hit.t = bestT; hit.triangle = best; hit.u = bestU; hit.v = bestV;
    return hit;
  }

  occluded(ray: Ray): boolean {
    const r = prepareRay(ray);
    const scratch = emptyTriangleHit();
    const n = this.mesh.indices.length / 3;
    for (let tri = 0; tri < n; tri++) {
      if (this.test(r, this.mesh.positions, this.mesh.indices, tri, r.tMin, r.tMax, scratch)) {
        this.work.trianglesTested += tri + 1;
        return true;
      }
    }
    this.work.trianglesTested += n;
    return false;
  }

  stats(): StructureStats {
    return { bytes: 0, nodes: 0, leaves: 1, maxDepth: 0, triangles: this.mesh.indices.length / 3 };
  }

  counters(): QueryCounters {
    return { ...this.work };
  }

  resetCounters(): void {
    this.work.nodesVisited = 0; this.work.boxesTested = 0; this.work.trianglesTested = 0;
  }
}

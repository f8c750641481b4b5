import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Octree } from '../../src/core/octree/octree';
import { record } from '../../src/core/trace';
import type { OctreeTraversalEvent } from '../../src/core/octree/traverse';
import { agreesWithBrute, rawRayArb, sceneArb } from './gridOctreeOracle';

describe('accelerators.octree against brute force', () => {
  it('nearest hit and occlusion agree on random and lattice scenes, any depth limit and leaf size', () => {
    const options = fc.oneof(
      fc.constant({}),
      fc.record({ maxDepth: fc.integer({ min: 0, max: 6 }), leafSize: fc.integer({ min: 1, max: 16 }) }),
      fc.constant({ maxDepth: 3, leafSize: 1 }),
    );
    agreesWithBrute('octree', options, 150);
  });

  it('enters the children of a node in the order of their entry parameters', () => {
    fc.assert(
      fc.property(sceneArb, fc.array(rawRayArb, { minLength: 10, maxLength: 10 }), (mesh, rays) => {
        const tree = new Octree(mesh, { leafSize: 4, maxDepth: 6 });
        for (const ray of rays) {
          const { events } = record<OctreeTraversalEvent, unknown>((trace) => tree.intersectTraced(ray, trace));
          // Per parent node: the entry parameter max(t0) of each child entered, in order.
          const entries = new Map<number, number[]>();
          for (const e of events) {
            if (e.step !== 'enter-child') continue;
            const list = entries.get(e.node) ?? [];
            list.push(Math.max(...e.t0));
            entries.set(e.node, list);
          }
          for (const list of entries.values()) {
            for (let i = 1; i < list.length; i++) expect(list[i]).toBeGreaterThanOrEqual(list[i - 1]);
          }
        }
      }),
      { seed: 42, numRuns: 30 },
    );
  });
});

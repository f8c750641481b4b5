import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { voxelWalk } from '../../src/core/grid/voxelWalk';
import { latticeWalkExact } from '../../src/core/grid/precision';
import type { Vec3 } from '../../src/core/types';
import { agreesWithBrute } from './gridOctreeOracle';

describe('accelerators.grid against brute force', () => {
  it('nearest hit and occlusion agree on random and lattice scenes, any resolution rule', () => {
    const options = fc.oneof(
      fc.constant({}),
      fc.record({ lambda: fc.constantFrom(0.5, 2, 16) }),
      fc.record({ nx: fc.integer({ min: 1, max: 12 }), ny: fc.integer({ min: 1, max: 12 }), nz: fc.integer({ min: 1, max: 12 }) }),
    );
    agreesWithBrute('grid', options, 150);
  });
});

describe('voxelWalk properties', () => {
  const dyadic = fc.integer({ min: 0, max: 64 * 16 }).map((x) => x / 64);
  const power = fc.constantFrom(0, -0, 1, -1, 2, -2, 0.5, -0.5, 0.25, -0.25);
  it('is face-connected, visits each cell once, and on integer-friendly rays equals the exact walk', () => {
    fc.assert(
      fc.property(fc.tuple(dyadic, dyadic, dyadic), fc.tuple(power, power, power), (o, d) => {
        if (d.every((x) => x === 0)) return;
        const n: Vec3 = [16, 16, 16];
        const walk = voxelWalk({ min: [0, 0, 0], max: n }, n, { origin: o as Vec3, direction: d as Vec3 });
        expect(new Set(walk.map((c) => c.join())).size).toBe(walk.length);
        for (let c = 1; c < walk.length; c++) {
          expect(Math.abs(walk[c][0] - walk[c - 1][0]) + Math.abs(walk[c][1] - walk[c - 1][1]) + Math.abs(walk[c][2] - walk[c - 1][2])).toBe(1);
        }
        // Origins inside or on the lattice: the exact integer walk from the same start.
        expect(Int32Array.from(walk.flat())).toEqual(latticeWalkExact(o as Vec3, d.map((x) => (x === 0 ? 0 : x)) as Vec3, n, 100));
      }),
      { seed: 42, numRuns: 300 },
    );
  });
});

import { describe, expect, it } from 'vitest';
import { teapotInStadium } from '../../../src/scenes/stadium';
import { UniformGrid } from '../../../src/core/grid/grid';
import { Octree } from '../../../src/core/octree/octree';
import { BruteForce } from '../../../src/core/brute/brute';
import { primaryRays, rayAt } from '../../../src/core/scenes/rays';
import type { Ray } from '../../../src/core/types';

describe('the teapot in a stadium', () => {
  const scene = teapotInStadium();
  const rays = primaryRays(scene.teapotBounds, 24, 24);

  it('is a teapot in a room 100 teapot lengths wide', () => {
    expect(scene.roomTriangles).toBe(12);
    expect(scene.mesh.indices.length / 3).toBe(scene.teapotTriangles + 12);
    const room = scene.roomBounds.max[0] - scene.roomBounds.min[0];
    const pot = scene.teapotBounds.max[0] - scene.teapotBounds.min[0];
    expect(room / pot).toBeCloseTo(100, 0);
  });

  it('collapses the grid: the teapot in one cell, hundreds of tests a ray, where the octree needs a few', () => {
    const grid = new UniformGrid(scene.mesh);
    const octree = new Octree(scene.mesh);
    const brute = new BruteForce(scene.mesh);
    const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
    for (let i = 0; i < rays.count; i++) {
      rayAt(rays, i, ray);
      const expected = brute.intersect(ray);
      expect(grid.intersect(ray)).toEqual(expected);
      expect(octree.intersect(ray)).toEqual(expected);
    }
    const gridTests = grid.counters().trianglesTested / rays.count;
    const octreeTests = octree.counters().trianglesTested / rays.count;
    expect(gridTests).toBeGreaterThan(500);
    expect(gridTests).toBeGreaterThan(20 * octreeTests);
    // Resolving the teapot costs the grid memory: lambda = 1024 puts the teapot in only a few cells, yet needs megabytes.
    const fine = new UniformGrid(scene.mesh, { lambda: 1024 });
    expect(fine.stats().bytes).toBeGreaterThan(50 * octree.stats().bytes);
  });
});

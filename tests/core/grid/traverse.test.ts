import { describe, expect, it } from 'vitest';
import { UniformGrid } from '../../../src/core/grid/grid';
import { GRID_TRAVERSE_STEPS, gridTraverseSource, type GridTraversalEvent } from '../../../src/core/grid/traverse';
import { voxelWalk } from '../../../src/core/grid/voxelWalk';
import { BruteForce } from '../../../src/core/brute/brute';
import { record } from '../../../src/core/trace';
import { accelerators } from '../../../src/core/accelerators';
import { mergeMeshes, randomSoup } from '../../../src/core/scenes/soup';
import type { Ray, TriangleMesh } from '../../../src/core/types';
import { fileStepMarkerCounts as stepMarkerCounts } from '../../helpers/steps';

/** A large triangle in the plane z = 0.5 across the whole box, plus a small one near the far end. */
function scene(): TriangleMesh {
  const big: TriangleMesh = { positions: new Float32Array([-1, -1, 0.5, 9, -1, 0.5, -1, 9, 0.5]), indices: new Uint32Array([0, 1, 2]) };
  const small: TriangleMesh = { positions: new Float32Array([6, 0.2, 0, 6, 0.8, 0, 6, 0.5, 1]), indices: new Uint32Array([0, 1, 2]) };
  const corner: TriangleMesh = { positions: new Float32Array([8, 8, 0, 8, 8, 1, 7.9, 8, 1]), indices: new Uint32Array([0, 1, 2]) };
  return mergeMeshes([big, small, corner]);
}

describe('grid traversal', () => {
  it('is registered as accelerators.grid', () => {
    expect(accelerators.grid(randomSoup(10)).stats().nodes).toBeGreaterThan(0);
  });

  it('walks the cells of voxelWalk, in order, and reports each step', () => {
    const grid = new UniformGrid(scene(), { nx: 9, ny: 9, nz: 3 });
    const ray: Ray = { origin: [-0.5, 0.3, 0.1], direction: [1, 0.02, 0.01] };
    const { events } = record<GridTraversalEvent, unknown>((trace) => grid.intersectTraced(ray, trace));
    const visited = events.filter((e) => e.step === 'visit-cell').map((e) => (e as { cell: number[] }).cell);
    const walk = voxelWalk(grid.data.bounds, grid.data.resolution, ray);
    expect(visited).toEqual(walk.slice(0, visited.length));
    const steps = events.filter((e) => e.step === 'step') as Extract<GridTraversalEvent, { step: 'step' }>[];
    for (const s of steps) {
      expect(s.tMax).toHaveLength(3);
      expect(s.tDelta).toHaveLength(3);
      expect(Math.abs(s.cell[s.axis] - s.from[s.axis])).toBe(1);
    }
  });

  it('tests a triangle spanning many cells once a ray (mailboxing), and finds the hit in a later cell', () => {
    const mesh = scene();
    const grid = new UniformGrid(mesh, { nx: 9, ny: 9, nz: 3 });
    // Along the big triangle's plane direction, slightly rising: it crosses many cells holding the big triangle.
    // It reaches z = 0.5 at t = 5 (x = 4.5), five cells after the first cell holding the big triangle.
    const ray: Ray = { origin: [-0.5, 0.5, 0.4], direction: [1, 0, 0.02] };
    const { result, events } = record<GridTraversalEvent, unknown>((trace) => grid.intersectTraced(ray, trace));
    const tests = events.filter((e) => e.step === 'test-triangle' && (e as { triangle: number }).triangle === 0);
    const skips = events.filter((e) => e.step === 'mailbox-skip' && (e as { triangle: number }).triangle === 0);
    expect(tests).toHaveLength(1);
    expect(skips.length).toBeGreaterThan(0);
    expect(result).toEqual(new BruteForce(mesh).intersect(ray));
    // The hit lies beyond the cell where the triangle was tested: the walk went on to it.
    const hit = result as { t: number; triangle: number };
    expect(hit.triangle).toBe(0);
    expect(hit.t).toBeCloseTo(5, 5);
    const testedIn = (tests[0] as { cell: number[] }).cell;
    expect(grid.cellOf([ray.origin[0] + hit.t, 0.5, 0.4 + 0.02 * hit.t])[0]).toBeGreaterThan(testedIn[0]);
    expect(events.at(-2)?.step === 'stop' || events.at(-1)?.step === 'stop').toBe(true);
  });

  it('occluded stops at the first hit; misses report miss-grid', () => {
    const grid = new UniformGrid(scene());
    expect(grid.occluded({ origin: [3, 3, 0], direction: [0, 0, 1] })).toBe(true);
    expect(grid.occluded({ origin: [3, 3, 0], direction: [0, 0, 1], tMax: 0.4 })).toBe(false);
    const { events } = record<GridTraversalEvent, unknown>((trace) => grid.intersectTraced({ origin: [50, 50, 50], direction: [1, 0, 0] }, trace));
    expect(events).toEqual([{ step: 'miss-grid' }]);
  });

  it('every step name appears exactly once as a // @step marker in its source', () => {
    const counts = stepMarkerCounts(gridTraverseSource);
    for (const name of GRID_TRAVERSE_STEPS) expect(counts.get(name), name).toBe(1);
    expect([...counts.keys()].sort()).toEqual([...GRID_TRAVERSE_STEPS].sort());
    // And every step a traversal emits is one of them.
    const grid = new UniformGrid(randomSoup(200, 4, 0.3));
    const seen = new Set<string>();
    for (let i = 0; i < 50; i++) {
      record<GridTraversalEvent, unknown>((trace) => grid.intersectTraced({ origin: [-2, i / 25 - 1, 0.3], direction: [1, 0.01 * i, 0.02] }, trace)).events.forEach((e) => seen.add(e.step));
    }
    for (const s of seen) expect(GRID_TRAVERSE_STEPS as readonly string[]).toContain(s);
  });
});

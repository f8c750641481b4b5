import { describe, expect, it } from 'vitest';
import { animatedScene, raceFrame, traceFourRays } from '../../../src/scenes/animated';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { validateMesh } from '../../../src/core/geometry/validate';
import { accelerators } from '../../../src/core/accelerators';
import { BruteForce } from '../../../src/core/brute/brute';
import { primaryRays, rayAt } from '../../../src/core/scenes/rays';
import type { Ray } from '../../../src/core/types';

describe('the animated scene (BART in spirit) for the rebuild-every-frame benchmark', () => {
  const scene = animatedScene(12_000);

  it('has about the asked number of triangles, moving parts, shared indices, and stays in its bounds', () => {
    expect(scene.triangleCount).toBeGreaterThanOrEqual(10_000);
    expect(scene.triangleCount).toBeLessThanOrEqual(14_000);
    const a = scene.frame(0), b = scene.frame(0.3);
    validateMesh(a);
    expect(a.indices).toBe(b.indices);
    expect(a.indices.length / 3).toBe(scene.triangleCount);
    let moved = 0;
    for (let i = 0; i < a.positions.length; i++) if (a.positions[i] !== b.positions[i]) moved++;
    expect(moved).toBeGreaterThan(a.positions.length / 2);
    expect(Array.from(scene.frame(1).positions.subarray(0, 12))).toEqual(Array.from(a.positions.subarray(0, 12))); // the floor is static
    for (let k = 0; k < 16; k++) {
      const box = meshBounds(scene.frame(k / 16));
      for (let c = 0; c < 3; c++) {
        expect(box.min[c]).toBeGreaterThanOrEqual(scene.bounds.min[c] - 1e-6);
        expect(box.max[c]).toBeLessThanOrEqual(scene.bounds.max[c] + 1e-6);
      }
    }
    expect(() => scene.frame(NaN)).toThrow(/t must be a finite number/);
  });

  it('a frame traced through accelerators.bih matches brute force', () => {
    const mesh = scene.frame(0.6);
    const bih = accelerators.bih(mesh), brute = new BruteForce(mesh);
    const rays = primaryRays(scene.camera, 12, 9), r: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
    let hits = 0;
    for (let i = 0; i < rays.count; i++) {
      rayAt(rays, i, r);
      const expected = brute.intersect(r);
      expect(bih.intersect(r)).toEqual(expected);
      if (expected) hits++;
    }
    expect(hits).toBeGreaterThan(rays.count / 3);
  });

  it('a race frame: the build, primary hits as brute force counts them, and 1 + 5 rays a primary hit in the four-rays pass', () => {
    const mesh = scene.frame(0.25);
    const camera = primaryRays(scene.camera, 16, 12);
    const race = raceFrame(accelerators.bih, mesh, camera, 3);
    const brute = raceFrame((m) => new BruteForce(m), mesh, camera, 3);
    expect(race.hits).toBe(brute.hits);
    expect(race.rays).toBe(camera.count + 5 * race.hits);
    expect(race.rays).toBe(brute.rays);
    // The race's structure did the tracing: each hit took at least one triangle test (a counter; the build time is not asserted).
    expect(race.accelerator.counters().trianglesTested).toBeGreaterThanOrEqual(race.hits);
    expect(race.accelerator.stats().nodes).toBeGreaterThan(1);
    expect(traceFourRays(race.accelerator, mesh, camera, 3)).toBe(race.rays); // seeded: the same rays again
  });
});

/** The one home of timing (stats.ts, workloads.ts): what is timed and how it is summed up, checked by counts, not by clocks. */
import { describe, expect, it } from 'vitest';
import { mraysOf, timeOnce, timeRuns, timeRunsAsync, timingOf } from '../../../src/core/measure/stats';
import { firstHitRate } from '../../../src/core/measure/workloads';
import { primaryRays, rayAt } from '../../../src/core/scenes/rays';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { closedSphere } from '../../../src/core/measure/scenes';
import { BVH } from '../../../src/core/bvh';
import type { Ray } from '../../../src/core/types';

describe('timing', () => {
  it('timeOnce calls once and returns the value; timeRuns calls warm-up + runs times', () => {
    let calls = 0;
    expect(timeOnce(() => ++calls).value).toBe(1);
    const t = timeRuns(() => ++calls, { warmup: 2, runs: 4 });
    expect(t.runs).toBe(4);
    expect(calls).toBe(1 + 2 + 4);
  });

  it('timeRunsAsync drops the warm-up and sums up what each run reports', async () => {
    const reported = [50, 7, 3, 5];
    const t = await timeRunsAsync(async () => reported.shift()!, { warmup: 1, runs: 3 });
    expect(t).toEqual({ median: 5, min: 3, max: 7, runs: 3 });
  });

  it('mraysOf turns pass times into rates: the fastest pass is the highest rate', () => {
    const r = mraysOf(1000, timingOf([1, 2, 4]));
    expect(r).toEqual({ median: 0.5, min: 0.25, max: 1, runs: 3 });
    expect(mraysOf(0, timingOf([1])).median).toBe(0);
  });

  it('firstHitRate counts the hits and the work a ray of one pass, through the public call', () => {
    const mesh = closedSphere(3);
    const bvh = new BVH(mesh);
    const rays = primaryRays(meshBounds(mesh), 16, 12);
    const rate = firstHitRate(bvh, rays, { runs: 2 });
    const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
    let hits = 0;
    bvh.resetCounters();
    for (let i = 0; i < rays.count; i++) if (bvh.intersect(rayAt(rays, i, ray))) hits++;
    expect(rate.hits).toBe(hits);
    expect(rate.trianglesPerRay).toBe(bvh.counters().trianglesTested / rays.count);
    expect(rate.rays).toBe(16 * 12);
    expect(rate.mrays.runs).toBe(rate.passMs.runs);
    expect(rate.mrays.runs).toBeGreaterThanOrEqual(2);
  });
});

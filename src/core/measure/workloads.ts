/**
 * The timed workloads that the bench (`npm run bench`) and the widgets that
 * measure live share, so a number on a page and a number in the bench are
 * measured the same way: warm-up, repeated passes, median and spread (stats.ts).
 */
import type { Ray, RayAccelerator } from '../types';
import { rayAt, type RaySet } from '../scenes/rays';
import { kept, mraysOf, timeRuns, type Timing } from './stats';

export interface FirstHitRate {
  /** Million first-hit rays a second: median and spread over the timed passes. */
  mrays: Timing;
  /** One pass, in milliseconds: median and spread. */
  passMs: Timing;
  /** Rays a pass and the hits of one pass. */
  rays: number;
  hits: number;
  /** Work a ray, from the counters of one more pass (counts, not time: the same on every machine). */
  nodesPerRay: number;
  trianglesPerRay: number;
}

/**
 * Passes of first-hit rays through the public call `acc.intersect(ray)`, one
 * reused Ray object: one untimed pass (the JIT compiles the traversal), then
 * at least `runs` passes and until `minMs` have passed, each timed alone.
 */
export function firstHitRate(acc: RayAccelerator, rays: RaySet, { minMs = 0, runs = 3, maxRuns = 50 } = {}): FirstHitRate {
  const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };
  const pass = (): number => {
    let hits = 0;
    for (let i = 0; i < rays.count; i++) {
      const hit = acc.intersect(rayAt(rays, i, ray));
      if (hit) { hits++; kept.value += hit.triangle; }
    }
    return hits;
  };
  const passMs = timeRuns(pass, { warmup: 1, runs, minMs, maxRuns });
  acc.resetCounters();
  const hits = pass();
  const work = acc.counters();
  const perRay = (x: number) => (rays.count > 0 ? x / rays.count : 0);
  return { mrays: mraysOf(rays.count, passMs), passMs, rays: rays.count, hits, nodesPerRay: perRay(work.nodesVisited), trianglesPerRay: perRay(work.trianglesTested) };
}

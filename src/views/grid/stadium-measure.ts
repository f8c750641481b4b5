/**
 * The measurements of "the teapot in a stadium", with no DOM: the widget runs
 * them in a Web Worker (stadium-worker.ts), so the page stays responsive while
 * three structures are built and timed, and the timings are not disturbed by
 * the page's own drawing.
 */
import { accelerators } from '../../core/accelerators';
import { primaryRays } from '../../core/scenes/rays';
import { firstHitRate } from '../../core/measure/workloads';
import { timeOnce } from '../../core/measure/stats';
import type { RayAccelerator, StructureStats } from '../../core/types';
import { teapotInStadium } from '../../scenes/stadium';

export const STADIUM_STRUCTURES = ['grid', 'octree', 'kdtree'] as const;
export type StadiumStructure = typeof STADIUM_STRUCTURES[number];

export interface StadiumRow { name: StadiumStructure; buildMs: number; stats: StructureStats; msPer1000: number; hits: number; rays: number; testsPerRay: number }

export interface StadiumSceneInfo { triangles: number; teapotTriangles: number; roomTriangles: number }

/** What the measuring side posts: the scene once, then one row a structure, then done (or an error). */
export type StadiumMessage =
  | { type: 'scene'; info: StadiumSceneInfo }
  | { type: 'row'; row: StadiumRow }
  | { type: 'done' }
  | { type: 'error'; message: string };

/**
 * Builds the scene and measures each structure as the bench's grid suite does
 * (core/measure's firstHitRate): the build timed once, then a warm-up pass and
 * timed passes for at least 120 ms, the median pass; triangle tests a ray from
 * the counters of one more pass (a count, not a clock). `post` gets each result
 * as it comes; `yieldNow` lets the main-thread fallback give the page a turn.
 */
export async function measureStadium(post: (m: StadiumMessage) => void, stopped: () => boolean, yieldNow: () => Promise<void>): Promise<void> {
  const scene = teapotInStadium({ roomScale: 100, teapotSegments: 6 });
  const rays = primaryRays(scene.teapotBounds, 48, 48);
  post({ type: 'scene', info: { triangles: scene.mesh.indices.length / 3, teapotTriangles: scene.teapotTriangles, roomTriangles: scene.roomTriangles } });
  for (const name of STADIUM_STRUCTURES) {
    await yieldNow();
    if (stopped()) return;
    const { value: acc, ms: buildMs } = timeOnce((): RayAccelerator => accelerators[name](scene.mesh));
    const rate = firstHitRate(acc, rays, { minMs: 120 });
    post({ type: 'row', row: { name, buildMs, stats: acc.stats(), msPer1000: (rate.passMs.median / rays.count) * 1000, hits: rate.hits, rays: rays.count, testsPerRay: rate.trianglesPerRay } });
  }
  post({ type: 'done' });
}

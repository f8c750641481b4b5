/**
 * The comparison's work, shared by the widget (compare.ts) and its worker
 * (compare-worker.ts): the builds compared, the seeded rays, and one ray's cost
 * through a build checked against brute force. No DOM here.
 */
import type { KdBuildOptions, KdScene2 } from '../../core/kdtree';
import { mulberry32 } from '../../core/random';
import type { Ray } from '../../core/types';
import type { KdViewNode } from './model';

export const BUILD_OPTIONS: KdBuildOptions[] = [
  { strategy: 'centre' },
  { strategy: 'median' },
  { strategy: 'sah', costModel: 'full' },
  { strategy: 'sah', costModel: 'lecture' },
  { strategy: 'binned', bins: 32 },
];

export interface CompareJob { scene: string; count: number; seed: number; rays: number }

/** The work of one build so far: rays traced, nodes visited and primitives tested by them, hits that differ from brute force. */
export interface Counts { rays: number; visited: number; tested: number; wrong: number }

/** What the worker tells the widget, in order: for each build `built`, then `counts` after every slice of rays; `done` at the end. */
export type CompareMessage =
  | { type: 'building'; build: number }
  /** `tree` is null past DRAWN_NODES: hundreds of thousands of splits are a grey square on a small picture. */
  | { type: 'built'; build: number; sahCost: number; nodes: number; leaves: number; maxDepth: number; tree: KdViewNode[] | null }
  | { type: 'counts'; build: number; counts: Counts }
  | { type: 'done' }
  | { type: 'error'; message: string };

/** The most nodes a picture draws (and the worker sends). */
export const DRAWN_NODES = 20_000;

/** One ray through one build: the nodes and primitives it costs, and whether its hit is brute force's. */
export function traceOne(kd: KdScene2, ray: Ray, counts: Counts): void {
  const before = [kd.scratch.nodesVisited, kd.scratch.trianglesTested];
  const hit = kd.intersect(ray);
  counts.visited += kd.scratch.nodesVisited - before[0];
  counts.tested += kd.scratch.trianglesTested - before[1];
  const brute = kd.intersectBrute(ray);
  if ((hit === null) !== (brute === null) || (hit && brute && hit.t !== brute.t)) counts.wrong++;
  counts.rays++;
}

/** Rays between random points on the border of the unit square grown by 10%: every ray crosses the scene. */
export function seededRays(count: number, seed: number): Ray[] {
  const random = mulberry32(seed * 7919 + 1);
  const border = (): [number, number] => {
    const s = random() * 4, u = s % 1;
    const p: [number, number] = s < 1 ? [u, 0] : s < 2 ? [1, u] : s < 3 ? [1 - u, 1] : [0, 1 - u];
    return [p[0] * 1.2 - 0.1, p[1] * 1.2 - 0.1];
  };
  const rays: Ray[] = [];
  while (rays.length < count) {
    const a = border(), b = border();
    const dx = b[0] - a[0], dy = b[1] - a[1];
    if (Math.hypot(dx, dy) > 0.05) rays.push({ origin: [a[0], a[1], 0], direction: [dx, dy, 0] });
  }
  return rays;
}

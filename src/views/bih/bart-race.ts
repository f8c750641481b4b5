/**
 * The BART-style race itself, with no DOM: for each frame of the animated
 * scene, rebuild accelerators.kdtree and accelerators.bih from the frame's
 * mesh (timed), trace a) the primary rays and b) about four rays a pixel with
 * the bench's workload (src/scenes/animated.ts), a slice of pixels at a time.
 * It runs in a Web Worker (bart-worker.ts), so a long kd-tree rebuild never
 * freezes the page; `pause` lets the main-thread fallback yield between slices.
 * Rebuilds are timed with core/measure's timeOnce, the tracing slice by slice
 * (only the work, not the pauses); each frame's time is kept for its median.
 */
import { accelerators } from '../../core/accelerators';
import { primaryRays, type RaySet } from '../../core/scenes/rays';
import { animatedScene, traceFourRays, tracePrimaryRays } from '../../scenes/animated';
import { timeOnce } from '../../core/measure/stats';

export const RACE_KEYS = ['kdtree', 'bih'] as const;
export type RaceKey = (typeof RACE_KEYS)[number];

export interface RaceSettings { frames: number; width: number; triangles: number }
/** Totals over the frames so far; frameMs: each frame's rebuild + full tracing, for the median and the spread. */
export interface RaceRun { buildMs: number; primaryMs: number; fullMs: number; rays: number; hits: number; frameMs: number[] }
export interface RaceInfo { frames: number; width: number; height: number; triangles: number }

export type RaceMessage =
  | { type: 'phase'; phase: 'scene' | 'build' | 'trace'; frame: number; frames: number; key: RaceKey | null; triangles: number }
  | { type: 'progress'; fraction: number }
  | { type: 'frame'; runs: Record<RaceKey, RaceRun>; info: RaceInfo }
  | { type: 'done'; info: RaceInfo }
  | { type: 'error'; message: string };

/** The longest a slice of tracing runs before it reports (and, on the main thread, yields). */
const SLICE_MS = 12;

export async function race(settings: RaceSettings, post: (m: RaceMessage) => void, stopped: () => boolean, pause: () => Promise<void>): Promise<void> {
  const { frames, width } = settings;
  const height = Math.max(6, Math.round((width * 3) / 4));
  post({ type: 'phase', phase: 'scene', frame: 0, frames, key: null, triangles: settings.triangles });
  await pause();
  const scene = animatedScene(settings.triangles);
  const camera = primaryRays(scene.camera, width, height);
  const info: RaceInfo = { frames: 0, width, height, triangles: scene.triangleCount };
  const runs: Record<RaceKey, RaceRun> = { kdtree: emptyRun(), bih: emptyRun() };
  const total = frames * RACE_KEYS.length;
  let done = 0;
  for (let f = 0; f < frames; f++) {
    const mesh = scene.frame(f / frames);
    for (const key of RACE_KEYS) {
      if (stopped()) return;
      post({ type: 'phase', phase: 'build', frame: f, frames, key, triangles: scene.triangleCount });
      await pause();
      const { value: acc, ms: build } = timeOnce(() => accelerators[key](mesh));
      post({ type: 'phase', phase: 'trace', frame: f, frames, key, triangles: scene.triangleCount });
      const primary = await sliced(camera.count, (i0, i1) => { runs[key].hits += tracePrimaryRays(acc, slice(camera, i0, i1)); },
        (p) => post({ type: 'progress', fraction: (done + 0.3 * p) / total }), stopped, pause);
      // Each slice is seeded (its ambient-occlusion directions), so a run is reproducible.
      const full = await sliced(camera.count, (i0, i1) => { runs[key].rays += traceFourRays(acc, mesh, slice(camera, i0, i1), 1000 * (f + 1) + i0); },
        (p) => post({ type: 'progress', fraction: (done + 0.3 + 0.7 * p) / total }), stopped, pause);
      if (primary < 0 || full < 0) return;
      runs[key].buildMs += build;
      runs[key].primaryMs += build + primary;
      runs[key].fullMs += build + full;
      runs[key].frameMs.push(build + full);
      done++;
      post({ type: 'progress', fraction: done / total });
    }
    info.frames = f + 1;
    post({ type: 'frame', runs: structuredClone(runs), info: { ...info } });
  }
  post({ type: 'done', info: { ...info } });
}

/** work(i0, i1) over [0, count) in slices of at most SLICE_MS; the summed time of the work, or -1 if stopped. */
async function sliced(count: number, work: (i0: number, i1: number) => void, progress: (fraction: number) => void, stopped: () => boolean, pause: () => Promise<void>): Promise<number> {
  let i = 0, spent = 0;
  while (i < count) {
    if (stopped()) return -1;
    const start = performance.now();
    while (i < count && performance.now() - start < SLICE_MS) {
      const end = Math.min(count, i + 32);
      work(i, end);
      i = end;
    }
    spent += performance.now() - start;
    progress(i / count);
    await pause();
  }
  return spent;
}

function slice(set: RaySet, i0: number, i1: number): RaySet {
  return { count: i1 - i0, data: set.data.subarray(6 * i0, 6 * i1) };
}

function emptyRun(): RaceRun {
  return { buildMs: 0, primaryMs: 0, fullMs: 0, rays: 0, hits: 0, frameMs: [] };
}

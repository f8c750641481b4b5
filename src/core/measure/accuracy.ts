/**
 * Accuracy against the exact reference (reference.ts), counted per ray:
 * - missed: the reference hits, the configuration finds nothing;
 * - extra: the configuration hits where the reference finds nothing;
 * - wrong triangle: both hit, but the configuration's triangle is not the
 *   nearest (nor one tied with it at exactly the same t);
 * - t error: |t - t_ref| / |t_ref| over the rays both hit, largest and median;
 * - occlusion mismatches: shadow rays whose occluded() differs from the reference;
 * - holes (closed meshes only): rays aimed at shared edges and vertices that the
 *   reference sees hit the surface and the configuration lets through (no hit,
 *   or a first hit beyond the surface).
 */
import type { Hit, Ray, RayAccelerator } from '../types';
import { batchRay, emptyRay, type RayBatch } from './rays';
import type { ExactReference } from './reference';
import { median } from './stats';

/** The reference's answers to one batch of nearest-hit rays. */
export interface NearestAnswers {
  /** The nearest triangle a ray, -1 for none. */
  triangle: Int32Array;
  /** Its exact t, rounded (NaN for none). */
  t: Float64Array;
  /** Rays with a tie at exactly the same t: the other triangles that are as right. */
  ties: Map<number, number[]>;
}

export function referenceNearest(ref: ExactReference, batch: RayBatch, onProgress?: (fraction: number) => void): NearestAnswers {
  const triangle = new Int32Array(batch.count).fill(-1), t = new Float64Array(batch.count).fill(NaN);
  const ties = new Map<number, number[]>();
  const ray = emptyRay();
  for (let i = 0; i < batch.count; i++) {
    const hit = ref.nearest(batchRay(batch, i, ray));
    if (hit) {
      triangle[i] = hit.triangle;
      t[i] = hit.t;
      if (hit.ties) ties.set(i, hit.ties);
    }
    if (onProgress && (i & 1023) === 1023) onProgress(i / batch.count);
  }
  return { triangle, t, ties };
}

export function referenceOccluded(ref: ExactReference, batch: RayBatch): Uint8Array {
  const out = new Uint8Array(batch.count);
  const ray = emptyRay();
  for (let i = 0; i < batch.count; i++) out[i] = ref.occluded(batchRay(batch, i, ray)) ? 1 : 0;
  return out;
}

export interface NearestAccuracy {
  rays: number;
  missed: number;
  extra: number;
  wrongTriangle: number;
  /** Rays both hit, and the largest and median relative error of t over them (0 when none). */
  bothHit: number;
  maxRelT: number;
  medianRelT: number;
}

/** What one configuration's first hits, one a ray, get wrong against the reference. */
export function compareNearest(hits: ArrayLike<number>, ts: ArrayLike<number>, answers: NearestAnswers): NearestAccuracy {
  let missed = 0, extra = 0, wrong = 0;
  const errors: number[] = [];
  for (let i = 0; i < answers.triangle.length; i++) {
    const want = answers.triangle[i], got = hits[i];
    if (want < 0 && got < 0) continue;
    if (got < 0) { missed++; continue; }
    if (want < 0) { extra++; continue; }
    if (got !== want && !(answers.ties.get(i)?.includes(got) ?? false)) wrong++;
    const tr = answers.t[i];
    errors.push(tr === 0 ? Math.abs(ts[i]) : Math.abs(ts[i] - tr) / Math.abs(tr));
  }
  let largest = 0;
  for (const e of errors) if (e > largest) largest = e;
  return { rays: answers.triangle.length, missed, extra, wrongTriangle: wrong, bothHit: errors.length, maxRelT: largest, medianRelT: errors.length ? median(errors) : 0 };
}

/** The configuration's first hit of every ray of a batch: triangle (-1 none) and t. */
export function nearestHits(acc: RayAccelerator, batch: RayBatch): { triangle: Int32Array; t: Float64Array } {
  const triangle = new Int32Array(batch.count).fill(-1), t = new Float64Array(batch.count).fill(NaN);
  const ray: Ray = emptyRay();
  const hit: Hit = { t: 0, triangle: 0, u: 0, v: 0 };
  for (let i = 0; i < batch.count; i++) {
    if (acc.intersect(batchRay(batch, i, ray), hit)) { triangle[i] = hit.triangle; t[i] = hit.t; }
  }
  return { triangle, t };
}

export function occlusionMismatches(acc: RayAccelerator, batch: RayBatch, answers: Uint8Array): number {
  const ray = emptyRay();
  let wrong = 0;
  for (let i = 0; i < batch.count; i++) if ((acc.occluded(batchRay(batch, i, ray)) ? 1 : 0) !== answers[i]) wrong++;
  return wrong;
}

/** How far past the surface a first hit may lie and still count as stopping there (relative t). */
export const HOLE_TOLERANCE = 1e-6;

/**
 * Holes: of the edge rays the reference sees hit (answers.triangle >= 0), those
 * whose first hit in the configuration is missing or lies beyond the reference's
 * t by more than HOLE_TOLERANCE. Returns the rays that must hit and the holes.
 */
export function countHoles(hits: { triangle: Int32Array; t: Float64Array }, answers: NearestAnswers): { mustHit: number; holes: number } {
  let mustHit = 0, holes = 0;
  for (let i = 0; i < answers.triangle.length; i++) {
    if (answers.triangle[i] < 0) continue;
    mustHit++;
    const tr = answers.t[i];
    if (hits.triangle[i] < 0 || hits.t[i] > tr + Math.abs(tr) * HOLE_TOLERANCE) holes++;
  }
  return { mustHit, holes };
}

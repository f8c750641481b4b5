/**
 * A photon map: a kd-tree over a point set, for k-nearest-neighbour and
 * radius queries (knn.ts, radius.ts). Points are zero-size boxes to the
 * builders, so every strategy applies; 'vvh' (the default here) is the one
 * tuned for photon queries of radius R, 'median' is the classic balanced map.
 *
 * The whole float64 range: a point set far outside 2^±32 is built in a FRAME
 * scaled by a power of two (its largest coordinate in [1, 2)), so its float32
 * splits and its heuristics' areas and volumes neither overflow nor round to
 * nothing; the tree's planes are then in frame units (2^frame times the
 * points'). The queries measure distances from the points as given, in the
 * oracle's scaled units (brute/points.ts), so the answers are exactly those
 * of the same scene at scale 1.
 */
import type { Vec2, Vec3 } from '../types';
import type { Tracer } from '../trace';
import { resolveOptions } from '../options';
import { exponentOf, largestMagnitude, powerOfTwo } from '../geometry/range';
import type { KdTree } from './layout';
import { pointPrimitives, toPointSet, type KdPointSet } from './primitives';
import type { KdBuildOptions } from './options';
import type { KdBuildEvent } from './builder';
import { buildKdTree } from './build';
import { KDTREE_SCHEMA } from './schema';

export interface KdPointTree {
  tree: KdTree;
  points: KdPointSet;
  /** The largest |coordinate| of the points (it picks each query's distance unit). */
  largest: number;
  /** The tree was built on the points times 2^frame (0 for a set within 2^±32). */
  frame: number;
}

/** Point sets whose largest magnitude lies in [2^-LIMIT, 2^LIMIT) are built as they are. */
const FRAME_EXPONENT_LIMIT = 32;

export function buildKdPointTree(points: Vec2[] | Vec3[] | Float64Array, options?: KdBuildOptions | null,
  trace?: Tracer<KdBuildEvent>): KdPointTree {
  const set = toPointSet(points);
  // Checked before the spread below, which would turn 5 or 'x' into {} without a word.
  resolveOptions('kdtree', KDTREE_SCHEMA, options);
  const largest = largestMagnitude(set.xyz);
  const frame = largest === 0 || (largest >= 2 ** -FRAME_EXPONENT_LIMIT && largest < 2 ** FRAME_EXPONENT_LIMIT)
    ? 0 : Math.min(1023, -exponentOf(largest));
  const given: KdBuildOptions = { strategy: 'vvh', ...options };
  // A radius given in the points' units is one in frame units too (kept inside the positive finite numbers).
  if (frame !== 0 && given.radius !== undefined) given.radius = Math.max(Number.MIN_VALUE, Math.min(Number.MAX_VALUE, given.radius * powerOfTwo(frame)));
  const tree = buildKdTree(pointPrimitives(set, powerOfTwo(frame)), given, trace);
  return { tree, points: set, largest, frame };
}

/** Checks a query point against the tree's dimension and returns it as xyz (z = 0 in 2D). */
export function queryPoint(name: string, q: unknown, dims: 2 | 3): [number, number, number] {
  if (!Array.isArray(q) || q.length !== dims) throw new TypeError(`${name} must be an array of ${dims} numbers`);
  for (let k = 0; k < dims; k++) {
    if (typeof q[k] !== 'number' || !Number.isFinite(q[k])) throw new RangeError(`${name}[${k}] must be a finite number, got ${String(q[k])}`);
  }
  return [q[0], q[1], dims === 3 ? q[2] : 0];
}

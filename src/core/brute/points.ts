/**
 * Brute-force point queries: the oracle for k-nearest-neighbour and radius
 * searches of every point structure. Obviously right: measure every point,
 * sort by (distance², index).
 *
 * Squared distances leave float64 long before the points do: a difference of
 * 1e160 squares to Infinity, one of 1e-170 to 0, and then every distance ties.
 * So distances are measured in units of 2^-s, with the power of two chosen
 * from the largest magnitude of the points and the query: the coordinates are
 * scaled into [1, 2) before they are subtracted and squared. Scaling by a power
 * of two is exact, so the answers are bit for bit those of the same scene at
 * scale 1 (distances scaled back). Within 2^±32 nothing is scaled (s = 0).
 */
import { requireFinite, requireInteger } from '../errors';
import { exponentOf, largestMagnitude, powerOfTwo } from '../geometry/range';

/** Points and queries whose largest magnitude lies in [2^-LIMIT, 2^LIMIT) are measured as they are. */
const UNSCALED_EXPONENT_LIMIT = 32;

/**
 * The exponent s of the unit 2^-s the distances from q are measured in: 0 when
 * the larger of `largest` (the points' largest magnitude) and q's lies within
 * 2^±32, else the s that brings it into [1, 2). Every point structure uses this
 * same rule, so its squared distances equal the oracle's bit for bit.
 */
export function distanceExponent(largest: number, qx: number, qy: number, qz: number): number {
  const m = Math.max(largest, Math.abs(qx), Math.abs(qy), Math.abs(qz));
  if (m === 0 || (m >= 2 ** -UNSCALED_EXPONENT_LIMIT && m < 2 ** UNSCALED_EXPONENT_LIMIT)) return 0;
  // 2^1074 is not a float64: a subnormal scene is scaled by 2^1023 only (it still lands far from underflow).
  return Math.min(1023, -exponentOf(m));
}

/**
 * The squared distance from point i of `xyz` to the query, in units of 2^-2s:
 * f = 2^s, and fx, fy, fz the query already multiplied by f. Scaled first,
 * then subtracted, so no difference can overflow.
 */
export function scaledDistance2(xyz: Float64Array, i: number, f: number, fx: number, fy: number, fz: number): number {
  const dx = xyz[3 * i] * f - fx, dy = xyz[3 * i + 1] * f - fy, dz = xyz[3 * i + 2] * f - fz;
  return dx * dx + dy * dy + dz * dz;
}

/** The k nearest of `xyz` (xyz triples) to q, nearest first, ties by lower index. */
export function bruteKNearest(xyz: Float64Array, q: [number, number, number], k: number): { indices: number[]; distances: number[] } {
  requireInteger('k', k, 1, 2 ** 31);
  const { f, all } = byDistance(xyz, q);
  const best = all.slice(0, Math.min(k, all.length));
  return { indices: best.map((e) => e.index), distances: best.map((e) => Math.sqrt(e.d2) / f) };
}

/** Every point within `radius` of q, nearest first, ties by lower index. */
export function bruteRadius(xyz: Float64Array, q: [number, number, number], radius: number): { indices: number[]; distances: number[] } {
  requireFinite('radius', radius);
  if (radius < 0) throw new RangeError(`radius must be at least 0, got ${radius}`);
  const { f, all } = byDistance(xyz, q);
  const r = radius * f, r2 = r * r;
  const inside = all.filter((e) => e.d2 <= r2);
  return { indices: inside.map((e) => e.index), distances: inside.map((e) => Math.sqrt(e.d2) / f) };
}

/** Every point's scaled squared distance, sorted; f = 2^s is the unit's inverse. */
function byDistance(xyz: Float64Array, q: [number, number, number]): { f: number; all: { d2: number; index: number }[] } {
  const f = powerOfTwo(distanceExponent(largestMagnitude(xyz), q[0], q[1], q[2]));
  const fx = q[0] * f, fy = q[1] * f, fz = q[2] * f;
  const all: { d2: number; index: number }[] = [];
  for (let i = 0; i < xyz.length / 3; i++) all.push({ d2: scaledDistance2(xyz, i, f, fx, fy, fz), index: i });
  all.sort((a, b) => a.d2 - b.d2 || a.index - b.index);
  return { f, all };
}

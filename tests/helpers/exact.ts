/**
 * An oracle that is exact where float64 is not: every ray/triangle decision
 * made with BigInt arithmetic on the exact values of the float64 inputs.
 *
 * A float64 is m * 2^e with integer m, so the coordinates of a test, brought
 * to a common exponent, are integers; the ray/triangle system
 *   u e1 + v e2 - t d = o - p0
 * is solved by Cramer's rule with integer determinants: no rounding, no
 * overflow, no underflow at any scale. The brute-force oracle rounds like the
 * structures do, so a fault they share (products overflowing at 1e160, say)
 * is invisible to it and visible here.
 *
 * Edges count as inside (u, v >= 0, u + v <= 1), a triangle parallel to the
 * ray (det = 0) is missed, ties at equal t go to the lower index.
 */
import type { Ray, TriangleMesh } from '../../src/core/types';

const view = new DataView(new ArrayBuffer(8));

/** x = m * 2^e exactly, m an integer (0 for x = 0). */
function decompose(x: number): { m: bigint; e: number } {
  if (x === 0) return { m: 0n, e: 0 };
  view.setFloat64(0, x);
  const hi = view.getUint32(0), lo = view.getUint32(4);
  const biased = (hi >>> 20) & 0x7ff;
  let mantissa = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  let e: number;
  if (biased === 0) e = -1074;
  else { mantissa |= 1n << 52n; e = biased - 1075; }
  return { m: x < 0 ? -mantissa : mantissa, e };
}

/** The numbers as integers over one common power of two: xs[i] = ints[i] * 2^exp. */
function common(xs: number[]): { ints: bigint[]; exp: number } {
  const parts = xs.map(decompose);
  let exp = Infinity;
  for (const p of parts) if (p.m !== 0n && p.e < exp) exp = p.e;
  if (exp === Infinity) exp = 0;
  return { ints: parts.map((p) => (p.m === 0n ? 0n : p.m << BigInt(p.e - exp))), exp };
}

/** A rational num / den * 2^shift with den > 0, kept unreduced. */
interface Rational { num: bigint; den: bigint; shift: number }

function compare(a: Rational, b: Rational): number {
  // a.num * 2^a.shift / a.den  vs  b.num * 2^b.shift / b.den
  let l = a.num * b.den, r = b.num * a.den;
  const s = a.shift - b.shift;
  if (s > 0) l <<= BigInt(s); else if (s < 0) r <<= BigInt(-s);
  return l < r ? -1 : l > r ? 1 : 0;
}

function fromNumber(x: number): Rational {
  const { m, e } = decompose(x);
  return { num: m, den: 1n, shift: e };
}

/** The nearest double of a rational (correct to about one ulp: enough to report t). */
export function toNumber(q: Rational): number {
  if (q.num === 0n) return 0;
  const negative = q.num < 0n;
  const n = negative ? -q.num : q.num;
  // Scale so that the integer quotient has about 64 bits.
  const shift = 64 - (n.toString(2).length - q.den.toString(2).length);
  const quotient = shift >= 0 ? (n << BigInt(shift)) / q.den : n / (q.den << BigInt(-shift));
  const e = q.shift - shift;
  let value = Number(quotient);
  // Multiply by 2^e in steps that cannot overflow or underflow early.
  let rest = e;
  while (rest > 1000) { value *= 2 ** 1000; rest -= 1000; }
  while (rest < -1000) { value *= 2 ** -1000; rest += 1000; }
  value *= 2 ** rest;
  return negative ? -value : value;
}

function det3(a: bigint[], b: bigint[], c: bigint[]): bigint {
  // Columns a, b, c.
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1]) + c[0] * (a[1] * b[2] - a[2] * b[1]);
}

export interface ExactHit { triangle: number; t: Rational; tNumber: number }

/** Whether the ray meets triangle `tri`, and at which exact t, or null. */
export function exactTriangle(mesh: TriangleMesh, tri: number, ray: Ray): Rational | null {
  const p = mesh.positions, ix = mesh.indices;
  const a = ix[3 * tri] * 3, b = ix[3 * tri + 1] * 3, c = ix[3 * tri + 2] * 3;
  const points = [p[a], p[a + 1], p[a + 2], p[b], p[b + 1], p[b + 2], p[c], p[c + 1], p[c + 2], ...ray.origin];
  const { ints, exp: E } = common(points);
  const { ints: d, exp: Ed } = common([...ray.direction]);
  const p0 = ints.slice(0, 3), p1 = ints.slice(3, 6), p2 = ints.slice(6, 9), o = ints.slice(9, 12);
  const e1 = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
  const e2 = [p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]];
  const s = [o[0] - p0[0], o[1] - p0[1], o[2] - p0[2]];
  const nd = [-d[0], -d[1], -d[2]];
  let det = det3(e1, e2, nd);
  if (det === 0n) return null;
  let du = det3(s, e2, nd), dv = det3(e1, s, nd), dt = det3(e1, e2, s);
  if (det < 0n) { det = -det; du = -du; dv = -dv; dt = -dt; }
  if (du < 0n || dv < 0n || du + dv > det) return null;
  // t = dt / det * 2^(3E) / 2^(2E + Ed).
  const t: Rational = { num: dt, den: det, shift: E - Ed };
  if (compare(t, fromNumber(ray.tMin ?? 0)) < 0) return null;
  const tMax = ray.tMax ?? Infinity;
  if (tMax !== Infinity && compare(t, fromNumber(tMax)) > 0) return null;
  return t;
}

/** The exact nearest hit over the whole mesh (lowest index at equal t), or null. */
export function exactNearest(mesh: TriangleMesh, ray: Ray): ExactHit | null {
  let best: ExactHit | null = null;
  const n = mesh.indices.length / 3;
  for (let tri = 0; tri < n; tri++) {
    const t = exactTriangle(mesh, tri, ray);
    if (t !== null && (best === null || compare(t, best.t) < 0)) best = { triangle: tri, t, tNumber: 0 };
  }
  if (best) best.tNumber = toNumber(best.t);
  return best;
}

/**
 * Every exact hit of the ray, nearest first (t rounded to the nearest double):
 * a test can see whether the two nearest are too close for float64 to order.
 */
export function exactHits(mesh: TriangleMesh, ray: Ray): { triangle: number; t: number }[] {
  const out: { triangle: number; t: number }[] = [];
  const n = mesh.indices.length / 3;
  for (let tri = 0; tri < n; tri++) {
    const t = exactTriangle(mesh, tri, ray);
    if (t !== null) out.push({ triangle: tri, t: toNumber(t) });
  }
  return out.sort((x, y) => x.t - y.t || x.triangle - y.triangle);
}

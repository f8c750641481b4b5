/**
 * Ray/triangle decisions with no rounding at all, for the lab's reference.
 *
 * A float64 is m * 2^e with an integer m, so the coordinates of one test,
 * brought to a common power of two, are integers; the system
 *   u e1 + v e2 - t d = o - p0
 * is then solved by Cramer's rule in BigInt: every sign is exact, at any
 * scale (no overflow at 1e150, no underflow at 1e-150). Edges count as
 * inside (u, v >= 0, u + v <= 1), a ray parallel to the plane misses. This
 * is slow (tens of microseconds a test), so the reference (reference.ts) asks
 * it only where float64 cannot be sure.
 */

/** A rational t = num / den * 2^shift with den > 0, kept unreduced. */
export interface ExactT {
  num: bigint;
  den: bigint;
  shift: number;
}

const view = new DataView(new ArrayBuffer(8));

/** x = m * 2^e exactly (m an integer; m = 0 for x = 0). */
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

/** The sign of a - b for two exact values (-1, 0 or 1). */
export function compareExact(a: ExactT, b: ExactT): number {
  let l = a.num * b.den, r = b.num * a.den;
  const s = a.shift - b.shift;
  if (s > 0) l <<= BigInt(s); else if (s < 0) r <<= BigInt(-s);
  return l < r ? -1 : l > r ? 1 : 0;
}

export function exactFromNumber(x: number): ExactT {
  const { m, e } = decompose(x);
  return { num: m, den: 1n, shift: e };
}

/** The double nearest to an exact value (to about an ulp: enough to report t and its error). */
export function exactToNumber(q: ExactT): number {
  if (q.num === 0n) return 0;
  const negative = q.num < 0n;
  const n = negative ? -q.num : q.num;
  // Scale so that the integer quotient has about 64 bits.
  const shift = 64 - (n.toString(2).length - q.den.toString(2).length);
  const quotient = shift >= 0 ? (n << BigInt(shift)) / q.den : n / (q.den << BigInt(-shift));
  let value = Number(quotient);
  // Multiply by 2^(q.shift - shift) in steps that can neither overflow nor underflow early.
  let rest = q.shift - shift;
  while (rest > 1000) { value *= 2 ** 1000; rest -= 1000; }
  while (rest < -1000) { value *= 2 ** -1000; rest += 1000; }
  value *= 2 ** rest;
  return negative ? -value : value;
}

function det3(a: bigint[], b: bigint[], c: bigint[]): bigint {
  // Columns a, b, c.
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1]) + c[0] * (a[1] * b[2] - a[2] * b[1]);
}

/**
 * The exact t at which the ray o + t d meets triangle `tri`, or null when it
 * misses it or the hit lies outside [tMin, tMax].
 */
export function exactTriangleT(
  positions: ArrayLike<number>, indices: ArrayLike<number>, tri: number,
  origin: readonly number[], direction: readonly number[], tMin: number, tMax: number,
): ExactT | null {
  const p = positions;
  const a = indices[3 * tri] * 3, b = indices[3 * tri + 1] * 3, c = indices[3 * tri + 2] * 3;
  const { ints, exp: E } = common([p[a], p[a + 1], p[a + 2], p[b], p[b + 1], p[b + 2], p[c], p[c + 1], p[c + 2], origin[0], origin[1], origin[2]]);
  const { ints: d, exp: Ed } = common([direction[0], direction[1], direction[2]]);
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
  const t: ExactT = { num: dt, den: det, shift: E - Ed };
  if (tMin !== -Infinity && compareExact(t, exactFromNumber(tMin)) < 0) return null;
  if (tMax !== Infinity && compareExact(t, exactFromNumber(tMax)) > 0) return null;
  return t;
}

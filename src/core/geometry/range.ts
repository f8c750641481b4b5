/**
 * The dynamic range of float64, and how the structures stay exact across it.
 *
 * The triangle test multiplies coordinates three deep (edge functions are
 * products of two differences, t is their sum times a third), so a scene near
 * 2^±510 overflows to Infinity or underflows to zero and every hit is lost;
 * float32 node boxes round to zero below about 2^-126. Scaling by a power of
 * two is exact in binary floating point (barring overflow and underflow), and
 * every structure here is scale-equivariant: the same scene scaled by 2^k
 * builds the same tree and answers the same hits, with t unchanged when the
 * ray is scaled alike. So the registry scales a far-off scene to [1, 2) at
 * build time and each ray alike at query time (rangeSafe.ts), and the answers
 * stay exact across the whole finite range, 2^-1074 .. 2^1023.
 *
 * A structure built directly (new BVH(mesh)) takes scene coordinates and ray
 * origins within 2^±RAW_EXPONENT_LIMIT and directions whose largest component
 * lies in 2^DIRECTION_MIN_EXPONENT .. 2^DIRECTION_MAX_EXPONENT: there the
 * triangle test's deepest product, t's numerator (coordinates cubed over the
 * direction), stays below 2^1010, and refuses others with a RangeError that
 * names the extent, the supported range and the registry that rescales.
 */

/** Raw structures take scene coordinates and ray origins below 2^this (and features above 2^-this). */
export const RAW_EXPONENT_LIMIT = 100;
/** Raw structures take directions whose largest component is at least 2^this… */
export const DIRECTION_MIN_EXPONENT = -700;
/** …and below 2^this. */
export const DIRECTION_MAX_EXPONENT = 300;
/** float32 storage (node boxes, split planes) takes scenes whose largest coordinate is within 2^±this. */
export const FLOAT32_EXPONENT_LIMIT = 90;
/** The registry rescales scenes and directions whose exponent is outside ±this (a scene at 1e-12 stays as it is). */
export const RESCALE_EXPONENT_LIMIT = 32;

const view = new DataView(new ArrayBuffer(8));

/**
 * The binary exponent e of a finite non-zero x: 2^e <= |x| < 2^(e+1), exactly
 * (read from the bits, not from Math.log2, which rounds near powers of two).
 */
export function exponentOf(x: number): number {
  view.setFloat64(0, x);
  const biased = (view.getUint16(0) >> 4) & 0x7ff;
  if (biased !== 0) return biased - 1023;
  // A subnormal: the exponent is that of its highest set mantissa bit.
  const hi = view.getUint32(0) & 0xfffff, lo = view.getUint32(4);
  return hi !== 0 ? -1023 - (Math.clz32(hi) - 12) : -1043 - Math.clz32(lo);
}

/** 2^e as a number, for any e in -1074..1023 (Math.pow is exact for powers of two, but this says so). */
export function powerOfTwo(e: number): number {
  if (e > 1023) return Infinity;
  if (e >= -1022) return 2 ** e;
  return 2 ** (e + 52) * 2 ** -52; // subnormal: two exact steps
}

/** The largest |coordinate| of the vertices (0 for an empty or all-zero mesh). */
export function largestMagnitude(positions: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < positions.length; i++) {
    const a = Math.abs(positions[i]);
    if (a > m) m = a;
  }
  return m;
}

/** "2^-600 (about 2.4e-181)": a magnitude as a student reads it. */
export function describeMagnitude(m: number): string {
  return m === 0 ? '0' : `2^${exponentOf(m)} (about ${m.toPrecision(2)})`;
}

/**
 * Checks that a scene's largest coordinate `m` lies where a structure built
 * directly answers exactly; `structure` names it in the message.
 */
export function requireRawRange(m: number, structure?: string, limit = RAW_EXPONENT_LIMIT, what = 'float64 arithmetic'): void {
  if (m === 0) return;
  const e = exponentOf(m);
  if (e >= limit || e < -limit) {
    throw new RangeError(
      `the scene's largest coordinate is ${describeMagnitude(m)}, outside 2^-${limit} .. 2^${limit}, where ${structure ? `the ${structure}` : 'a structure built directly'} ` +
      `answers exactly with ${what}; build it through ${structure ? `accelerators.${structure}(mesh)` : 'the accelerators registry'}, which rescales the scene by a power of two`,
    );
  }
}

/** Checks a ray's origin and direction for a structure built directly (no rescaling). Cheap: runs once a ray. */
export function rayInRawRange(ox: number, oy: number, oz: number, dx: number, dy: number, dz: number): boolean {
  const o = Math.max(Math.abs(ox), Math.abs(oy), Math.abs(oz));
  const d = Math.max(Math.abs(dx), Math.abs(dy), Math.abs(dz));
  return o < RAW_LIMIT_VALUE && d < DIRECTION_MAX && d >= DIRECTION_MIN;
}

const RAW_LIMIT_VALUE = 2 ** RAW_EXPONENT_LIMIT;
const DIRECTION_MIN = 2 ** DIRECTION_MIN_EXPONENT;
const DIRECTION_MAX = 2 ** DIRECTION_MAX_EXPONENT;

/** The message for a ray outside that range. */
export function rayRangeMessage(name: string, origin: ArrayLike<number>, direction: ArrayLike<number>): string {
  const o = Math.max(Math.abs(origin[0]), Math.abs(origin[1]), Math.abs(origin[2]));
  const d = Math.max(Math.abs(direction[0]), Math.abs(direction[1]), Math.abs(direction[2]));
  const part = o >= RAW_LIMIT_VALUE ? `${name}.origin reaches ${describeMagnitude(o)}, outside -2^${RAW_EXPONENT_LIMIT} .. 2^${RAW_EXPONENT_LIMIT}`
    : `${name}.direction's largest component is ${describeMagnitude(d)}, outside 2^${DIRECTION_MIN_EXPONENT} .. 2^${DIRECTION_MAX_EXPONENT}`;
  return `${part}, where a structure built directly answers exactly; ` +
    'build it through the accelerators registry, which rescales rays by a power of two';
}

/**
 * Morton codes (Z-order): interleave the bits of the coordinates (Morton 1966).
 *
 * The lecture's riddle: 2 op 3 == 13. Write 2 = 010 and 3 = 011 and interleave
 * them pair by pair, the first operand's bit first: 0 0 | 1 1 | 0 1 = 13. In code
 * that is z(x = 3, y = 2): y takes the odd bits, x the even ones.
 *
 * Three ways to compute the same code, which a test proves equal and the bench races:
 *   - the bit loop (the definition, and the one the riddle widget steps through);
 *   - the lecture's MortonTable256 (spread a byte at a time by table lookup);
 *   - "magic numbers": spread the bits with shifts and masks, no memory at all.
 *
 * The JavaScript pitfall: `|`, `<<` and `&` work on SIGNED 32-bit integers. With
 * 16 bits an axis the top bit of a 2D code is the sign bit, so every result goes
 * through `>>> 0` to read it as unsigned. A 3D code with more than 10 bits an axis
 * needs more than 32 bits, so mortonEncode3Big uses BigInt (21 bits an axis, 63 bits).
 */
import type { Tracer } from '../trace';
import { requireInteger } from '../errors';

/** This file, for the code panel that shows it. */
export const mortonSource = 'src/core/zorder/morton.ts';

const MAX16 = 0xffff;
const MAX10 = 0x3ff;
const MAX21 = 0x1fffff;
const MAX_CODE2 = 0xffffffff;

/** z(x, y) with x on the even bits and y on the odd bits; 16 bits an axis, result in [0, 2^32). */
export function mortonEncode2(x: number, y: number): number {
  requireInteger('x', x, 0, MAX16);
  requireInteger('y', y, 0, MAX16);
  return ((part1By1(y) << 1) | part1By1(x)) >>> 0;
}

/** The inverse of mortonEncode2: [x, y] of a code in [0, 2^32). */
export function mortonDecode2(code: number): [number, number] {
  requireInteger('code', code, 0, MAX_CODE2);
  return [compact1By1(code), compact1By1(code >>> 1)];
}

/** z(x, y, z) with x on bits 0, 3, 6, …, y on 1, 4, 7, …, z on 2, 5, 8, …; 10 bits an axis (30 bits). */
export function mortonEncode3(x: number, y: number, z: number): number {
  requireInteger('x', x, 0, MAX10);
  requireInteger('y', y, 0, MAX10);
  requireInteger('z', z, 0, MAX10);
  return part1By2(x) | (part1By2(y) << 1) | (part1By2(z) << 2);
}

/** The inverse of mortonEncode3. */
export function mortonDecode3(code: number): [number, number, number] {
  requireInteger('code', code, 0, 2 ** 30 - 1);
  return [compact1By2(code), compact1By2(code >>> 1), compact1By2(code >>> 2)];
}

/** The 3D code with 21 bits an axis: up to 63 bits, so it is a BigInt. */
export function mortonEncode3Big(x: number, y: number, z: number): bigint {
  requireInteger('x', x, 0, MAX21);
  requireInteger('y', y, 0, MAX21);
  requireInteger('z', z, 0, MAX21);
  return part1By2Big(BigInt(x)) | (part1By2Big(BigInt(y)) << 1n) | (part1By2Big(BigInt(z)) << 2n);
}

/** The inverse of mortonEncode3Big. */
export function mortonDecode3Big(code: bigint): [number, number, number] {
  if (typeof code !== 'bigint') throw new TypeError(`code must be a bigint, got ${typeof code}`);
  if (code < 0n || code >= 1n << 63n) throw new RangeError(`code must be a bigint from 0 to 2^63 - 1, got ${code}`);
  return [Number(compact1By2Big(code)), Number(compact1By2Big(code >> 1n)), Number(compact1By2Big(code >> 2n))];
}

// ---------------------------------------------------------------------------
// Variant 1: the bit loop, straight from the definition. Steppable.

export interface MortonBitEvent {
  step: 'take-x-bit' | 'take-y-bit' | 'done';
  /** Which bit of the operand (0 = lowest). */
  bit: number;
  /** The bit's value, 0 or 1. */
  value: number;
  /** Where it lands in the code. */
  position: number;
  /** The code after this step, as an unsigned number. */
  code: number;
}

export const MORTON_LOOP_STEPS = ['take-x-bit', 'take-y-bit', 'done'] as const;

/** z(x, y) by moving one bit at a time: bit i of x to position 2i, bit i of y to position 2i + 1. */
export function mortonEncode2Loop(x: number, y: number, trace?: Tracer<MortonBitEvent>, bits = 16): number {
  requireInteger('bits', bits, 1, 16);
  // With fewer bits, a coordinate must fit in them: its high bits would be cut silently.
  requireInteger('x', x, 0, 2 ** bits - 1);
  requireInteger('y', y, 0, 2 ** bits - 1);
  let code = 0;
  for (let i = 0; i < bits; i++) {
    const xBit = (x >>> i) & 1;
    // Plain arithmetic instead of `|`: position 31 would make `|` return a negative number.
    code += xBit * 2 ** (2 * i);
    trace?.({ step: 'take-x-bit', bit: i, value: xBit, position: 2 * i, code }); // @step take-x-bit
    const yBit = (y >>> i) & 1;
    code += yBit * 2 ** (2 * i + 1);
    trace?.({ step: 'take-y-bit', bit: i, value: yBit, position: 2 * i + 1, code }); // @step take-y-bit
  }
  trace?.({ step: 'done', bit: bits, value: 0, position: 2 * bits, code }); // @step done
  return code;
}

export interface MortonBit3Event {
  step: 'take-bit-3d' | 'done-3d';
  /** 0 for x, 1 for y, 2 for z. */
  axis: number;
  bit: number;
  value: number;
  position: number;
  code: number;
}

export const MORTON_LOOP3_STEPS = ['take-bit-3d', 'done-3d'] as const;

/** z(x, y, z) by the same bit loop in 3D: bit i of axis a goes to position 3i + a. */
export function mortonEncode3Loop(x: number, y: number, z: number, trace?: Tracer<MortonBit3Event>, bits = 10): number {
  requireInteger('bits', bits, 1, 10);
  const top = 2 ** bits - 1;
  const axes = [requireInteger('x', x, 0, top), requireInteger('y', y, 0, top), requireInteger('z', z, 0, top)];
  let code = 0;
  for (let i = 0; i < bits; i++) {
    for (let axis = 0; axis < 3; axis++) {
      const value = (axes[axis] >>> i) & 1;
      code += value * 2 ** (3 * i + axis);
      trace?.({ step: 'take-bit-3d', axis, bit: i, value, position: 3 * i + axis, code }); // @step take-bit-3d
    }
  }
  trace?.({ step: 'done-3d', axis: 0, bit: bits, value: 0, position: 3 * bits, code }); // @step done-3d
  return code;
}

// ---------------------------------------------------------------------------
// Variant 2: the lecture's byte table. MortonTable256[b] is byte b with a zero
// bit inserted after each of its bits (b = abcdefgh -> 0a0b0c0d0e0f0g0h).

export const MortonTable256: Uint16Array = (() => {
  const table = new Uint16Array(256);
  for (let b = 0; b < 256; b++) {
    let spread = 0;
    for (let i = 0; i < 8; i++) spread |= ((b >> i) & 1) << (2 * i);
    table[b] = spread;
  }
  return table;
})();

export interface MortonTableEvent {
  step: 'lookup-y-high' | 'lookup-x-high' | 'lookup-y-low' | 'lookup-x-low' | 'combine';
  /** The byte looked up, and what the table returns for it. */
  byte: number;
  entry: number;
  /** The entry after its shift, and the code so far (unsigned). */
  shifted: number;
  code: number;
}

export const MORTON_TABLE_STEPS = ['lookup-y-high', 'lookup-x-high', 'lookup-y-low', 'lookup-x-low', 'combine'] as const;

/** z(x, y) as on the slide: four table lookups, shifted into place and or-ed. */
export function mortonEncode2Table(x: number, y: number, trace?: Tracer<MortonTableEvent>): number {
  requireInteger('x', x, 0, MAX16);
  requireInteger('y', y, 0, MAX16);
  if (!trace) {
    return ((MortonTable256[y >> 8] << 17) | (MortonTable256[x >> 8] << 16) |
      (MortonTable256[y & 0xff] << 1) | MortonTable256[x & 0xff]) >>> 0;
  }
  // The same expression, one term at a time, for the step-through.
  let code = 0;
  const yHigh = (MortonTable256[y >> 8] << 17) >>> 0;
  code = (code | yHigh) >>> 0;
  trace({ step: 'lookup-y-high', byte: y >> 8, entry: MortonTable256[y >> 8], shifted: yHigh, code }); // @step lookup-y-high
  const xHigh = (MortonTable256[x >> 8] << 16) >>> 0;
  code = (code | xHigh) >>> 0;
  trace({ step: 'lookup-x-high', byte: x >> 8, entry: MortonTable256[x >> 8], shifted: xHigh, code }); // @step lookup-x-high
  const yLow = MortonTable256[y & 0xff] << 1;
  code = (code | yLow) >>> 0;
  trace({ step: 'lookup-y-low', byte: y & 0xff, entry: MortonTable256[y & 0xff], shifted: yLow, code }); // @step lookup-y-low
  const xLow = MortonTable256[x & 0xff];
  code = (code | xLow) >>> 0;
  trace({ step: 'lookup-x-low', byte: x & 0xff, entry: xLow, shifted: xLow, code }); // @step lookup-x-low
  trace({ step: 'combine', byte: 0, entry: 0, shifted: 0, code }); // @step combine
  return code;
}

// ---------------------------------------------------------------------------
// Variant 3: magic numbers. Spread 16 bits to the even positions of 32 in four
// shift-and-mask rounds (8, 4, 2, 1 bit gaps), as in "Bit Twiddling Hacks".

/** z(x, y) with shifts and masks only: the same result as mortonEncode2, without argument checks. */
export function mortonEncode2Magic(x: number, y: number): number {
  return ((part1By1(y) << 1) | part1By1(x)) >>> 0;
}

/** Inserts a zero bit after each of the low 16 bits of n. */
function part1By1(n: number): number {
  n &= 0x0000ffff;
  n = (n | (n << 8)) & 0x00ff00ff;
  n = (n | (n << 4)) & 0x0f0f0f0f;
  n = (n | (n << 2)) & 0x33333333;
  n = (n | (n << 1)) & 0x55555555;
  return n;
}

/** Keeps the even bits of n and packs them into the low 16 bits. */
function compact1By1(n: number): number {
  n &= 0x55555555;
  n = (n | (n >>> 1)) & 0x33333333;
  n = (n | (n >>> 2)) & 0x0f0f0f0f;
  n = (n | (n >>> 4)) & 0x00ff00ff;
  n = (n | (n >>> 8)) & 0x0000ffff;
  return n;
}

/** Inserts two zero bits after each of the low 10 bits of n. */
function part1By2(n: number): number {
  n &= 0x000003ff;
  n = (n | (n << 16)) & 0x030000ff;
  n = (n | (n << 8)) & 0x0300f00f;
  n = (n | (n << 4)) & 0x030c30c3;
  n = (n | (n << 2)) & 0x09249249;
  return n;
}

function compact1By2(n: number): number {
  n &= 0x09249249;
  n = (n | (n >>> 2)) & 0x030c30c3;
  n = (n | (n >>> 4)) & 0x0300f00f;
  n = (n | (n >>> 8)) & 0x030000ff;
  n = (n | (n >>> 16)) & 0x000003ff;
  return n;
}

function part1By2Big(n: bigint): bigint {
  n &= 0x1fffffn;
  n = (n | (n << 32n)) & 0x1f00000000ffffn;
  n = (n | (n << 16n)) & 0x1f0000ff0000ffn;
  n = (n | (n << 8n)) & 0x100f00f00f00f00fn;
  n = (n | (n << 4n)) & 0x10c30c30c30c30c3n;
  n = (n | (n << 2n)) & 0x1249249249249249n;
  return n;
}

function compact1By2Big(n: bigint): bigint {
  n &= 0x1249249249249249n;
  n = (n | (n >> 2n)) & 0x10c30c30c30c30c3n;
  n = (n | (n >> 4n)) & 0x100f00f00f00f00fn;
  n = (n | (n >> 8n)) & 0x1f0000ff0000ffn;
  n = (n | (n >> 16n)) & 0x1f00000000ffffn;
  n = (n | (n >> 32n)) & 0x1fffffn;
  return n;
}

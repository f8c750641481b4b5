import { describe, expect, it } from 'vitest';
import {
  mortonEncode2, mortonDecode2, mortonEncode2Loop, mortonEncode3Loop, mortonEncode2Table, mortonEncode2Magic, MortonTable256,
  mortonEncode3, mortonDecode3, mortonEncode3Big, mortonDecode3Big, type MortonBitEvent, type MortonTableEvent, type MortonBit3Event,
} from '../../../src/core/zorder';
import { record } from '../../../src/core/trace';

/** The definition, independent of every implementation: bit i of x to 2i, of y to 2i + 1. */
function definition2(x: number, y: number): number {
  let code = 0;
  for (let i = 0; i < 16; i++) code += (Math.floor(x / 2 ** i) % 2) * 2 ** (2 * i) + (Math.floor(y / 2 ** i) % 2) * 2 ** (2 * i + 1);
  return code;
}

describe('the lecture riddle: 2 op 3 == 13', () => {
  it('z(x = 3, y = 2) is 13 in every variant', () => {
    expect(mortonEncode2(3, 2)).toBe(13);
    expect(mortonEncode2Loop(3, 2)).toBe(13);
    expect(mortonEncode2Table(3, 2)).toBe(13);
    expect(mortonEncode2Magic(3, 2)).toBe(13);
    expect(mortonDecode2(13)).toEqual([3, 2]);
  });

  it('the bit loop moves each bit to its place, y on the odd positions', () => {
    const { result, events } = record<MortonBitEvent, number>((trace) => mortonEncode2Loop(3, 2, trace, 3));
    expect(result).toBe(13);
    expect(events.map((e) => [e.step, e.value, e.position])).toEqual([
      ['take-x-bit', 1, 0], ['take-y-bit', 0, 1],
      ['take-x-bit', 1, 2], ['take-y-bit', 1, 3],
      ['take-x-bit', 0, 4], ['take-y-bit', 0, 5],
      ['done', 0, 6],
    ]);
    expect(events.map((e) => e.code)).toEqual([1, 1, 5, 13, 13, 13, 13]);
  });

  it('the table variant does four lookups and or-s them', () => {
    const { result, events } = record<MortonTableEvent, number>((trace) => mortonEncode2Table(0x1234, 0xabcd, trace));
    expect(events.map((e) => e.step)).toEqual(['lookup-y-high', 'lookup-x-high', 'lookup-y-low', 'lookup-x-low', 'combine']);
    expect(result).toBe(definition2(0x1234, 0xabcd));
    expect(events[4].code).toBe(result);
  });
});

describe('MortonTable256', () => {
  it('spreads each byte onto the even bits', () => {
    expect(MortonTable256[0]).toBe(0);
    expect(MortonTable256[1]).toBe(1);
    expect(MortonTable256[2]).toBe(4);
    expect(MortonTable256[3]).toBe(5);
    expect(MortonTable256[255]).toBe(0x5555);
    for (let b = 0; b < 256; b++) expect(MortonTable256[b]).toBe(definition2(b, 0));
  });
});

describe('the signed 32-bit pitfall', () => {
  it('the top bit stays unsigned', () => {
    expect(mortonEncode2(0, 0x8000)).toBe(2 ** 31);
    expect(mortonEncode2(0xffff, 0xffff)).toBe(2 ** 32 - 1);
    expect(mortonEncode2Table(0xffff, 0xffff)).toBe(2 ** 32 - 1);
    expect(mortonEncode2Loop(0xffff, 0xffff)).toBe(2 ** 32 - 1);
    expect(mortonEncode2Magic(0, 0x8000)).toBeGreaterThan(0);
    // Without >>> 0 the same bits read as a negative number:
    expect((0x8000 << 16) | 0).toBeLessThan(0);
    expect(mortonDecode2(2 ** 32 - 1)).toEqual([0xffff, 0xffff]);
  });

  it('every variant equals the definition on corner and random values', () => {
    const values = [0, 1, 2, 3, 0x7f, 0x80, 0xff, 0x100, 0x7fff, 0x8000, 0xfffe, 0xffff];
    for (let i = 0; i < 200; i++) values.push((i * 7919) % 0x10000);
    for (const x of values) {
      for (const y of values.slice(0, 30)) {
        const expected = definition2(x, y);
        expect(mortonEncode2(x, y)).toBe(expected);
        expect(mortonEncode2Loop(x, y)).toBe(expected);
        expect(mortonEncode2Table(x, y)).toBe(expected);
        expect(mortonEncode2Magic(x, y)).toBe(expected);
      }
    }
  });
});

describe('3D codes', () => {
  it('put x on bits 0, 3, 6 and fit 30 bits', () => {
    expect(mortonEncode3(1, 0, 0)).toBe(1);
    expect(mortonEncode3(0, 1, 0)).toBe(2);
    expect(mortonEncode3(0, 0, 1)).toBe(4);
    expect(mortonEncode3(2, 0, 0)).toBe(8);
    expect(mortonEncode3(1023, 1023, 1023)).toBe(2 ** 30 - 1);
    expect(mortonDecode3(2 ** 30 - 1)).toEqual([1023, 1023, 1023]);
    expect(mortonDecode3(mortonEncode3(5, 700, 1000))).toEqual([5, 700, 1000]);
  });

  it('BigInt codes reach 63 bits and agree with the 30-bit code below 1024', () => {
    expect(mortonEncode3Big(0x1fffff, 0x1fffff, 0x1fffff)).toBe((1n << 63n) - 1n);
    expect(mortonEncode3Big(0, 0, 0x100000)).toBe(1n << 62n);
    expect(mortonDecode3Big((1n << 63n) - 1n)).toEqual([0x1fffff, 0x1fffff, 0x1fffff]);
    for (const [x, y, z] of [[0, 0, 0], [1, 2, 3], [1023, 0, 511], [77, 1000, 3]]) {
      expect(mortonEncode3Big(x, y, z)).toBe(BigInt(mortonEncode3(x, y, z)));
    }
  });
});

describe('bad input', () => {
  it('names the argument and its range', () => {
    expect(() => mortonEncode2(-1, 0)).toThrow(RangeError);
    expect(() => mortonEncode2(-1, 0)).toThrow(/x must be an integer from 0 to 65535, got -1/);
    expect(() => mortonEncode2(0, 65536)).toThrow(/y must be an integer from 0 to 65535/);
    expect(() => mortonEncode2(1.5, 0)).toThrow(/x must be an integer/);
    expect(() => mortonEncode2(NaN, 0)).toThrow(/got NaN/);
    expect(() => mortonEncode2(Infinity, 0)).toThrow(RangeError);
    expect(() => mortonEncode2('3' as unknown as number, 0)).toThrow(TypeError);
    expect(() => mortonDecode2(2 ** 32)).toThrow(/code must be an integer from 0 to 4294967295/);
    expect(() => mortonEncode3(1024, 0, 0)).toThrow(/x must be an integer from 0 to 1023/);
    expect(() => mortonEncode3Big(0, 0, 2 ** 21)).toThrow(/z must be an integer from 0 to 2097151/);
    expect(() => mortonDecode3Big(-1n)).toThrow(RangeError);
  });
});

describe('the 3D bit loop', () => {
  it('equals mortonEncode3 and puts bit i of axis a at 3i + a', async () => {
    const { mortonEncode3Loop } = await import('../../../src/core/zorder');
    for (const [x, y, z] of [[0, 0, 0], [3, 2, 1], [1023, 1023, 1023], [5, 600, 77]]) {
      expect(mortonEncode3Loop(x, y, z)).toBe(mortonEncode3(x, y, z));
    }
    const { events } = record<MortonBit3Event, number>((trace) => mortonEncode3Loop(1, 2, 4, trace, 3));
    expect(events.filter((e) => e.value === 1).map((e) => e.position)).toEqual([0, 4, 8]);
  });
});

describe('the bit loops refuse coordinates that do not fit in their bits', () => {
  it('mortonEncode2Loop(255, 0, bits = 4) is a RangeError, not 85 with the high bits cut', () => {
    expect(() => mortonEncode2Loop(255, 0, undefined, 4)).toThrow(/x must be an integer from 0 to 15, got 255/);
    expect(() => mortonEncode2Loop(0, 16, undefined, 4)).toThrow(RangeError);
    expect(mortonEncode2Loop(15, 15, undefined, 4)).toBe(255);
  });

  it('mortonEncode3Loop likewise', () => {
    expect(() => mortonEncode3Loop(8, 0, 0, undefined, 3)).toThrow(/x must be an integer from 0 to 7, got 8/);
    expect(mortonEncode3Loop(7, 7, 7, undefined, 3)).toBe(511);
  });
});

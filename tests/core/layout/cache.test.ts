import { describe, expect, it } from 'vitest';
import { CacheLevel, CacheSimulator, CACHE_PRESETS } from '../../../src/core/layout';

/** Feeds byte addresses one at a time and returns 'h' or 'm' for each (L1 only). */
function pattern(cache: CacheSimulator, addresses: number[]): string {
  return addresses.map((a) => (cache.access(a) === 0 ? 'h' : 'm')).join('');
}

describe('a set-associative LRU cache, against hand-computed cases', () => {
  // 16-byte lines: address 0 and 4 share line 0; 16 is line 1; 64 is line 4; 80 is line 5.
  const addresses = [0, 4, 16, 64, 0, 80, 16];

  it('direct-mapped, 4 sets: lines 0 and 4 (and 1 and 5) fight over one set', () => {
    const cache = new CacheSimulator([{ sizeBytes: 64, lineBytes: 16, ways: 1 }]);
    // 0 miss, 4 hit (same line), 16 miss, 64 -> set 0 evicts line 0, 0 misses again and evicts 4,
    // 80 -> set 1 evicts line 1, 16 misses again.
    expect(pattern(cache, addresses)).toBe('mhmmmmm');
    expect(cache.stats()[0]).toMatchObject({ accesses: 7, hits: 1, misses: 6 });
  });

  it('2-way, 2 sets: the same lines now fit side by side', () => {
    const cache = new CacheSimulator([{ sizeBytes: 64, lineBytes: 16, ways: 2 }]);
    // Sets: line mod 2. Set 0 holds lines 0 and 4, set 1 holds 1 and 5: only first touches miss.
    expect(pattern(cache, addresses)).toBe('mhmmhmh');
    expect(cache.stats()[0]).toMatchObject({ hits: 3, misses: 4 });
  });

  it('evicts the least recently used line, not the oldest loaded', () => {
    // Fully associative, two 16-byte lines: A = 0, B = 16, C = 32.
    const cache = new CacheSimulator([{ sizeBytes: 32, lineBytes: 16, ways: 2 }]);
    // A miss, B miss, A hit (A is now newer than B), C miss evicts B, B miss evicts A, A miss evicts C.
    expect(pattern(cache, [0, 16, 0, 32, 16, 0])).toBe('mmhmmm');
    const level = cache.levels[0];
    expect([level.contains(0), level.contains(16), level.contains(32)]).toEqual([true, true, false]);
    expect(level.lines()).toEqual([0, 1]);
  });

  it('a read that straddles a line boundary touches both lines', () => {
    const cache = new CacheSimulator([{ sizeBytes: 256, lineBytes: 64, ways: 4 }]);
    expect(cache.accessDetailed(60, 8)).toEqual([{ line: 0, level: 1 }, { line: 1, level: 1 }]);
    expect(cache.access(56, 8)).toBe(0);
    expect(cache.access(120, 16)).toBe(1);
    expect(cache.stats()[0]).toMatchObject({ accesses: 5, misses: 3, hits: 2 });
  });

  it('L2 sees only the misses of L1', () => {
    // L1: one 16-byte line. L2: two lines, fully associative.
    const cache = new CacheSimulator([{ sizeBytes: 16, lineBytes: 16, ways: 1 }, { sizeBytes: 32, lineBytes: 16, ways: 2 }]);
    expect(cache.accessDetailed(0, 1)).toEqual([{ line: 0, level: 2 }]);
    expect(cache.accessDetailed(16, 1)).toEqual([{ line: 1, level: 2 }]);
    // Line 0 left L1 when line 1 came in, but L2 still has it.
    expect(cache.accessDetailed(0, 1)).toEqual([{ line: 0, level: 1 }]);
    expect(cache.accessDetailed(4, 1)).toEqual([{ line: 0, level: 0 }]);
    const [l1, l2] = cache.stats();
    expect(l1).toMatchObject({ name: 'L1', accesses: 4, hits: 1, misses: 3 });
    expect(l2).toMatchObject({ name: 'L2', accesses: 3, hits: 1, misses: 2 });
  });

  it('the lecture\'s cache of 43 elements: after element 6, the Z-region 6..48 is in the cache', () => {
    // One element a line, 43 lines, fully associative: a cache that holds 43 elements. Reading from
    // element 6 on fills it with 6..48 (48 - 6 + 1 = 43), the green region of the picture.
    const cache = new CacheSimulator([{ sizeBytes: 43, lineBytes: 1, ways: 43 }]);
    for (let e = 6; e <= 48; e++) cache.access(e);
    expect(cache.stats()[0].misses).toBe(43);
    const l1 = cache.levels[0];
    const cached = (lo: number, hi: number) => { let n = 0; for (let e = lo; e <= hi; e++) if (l1.contains(e)) n++; return n; };
    // The three Z-regions of the slide: 6-48 is wholly in the cache, 3-11 lacks 3, 4, 5; 0-15 lacks 0..5.
    expect(cached(6, 48)).toBe(43);
    expect(cached(3, 11)).toBe(9 - 3);
    expect(cached(0, 15)).toBe(16 - 6);
    // Queries inside 6-48 cost no miss at all.
    const before = cache.stats()[0].misses;
    for (let e = 20; e <= 30; e++) cache.access(e);
    expect(cache.stats()[0].misses).toBe(before);
    // One element more pushes out the least recently used one: element 6, read first and not since.
    cache.access(49);
    expect([l1.contains(6), l1.contains(7), l1.contains(49)]).toEqual([false, true, true]);
  });

  it('presets: L1 32 KiB 8-way, L2 1 MiB 16-way, 64-byte lines', () => {
    const both = new CacheSimulator('L1+L2');
    expect(both.levels.map((l) => l.geometry)).toEqual([
      { name: 'L1', sizeBytes: 32768, lineBytes: 64, ways: 8, sets: 64 },
      { name: 'L2', sizeBytes: 1048576, lineBytes: 64, ways: 16, sets: 1024 },
    ]);
    expect(new CacheSimulator('L2').levels[0].geometry.sets).toBe(CACHE_PRESETS.L2[0].sizeBytes / (64 * 16));
    // A scan of 32 KiB fits L1 exactly: the second pass hits every line.
    const l1 = new CacheSimulator('L1');
    for (let pass = 0; pass < 2; pass++) for (let a = 0; a < 32768; a += 64) l1.access(a, 64);
    expect(l1.stats()[0]).toMatchObject({ misses: 512, hits: 512 });
  });

  it('reset empties the cache and its counts', () => {
    const cache = new CacheSimulator([{ sizeBytes: 64, lineBytes: 16, ways: 4 }]);
    cache.access(0);
    cache.reset();
    expect(cache.stats()[0]).toMatchObject({ accesses: 0, misses: 0 });
    expect(cache.access(0)).toBe(1);
  });
});

describe('bad cache configurations are refused with a clear error', () => {
  it('a line that is not a power of two', () => {
    expect(() => new CacheLevel({ sizeBytes: 480, lineBytes: 48, ways: 1 })).toThrow(RangeError);
    expect(() => new CacheLevel({ sizeBytes: 480, lineBytes: 48, ways: 1 })).toThrow(/lineBytes .* power of two .* got 48: try 32 or 64/);
  });

  it('a size that is not a multiple of line x ways', () => {
    expect(() => new CacheLevel({ sizeBytes: 1000, lineBytes: 64, ways: 8 })).toThrow(RangeError);
    expect(() => new CacheLevel({ sizeBytes: 1000, lineBytes: 64, ways: 8 })).toThrow(/sizeBytes .* multiple of lineBytes x ways = 64 x 8 = 512 .* got 1000: try 512 or 1024/);
    expect(() => new CacheLevel({ sizeBytes: 100, lineBytes: 64, ways: 2 })).toThrow(/got 100: try 128/);
  });

  it('out-of-range and wrongly typed values, and unknown options', () => {
    expect(() => new CacheLevel({ ways: 0 })).toThrow(RangeError);
    expect(() => new CacheLevel({ sizeBytes: '32k' as unknown as number })).toThrow(TypeError);
    expect(() => new CacheLevel({ linebytes: 64 } as never)).toThrow(/linebytes is not a cache option. Did you mean lineBytes\?/);
    expect(() => new CacheLevel([] as never)).toThrow(TypeError);
  });

  it('an unknown preset, no levels, or a level that is not an object', () => {
    expect(() => new CacheSimulator('L3' as never)).toThrow(/preset must be one of 'L1', 'L2', 'L1\+L2', got "L3"/);
    expect(() => new CacheSimulator([])).toThrow(RangeError);
    expect(() => new CacheSimulator([null as never])).toThrow(TypeError);
    expect(() => new CacheSimulator(64 as never)).toThrow(TypeError);
  });
});

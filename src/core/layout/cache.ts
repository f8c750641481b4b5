/**
 * A cache simulator: set-associative, least-recently-used replacement, one
 * level or a hierarchy (L1, then L2). It is fed the byte addresses a traversal
 * reads and counts, per level, the lines found (hits) and the lines that had to
 * come from the next level (misses).
 *
 * How a set-associative cache works, the way this file does it:
 *
 *   line  = floor(address / lineBytes)       memory moves in whole lines
 *   set   = line mod sets                    a line may only sit in its set
 *   sets  = sizeBytes / (lineBytes * ways)   each set holds `ways` lines
 *
 * A read of `bytes` bytes touches every line from the first byte's to the last
 * byte's (an 8-byte node at address 60 touches two 64-byte lines). A line that
 * is in its set is a hit and becomes the most recently used; otherwise it is a
 * miss: the level asks the next level for it (L2 sees only L1's misses) and
 * puts it in the set, evicting the least recently used line when the set is
 * full. `ways = 1` is a direct-mapped cache; `ways = sizeBytes / lineBytes` a
 * fully associative one (one set).
 *
 * The hierarchy is the simplest one that teaches: every level keeps its own
 * LRU order, a miss fills every level it passed, nothing is written back, and
 * there is no prefetcher. Real caches add all of that (and pseudo-LRU), so the
 * simulator's counts are a model to reason with, not a hardware counter.
 */
import { resolveOptions, type OptionSchema } from '../options';
import { describe } from '../errors';

export const CACHE_SCHEMA = {
  sizeBytes: { type: 'integer', min: 1, max: 2 ** 31, default: 32 * 1024, doc: 'capacity in bytes; a multiple of lineBytes x ways (that many bytes make one set)', docRu: "ёмкость в байтах; кратна lineBytes x ways (столько байт составляют один набор)" },
  lineBytes: { type: 'integer', min: 1, max: 4096, default: 64, doc: 'bytes a line (the unit memory moves in): a power of two, 64 on today\'s x86 and ARM cores', docRu: "байт в строке (единица, которой движется память): степень двойки, 64 на нынешних ядрах x86 и ARM" },
  ways: { type: 'integer', min: 1, max: 4096, default: 8, doc: 'lines a set (associativity): 1 is direct-mapped, sizeBytes / lineBytes is fully associative', docRu: "строк в наборе (ассоциативность): 1 — прямое отображение, sizeBytes / lineBytes — полностью ассоциативный" },
} as const satisfies OptionSchema;

export interface CacheOptions {
  sizeBytes?: number;
  lineBytes?: number;
  ways?: number;
}

/** A level's configuration after validation. */
export interface CacheGeometry {
  name: string;
  sizeBytes: number;
  lineBytes: number;
  ways: number;
  sets: number;
}

/** The counts of one level since the last reset. */
export interface CacheLevelStats {
  name: string;
  /** Line lookups at this level (L2 is only asked for L1's misses). */
  accesses: number;
  hits: number;
  misses: number;
}

/**
 * Presets of a typical x86 core of today (the bench machine's own, as `lscpu`
 * reports it: 32 KiB 8-way L1d and a 1 MiB L2 a core, 64-byte lines).
 */
export const CACHE_PRESETS = {
  L1: [{ name: 'L1', sizeBytes: 32 * 1024, lineBytes: 64, ways: 8 }],
  L2: [{ name: 'L2', sizeBytes: 1024 * 1024, lineBytes: 64, ways: 16 }],
  'L1+L2': [
    { name: 'L1', sizeBytes: 32 * 1024, lineBytes: 64, ways: 8 },
    { name: 'L2', sizeBytes: 1024 * 1024, lineBytes: 64, ways: 16 },
  ],
} as const;

export type CachePreset = keyof typeof CACHE_PRESETS;
export const CACHE_PRESET_NAMES = Object.keys(CACHE_PRESETS) as CachePreset[];

/** Checks a level's options: the schema's ranges, a power-of-two line, and a size made of whole sets. */
export function resolveCacheGeometry(options: CacheOptions | undefined, name = 'cache'): CacheGeometry {
  const o = resolveOptions('cache', CACHE_SCHEMA, options) as { sizeBytes: number; lineBytes: number; ways: number };
  const { sizeBytes, lineBytes, ways } = o;
  if ((lineBytes & (lineBytes - 1)) !== 0) {
    const below = 2 ** Math.floor(Math.log2(lineBytes));
    throw new RangeError(`options.lineBytes of the ${name} must be a power of two (1, 2, 4, ... 4096), got ${lineBytes}: try ${below} or ${below * 2}`);
  }
  const setBytes = lineBytes * ways;
  if (sizeBytes % setBytes !== 0) {
    const lower = Math.floor(sizeBytes / setBytes) * setBytes;
    throw new RangeError(`options.sizeBytes of the ${name} must be a multiple of lineBytes x ways = ${lineBytes} x ${ways} = ${setBytes} bytes (one set), got ${sizeBytes}: try ${lower > 0 ? `${lower} or ` : ''}${lower + setBytes}`);
  }
  return { name, sizeBytes, lineBytes, ways, sets: sizeBytes / setBytes };
}

/**
 * One level: `sets` sets of `ways` lines. Each set keeps its lines in LRU
 * order, most recently used first: a hit moves its line to the front, a miss
 * drops the last line (the least recently used) and puts the new one in front.
 */
export class CacheLevel {
  readonly geometry: CacheGeometry;
  hits = 0;
  misses = 0;
  private readonly ways: number;
  private readonly sets: number;
  /** The line numbers of set s at [s * ways, (s + 1) * ways), most recently used first; -1: an empty way. */
  private readonly tags: Float64Array;

  constructor(options?: CacheOptions, name = 'cache') {
    this.geometry = resolveCacheGeometry(options, name);
    this.ways = this.geometry.ways;
    this.sets = this.geometry.sets;
    this.tags = new Float64Array(this.sets * this.ways).fill(-1);
  }

  /** Looks line `line` up (a line number: address / lineBytes); on a miss loads it in place of the set's LRU line. True on a hit. */
  accessLine(line: number): boolean {
    const ways = this.ways, tags = this.tags;
    const base = (line % this.sets) * ways, end = base + ways;
    let w = base;
    while (w < end && tags[w] !== line) w++;
    const hit = w < end;
    if (hit) this.hits++; else { this.misses++; w = end - 1; }
    // Move to the front: the lines used more recently than this one (or, on a miss, all) move back one way.
    for (; w > base; w--) tags[w] = tags[w - 1];
    tags[base] = line;
    return hit;
  }

  /** Whether the line holding byte `address` is in the cache (a look that changes nothing, for views and tests). */
  contains(address: number): boolean {
    const line = Math.floor(address / this.geometry.lineBytes);
    const base = (line % this.sets) * this.ways;
    for (let w = base; w < base + this.ways; w++) if (this.tags[w] === line) return true;
    return false;
  }

  /** The line numbers in the cache, most recently used first within each set, sets in order (for views and tests). */
  lines(): number[] {
    return [...this.tags].filter((line) => line >= 0);
  }

  reset(): void {
    this.tags.fill(-1);
    this.clearCounts();
  }

  /** Zeroes the counts and keeps the lines (to measure a warm cache). */
  clearCounts(): void {
    this.hits = 0;
    this.misses = 0;
  }
}

/** Where each line of an access was found: 0 in L1, 1 in L2, ..., levels.length in memory. */
export interface LineOutcome {
  line: number;
  level: number;
}

/**
 * A hierarchy of cache levels fed byte reads. Levels are given innermost
 * first (L1, then L2); a preset name is a shorthand for the arrays above.
 * It is a MemoryProbe, so a traversal can feed it directly.
 */
export class CacheSimulator implements MemoryProbe {
  readonly levels: CacheLevel[];
  /** Bytes a line of the first level (the unit the touched-lines counts are in). */
  readonly lineBytes: number;
  private readonly first: CacheLevel;
  private readonly rest: CacheLevel[];

  constructor(levels: CachePreset | readonly (CacheOptions & { name?: string })[] = 'L1') {
    let list: readonly (CacheOptions & { name?: string })[];
    if (typeof levels === 'string') {
      if (!(levels in CACHE_PRESETS)) {
        throw new RangeError(`cache preset must be one of ${CACHE_PRESET_NAMES.map((p) => `'${p}'`).join(', ')}, got ${describe(levels)}`);
      }
      list = CACHE_PRESETS[levels];
    } else if (Array.isArray(levels)) {
      list = levels;
    } else {
      throw new TypeError(`levels must be a preset name (${CACHE_PRESET_NAMES.join(', ')}) or an array of { sizeBytes, lineBytes, ways }, got ${describe(levels)}`);
    }
    if (list.length === 0) throw new RangeError('levels must hold at least one cache level, got an empty array');
    this.levels = list.map((level, i) => {
      if (level === null || typeof level !== 'object') throw new TypeError(`levels[${i}] must be an object { sizeBytes, lineBytes, ways }, got ${describe(level)}`);
      const { name, ...options } = level;
      return new CacheLevel(options, name ?? `L${i + 1}`);
    });
    this.lineBytes = this.levels[0].geometry.lineBytes;
    this.first = this.levels[0];
    this.rest = this.levels.slice(1);
  }

  /**
   * Reads `bytes` bytes at `address`: each line they cover is looked up in L1,
   * L1's misses in L2, and so on. Returns the number of lines that missed L1.
   */
  access(address: number, bytes = 1): number {
    const lineBytes = this.lineBytes;
    const first = Math.floor(address / lineBytes), last = Math.floor((address + Math.max(1, bytes) - 1) / lineBytes);
    let missed = 0;
    for (let line = first; line <= last; line++) {
      if (this.first.accessLine(line)) continue;
      missed++;
      const byte = line * lineBytes;
      for (const level of this.rest) {
        if (level.accessLine(Math.floor(byte / level.geometry.lineBytes))) break;
      }
    }
    return missed;
  }

  /** As access(), and says for each line touched where it was found (for the views). */
  accessDetailed(address: number, bytes = 1): LineOutcome[] {
    const lineBytes = this.lineBytes;
    const first = Math.floor(address / lineBytes), last = Math.floor((address + Math.max(1, bytes) - 1) / lineBytes);
    const out: LineOutcome[] = [];
    for (let line = first; line <= last; line++) {
      let level = 0;
      const byte = line * lineBytes;
      while (level < this.levels.length && !this.levels[level].accessLine(Math.floor(byte / this.levels[level].geometry.lineBytes))) level++;
      out.push({ line, level });
    }
    return out;
  }

  /** A MemoryProbe: a traversal's read of `bytes` bytes at `address`. */
  touch(address: number, bytes: number): void {
    this.access(address, bytes);
  }

  stats(): CacheLevelStats[] {
    return this.levels.map((l) => ({ name: l.geometry.name, accesses: l.hits + l.misses, hits: l.hits, misses: l.misses }));
  }

  reset(): void {
    for (const level of this.levels) level.reset();
  }

  /** Zeroes every level's counts and keeps what the cache holds. */
  clearCounts(): void {
    for (const level of this.levels) level.clearCounts();
  }
}

/** What a traversal tells about its memory: one call for each read of `bytes` bytes at byte `address`. */
export interface MemoryProbe {
  touch(address: number, bytes: number): void;
}

/** A probe that only counts reads and bytes (the traversals' node reads without a cache). */
export class ReadCounter implements MemoryProbe {
  reads = 0;
  bytes = 0;
  touch(_address: number, bytes: number): void {
    this.reads++;
    this.bytes += bytes;
  }
}

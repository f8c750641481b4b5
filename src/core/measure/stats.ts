/**
 * Repeated runs and what is said about them: the median (one slow run, a
 * garbage collection or another tab, does not move it) and the spread (the
 * fastest and the slowest run), so a reader sees how far to trust a number.
 */

export interface Timing {
  /** Milliseconds: the median run, the fastest and the slowest. */
  median: number;
  min: number;
  max: number;
  runs: number;
}

export function median(values: ArrayLike<number>): number {
  const n = values.length;
  if (n === 0) return NaN;
  const sorted = Float64Array.from(values).sort();
  return n % 2 === 1 ? sorted[(n - 1) / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
}

export function timingOf(ms: number[]): Timing {
  return { median: median(ms), min: Math.min(...ms), max: Math.max(...ms), runs: ms.length };
}

/** The spread as a fraction of the median: (slowest - fastest) / median. */
export function spread(t: Timing): number {
  return t.median > 0 ? (t.max - t.min) / t.median : 0;
}

/**
 * Runs `fn` `warmup` times untimed (the JIT compiles it), then at least
 * `runs` times and until `minMs` have passed (at most `maxRuns`), each run
 * timed alone. `fn` returns a value that is kept, so the work cannot be dropped.
 */
export function timeRuns(fn: () => unknown, { warmup = 1, runs = 3, minMs = 0, maxRuns = 50 } = {}): Timing {
  for (let i = 0; i < warmup; i++) sink(fn());
  const ms: number[] = [];
  const start = performance.now();
  while (ms.length < maxRuns && (ms.length < runs || performance.now() - start < minMs)) {
    const t0 = performance.now();
    sink(fn());
    ms.push(performance.now() - t0);
  }
  return timingOf(ms);
}

/** Keeps results alive (the optimiser cannot prove them unused). */
export const kept = { value: 0 };
function sink(x: unknown): void {
  if (typeof x === 'number') kept.value += x;
  else if (x) kept.value++;
}

/** One timed call: its value and its milliseconds (a build, a slice of rays: work that is done once, not repeated). */
export function timeOnce<T>(fn: () => T): { value: T; ms: number } {
  const t0 = performance.now();
  const value = fn();
  return { value, ms: performance.now() - t0 };
}

/**
 * timeRuns for work that ends later (a frame traced by workers): `run`
 * resolves with the milliseconds it measured itself (so it times only what
 * it says, not the waiting around it), `warmup` runs are dropped, `runs` kept.
 */
export async function timeRunsAsync(run: () => Promise<number>, { warmup = 1, runs = 3 } = {}): Promise<Timing> {
  for (let i = 0; i < warmup; i++) await run();
  const ms: number[] = [];
  while (ms.length < Math.max(1, runs)) ms.push(await run());
  return timingOf(ms);
}

/**
 * Million rays a second from the timing of passes over `rays` rays. The
 * fastest pass is the highest rate, so min and max swap.
 */
export function mraysOf(rays: number, passes: Timing): Timing {
  const rate = (ms: number) => (rays > 0 && ms > 0 ? rays / ms / 1000 : 0);
  return { median: rate(passes.median), min: rate(passes.max), max: rate(passes.min), runs: passes.runs };
}

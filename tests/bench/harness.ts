/**
 * The benchmark harness every structure adds a suite to. One process, one
 * machine, the same scenes and rays for every structure and peer: ratios within
 * one run are what the README and the lessons quote.
 *
 * A suite returns tables; the harness prints them as markdown and writes all of
 * them to bench-results.json.
 */

import { kept, timeRuns, type Timing } from '../../src/core/measure/stats';

export interface BenchTable {
  title: string;
  columns: string[];
  rows: (string | number)[][];
  /** Sentences printed under the table: what was measured, and the ratios that matter. */
  notes?: string[];
}

export interface BenchContext {
  /** `--quick`: smaller scenes and fewer repetitions (a smoke run, not for quoting). */
  quick: boolean;
  log(message: string): void;
}

export interface BenchSuite {
  name: string;
  description: string;
  run(ctx: BenchContext): Promise<BenchTable[]> | BenchTable[];
}

/**
 * Runs `fn` repeatedly for at least `minMs` (after one warm-up call, at least 3 runs, at most
 * `maxRuns`) and returns the best milliseconds per call. The timing is src/core/measure's
 * (timeRuns), the one the lab and the widgets use; the bench quotes its fastest run.
 */
export function timeIt(fn: () => unknown, minMs = 300, maxRuns = 50): number {
  return timeRuns(fn, { warmup: 1, runs: 3, minMs, maxRuns }).min;
}

/** The same, with the median and the spread as well (milliseconds a call). */
export function timeRunsOf(fn: () => unknown, minMs = 300, maxRuns = 50): Timing {
  return timeRuns(fn, { warmup: 1, runs: 3, minMs, maxRuns });
}

/** A sink that keeps results alive, so the JIT cannot drop the work being timed (core/measure's own). */
export const blackhole = kept;

export function formatNumber(x: number, digits = 3): string {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  const magnitude = Math.abs(x);
  if (magnitude >= 1000) return Math.round(x).toLocaleString('en-US');
  return x.toPrecision(digits);
}

export function markdownTable(table: BenchTable): string {
  const cell = (v: string | number) => (typeof v === 'number' ? formatNumber(v) : v);
  const lines = [
    `### ${table.title}`,
    '',
    `| ${table.columns.join(' | ')} |`,
    `| ${table.columns.map((_, i) => (i === 0 ? '---' : '---:')).join(' | ')} |`,
    ...table.rows.map((row) => `| ${row.map(cell).join(' | ')} |`),
  ];
  if (table.notes?.length) lines.push('', ...table.notes.map((n) => `- ${n}`));
  return lines.join('\n');
}

/** Least-squares slope of log(y) against log(x): the exponent b of y ~ a * x^b. */
export function fittedExponent(xs: number[], ys: number[]): number {
  const lx = xs.map(Math.log), ly = ys.map(Math.log);
  const mx = lx.reduce((a, b) => a + b, 0) / lx.length;
  const my = ly.reduce((a, b) => a + b, 0) / ly.length;
  let num = 0, den = 0;
  for (let i = 0; i < lx.length; i++) { num += (lx[i] - mx) * (ly[i] - my); den += (lx[i] - mx) ** 2; }
  return num / den;
}

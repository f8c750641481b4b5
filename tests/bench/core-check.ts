/**
 * Do this machine's cores scale? The frame test's speed-up is bounded by what
 * two threads get from the hardware, so this measures that alone, with no
 * tracing: three small loops, each run by one worker thread alone and then by
 * two at once, every thread timing itself. A per-thread time that stays the
 * same means two cores' worth of that work; one that doubles means the two
 * threads share one core's units (two hyperthreads of one physical core, as a
 * cloud VM's "2 vCPUs" often are, whatever lscpu says) or the machine's other
 * work took the second core.
 * - chain: one dependent multiply-add (latency-bound: leaves a core's units
 *   mostly idle, so even two hyperthreads of one core scale on it);
 * - independent: eight independent integer chains (throughput-bound);
 * - branchy: unpredictable branches over a small table (what a ray traversal does).
 */
import { Worker } from 'node:worker_threads';

const LOOPS: Record<string, string> = {
  chain: 'let s = 0; for (let i = 0; i < n; i++) s = s * 0.9999999 + 1; return s;',
  independent: `let a = 1, b = 2, c = 3, d = 4, e = 5, f = 6, g = 7, h = 8;
    for (let i = 0; i < n; i++) { a = (a + i) | 0; b = (b ^ i) | 0; c = (c + (i << 1)) | 0; d = (d - i) | 0; e = (e + (a >> 3)) | 0; f = (f ^ b) | 0; g = (g + c) | 0; h = (h ^ d) | 0; }
    return a + b + c + d + e + f + g + h;`,
  branchy: `let s = 0, k = 0, x = 12345;
    for (let i = 0; i < n; i++) { x = (x * 1103515245 + 12345) | 0; const v = table[k]; k = (k + (x >>> 20)) & 16383; if (v < 0.5) s += v; else s -= v * 0.5; }
    return s;`,
};
const ITERATIONS: Record<string, number> = { chain: 4e7, independent: 3e7, branchy: 1e7 };

function thread(kind: string): Worker {
  const source = `
    const { parentPort } = require('node:worker_threads');
    const table = new Float64Array(16384); let seed = 7;
    for (let i = 0; i < table.length; i++) { seed = (seed * 1103515245 + 12345) | 0; table[i] = (seed >>> 8) / 16777216; }
    const loop = new Function('n', 'table', ${JSON.stringify(LOOPS[kind])});
    loop(1e6, table); loop(1e6, table);
    parentPort.postMessage('ready');
    parentPort.on('message', (n) => { const t0 = performance.now(); const v = loop(n, table); parentPort.postMessage({ ms: performance.now() - t0, v }); });`;
  return new Worker(source, { eval: true });
}

const ready = (w: Worker) => new Promise<void>((resolve) => w.once('message', () => resolve()));
const run = (w: Worker, n: number) => new Promise<number>((resolve) => { w.once('message', (m: { ms: number }) => resolve(m.ms)); w.postMessage(n); });

/** Per loop: ms for one thread alone, and the slower of two threads running it at once (each the same work), best of `repeats`. */
export async function coreCheck(repeats = 3): Promise<{ loop: string; aloneMs: number; togetherMs: number }[]> {
  const out: { loop: string; aloneMs: number; togetherMs: number }[] = [];
  for (const loop of Object.keys(LOOPS)) {
    const a = thread(loop), b = thread(loop);
    try {
      await Promise.all([ready(a), ready(b)]);
      let aloneMs = Infinity, togetherMs = Infinity;
      for (let r = 0; r < repeats; r++) {
        aloneMs = Math.min(aloneMs, await run(a, ITERATIONS[loop]));
        const both = await Promise.all([run(a, ITERATIONS[loop]), run(b, ITERATIONS[loop])]);
        togetherMs = Math.min(togetherMs, Math.max(...both));
      }
      out.push({ loop, aloneMs, togetherMs });
    } finally {
      await Promise.all([a.terminate(), b.terminate()]);
    }
  }
  return out;
}

/**
 * The page's tile pool (src/views/kit/tile-pool.ts) on Node worker threads
 * instead of Web Workers: each thread runs lab-tile-worker.ts, the same
 * handler as the page's workers. Node threads always share memory.
 */
import { Worker } from 'node:worker_threads';
import type { TilePort } from '../../src/views/kit/tile-pool';
import type { FromTileWorker } from '../../src/core/measure/tile-worker';

// A thread does not inherit the parent's TypeScript loader: it registers tsx first.
const THREAD = `import('tsx/esm/api').then(({ register }) => { register(); return import(${JSON.stringify(new URL('./lab-tile-worker.ts', import.meta.url).href)}); })`;

export function nodeTilePort(): TilePort {
  const worker = new Worker(THREAD, { eval: true });
  return {
    post: (message, transfer) => worker.postMessage(message, transfer),
    listen(onMessage, onError) {
      worker.on('message', (m: FromTileWorker) => onMessage(m));
      worker.on('error', onError);
    },
    terminate: () => { void worker.terminate(); },
  };
}

/**
 * A Node worker thread that runs the page's tile worker (src/core/measure/tile-worker.ts,
 * the handler behind src/views/kit/tile-worker.ts), for the lab suite's frame test and
 * tests/core/measure/tile-pool.test.ts. Started by tile-threads.ts.
 */
import { parentPort } from 'node:worker_threads';
import { tileWorker, type ToTileWorker } from '../../src/core/measure/tile-worker';

const handle = tileWorker((message, transfer) => parentPort!.postMessage(message, transfer));
parentPort!.on('message', (message: ToTileWorker) => handle(message));

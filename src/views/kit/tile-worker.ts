/**
 * A tile worker of the page (started by tile-pool.ts): the DOM-free handler
 * of src/core/measure/tile-worker.ts, wired to this worker's messages.
 */
import { tileWorker, type FromTileWorker, type ToTileWorker } from '../../core/measure/tile-worker';

const scope = self as unknown as { postMessage(m: FromTileWorker, transfer: Transferable[]): void; onmessage: ((e: MessageEvent<ToTileWorker>) => void) | null };
const handle = tileWorker((message, transfer) => scope.postMessage(message, transfer));
scope.onmessage = (event) => handle(event.data);

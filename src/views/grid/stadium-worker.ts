/** "The teapot in a stadium" measured off the main thread: one message starts it; every result is posted back. */
import { measureStadium, type StadiumMessage } from './stadium-measure';

const scope = self as unknown as { postMessage(m: StadiumMessage): void; onmessage: ((e: MessageEvent) => void) | null };

scope.onmessage = () => {
  measureStadium((m) => scope.postMessage(m), () => false, () => Promise.resolve())
    .catch((error: unknown) => scope.postMessage({ type: 'error', message: (error as Error).message }));
};

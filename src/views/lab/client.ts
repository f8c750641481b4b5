/**
 * The page's side of the lab's workers: one request, one promise. A request
 * carries a job number and resolves with the worker's final answer for it
 * (rejects on its error); progress messages go to a callback. terminate()
 * stops the worker at once: that is how Cancel works (a measurement cannot
 * be interrupted half way otherwise), and the next request starts a fresh one.
 */
import type { FromWorker, SceneSource, ToWorker } from './protocol';

type Request = ToWorker extends infer T ? (T extends { job: number } ? Omit<T, 'job'> : never) : never;

let jobs = 0;

export class LabWorker {
  private worker: Worker | null = null;
  private pending = new Map<number, { resolve: (m: FromWorker) => void; reject: (e: Error) => void; progress?: (fraction: number, phase: string) => void }>();
  /** The scene the worker holds (by key), so it is sent once. */
  sceneKey: string | null = null;

  private start(): Worker {
    if (this.worker) return this.worker;
    const worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
    worker.onmessage = (event: MessageEvent<FromWorker>) => {
      const m = event.data;
      const waiting = this.pending.get(m.job);
      if (!waiting) return;
      if (m.type === 'progress') { waiting.progress?.(m.fraction, m.phase); return; }
      this.pending.delete(m.job);
      if (m.type === 'error') waiting.reject(Object.assign(new Error(m.message), { ru: m.messageRu }));
      else waiting.resolve(m);
    };
    worker.onerror = (event) => {
      event.preventDefault();
      const error = new Error(event.message || 'a lab worker failed');
      for (const w of this.pending.values()) w.reject(error);
      this.pending.clear();
      this.terminate();
    };
    this.worker = worker;
    return worker;
  }

  request(message: Request, progress?: (fraction: number, phase: string) => void, transfer: Transferable[] = []): Promise<FromWorker> {
    const worker = this.start();
    const job = ++jobs;
    return new Promise((resolve, reject) => {
      this.pending.set(job, { resolve, reject, progress });
      worker.postMessage({ ...message, job } as ToWorker, transfer);
    });
  }

  /** Makes sure the worker holds this scene (sends it once per worker). */
  async useScene(key: string, source: SceneSource): Promise<void> {
    if (this.sceneKey === key && this.worker) return;
    this.sceneKey = null;
    await this.request({ type: 'scene', key, source });
    this.sceneKey = key;
  }

  get busy(): boolean {
    return this.pending.size > 0;
  }

  /** Stops the worker now; what it was doing is rejected as cancelled. */
  terminate(): void {
    this.worker?.terminate();
    this.worker = null;
    this.sceneKey = null;
    const cancelled = new Error('cancelled');
    for (const w of this.pending.values()) w.reject(cancelled);
    this.pending.clear();
  }
}

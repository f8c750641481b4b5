/**
 * A frame traced in tiles across Web Workers, one a core: the page's side.
 * The lab's pictures and the BVH's "20 fps" widget both use this pool; the
 * work of a tile is DOM-free (src/core/measure/tile-worker.ts, frame.ts).
 *
 * Where the page is cross-origin isolated (the COOP and COEP headers of
 * vite.config.ts), the mesh goes into a SharedArrayBuffer once, one worker
 * builds the tree and puts it into shared memory too, and every worker reads
 * those same bytes; the first hits are written straight into one shared
 * image. Where it is not (a static host without the headers), the same
 * steps post copies instead: each worker gets its own copy of the mesh and of
 * the tree, and sends its tiles back. `shared` says which, so a page can say so.
 *
 * Each worker takes the next band of rows as soon as it is free, so a slow
 * band does not hold the others up. With shared memory a frame of first hits
 * is one message a worker, and the workers claim the bands themselves from a
 * shared counter (Atomics.add: work stealing, no round trip through the
 * page a band); with copies the page hands out the bands one message each.
 */
import type { TriangleMesh, Vec3 } from '../../core/types';
import type { Camera } from '../../core/measure/rays';
import type { Tile } from '../../core/measure/frame';
import { configKey, type LabConfig } from '../../core/measure/configs';
import { canShareMemory, isShared, shareMesh, sharedMemory } from '../../core/measure/shared';
import type { FromTileWorker, ToTileWorker } from '../../core/measure/tile-worker';

/** One worker as the pool sees it: a Web Worker in the page, a worker thread in the tests. */
export interface TilePort {
  post(message: ToTileWorker, transfer: ArrayBuffer[]): void;
  listen(onMessage: (message: FromTileWorker) => void, onError: (error: Error) => void): void;
  terminate(): void;
}

/** The page's tile worker (src/views/kit/tile-worker.ts) behind a TilePort. */
export function webTileWorker(): TilePort {
  const worker = new Worker(new URL('./tile-worker.ts', import.meta.url), { type: 'module' });
  return {
    post: (message, transfer) => worker.postMessage(message, transfer),
    listen(onMessage, onError) {
      worker.onmessage = (event: MessageEvent<FromTileWorker>) => onMessage(event.data);
      worker.onerror = (event) => { event.preventDefault(); onError(new Error(event.message || 'a tile worker failed')); };
    },
    terminate: () => worker.terminate(),
  };
}

/** The cores the browser reports (navigator.hardwareConcurrency), 2 when it does not say. */
export function reportedCores(): number {
  return (typeof navigator !== 'undefined' && navigator.hardwareConcurrency) || 2;
}

export interface TilePoolOptions {
  /** Workers to start: one a core, at most 8, by default. */
  size?: number;
  /** Share memory (SharedArrayBuffer) or post copies; by default shared where the page may (crossOriginIsolated). */
  shared?: boolean;
  spawn?: () => TilePort;
}

/** A frame of first hits and what it cost. */
export interface HitFrame {
  width: number;
  height: number;
  /** The triangle each pixel sees (-1: none) and the t of its hit (Infinity: none), row by row. */
  triangle: Int32Array;
  t: Float64Array;
  hits: number;
  /** The page's clock: from the first band sent to the last one back (what a user waits for). */
  wallMs: number;
  /** Each worker's own clock around its tracing alone, summed over its bands; and the bands it traced. */
  workerMs: number[];
  bands: number[];
}

/** A request's answer, in order: a worker answers its messages one by one. */
class PoolWorker {
  private readonly waiting: { resolve: (m: FromTileWorker) => void; reject: (e: Error) => void }[] = [];
  sceneKey: string | null = null;

  constructor(private readonly port: TilePort, onFail: (error: Error) => void) {
    port.listen((m) => {
      const w = this.waiting.shift();
      if (!w) return;
      if (m.type === 'error') w.reject(new Error(m.message));
      else w.resolve(m);
    }, (error) => {
      for (const w of this.waiting.splice(0)) w.reject(error);
      onFail(error);
    });
  }

  request(message: ToTileWorker, transfer: ArrayBuffer[] = []): Promise<FromTileWorker> {
    return new Promise((resolve, reject) => {
      this.waiting.push({ resolve, reject });
      this.port.post(message, transfer);
    });
  }

  terminate(): void {
    this.port.terminate();
    const cancelled = new Error('cancelled');
    for (const w of this.waiting.splice(0)) w.reject(cancelled);
  }
}

interface Prepared { buildMs: number; sharedTree: boolean }

export class TilePool {
  readonly size: number;
  readonly shared: boolean;
  private readonly spawn: () => TilePort;
  private workers: PoolWorker[] | null = null;
  private scene: { key: string; mesh: TriangleMesh } | null = null;
  private readonly prepared = new Map<string, Promise<Prepared>>();
  private generation = 0;
  /** The band counter of the shared frame in progress: cancel() moves it past the last band, so the workers stop claiming. */
  private claiming: { next: Int32Array; bandCount: number } | null = null;

  constructor(options: TilePoolOptions = {}) {
    this.size = Math.max(1, Math.min(8, Math.floor(options.size ?? reportedCores())));
    this.shared = (options.shared ?? canShareMemory()) && typeof SharedArrayBuffer !== 'undefined';
    this.spawn = options.spawn ?? webTileWorker;
  }

  /** How many workers are running now (they start with the first frame). */
  get started(): number {
    return this.workers?.length ?? 0;
  }

  private pool(): PoolWorker[] {
    this.workers ??= Array.from({ length: this.size }, () => new PoolWorker(this.spawn(), () => this.dispose()));
    return this.workers;
  }

  /** The scene every tile is traced in; sent to each worker once (shared, or a copy each). */
  useScene(key: string, mesh: TriangleMesh): void {
    if (this.scene?.key === key) return;
    const sendable = this.shared && !(isShared(mesh.positions) && isShared(mesh.indices)) ? shareMesh(mesh, sharedMemory) : mesh;
    this.scene = { key, mesh: sendable };
    this.prepared.clear();
  }

  private sendScene(w: PoolWorker): void {
    if (!this.scene) throw new Error('the tile pool has no scene: call useScene first');
    if (w.sceneKey === this.scene.key) return;
    w.sceneKey = this.scene.key;
    // Answers come in order: the tiles sent after this message see this scene.
    void w.request({ type: 'scene', key: this.scene.key, mesh: this.scene.mesh }).catch(() => undefined);
  }

  /**
   * Builds `config` once, in the first worker (timed there), and hands a
   * plain BVH to the others (shared, or copied); any other structure is
   * built by each worker for itself, on its first tile.
   */
  prepare(config: LabConfig): Promise<Prepared> {
    const key = configKey(config);
    let p = this.prepared.get(key);
    if (!p) {
      p = this.build(config);
      this.prepared.set(key, p);
      p.catch(() => this.prepared.delete(key));
    }
    return p;
  }

  private async build(config: LabConfig): Promise<Prepared> {
    const [first, ...others] = this.pool();
    for (const w of this.pool()) this.sendScene(w);
    const m = await first.request({ type: 'build', config, pack: this.size === 1 ? 'none' : this.shared ? 'shared' : 'copy' });
    if (m.type !== 'built') throw new Error('a tile worker answered a build with something else');
    const tree = m.tree;
    if (tree) await Promise.all(others.map((w) => w.request({ type: 'adopt', config, tree })));
    return { buildMs: m.ms, sharedTree: tree !== null };
  }

  /**
   * `count` workers of the pool, from worker `first` on (wrapping): a bench that times one
   * worker takes each in turn, since the threads may run on cores of different speed.
   */
  private chosen(count: number, first: number): PoolWorker[] {
    const pool = this.pool(), used = Math.max(1, Math.min(count, this.size));
    return Array.from({ length: used }, (_, i) => pool[(first + i) % this.size]);
  }

  /** Rows 0 .. height in bands, handed to `count` workers as each gets free; false when a newer frame or cancel() stopped it. */
  private async bands(generation: number, count: number, first: number, height: number, rowsPerTile: number, send: (w: PoolWorker, index: number, y0: number, y1: number) => Promise<void>): Promise<boolean> {
    const workers = this.chosen(count, first);
    for (const w of workers) this.sendScene(w);
    let next = 0;
    await Promise.all(workers.map(async (w, index) => {
      while (next * rowsPerTile < height && generation === this.generation) {
        const y0 = next++ * rowsPerTile;
        await send(w, index, y0, Math.min(height, y0 + rowsPerTile));
      }
    }));
    return generation === this.generation;
  }

  /**
   * The first hits of a frame, traced by `workers` of the pool (all by
   * default; from worker `firstWorker` on): the same image whatever the
   * count, bit for bit. Null when a newer frame or cancel() stopped it.
   */
  async traceHits(config: LabConfig, camera: Camera, width: number, height: number, { workers = this.size, rowsPerTile = 8, firstWorker = 0 } = {}): Promise<HitFrame | null> {
    this.cancel(); // a newer frame stops the one in progress
    const generation = this.generation;
    await this.prepare(config);
    if (generation !== this.generation) return null;
    const count = width * height;
    // Shared: one image every worker writes its rows into. Copies: each band comes back and is put in place here.
    const triangle = this.shared ? new Int32Array(new SharedArrayBuffer(4 * count)) : new Int32Array(count);
    const t = this.shared ? new Float64Array(new SharedArrayBuffer(8 * count)) : new Float64Array(count);
    const used = Math.max(1, Math.min(workers, this.size));
    const workerMs = new Array<number>(used).fill(0), bands = new Array<number>(used).fill(0);
    let hits = 0;
    if (this.shared) {
      const chosen = this.chosen(used, firstWorker);
      for (const w of chosen) this.sendScene(w);
      const next = new Int32Array(new SharedArrayBuffer(4));
      const claiming = { next, bandCount: Math.ceil(height / rowsPerTile) };
      this.claiming = claiming;
      const start = performance.now();
      const answers = await Promise.all(chosen.map((w) => w.request({ type: 'frame', config, camera, width, height, rowsPerTile, triangle, t, next })));
      const wallMs = performance.now() - start;
      if (this.claiming === claiming) this.claiming = null;
      if (generation !== this.generation) return null;
      answers.forEach((m, index) => {
        if (m.type !== 'frame') return;
        workerMs[index] = m.ms; bands[index] = m.bands; hits += m.hits;
      });
      return { width, height, triangle, t, hits, wallMs, workerMs, bands };
    }
    const start = performance.now();
    const complete = await this.bands(generation, used, firstWorker, height, rowsPerTile, async (w, index, y0, y1) => {
      const m = await w.request({ type: 'hits', config, camera, width, height, y0, y1 });
      if (m.type !== 'hits') return;
      if (m.triangle && m.t) { triangle.set(m.triangle, y0 * width); t.set(m.t, y0 * width); }
      workerMs[index] += m.ms;
      bands[index]++;
      hits += m.hits;
    });
    const wallMs = performance.now() - start;
    return complete ? { width, height, triangle, t, hits, wallMs, workerMs, bands } : null;
  }

  /** The lab's three pictures of a frame in bands (traceTile); tiles arrive in any order. False when stopped on the way. */
  async traceLab(config: LabConfig, camera: Camera, width: number, height: number, light: Vec3,
    onTile: (tile: Tile, done: number, total: number) => void, rowsPerTile = 8, workers = this.size, firstWorker = 0): Promise<boolean> {
    this.cancel(); // a newer frame stops the one in progress
    const generation = this.generation;
    await this.prepare(config);
    if (generation !== this.generation) return false;
    const total = Math.ceil(height / rowsPerTile);
    let done = 0;
    return this.bands(generation, workers, firstWorker, height, rowsPerTile, async (w, _index, y0, y1) => {
      const m = await w.request({ type: 'lab', config, camera, width, height, y0, y1, light });
      if (m.type === 'lab' && generation === this.generation) onTile(m.tile, ++done, total);
    });
  }

  /** Forgets the frame in progress: its remaining bands are not sent, those under way are dropped. */
  cancel(): void {
    this.generation++;
    if (this.claiming) Atomics.store(this.claiming.next, 0, this.claiming.bandCount);
    this.claiming = null;
  }

  /** Stops every worker now; the next frame starts fresh ones. */
  dispose(): void {
    this.cancel();
    const workers = this.workers;
    this.workers = null;
    this.prepared.clear();
    for (const w of workers ?? []) w.terminate();
  }
}

/**
 * What one tile worker does, DOM-free: the page's Web Workers
 * (src/views/kit/tile-worker.ts) and the tests' Node threads run this same
 * handler, so what the tests check is what the page runs.
 *
 * A worker holds one scene (the mesh, shared or copied) and the structures
 * built over it, by configuration. Asked to `build`, it builds one and, for a
 * plain BVH, packs its arrays for the others (shared.ts); asked to `adopt`,
 * it takes such a packed tree instead of building. Then it traces tiles: a
 * band of rows, either first hits only (`hits`: the frame tracer) or the
 * lab's three pictures (`lab`: traceTile). With shared memory a whole frame
 * of first hits is one message (`frame`): every worker takes the next band
 * from one shared counter (Atomics.add) until none is left, so no band waits
 * for a message to come back. Messages are handled one at a time, in order,
 * so a tile never runs while the scene changes under it.
 */
import type { RayAccelerator, TriangleMesh, Vec3 } from '../types';
import type { Camera } from './rays';
import { buildConfig, configKey, type LabConfig } from './configs';
import { ExactReference } from './reference';
import { traceHits, traceTile, type Tile } from './frame';
import { adoptBvh, packableBvh, packBvh, privateMemory, sharedMemory, type SharedBvhData } from './shared';

export interface TileBand { config: LabConfig; camera: Camera; width: number; height: number; y0: number; y1: number }

export type ToTileWorker =
  | { type: 'scene'; key: string; mesh: TriangleMesh }
  /** Build `config` (timed); `pack`: hand a plain BVH to the others, in shared memory or as a copy. */
  | { type: 'build'; config: LabConfig; pack: 'shared' | 'copy' | 'none' }
  | { type: 'adopt'; config: LabConfig; tree: SharedBvhData }
  /** First hits of rows y0 .. y1 - 1; with `triangle` and `t` (shared, the whole image) written in place. */
  | ({ type: 'hits'; triangle?: Int32Array; t?: Float64Array } & TileBand)
  /**
   * A frame of first hits in shared memory: bands of `rowsPerTile` rows, band b = rows b * rowsPerTile ..;
   * the worker claims the next band with Atomics.add(next, 0, 1) until the count reaches the last band.
   */
  | ({ type: 'frame'; triangle: Int32Array; t: Float64Array; next: Int32Array; rowsPerTile: number } & Omit<TileBand, 'y0' | 'y1'>)
  | ({ type: 'lab'; light: Vec3 } & TileBand);

export type FromTileWorker =
  | { type: 'ready' }
  | { type: 'built'; ms: number; tree: SharedBvhData | null }
  /** `ms`: the worker's own clock around traceHits alone. `triangle`/`t`: the band, when it was not written in place. */
  | { type: 'hits'; y0: number; y1: number; ms: number; hits: number; triangle: Int32Array | null; t: Float64Array | null }
  /** `ms`: the worker's own clock around its traceHits calls; `bands`: how many it claimed. */
  | { type: 'frame'; ms: number; hits: number; bands: number }
  | { type: 'lab'; tile: Tile }
  | { type: 'error'; message: string };

export type PostFromTileWorker = (message: FromTileWorker, transfer: ArrayBuffer[]) => void;

/** A tile worker's state and its message handler; `post` answers the page (or the test). */
export function tileWorker(post: PostFromTileWorker): (message: ToTileWorker) => void {
  let mesh: TriangleMesh | null = null;
  let reference: ExactReference | null = null;
  const built = new Map<string, RayAccelerator>();

  const sceneMesh = (): TriangleMesh => {
    if (!mesh) throw new Error('this tile worker has no scene yet');
    return mesh;
  };
  const accelerator = (config: LabConfig): RayAccelerator => {
    const key = configKey(config);
    let acc = built.get(key);
    if (!acc) {
      acc = buildConfig(sceneMesh(), config);
      built.set(key, acc);
    }
    return acc;
  };

  const handle = (m: ToTileWorker): void => {
    switch (m.type) {
      case 'scene': {
        mesh = m.mesh;
        reference = null;
        built.clear();
        post({ type: 'ready' }, []);
        return;
      }
      case 'build': {
        const start = performance.now();
        const acc = accelerator(m.config);
        const ms = performance.now() - start;
        const bvh = m.pack === 'none' ? null : packableBvh(acc);
        const tree = bvh ? packBvh(bvh, m.pack === 'shared' ? sharedMemory : privateMemory) : null;
        // A copy is handed over (transferred), the worker keeps its own tree.
        const transfer = tree && m.pack === 'copy' ? [tree.nodeBuffer as ArrayBuffer, tree.triangles.buffer as ArrayBuffer, tree.leafIndices.buffer as ArrayBuffer] : [];
        post({ type: 'built', ms, tree }, transfer);
        return;
      }
      case 'adopt': {
        built.set(configKey(m.config), adoptBvh(m.tree, sceneMesh()));
        post({ type: 'ready' }, []);
        return;
      }
      case 'hits': {
        const acc = accelerator(m.config);
        const inPlace = m.triangle !== undefined && m.t !== undefined;
        const count = m.width * (m.y1 - m.y0);
        const triangle = inPlace ? m.triangle! : new Int32Array(count);
        const t = inPlace ? m.t! : new Float64Array(count);
        const offset = inPlace ? m.y0 * m.width : 0;
        const start = performance.now();
        const hits = traceHits(acc, m.camera, m.width, m.height, m.y0, m.y1, triangle, t, offset);
        const ms = performance.now() - start;
        if (inPlace) post({ type: 'hits', y0: m.y0, y1: m.y1, ms, hits, triangle: null, t: null }, []);
        else post({ type: 'hits', y0: m.y0, y1: m.y1, ms, hits, triangle, t }, [triangle.buffer as ArrayBuffer, t.buffer as ArrayBuffer]);
        return;
      }
      case 'frame': {
        const acc = accelerator(m.config);
        const bandCount = Math.ceil(m.height / m.rowsPerTile);
        let hits = 0, bands = 0, ms = 0;
        for (;;) {
          // Work stealing: the next band nobody has taken (the pool sets the counter past the end to cancel).
          const band = Atomics.add(m.next, 0, 1);
          if (band >= bandCount) break;
          const y0 = band * m.rowsPerTile, y1 = Math.min(m.height, y0 + m.rowsPerTile);
          const start = performance.now();
          hits += traceHits(acc, m.camera, m.width, m.height, y0, y1, m.triangle, m.t, y0 * m.width);
          ms += performance.now() - start;
          bands++;
        }
        post({ type: 'frame', ms, hits, bands }, []);
        return;
      }
      case 'lab': {
        const acc = accelerator(m.config);
        reference ??= new ExactReference(sceneMesh());
        const tile = traceTile(acc, reference, sceneMesh(), m);
        post({ type: 'lab', tile }, [tile.shade.buffer as ArrayBuffer, tile.nodes.buffer as ArrayBuffer, tile.triangles.buffer as ArrayBuffer, tile.errors.buffer as ArrayBuffer]);
        return;
      }
    }
  };

  return (message) => {
    try {
      handle(message);
    } catch (error) {
      post({ type: 'error', message: error instanceof Error ? error.message : String(error) }, []);
    }
  };
}

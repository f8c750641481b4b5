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
 * lab's three pictures (`lab`: traceTile). Messages are handled one at a
 * time, in order, so a tile never runs while the scene changes under it.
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
  | ({ type: 'lab'; light: Vec3 } & TileBand);

export type FromTileWorker =
  | { type: 'ready' }
  | { type: 'built'; ms: number; tree: SharedBvhData | null }
  /** `ms`: the worker's own clock around traceHits alone. `triangle`/`t`: the band, when it was not written in place. */
  | { type: 'hits'; y0: number; y1: number; ms: number; hits: number; triangle: Int32Array | null; t: Float64Array | null }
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

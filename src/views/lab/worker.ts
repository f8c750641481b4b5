/**
 * The lab's worker: everything that takes time runs here, so the page stays
 * responsive. One worker measures configurations one after another (so
 * their timings do not compete); a short-lived one parses a dropped file.
 * The pictures are traced by the kit's tile pool (src/views/kit/tile-pool.ts),
 * which gets the scene's mesh from here: made once, in shared memory where
 * the page is cross-origin isolated, so the pool's workers read these bytes.
 */
import type { AABB, TriangleMesh } from '../../core/types';
import { prepareScene, measureConfig, type LabScene } from '../../core/measure/measure';
import { configKey, configLabel, labBuild } from '../../core/measure/configs';
import { canShareMemory, shareMesh, sharedMemory } from '../../core/measure/shared';
import { meshBounds } from '../../core/geometry/mesh';
import { validateMesh } from '../../core/geometry/validate';
import { loadMesh, MeshLoadError } from './loaders';
import { labScene } from './scenes';
import type { FromWorker, SceneInfo, ToWorker } from './protocol';

const scope = self as unknown as { postMessage(m: FromWorker, transfer?: Transferable[]): void; onmessage: ((e: MessageEvent<ToWorker>) => void) | null };

let mesh: TriangleMesh | null = null;
let sceneName = '';
let sceneView: AABB | undefined;
let prepared: LabScene | null = null;
let sceneKey = '';

function post(m: FromWorker, transfer: Transferable[] = []): void {
  scope.postMessage(m, transfer);
}

function info(s: LabScene): SceneInfo {
  return {
    name: s.name, triangles: s.triangles, sceneBytes: s.sceneBytes, bounds: s.bounds, closed: s.closed, camera: s.camera, light: s.light,
    width: s.width, height: s.height, hitFraction: s.hitFraction, primaryRays: s.primary.count, shadowRays: s.shadow.count,
    randomRays: s.random.count, edgeRays: s.edge?.count ?? 0, referenceMs: s.referenceMs, exactTests: s.exactTests, filteredTests: s.filteredTests,
  };
}

async function handle(m: ToWorker): Promise<void> {
  switch (m.type) {
    case 'scene': {
      const entry = m.source.kind === 'bundled' ? labScene(m.source.id) : undefined;
      const next = m.source.kind === 'bundled' ? entry?.make() : m.source.mesh;
      sceneView = entry?.view?.();
      if (!next) throw new Error(`there is no bundled scene "${m.source.kind === 'bundled' ? m.source.id : ''}"`);
      validateMesh(next, 'the scene', false);
      // In shared memory where the page may share: the tile pool's workers then read this very mesh.
      mesh = canShareMemory() ? shareMesh(next, sharedMemory) : next;
      sceneName = m.source.kind === 'bundled' ? m.source.id : m.source.name;
      sceneKey = m.key;
      prepared = null;
      post({ type: 'scene-ready', job: m.job, key: m.key, triangles: next.indices.length / 3, bounds: meshBounds(next) });
      return;
    }
    case 'prepare': {
      if (!mesh) throw new Error('no scene yet');
      prepared = prepareScene(sceneName, mesh, { width: m.width, height: m.height, camera: m.camera ?? undefined, view: sceneView },
        (fraction, phase) => post({ type: 'progress', job: m.job, fraction, phase }));
      post({ type: 'prepared', job: m.job, info: info(prepared) });
      return;
    }
    case 'measure': {
      if (!prepared) throw new Error('the scene is not prepared');
      const c = m.config;
      const row = measureConfig(prepared, { id: configKey(c), label: configLabel(c), structure: c.structure, options: c.options }, labBuild(c.structure), m.settings,
        (fraction, phase) => post({ type: 'progress', job: m.job, fraction, phase }));
      post({ type: 'row', job: m.job, row });
      return;
    }
    case 'mesh': {
      if (!mesh) throw new Error('no scene yet');
      // Not transferred: the worker keeps measuring on it. Shared memory is shared; otherwise this posts a copy.
      post({ type: 'mesh', job: m.job, key: sceneKey, mesh });
      return;
    }
    case 'load': {
      const buffer = await readWithProgress(m.file, (fraction) => post({ type: 'progress', job: m.job, fraction: 0.5 * fraction, phase: 'read' }));
      const loaded = loadMesh(m.name, buffer, m.limits, (fraction, phase) => post({ type: 'progress', job: m.job, fraction: 0.5 + 0.5 * fraction, phase }));
      const { positions, indices } = loaded.mesh;
      post({ type: 'loaded', job: m.job, name: loaded.name, format: loaded.format, mesh: loaded.mesh, triangles: loaded.triangles, vertices: loaded.vertices, notes: loaded.notes },
        [positions.buffer, indices.buffer]);
      return;
    }
  }
}

/** Reads a file chunk by chunk, reporting the share read. */
async function readWithProgress(file: Blob, onProgress: (fraction: number) => void): Promise<ArrayBuffer> {
  const out = new Uint8Array(file.size);
  const reader = file.stream().getReader();
  let offset = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    out.set(value, offset);
    offset += value.length;
    onProgress(file.size > 0 ? offset / file.size : 1);
  }
  return out.buffer;
}

// One message at a time, in order: a tile never runs while the scene changes under it.
let queue = Promise.resolve();
scope.onmessage = (event) => {
  const m = event.data;
  queue = queue.then(() => handle(m)).catch((error: unknown) => {
    const message = error instanceof Error ? error.message : String(error);
    post({ type: 'error', job: m.job, message, ...(error instanceof MeshLoadError ? { messageRu: error.ru } : {}) });
  });
};

/**
 * The messages between the lab page and its workers (worker.ts): plain
 * objects and typed arrays, nothing else, so structured cloning carries them
 * and a test can read them. Every request names a job; every answer repeats
 * it, so answers to a cancelled job are recognised and dropped.
 */
import type { AABB, TriangleMesh } from '../../core/types';
import type { Camera } from '../../core/measure/rays';
import type { LabRow, LabScene, MeasureSettings } from '../../core/measure/measure';
import type { LabConfig } from '../../core/measure/configs';
import type { LoadLimits, MeshFormat, Words } from './loaders';

/** A scene: a bundled one by id (the worker makes it), or the user's mesh itself. */
export type SceneSource = { kind: 'bundled'; id: string } | { kind: 'mesh'; name: string; mesh: TriangleMesh };

/** What the page learns of a prepared scene (the rays and the reference's answers stay in the worker). */
export interface SceneInfo extends Pick<LabScene, 'name' | 'triangles' | 'sceneBytes' | 'bounds' | 'closed' | 'camera' | 'light' | 'width' | 'height' | 'hitFraction'> {
  primaryRays: number;
  shadowRays: number;
  randomRays: number;
  edgeRays: number;
  referenceMs: number;
  exactTests: number;
  filteredTests: number;
}

export type ToWorker =
  | { type: 'scene'; job: number; key: string; source: SceneSource }
  | { type: 'prepare'; job: number; camera: Camera | null; width: number; height: number }
  | { type: 'measure'; job: number; config: LabConfig; settings: MeasureSettings }
  /** The scene's mesh, for the tile pool (shared memory where the page is cross-origin isolated, else a copy). */
  | { type: 'mesh'; job: number }
  | { type: 'load'; job: number; file: Blob; name: string; limits?: LoadLimits };

export type FromWorker =
  | { type: 'scene-ready'; job: number; key: string; triangles: number; bounds: AABB }
  | { type: 'prepared'; job: number; info: SceneInfo }
  | { type: 'progress'; job: number; fraction: number; phase: string }
  | { type: 'row'; job: number; row: LabRow }
  | { type: 'mesh'; job: number; key: string; mesh: TriangleMesh }
  | { type: 'loaded'; job: number; name: string; format: MeshFormat; mesh: TriangleMesh; triangles: number; vertices: number; notes: Words[] }
  /** `messageRu`: the same in Russian, where the worker knows it (a file the loader refused). */
  | { type: 'error'; job: number; message: string; messageRu?: string };

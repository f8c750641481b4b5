/**
 * Measuring one configuration on one scene: the lab's row, the same in the
 * page (in a Web Worker) and in `npm run bench -- lab`.
 *
 * prepareScene() does the per-scene work once: the camera (one from which at
 * least a third of the primary rays hit, unless one is given), the three ray
 * sets, the edge rays of a closed mesh, and the exact reference's answers to
 * all of them. measureConfig() then builds the configuration at least three
 * times (median and spread of the build), times each ray set in whole passes
 * after a warm-up pass, and counts its answers against the reference.
 */
import type { AABB, RayAccelerator, TriangleMesh, Vec3 } from '../types';
import { meshBounds } from '../geometry/mesh';
import { ExactReference } from './reference';
import {
  batchRay, cameraRays, defaultLight, emptyRay, everyKth, fitCamera, randomInsideRays, shadowRays,
  type Camera, type RayBatch,
} from './rays';
import { edgeInfo, edgeRays } from './closed';
import {
  compareNearest, countHoles, nearestHits, occlusionMismatches, referenceNearest, referenceOccluded,
  type NearestAccuracy, type NearestAnswers,
} from './accuracy';
import { mraysOf, timeRuns, timingOf, type Timing } from './stats';

export interface SceneSettings {
  /** The primary image: width x height rays. */
  width: number;
  height: number;
  /** Random rays (default: as many as primary rays). */
  randomCount?: number;
  /** Edge rays on a closed mesh (default 2048). */
  edgeCount?: number;
  /** The camera; default: fitted so that at least a third of the primary rays hit. */
  camera?: Camera;
  /** The box the fitted camera looks at and the light is placed by (default: the scene's; the teapot in a stadium: the teapot's). */
  view?: AABB;
}

export interface LabScene {
  name: string;
  mesh: TriangleMesh;
  triangles: number;
  /** The scene's own arrays: positions and indices. */
  sceneBytes: number;
  bounds: AABB;
  closed: boolean;
  camera: Camera;
  light: Vec3;
  width: number;
  height: number;
  /** The share of primary rays that hit (exactly). */
  hitFraction: number;
  primary: RayBatch;
  shadow: RayBatch;
  random: RayBatch;
  edge: RayBatch | null;
  answers: { primary: NearestAnswers; random: NearestAnswers; shadow: Uint8Array; edge: NearestAnswers | null };
  reference: ExactReference;
  /** How long the reference took (all sets), and how many of its tests needed BigInt. */
  referenceMs: number;
  exactTests: number;
  filteredTests: number;
}

export type Progress = (fraction: number, phase: string) => void;

/** The reference's hit fraction on a small image: for fitting the camera. */
function hitFractionOf(ref: ExactReference, camera: Camera): number {
  const batch = cameraRays(camera, 24, 18);
  const ray = emptyRay();
  let hits = 0;
  for (let i = 0; i < batch.count; i++) if (ref.nearest(batchRay(batch, i, ray))) hits++;
  return hits / batch.count;
}

/** How near t = 1 the first exact hit of an edge ray must be for the ray to reach its aimed point first. */
const AIMED = 1e-6;

/**
 * The edge rays that must hit: those whose first exact hit is the aimed edge
 * or vertex (t = 1, to AIMED). A ray that meets other geometry first tests
 * nothing about the edge, and is dropped (marked as no hit).
 */
function keepAimed(answers: NearestAnswers): void {
  for (let i = 0; i < answers.t.length; i++) {
    if (answers.triangle[i] >= 0 && !(Math.abs(answers.t[i] - 1) <= AIMED)) { answers.triangle[i] = -1; answers.t[i] = NaN; }
  }
}

export function prepareScene(name: string, mesh: TriangleMesh, settings: SceneSettings, onProgress?: Progress): LabScene {
  const started = performance.now();
  const triangles = mesh.indices.length / 3;
  if (triangles === 0) throw new RangeError(`the scene "${name}" has no triangles: there is nothing to measure`);
  const bounds = meshBounds(mesh);
  onProgress?.(0, 'reference');
  const reference = new ExactReference(mesh);
  const camera = settings.camera ?? fitCamera(settings.view ?? bounds, (c) => hitFractionOf(reference, c)).camera;
  const primary = cameraRays(camera, settings.width, settings.height);
  onProgress?.(0.05, 'primary');
  const answersPrimary = referenceNearest(reference, primary, (f) => onProgress?.(0.05 + 0.4 * f, 'primary'));
  // Shadow rays from the exact hit points (the same rays for every configuration).
  const light = defaultLight(settings.view ?? bounds);
  const points: number[] = [];
  for (let i = 0; i < primary.count; i++) {
    const t = answersPrimary.t[i];
    if (!(answersPrimary.triangle[i] >= 0)) continue;
    for (let a = 0; a < 3; a++) points.push(primary.data[6 * i + a] + t * primary.data[6 * i + 3 + a]);
  }
  const shadow = shadowRays(Float64Array.from(points), light);
  onProgress?.(0.45, 'shadow');
  const answersShadow = referenceOccluded(reference, shadow);
  const random = randomInsideRays(bounds, settings.randomCount ?? primary.count);
  onProgress?.(0.6, 'random');
  const answersRandom = referenceNearest(reference, random, (f) => onProgress?.(0.6 + 0.3 * f, 'random'));
  const info = edgeInfo(mesh);
  let edge: RayBatch | null = null, answersEdge: NearestAnswers | null = null;
  if (info.closed) {
    edge = edgeRays(mesh, info, settings.edgeCount ?? 2048, 5, bounds);
    onProgress?.(0.9, 'edges');
    answersEdge = referenceNearest(reference, edge);
    keepAimed(answersEdge);
  }
  onProgress?.(1, 'ready');
  let hits = 0;
  for (let i = 0; i < primary.count; i++) if (answersPrimary.triangle[i] >= 0) hits++;
  return {
    name, mesh, triangles, sceneBytes: mesh.positions.byteLength + mesh.indices.byteLength, bounds, closed: info.closed,
    camera, light, width: settings.width, height: settings.height, hitFraction: hits / primary.count,
    primary, shadow, random, edge,
    answers: { primary: answersPrimary, random: answersRandom, shadow: answersShadow, edge: answersEdge },
    reference, referenceMs: performance.now() - started, exactTests: reference.exact, filteredTests: reference.filtered,
  };
}

/** One ray set's speed: Mrays/s of each timed pass (median, fastest, slowest), on how many rays, and the work a ray. */
export interface RateRow {
  mrays: Timing;
  rays: number;
  /** Every k-th ray was used (1: all), for a configuration too slow for whole passes. */
  stride: number;
  nodesPerRay: number;
  trianglesPerRay: number;
}

export interface LabRow {
  /** The configuration's key (configs.ts) and its label. */
  id: string;
  label: string;
  structure: string;
  options: Record<string, unknown>;
  /** Why it could not be measured (a build over maxBytes, bad options), or null. */
  error: string | null;
  build: Timing | null;
  bytes: number;
  bytesPerTriangle: number;
  /** bytes / the scene's own bytes. */
  memoryRatio: number;
  nodes: number;
  leaves: number;
  depth: number;
  primary: RateRow | null;
  shadow: RateRow | null;
  random: RateRow | null;
  accuracy: {
    primary: NearestAccuracy;
    random: NearestAccuracy;
    shadowRays: number;
    occlusionMismatches: number;
    /** Closed meshes: edge rays that must hit, and the holes among them; null otherwise. */
    holeRays: number | null;
    holes: number | null;
  } | null;
  /** For a tree built on demand: what the current view's primary rays made of it, against the full tree. */
  lazy: { viewNodes: number; fullNodes: number; viewBuildMs: number; fullBuildMs: number } | null;
}

export interface MeasureSettings {
  /** Builds timed (at least 3). */
  buildRuns?: number;
  /** Each ray set is timed in passes for at least this long. */
  minMs?: number;
  /** A configuration whose pass would take longer than this is timed on every k-th ray. */
  maxPassMs?: number;
}

export type BuildFn = (mesh: TriangleMesh, options: Record<string, unknown>) => RayAccelerator;

export interface LabConfigLike {
  id: string;
  label: string;
  structure: string;
  options: Record<string, unknown>;
}

function failed(config: LabConfigLike, error: unknown): LabRow {
  return {
    id: config.id, label: config.label, structure: config.structure, options: config.options,
    error: error instanceof Error ? error.message : String(error),
    build: null, bytes: NaN, bytesPerTriangle: NaN, memoryRatio: NaN, nodes: NaN, leaves: NaN, depth: NaN,
    primary: null, shadow: null, random: null, accuracy: null, lazy: null,
  };
}

/** The answers of every k-th ray. */
function strideAnswers(a: NearestAnswers, k: number): NearestAnswers {
  if (k <= 1) return a;
  const n = Math.ceil(a.triangle.length / k);
  const triangle = new Int32Array(n), t = new Float64Array(n), ties = new Map<number, number[]>();
  for (let i = 0; i < n; i++) {
    triangle[i] = a.triangle[i * k]; t[i] = a.t[i * k];
    const tie = a.ties.get(i * k);
    if (tie) ties.set(i, tie);
  }
  return { triangle, t, ties };
}

function strideOf(acc: RayAccelerator, batch: RayBatch, occluded: boolean, maxPassMs: number): number {
  // A probe of 64 rays (after one untimed ray) estimates the pass.
  const ray = emptyRay();
  const probe = Math.min(64, batch.count);
  if (probe === 0) return 1;
  if (occluded) acc.occluded(batchRay(batch, 0, ray)); else acc.intersect(batchRay(batch, 0, ray));
  const t0 = performance.now();
  for (let i = 0; i < probe; i++) {
    if (occluded) acc.occluded(batchRay(batch, i, ray)); else acc.intersect(batchRay(batch, i, ray));
  }
  const estimate = ((performance.now() - t0) / probe) * batch.count;
  if (estimate <= maxPassMs) return 1;
  return Math.ceil(estimate / maxPassMs) | 1;
}

function rateOf(acc: RayAccelerator, batch: RayBatch, occluded: boolean, minMs: number, stride: number): RateRow {
  const rays = everyKth(batch, stride);
  const ray = emptyRay();
  const hit = { t: 0, triangle: 0, u: 0, v: 0 };
  const pass = (): number => {
    let hits = 0;
    for (let i = 0; i < rays.count; i++) {
      if (occluded ? acc.occluded(batchRay(rays, i, ray)) : acc.intersect(batchRay(rays, i, ray), hit)) hits++;
    }
    return hits;
  };
  const ms = timeRuns(pass, { warmup: 1, runs: 3, minMs, maxRuns: 30 });
  // The work a ray, from one more pass with fresh counters (counts, not time: the same on every machine).
  acc.resetCounters();
  pass();
  const work = acc.counters();
  return {
    mrays: mraysOf(rays.count, ms),
    rays: rays.count, stride,
    nodesPerRay: rays.count ? work.nodesVisited / rays.count : 0,
    trianglesPerRay: rays.count ? work.trianglesTested / rays.count : 0,
  };
}

export function measureConfig(scene: LabScene, config: LabConfigLike, build: BuildFn, settings: MeasureSettings = {}, onProgress?: Progress): LabRow {
  const buildRuns = Math.max(3, settings.buildRuns ?? 3);
  const minMs = settings.minMs ?? 100;
  const maxPassMs = settings.maxPassMs ?? 400;
  let acc: RayAccelerator | null = null;
  const buildMs: number[] = [];
  try {
    for (let i = 0; i < buildRuns; i++) {
      onProgress?.((0.2 * i) / buildRuns, 'build');
      acc = null; // the previous one can go before the next is made
      const t0 = performance.now();
      acc = build(scene.mesh, config.options);
      buildMs.push(performance.now() - t0);
    }
  } catch (error) {
    return failed(config, error);
  }
  const a = acc!;
  // A tree built on demand: what the view's primary rays make of it, against the whole tree.
  let lazy: LabRow['lazy'] = null;
  const fresh = a.stats();
  if (typeof fresh.unbuilt === 'number' && config.options.eager !== true) {
    onProgress?.(0.2, 'view');
    const ray = emptyRay();
    for (let i = 0; i < scene.primary.count; i++) a.intersect(batchRay(scene.primary, i, ray));
    const view = a.stats();
    const fullMs: number[] = [];
    let fullNodes = 0;
    for (let i = 0; i < buildRuns; i++) {
      const t0 = performance.now();
      const full = build(scene.mesh, { ...config.options, eager: true });
      fullMs.push(performance.now() - t0);
      fullNodes = full.stats().nodes;
    }
    lazy = { viewNodes: view.nodes, fullNodes, viewBuildMs: timingOf(buildMs).median + view.expandMs, fullBuildMs: timingOf(fullMs).median };
  }
  onProgress?.(0.25, 'primary');
  const sPrimary = strideOf(a, scene.primary, false, maxPassMs);
  const primary = rateOf(a, scene.primary, false, minMs, sPrimary);
  onProgress?.(0.45, 'shadow');
  const sShadow = strideOf(a, scene.shadow, true, maxPassMs);
  const shadow = rateOf(a, scene.shadow, true, minMs, sShadow);
  onProgress?.(0.6, 'random');
  const sRandom = strideOf(a, scene.random, false, maxPassMs);
  const random = rateOf(a, scene.random, false, minMs, sRandom);
  onProgress?.(0.75, 'accuracy');
  const primaryHits = nearestHits(a, everyKth(scene.primary, sPrimary));
  const randomHits = nearestHits(a, everyKth(scene.random, sRandom));
  const shadowSample = everyKth(scene.shadow, sShadow);
  const shadowAnswers = sShadow > 1 ? Uint8Array.from({ length: shadowSample.count }, (_, i) => scene.answers.shadow[i * sShadow]) : scene.answers.shadow;
  let holes: number | null = null, holeRays: number | null = null;
  if (scene.edge && scene.answers.edge) {
    const sEdge = strideOf(a, scene.edge, false, maxPassMs);
    const counted = countHoles(nearestHits(a, everyKth(scene.edge, sEdge)), strideAnswers(scene.answers.edge, sEdge));
    holes = counted.holes;
    holeRays = counted.mustHit;
  }
  const accuracy = {
    primary: compareNearest(primaryHits.triangle, primaryHits.t, strideAnswers(scene.answers.primary, sPrimary)),
    random: compareNearest(randomHits.triangle, randomHits.t, strideAnswers(scene.answers.random, sRandom)),
    shadowRays: shadowSample.count,
    occlusionMismatches: occlusionMismatches(a, shadowSample, shadowAnswers),
    holeRays, holes,
  };
  const s = a.stats();
  onProgress?.(1, 'done');
  return {
    id: config.id, label: config.label, structure: config.structure, options: config.options, error: null,
    build: timingOf(buildMs), bytes: s.bytes, bytesPerTriangle: s.bytes / scene.triangles, memoryRatio: s.bytes / scene.sceneBytes,
    nodes: s.nodes, leaves: s.leaves, depth: s.maxDepth,
    primary, shadow, random, accuracy, lazy,
  };
}

/** Wrong answers of a row, all kinds together (missed, extra, wrong triangle, occlusion, holes). */
export function wrongAnswers(row: LabRow): number {
  const a = row.accuracy;
  if (!a) return NaN;
  return a.primary.missed + a.primary.extra + a.primary.wrongTriangle + a.random.missed + a.random.extra + a.random.wrongTriangle
    + a.occlusionMismatches + (a.holes ?? 0);
}

/** All rays the accuracy was counted on. */
export function checkedRays(row: LabRow): number {
  const a = row.accuracy;
  if (!a) return 0;
  return a.primary.rays + a.random.rays + a.shadowRays + (a.holeRays ?? 0);
}

/** The largest relative t error over primary and random rays. */
export function maxRelT(row: LabRow): number {
  return row.accuracy ? Math.max(row.accuracy.primary.maxRelT, row.accuracy.random.maxRelT) : NaN;
}

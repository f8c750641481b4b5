/**
 * voxelWalk: the cells a ray crosses, as the public API promises
 * (docs/architecture.md): the cells [i, j, k] of a grid of `resolution` cells
 * over `bounds` that the ray crosses for tMin <= t <= tMax, in ray order, each
 * once, each step to a face neighbour. A point on a cell face belongs to the
 * cell above it (floor), clamped into the grid; a ray that misses the bounds
 * visits nothing. Through an edge or a corner the walk steps one axis at a
 * time, x before y before z (so one of the cells it lists there touches the
 * ray in a single point).
 *
 * It is the float64 Amanatides & Woo walk of dda.ts, the same one the grid
 * traversal runs.
 *
 * The list is bounded before it grows: a ray crosses at most nx + ny + nz - 2
 * cells (each step moves one index one cell in a fixed direction), and the
 * default limit is that number, capped at 2^20 cells (a list of [i, j, k]
 * arrays costs about 80 bytes a cell, so the cap keeps it near 80 MB).
 */
import type { AABB, Ray, Vec3 } from '../types';
import { describe, requireFinite } from '../errors';
import { prepareRay } from '../geometry/ray';
import { resolveOptions, type OptionSchema } from '../options';
import { ddaStart, ddaStep, emptyDdaState } from './dda';
import { checkResolution } from './build';

/** The largest default limit of voxelWalk: 2^20 cells, about 80 MB of [i, j, k] arrays. */
export const VOXEL_WALK_DEFAULT_CAP = 1 << 20;

export const VOXEL_WALK_SCHEMA = {
  maxCells: {
    type: 'integer', min: 1, max: 1 << 26, default: undefined,
    defaultText: 'nx + ny + nz (the most cells a ray crosses), at most 2^20',
    defaultTextRu: 'nx + ny + nz (больше всего ячеек, которые пересекает луч), не более 2^20',
    doc: 'stop with a RangeError past this many cells, before the list fills memory',
    docRu: 'остановиться с RangeError после стольких ячеек, пока список не заполнил память',
  },
} as const satisfies OptionSchema;

export interface VoxelWalkOptions {
  /** Stop with a RangeError past this many cells (default nx + ny + nz, at most 2^20), instead of filling memory. */
  maxCells?: number;
}

export function voxelWalk(bounds: AABB, resolution: Vec3, ray: Ray, options?: VoxelWalkOptions | null): Vec3[] {
  const box = checkBounds('bounds', bounds);
  const res = checkResolution('resolution', resolution);
  const r = prepareRay(ray);
  const given = resolveOptions('voxelWalk', VOXEL_WALK_SCHEMA, options).maxCells as number | undefined;
  const crossable = res[0] + res[1] + res[2];
  const maxCells = given ?? Math.min(crossable, VOXEL_WALK_DEFAULT_CAP);
  const s = emptyDdaState();
  const cells: Vec3[] = [];
  if (!ddaStart(s, box, res, r)) return cells;
  do {
    if (cells.length >= maxCells) throw tooManyCells(maxCells, given !== undefined, res);
    cells.push([s.i, s.j, s.k]);
  } while (ddaStep(s) >= 0);
  return cells;
}

function tooManyCells(maxCells: number, given: boolean, res: Vec3): RangeError {
  const crossable = res[0] + res[1] + res[2];
  const why = given
    ? `options.maxCells = ${maxCells}`
    : maxCells < crossable
      ? `the default limit of ${maxCells} cells (nx + ny + nz = ${crossable}, capped at 2^20 so the list stays near 80 MB)`
      : `nx + ny + nz = ${crossable} cells, the most a ray can cross a ${res.join(' x ')} grid (the bounds or the ray hold a NaN or Infinity)`;
  return new RangeError(`voxelWalk: the walk passes ${why}; give a shorter ray (tMax) or pass a larger options.maxCells (at most 2^26)`);
}

/** Checks a box: finite corners with min < max and a finite extent on every axis (a grid needs cells of positive, finite size). */
export function checkBounds(name: string, bounds: AABB): AABB {
  if (bounds === null || typeof bounds !== 'object' || !Array.isArray(bounds.min) || !Array.isArray(bounds.max)) {
    throw new TypeError(`${name} must be { min: [x, y, z], max: [x, y, z] }`);
  }
  for (let a = 0; a < 3; a++) {
    requireFinite(`${name}.min[${a}]`, bounds.min[a]);
    requireFinite(`${name}.max[${a}]`, bounds.max[a]);
    if (!(bounds.min[a] < bounds.max[a])) {
      throw new RangeError(`${name}: min[${a}] (${describe(bounds.min[a])}) must be less than max[${a}] (${describe(bounds.max[a])})`);
    }
    // Finite corners can still be too far apart: at ±1.6e308, max - min is Infinity and every cell size NaN.
    if (!Number.isFinite(bounds.max[a] - bounds.min[a])) {
      throw new RangeError(
        `${name}: the extent along ${'xyz'[a]}, max[${a}] - min[${a}] = ${describe(bounds.max[a])} - (${describe(bounds.min[a])}), overflows float64; ` +
        'a box must be at most Number.MAX_VALUE (about 1.8e308) wide',
      );
    }
  }
  return bounds;
}

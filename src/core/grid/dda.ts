/**
 * The 3D DDA of Amanatides & Woo 1987, "A fast voxel traversal algorithm for
 * ray tracing": the 3D analogue of Bresenham's line. After a set-up per ray,
 * each step is one comparison of tMax values and one addition:
 *
 *   tMax[a]   the ray parameter t at which the ray crosses the next cell face on axis a
 *   tDelta[a] how far t moves between two faces on axis a (cellSize / |d[a]|)
 *
 * The axis with the smallest tMax is stepped (ties go to x, then y, then z, so
 * the walk moves to a face neighbour even through an edge or a corner), and its
 * tMax grows by tDelta. tMax is accumulated, as in the paper, in float64; see
 * precision.ts for what float32 does to the same loop.
 *
 * Conventions (docs: voxelWalk): a point on a cell face belongs to the cell
 * above it (floor), clamped into the grid; a zero or -0 direction component
 * never steps (tMax = tDelta = Infinity).
 */
import type { AABB, Vec3 } from '../types';
import { slabEntry, type PreparedRay } from '../geometry/ray';

/** This file, for the code panel that shows it. */
export const gridDdaSource = 'src/core/grid/dda.ts';

/** The walk's state: one object a query, reused (no allocation per cell). */
export interface DdaState {
  /** The current cell. */
  i: number; j: number; k: number;
  /** +1, -1, or 0 for a zero direction component. */
  stepX: number; stepY: number; stepZ: number;
  tMaxX: number; tMaxY: number; tMaxZ: number;
  tDeltaX: number; tDeltaY: number; tDeltaZ: number;
  /** The ray parameter at which the walk entered the current cell. */
  tEnter: number;
  /** The ray's tMax: the walk ends at the first cell entered after it. */
  tEnd: number;
  nx: number; ny: number; nz: number;
}

export function emptyDdaState(): DdaState {
  return {
    i: 0, j: 0, k: 0, stepX: 0, stepY: 0, stepZ: 0,
    tMaxX: Infinity, tMaxY: Infinity, tMaxZ: Infinity,
    tDeltaX: Infinity, tDeltaY: Infinity, tDeltaZ: Infinity,
    tEnter: 0, tEnd: Infinity, nx: 1, ny: 1, nz: 1,
  };
}

/**
 * Set-up: clips the ray to the grid box (the shared slab test), finds the
 * first cell by the point lookup, and the first tMax and the tDelta of each axis.
 * Returns false when the ray misses the box in [tMin, tMax].
 */
export function ddaStart(s: DdaState, bounds: AABB, resolution: Vec3, r: PreparedRay): boolean {
  const { min, max } = bounds;
  const tEnter = slabEntry(r, min[0], min[1], min[2], max[0], max[1], max[2], r.tMin, r.tMax); // @step dda-setup
  if (tEnter === Infinity) return false;
  s.nx = resolution[0]; s.ny = resolution[1]; s.nz = resolution[2];
  s.tEnter = tEnter;
  s.tEnd = r.tMax;
  // Axis x.
  let size = (max[0] - min[0]) / s.nx;
  s.i = entryCell(r.ox, r.dx, tEnter, min[0], s.nx / (max[0] - min[0]), s.nx);
  if (r.dx > 0) {
    s.stepX = 1; s.tDeltaX = size / r.dx; s.tMaxX = (min[0] + (s.i + 1) * size - r.ox) / r.dx;
  } else if (r.dx < 0) {
    s.stepX = -1; s.tDeltaX = -size / r.dx; s.tMaxX = (min[0] + s.i * size - r.ox) / r.dx;
  } else {
    s.stepX = 0; s.tDeltaX = Infinity; s.tMaxX = Infinity;
  }
  // Axis y.
  size = (max[1] - min[1]) / s.ny;
  s.j = entryCell(r.oy, r.dy, tEnter, min[1], s.ny / (max[1] - min[1]), s.ny);
  if (r.dy > 0) {
    s.stepY = 1; s.tDeltaY = size / r.dy; s.tMaxY = (min[1] + (s.j + 1) * size - r.oy) / r.dy;
  } else if (r.dy < 0) {
    s.stepY = -1; s.tDeltaY = -size / r.dy; s.tMaxY = (min[1] + s.j * size - r.oy) / r.dy;
  } else {
    s.stepY = 0; s.tDeltaY = Infinity; s.tMaxY = Infinity;
  }
  // Axis z.
  size = (max[2] - min[2]) / s.nz;
  s.k = entryCell(r.oz, r.dz, tEnter, min[2], s.nz / (max[2] - min[2]), s.nz);
  if (r.dz > 0) {
    s.stepZ = 1; s.tDeltaZ = size / r.dz; s.tMaxZ = (min[2] + (s.k + 1) * size - r.oz) / r.dz;
  } else if (r.dz < 0) {
    s.stepZ = -1; s.tDeltaZ = -size / r.dz; s.tMaxZ = (min[2] + s.k * size - r.oz) / r.dz;
  } else {
    s.stepZ = 0; s.tDeltaZ = Infinity; s.tMaxZ = Infinity;
  }
  return true;
}

/** The t at which the ray leaves the current cell: the smallest tMax. */
export function ddaExit(s: DdaState): number {
  return Math.min(s.tMaxX, s.tMaxY, s.tMaxZ);
}

/**
 * One step to the face neighbour with the smallest tMax. Returns the axis
 * stepped (0, 1, 2), or -1 when the walk leaves the grid or passes the ray's
 * tMax, or when no face is ever reached (every tMax Infinity: zero or
 * subnormal direction components, whose tDelta overflows). A face reached
 * exactly at the ray's tMax is crossed only upwards: the point there belongs
 * to the cell above it, so a downward step would list a cell the ray never enters.
 */
export function ddaStep(s: DdaState): number {
  let axis: number;
  if (s.tMaxX <= s.tMaxY && s.tMaxX <= s.tMaxZ) {
    if (s.tMaxX > s.tEnd || (s.tMaxX === s.tEnd && s.stepX < 0) || s.tMaxX === Infinity) return -1;
    s.i += s.stepX;
    if (s.i < 0 || s.i >= s.nx) return -1;
    s.tEnter = s.tMaxX;
    s.tMaxX += s.tDeltaX; // @step dda-step-x
    axis = 0;
  } else if (s.tMaxY <= s.tMaxZ) {
    if (s.tMaxY > s.tEnd || (s.tMaxY === s.tEnd && s.stepY < 0) || s.tMaxY === Infinity) return -1;
    s.j += s.stepY;
    if (s.j < 0 || s.j >= s.ny) return -1;
    s.tEnter = s.tMaxY;
    s.tMaxY += s.tDeltaY; // @step dda-step-y
    axis = 1;
  } else {
    if (s.tMaxZ > s.tEnd || (s.tMaxZ === s.tEnd && s.stepZ < 0) || s.tMaxZ === Infinity) return -1;
    s.k += s.stepZ;
    if (s.k < 0 || s.k >= s.nz) return -1;
    s.tEnter = s.tMaxZ;
    s.tMaxZ += s.tDeltaZ; // @step dda-step-z
    axis = 2;
  }
  return axis;
}

/**
 * The first cell on one axis: the point lookup at the entry point, floored and
 * clamped. On an axis where the ray does not move, the origin itself is used,
 * so a ray along a grid plane stays in the cell above the plane.
 */
function entryCell(o: number, d: number, tEnter: number, min: number, k: number, n: number): number {
  const p = d === 0 ? o : o + tEnter * d;
  const i = Math.floor(k * (p - min));
  return i < 0 ? 0 : i >= n ? n - 1 : i;
}

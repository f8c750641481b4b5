/**
 * Building a regular grid (Fujimoto et al. 1986; the resolution rule of
 * Cleary & Wyvill 1988 and Wald et al. 2006): about `lambda * N` cells for N
 * triangles, split between the axes in proportion to the scene's extent so
 * that cells are close to cubes.
 *
 * Storage is compact, two arrays and nothing per cell but an offset:
 *
 * | array        | type        | length     | meaning                                             |
 * |--------------|-------------|------------|-----------------------------------------------------|
 * | `cellStart`  | Uint32Array | cells + 1  | cell c holds refs[cellStart[c] .. cellStart[c+1])   |
 * | `refs`       | Uint32Array | references | triangle indices, cell after cell                   |
 *
 * Cell c = i + nx * (j + ny * k). Memory is O(cells + references), and
 * `gridBytes` reports exactly those bytes. A triangle goes into every cell
 * its bounding box touches (closed boxes, grown by a few ulps), so a ray that
 * hits it at a point of a cell always finds it in that cell.
 *
 * The build counts every array it allocates in `options.maxBytes` (budget.ts)
 * before allocating it, temporaries included, so a grid too fine for the scene
 * stops with a RangeError instead of filling memory.
 */
import type { AABB, TriangleMesh, Vec3 } from '../types';
import { describe, requireInteger } from '../errors';
import { validateMesh } from '../geometry/validate';
import { meshBounds, triangleBounds } from '../geometry/mesh';
import { resolveOptions } from '../options';
import { Budget } from '../budget';
import { GRID_SCHEMA, MAX_GRID_AXIS } from './schema';

export { MAX_GRID_AXIS } from './schema';

export interface GridOptions {
  /** Cells per triangle: the grid gets about lambda * N cells (default 4). */
  lambda?: number;
  /** Cells along every axis (an integer from 1 to MAX_GRID_AXIS) instead of the lambda rule. */
  resolution?: number;
  /** Cells along x, y, z (integers from 1 to MAX_GRID_AXIS); each one given replaces the rule above on its axis. */
  nx?: number;
  ny?: number;
  nz?: number;
  /** The build throws a RangeError instead of allocating more than this (default 256 MiB). */
  maxBytes?: number;
}

export const GRID_DEFAULTS = { lambda: GRID_SCHEMA.lambda.default, maxBytes: GRID_SCHEMA.maxBytes.default } as const;

/**
 * The largest scene extent (max - min of the vertices, on any axis) a grid
 * takes: 2^1020, about 1.1e307. Past it the bounds, cell sizes and the DDA's
 * t values would overflow float64 (at ±1.6e308, max - min is Infinity). The
 * registry (accelerators.grid) rescales such scenes by a power of two first.
 */
export const MAX_GRID_EXTENT = 2 ** 1020;
/** The smallest non-zero longest extent: below it, cells per unit length (res / size) would overflow. */
export const MIN_GRID_EXTENT = 2 ** -960;

export interface GridData {
  /** The box the grid covers (the mesh bounds, flat axes grown so no cell has zero size). */
  bounds: AABB;
  resolution: Vec3;
  /** Cell size along each axis. */
  cellSize: Vec3;
  /** The lecture's kx, ky, kz: cells per unit length, so i = floor(kx * (p.x - min.x)). */
  k: Vec3;
  cellStart: Uint32Array;
  refs: Uint32Array;
  triangleCount: number;
}

export function buildGrid(mesh: TriangleMesh, options?: GridOptions | Record<string, unknown> | null): GridData {
  const o = resolveOptions('grid', GRID_SCHEMA, options);
  validateMesh(mesh);
  const lambda = o.lambda as number;
  const budget = new Budget('grid', o.maxBytes as number, 'Lower options.lambda (or options.nx, ny, nz)');
  const n = mesh.indices.length / 3;
  const bounds = gridBounds(mesh);
  const r = o.resolution as number | undefined;
  const resolution: Vec3 = r !== undefined ? [r, r, r] : chooseResolution(bounds, n, lambda);
  if (o.nx !== undefined) resolution[0] = o.nx as number;
  if (o.ny !== undefined) resolution[1] = o.ny as number;
  if (o.nz !== undefined) resolution[2] = o.nz as number;
  const [nx, ny, nz] = resolution;
  const cells = nx * ny * nz;
  // The budget is checked before anything large is allocated: first the boxes and the cells alone, ...
  budget.take(48 * n, `the bounding boxes of ${n} triangles (48 bytes each)`);
  budget.take(4 * (cells + 1), `the offsets of ${nx} x ${ny} x ${nz} = ${cells} cells (4 bytes each)`);
  const size = [0, 1, 2].map((a) => bounds.max[a] - bounds.min[a]);
  const cellSize: Vec3 = [size[0] / nx, size[1] / ny, size[2] / nz];
  const k: Vec3 = [nx / size[0], ny / size[1], nz / size[2]];
  const boxes = triangleBounds(mesh);
  const range = new Int32Array(6);

  // Pass 1: count the references of every cell (in cellStart, shifted by one).
  const cellStart = new Uint32Array(cells + 1);
  let references = 0;
  for (let tri = 0; tri < n; tri++) references += cellRange(boxes, tri, bounds, k, resolution, range);
  // ... then the references and the fill cursors (a temporary copy of the offsets).
  budget.take(4 * references, `${references} references of triangles in cells (4 bytes each)`);
  // Offsets are uint32: past 2^32 references they would wrap (only a budget of more than 16 GiB gets here).
  if (references >= 2 ** 32) throw new RangeError(`the grid would hold ${references} references, past the 2^32 its uint32 offsets can count; lower options.lambda`);
  budget.take(4 * cells, `the fill cursors of ${cells} cells (a temporary, 4 bytes each)`);
  for (let tri = 0; tri < n; tri++) {
    cellRange(boxes, tri, bounds, k, resolution, range);
    for (let z = range[2]; z <= range[5]; z++)
      for (let y = range[1]; y <= range[4]; y++)
        for (let x = range[0]; x <= range[3]; x++) cellStart[x + nx * (y + ny * z) + 1]++;
  }
  // Prefix sums turn counts into offsets.
  for (let c = 0; c < cells; c++) cellStart[c + 1] += cellStart[c];

  // Pass 2: fill, with a cursor per cell that starts at the cell's offset.
  const refs = new Uint32Array(references);
  const cursor = cellStart.slice(0, cells);
  for (let tri = 0; tri < n; tri++) {
    cellRange(boxes, tri, bounds, k, resolution, range);
    for (let z = range[2]; z <= range[5]; z++)
      for (let y = range[1]; y <= range[4]; y++)
        for (let x = range[0]; x <= range[3]; x++) refs[cursor[x + nx * (y + ny * z)]++] = tri;
  }
  return { bounds, resolution, cellSize, k, cellStart, refs, triangleCount: n };
}

/** Real bytes of the grid's arrays: the offsets and the reference list. */
export function gridBytes(grid: GridData): number {
  return grid.cellStart.byteLength + grid.refs.byteLength;
}

/** The lecture's point lookup: i = kx * (p.x - min.x), floored and clamped into the grid. */
export function cellOf(grid: Pick<GridData, 'bounds' | 'k' | 'resolution'>, p: Vec3): Vec3 {
  return [0, 1, 2].map((a) => clampCell(Math.floor(grid.k[a] * (p[a] - grid.bounds.min[a])), grid.resolution[a])) as Vec3;
}

/** Checks a resolution: three integers from 1 to MAX_GRID_AXIS. */
export function checkResolution(name: string, resolution: unknown): Vec3 {
  if (!Array.isArray(resolution) || resolution.length !== 3) throw new TypeError(`${name} must be an array [nx, ny, nz]`);
  for (let a = 0; a < 3; a++) requireInteger(`${name}[${a}]`, resolution[a], 1, MAX_GRID_AXIS);
  return [resolution[0], resolution[1], resolution[2]];
}

/**
 * About lambda * N cells, per axis proportional to the extent:
 * n_a = size_a * cbrt(lambda * N / V). Flat axes get one cell, and then the
 * rule is applied to the remaining area (or length).
 */
export function chooseResolution(bounds: AABB, triangles: number, lambda: number): Vec3 {
  const size = [0, 1, 2].map((a) => bounds.max[a] - bounds.min[a]);
  const wanted = Math.max(1, lambda * triangles);
  const res: Vec3 = [1, 1, 1];
  // An axis that would get less than one cell is flat: it keeps one cell, and the
  // cells are spread over the other axes (an area, or a length). At most three rounds.
  let live = [0, 1, 2].filter((a) => size[a] > 0);
  for (let round = 0; round < 3 && live.length; round++) {
    const measure = live.reduce((m, a) => m * size[a], 1);
    const perUnit = Math.pow(wanted / measure, 1 / live.length);
    const thin = live.filter((a) => size[a] * perUnit < 1);
    if (thin.length === 0) {
      for (const a of live) res[a] = Math.min(MAX_GRID_AXIS, Math.max(1, Math.round(size[a] * perUnit)));
      break;
    }
    live = live.filter((a) => !thin.includes(a));
  }
  return res;
}

/**
 * The mesh bounds, with every axis grown to a positive size (a flat or empty
 * scene still gets a real box). A scene whose extent passes MAX_GRID_EXTENT is
 * refused here, before a NaN or Infinity can reach a cell size or a walk.
 */
export function gridBounds(mesh: TriangleMesh): AABB {
  const b = meshBounds(mesh);
  if (!(b.min[0] <= b.max[0])) return { min: [0, 0, 0], max: [1, 1, 1] };
  requireExtent('grid', b);
  const longest = Math.max(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]);
  const pad = longest > 0 ? longest * 1e-6 : Math.max(1e-6, Math.abs(b.min[0]) * 1e-6, Math.abs(b.min[1]) * 1e-6, Math.abs(b.min[2]) * 1e-6);
  const min = b.min.slice() as Vec3, max = b.max.slice() as Vec3;
  for (let a = 0; a < 3; a++) {
    if (max[a] - min[a] <= longest * 1e-6) { min[a] -= pad; max[a] += pad; }
  }
  return { min, max };
}

/**
 * Refuses a scene outside the range where a grid's (or an octree's) numbers
 * stay finite: an extent on some axis that is not finite or passes 2^1020,
 * coordinates past 2^1021 (the grown box would overflow), or a longest extent
 * below 2^-960 that is not zero (cells per unit length would overflow). The
 * message names the axis, the extent and the supported range.
 */
export function requireExtent(structure: string, b: AABB): void {
  const range = `the ${structure} takes extents from 2^-960 (about 1e-289) to 2^1020 (about 1.1e307) and coordinates within ±2^1021, ` +
    `where its bounds, cell sizes and t values stay finite; build it through accelerators.${structure}(mesh), which rescales the scene by a power of two`;
  let longest = 0;
  for (let a = 0; a < 3; a++) {
    const extent = b.max[a] - b.min[a];
    if (!(extent <= MAX_GRID_EXTENT) || !(Math.abs(b.min[a]) <= 2 * MAX_GRID_EXTENT) || !(Math.abs(b.max[a]) <= 2 * MAX_GRID_EXTENT)) {
      throw new RangeError(`the scene's extent along ${'xyz'[a]} is ${describe(extent)} (from ${describe(b.min[a])} to ${describe(b.max[a])}): ${range}`);
    }
    longest = Math.max(longest, extent);
  }
  if (longest > 0 && longest < MIN_GRID_EXTENT) {
    throw new RangeError(`the scene's longest extent is ${describe(longest)}: ${range}`);
  }
}

function clampCell(i: number, n: number): number {
  return i < 0 ? 0 : i >= n ? n - 1 : i;
}

/**
 * Writes the inclusive cell range [lo, hi] of triangle `tri`'s box into `out`
 * (loX, loY, loZ, hiX, hiY, hiZ) and returns the number of cells. The box is
 * grown by 1e-9 of a cell so that rounding in the point lookup can only add
 * a neighbour, never lose the cell a hit lies in.
 */
function cellRange(boxes: Float64Array, tri: number, bounds: AABB, k: Vec3, res: Vec3, out: Int32Array): number {
  let count = 1;
  for (let a = 0; a < 3; a++) {
    const lo = k[a] * (boxes[6 * tri + a] - bounds.min[a]);
    const hi = k[a] * (boxes[6 * tri + 3 + a] - bounds.min[a]);
    out[a] = clampCell(Math.floor(lo - 1e-9 * (1 + Math.abs(lo))), res[a]);
    out[3 + a] = clampCell(Math.floor(hi + 1e-9 * (1 + Math.abs(hi))), res[a]);
    count *= out[3 + a] - out[a] + 1;
  }
  return count;
}

/**
 * Ray traversal of a regular grid: walk the cells in ray order with the
 * Amanatides & Woo DDA (dda.ts) and test the triangles of each cell.
 *
 * Two details make it correct and fast:
 * - A triangle spanning several cells can be hit outside the cell being
 *   tested, so a hit ends the walk only once the walk has passed it: when
 *   the nearest hit so far lies before the current cell's exit (tMin of the
 *   next cell). Until then the next cells are tested too.
 * - Mailboxing (Amanatides & Woo 1987, section 4; Arnaldi et al. 1987): every
 *   triangle remembers the id of the last ray tested against it, so a triangle
 *   in many cells is tested once a ray. Its result is already in `best`.
 *
 * The walk is bounded: every step moves one index one cell in a fixed
 * direction, so a ray crosses at most nx + ny + nz - 2 cells. A walk past
 * nx + ny + nz cells can only come from a NaN or Infinity in the grid's
 * numbers, and it stops with a RangeError instead of spinning forever.
 */
import type { Hit, QueryCounters, Ray, TriangleMesh, Vec3 } from '../types';
import type { Tracer } from '../trace';
import { emptyPreparedRay, prepareRay, type PreparedRay } from '../geometry/ray';
import { emptyTriangleHit, intersectTriangle, type TriangleHit, type TriangleTest } from '../geometry/triangle';
import { ddaExit, ddaStart, ddaStep, emptyDdaState, type DdaState } from './dda';
import type { GridData } from './build';

export const GRID_TRAVERSE_STEPS = ['miss-grid', 'enter-grid', 'visit-cell', 'mailbox-skip', 'test-triangle', 'hit-found', 'stop', 'step', 'leave-grid'] as const;
export const gridTraverseSource = 'src/core/grid/traverse.ts';

export type GridTraversalEvent =
  | { step: 'miss-grid' }
  | { step: 'enter-grid'; tEnter: number; cell: Vec3; tMax: Vec3; tDelta: Vec3 }
  | { step: 'visit-cell'; cell: Vec3; tEnter: number; tExit: number; tMax: Vec3; tDelta: Vec3; triangles: number[] }
  | { step: 'mailbox-skip'; cell: Vec3; triangle: number }
  | { step: 'test-triangle'; cell: Vec3; triangle: number; hit: boolean; t: number }
  | { step: 'hit-found'; cell: Vec3; triangle: number; t: number }
  | { step: 'stop'; cell: Vec3; t: number; tExit: number; triangle: number }
  | { step: 'step'; axis: number; from: Vec3; cell: Vec3; tMax: Vec3; tDelta: Vec3 }
  | { step: 'leave-grid'; cell: Vec3 };

/** Scratch reused by every query of one grid: no allocation per ray or per cell. */
export interface GridQuery {
  ray: PreparedRay;
  /** The ray/triangle test (options.triangleTest). */
  test: TriangleTest;
  dda: DdaState;
  hit: TriangleHit;
  /** mailbox[tri] = id of the last ray tested against triangle tri. */
  mailbox: Uint32Array;
  rayId: number;
  /**
   * The work of every query (types.ts): nodesVisited = cells stepped into,
   * boxesTested = one a ray (the grid's box, the only box a grid tests),
   * trianglesTested = ray/triangle tests run (mailbox skips not counted).
   */
  counters: QueryCounters;
}

export function createGridQuery(grid: GridData, test: TriangleTest = intersectTriangle): GridQuery {
  return {
    test, ray: emptyPreparedRay(), dda: emptyDdaState(), hit: emptyTriangleHit(),
    mailbox: new Uint32Array(grid.triangleCount), rayId: 0,
    counters: { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 },
  };
}

/**
 * The nearest hit in [tMin, tMax] (anyHit: the first one found), or null.
 * Ties at equal t go to the lower triangle index, as in brute force. With
 * `out`, the hit is written into it and returned (no allocation a ray).
 */
export function traverseGrid(
  grid: GridData,
  mesh: TriangleMesh,
  ray: Ray,
  query: GridQuery,
  anyHit = false,
  trace?: Tracer<GridTraversalEvent>,
  out?: Hit,
): Hit | null {
  const r = prepareRay(ray, query.ray);
  const s = query.dda;
  const work = query.counters;
  work.boxesTested++;
  if (!ddaStart(s, grid.bounds, grid.resolution, r)) {
    trace?.({ step: 'miss-grid' }); // @step miss-grid
    return null;
  }
  trace?.({ step: 'enter-grid', tEnter: s.tEnter, cell: [s.i, s.j, s.k], tMax: tMaxOf(s), tDelta: tDeltaOf(s) }); // @step enter-grid
  // A new ray id; on wrap-around the mailboxes are cleared so an old id cannot match.
  query.rayId = (query.rayId + 1) >>> 0;
  if (query.rayId === 0) { query.mailbox.fill(0); query.rayId = 1; }
  const { mailbox, rayId, hit } = query;
  const { positions, indices } = mesh;
  const { cellStart, refs } = grid;
  const nx = s.nx, nxy = s.nx * s.ny;
  let bestT = r.tMax, bestTri = -1, bestU = 0, bestV = 0;
  // The most cells a ray can cross; written so that a NaN resolution fails the test at once.
  let cellsLeft = s.nx + s.ny + s.nz;
  while (true) {
    if (!(cellsLeft-- > 0)) throw walkOverrun(s);
    const cell = s.i + nx * s.j + nxy * s.k;
    const start = cellStart[cell], end = cellStart[cell + 1];
    const tExit = ddaExit(s);
    work.nodesVisited++;
    trace?.({ step: 'visit-cell', cell: [s.i, s.j, s.k], tEnter: s.tEnter, tExit, tMax: tMaxOf(s), tDelta: tDeltaOf(s), triangles: Array.from(refs.subarray(start, end)) }); // @step visit-cell
    for (let ref = start; ref < end; ref++) {
      const tri = refs[ref];
      if (mailbox[tri] === rayId) {
        trace?.({ step: 'mailbox-skip', cell: [s.i, s.j, s.k], triangle: tri }); // @step mailbox-skip
        continue;
      }
      mailbox[tri] = rayId;
      work.trianglesTested++;
      const found = query.test(r, positions, indices, tri, r.tMin, bestT, hit);
      trace?.({ step: 'test-triangle', cell: [s.i, s.j, s.k], triangle: tri, hit: found, t: found ? hit.t : Infinity }); // @step test-triangle
      if (found && (hit.t < bestT || bestTri < 0 || tri < bestTri)) {
        bestT = hit.t; bestTri = tri; bestU = hit.u; bestV = hit.v;
        trace?.({ step: 'hit-found', cell: [s.i, s.j, s.k], triangle: tri, t: hit.t }); // @step hit-found
        if (anyHit) break;
      }
    }
    // The nearest hit lies before the next cell begins: nothing later can be nearer.
    if (bestTri >= 0 && (anyHit || bestT < tExit)) {
      trace?.({ step: 'stop', cell: [s.i, s.j, s.k], t: bestT, tExit, triangle: bestTri }); // @step stop
      break;
    }
    const from: Vec3 | null = trace ? [s.i, s.j, s.k] : null;
    const axis = ddaStep(s);
    if (axis < 0) {
      trace?.({ step: 'leave-grid', cell: from as Vec3 }); // @step leave-grid
      break;
    }
    trace?.({ step: 'step', axis, from: from as Vec3, cell: [s.i, s.j, s.k], tMax: tMaxOf(s), tDelta: tDeltaOf(s) }); // @step step
  }
  if (bestTri < 0) return null;
  const result = out ?? { t: 0, triangle: 0, u: 0, v: 0 };
  result.t = bestT; result.triangle = bestTri; result.u = bestU; result.v = bestV;
  return result;
}

/** The error of a walk that passed the most cells a ray can cross: the grid's numbers or the ray hold a NaN or Infinity. */
function walkOverrun(s: DdaState): RangeError {
  return new RangeError(
    `the grid walk passed nx + ny + nz = ${s.nx + s.ny + s.nz} cells (${s.nx} x ${s.ny} x ${s.nz}), more than a ray can cross: ` +
    'the grid\'s bounds or resolution hold a NaN or Infinity (a scene outside the range the grid takes)',
  );
}

function tMaxOf(s: DdaState): Vec3 {
  return [s.tMaxX, s.tMaxY, s.tMaxZ];
}

function tDeltaOf(s: DdaState): Vec3 {
  return [s.tDeltaX, s.tDeltaY, s.tDeltaZ];
}

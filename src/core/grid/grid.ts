/**
 * The regular grid as a ray accelerator (registered as `accelerators.grid`):
 * build once (build.ts), then answer rays with the DDA walk (traverse.ts).
 */
import type { Hit, QueryCounters, Ray, RayAccelerator, StructureStats, TriangleMesh, Vec3 } from '../types';
import type { Tracer } from '../trace';
import { buildGrid, cellOf, gridBytes, type GridData, type GridOptions } from './build';
import { createGridQuery, traverseGrid, type GridQuery, type GridTraversalEvent } from './traverse';
import { triangleTestOf } from '../geometry/triangle';

export class UniformGrid implements RayAccelerator {
  readonly data: GridData;
  readonly mesh: TriangleMesh;
  /** Milliseconds the build took (for the panels; tests compare counters, never this). */
  readonly buildMs: number;
  private readonly query: GridQuery;

  /** Options are checked against GRID_SCHEMA (schema.ts): unknown keys, wrong types and values out of range throw. */
  constructor(mesh: TriangleMesh, options?: GridOptions | Record<string, unknown> | null) {
    const started = performance.now();
    this.data = buildGrid(mesh, options);
    this.buildMs = performance.now() - started;
    this.mesh = mesh;
    this.query = createGridQuery(this.data, triangleTestOf((options as { triangleTest?: unknown } | null | undefined)?.triangleTest));
  }

  /** The nearest hit; with `out`, written into it (no allocation a ray) and returned. */
  intersect(ray: Ray, out?: Hit): Hit | null {
    return traverseGrid(this.data, this.mesh, ray, this.query, false, undefined, out);
  }

  occluded(ray: Ray): boolean {
    return traverseGrid(this.data, this.mesh, ray, this.query, true, undefined, this.shadowHit) !== null;
  }

  /** The nearest hit (anyHit: the first found) with every step of the walk reported to `trace`: for the lab. */
  intersectTraced(ray: Ray, trace: Tracer<GridTraversalEvent>, anyHit = false): Hit | null {
    return traverseGrid(this.data, this.mesh, ray, this.query, anyHit, trace);
  }

  /** Scratch for occluded(): a shadow ray needs only whether, not where. */
  private readonly shadowHit: Hit = { t: 0, triangle: -1, u: 0, v: 0 };

  /** The cell [i, j, k] holding point p (clamped into the grid). */
  cellOf(p: Vec3): Vec3 {
    return cellOf(this.data, p);
  }

  /** Triangle indices stored in cell [i, j, k]. */
  cellTriangles(i: number, j: number, k: number): Uint32Array {
    const [nx, ny] = this.data.resolution;
    const c = i + nx * (j + ny * k);
    return this.data.refs.subarray(this.data.cellStart[c], this.data.cellStart[c + 1]);
  }

  /** Since the build or resetCounters(): cells stepped into, one box a ray (the grid's), triangles tested (mailbox skips not counted). */
  counters(): QueryCounters {
    return { ...this.query.counters };
  }

  resetCounters(): void {
    const c = this.query.counters;
    c.nodesVisited = 0; c.boxesTested = 0; c.trianglesTested = 0;
  }

  stats(): StructureStats {
    const { cellStart, refs, resolution, triangleCount } = this.data;
    const cells = resolution[0] * resolution[1] * resolution[2];
    let emptyCells = 0, maxPerCell = 0;
    for (let c = 0; c < cells; c++) {
      const count = cellStart[c + 1] - cellStart[c];
      if (count === 0) emptyCells++;
      if (count > maxPerCell) maxPerCell = count;
    }
    return {
      bytes: gridBytes(this.data),
      nodes: cells,
      leaves: cells,
      maxDepth: 0,
      emptyCells,
      references: refs.length,
      referencesPerTriangle: triangleCount ? refs.length / triangleCount : 0,
      maxTrianglesPerCell: maxPerCell,
      nx: resolution[0], ny: resolution[1], nz: resolution[2],
      // Mailboxes (4 bytes a triangle) are query scratch, reported apart from the structure.
      mailboxBytes: this.query.mailbox.byteLength,
    };
  }
}

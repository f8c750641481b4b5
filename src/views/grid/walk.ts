/**
 * What the grid DDA widget shows of a recorded walk at a position of its
 * timeline, folded from the core's events (bookkeeping only, no algorithm):
 * the cells walked, the current one, tMax and tDelta, the triangles tested and
 * skipped by the mailbox in this cell, the counts so far and the best hit.
 */
import type { GridTraversalEvent } from '../../core/grid';
import type { Vec3 } from '../../core/types';

export const AXES = ['x', 'y', 'z'];

export interface GridWalk {
  /** The event at this position, null before the first. */
  event: GridTraversalEvent | null;
  cells: Vec3[];
  current: Vec3 | null;
  tEnter: number;
  tExit: number;
  tMax: Vec3 | null;
  tDelta: Vec3 | null;
  tested: number[];
  skipped: number[];
  skipsSoFar: number;
  testsSoFar: number;
  best: { t: number; triangle: number } | null;
  stepAxis: number;
}

export function gridWalk(events: readonly GridTraversalEvent[], index: number): GridWalk {
  const s: GridWalk = {
    event: index > 0 ? events[index - 1] : null, cells: [], current: null, tEnter: NaN, tExit: NaN, tMax: null, tDelta: null,
    tested: [], skipped: [], skipsSoFar: 0, testsSoFar: 0, best: null, stepAxis: -1,
  };
  for (const e of events.slice(0, index)) {
    switch (e.step) {
      case 'enter-grid': s.current = e.cell; s.tEnter = e.tEnter; s.tMax = e.tMax; s.tDelta = e.tDelta; break;
      case 'visit-cell':
        s.cells.push(e.cell); s.current = e.cell; s.tEnter = e.tEnter; s.tExit = e.tExit; s.tMax = e.tMax; s.tDelta = e.tDelta;
        s.tested = []; s.skipped = []; s.stepAxis = -1;
        break;
      case 'mailbox-skip': s.skipped.push(e.triangle); s.skipsSoFar++; break;
      case 'test-triangle': s.tested.push(e.triangle); s.testsSoFar++; break;
      case 'hit-found': s.best = { t: e.t, triangle: e.triangle }; break;
      case 'step': s.current = e.cell; s.tMax = e.tMax; s.tDelta = e.tDelta; s.stepAxis = e.axis; break;
      default: break;
    }
  }
  return s;
}

/**
 * What the octree traversal widget shows of a recorded walk at a position of
 * its timeline, folded from the core's events (bookkeeping only): the
 * mirroring bits, the current node and its parameters t0, t1 and tm, the path
 * of nested nodes down to it, the leaves entered, the exit-table entry of this
 * step and the hit. One fold serves the octree (3D) and the quadtree (2D).
 */
import type { OctreeTraversalEvent, QuadtreeTraversalEvent } from '../../core/octree';

export type OctreeAnyEvent = OctreeTraversalEvent | QuadtreeTraversalEvent;

export interface OctreeWalk {
  /** The event at this position, null before the first. */
  event: OctreeAnyEvent | null;
  a: number;
  node: number;
  depth: number;
  t0: number[] | null;
  t1: number[] | null;
  tm: Map<number, number[]>;
  path: number[];
  leaves: number[];
  entered: number[];
  row: number;
  column: number;
  next: number;
  hit: { t: number; id: number } | null;
  /** For enter-child: the parent node and the child's entry parameter max(t0). */
  parent: number;
  childEntry: number;
}

export function octreeWalk(events: readonly OctreeAnyEvent[], index: number): OctreeWalk {
  const f: OctreeWalk = {
    event: index > 0 ? events[index - 1] : null, a: 0, node: -1, depth: 0, t0: null, t1: null, tm: new Map(), path: [],
    leaves: [], entered: [], row: -1, column: -1, next: -1, hit: null, parent: -1, childEntry: NaN,
  };
  const parentOf = new Map<number, number>();
  for (const e of events.slice(0, index)) {
    f.row = -1; f.column = -1; f.next = -1; f.parent = -1; f.childEntry = NaN;
    switch (e.step) {
      case 'mirror': f.a = e.a; break;
      case 'enter-node':
        f.node = e.node; f.depth = e.depth; f.t0 = e.t0; f.t1 = e.t1;
        f.entered.push(e.node);
        if (e.leaf) f.leaves.push(e.node);
        break;
      case 'first-node': f.tm.set(e.node, e.tm); f.node = e.node; break;
      case 'exit-table': f.row = e.row; f.column = e.column; f.next = e.next; f.node = e.node; break;
      case 'enter-child':
        f.parent = e.node; f.childEntry = Math.max(...e.t0); parentOf.set(e.childNode, e.node);
        f.node = e.childNode; f.t0 = e.t0; f.t1 = e.t1;
        break;
      case 'exit-node': f.node = e.node; break;
      case 'hit': f.hit = { t: e.t, id: 'segment' in e ? e.segment : e.triangle }; break;
      default: break;
    }
  }
  // The path from the root to the current node, for the nested cubes.
  for (let n = f.node; n >= 0; n = parentOf.get(n) ?? -1) {
    f.path.unshift(n);
    if (n === 0) break;
  }
  return f;
}

/**
 * What the BIH traversal widget shows of a recorded walk at a position of its
 * timeline: the event there, the last visit, the interval stack, the best hit
 * and the current interval. A read of the core's events only (bookkeeping, no
 * algorithm), and the node names: paths of L and R from the root.
 */
import type { BihStackEntry, BihTraverseEvent, BihTree } from '../../core/bih';
import type { AABB } from '../../core/types';

/** The tree's bounds as a box. */
export function bihBounds(tree: BihTree): AABB {
  const b = tree.bounds;
  return { min: [b[0], b[1], b[2]], max: [b[3], b[4], b[5]] };
}

export type BihVisit = Extract<BihTraverseEvent, { step: 'visit' }>;

export interface BihWalk {
  /** The event at this position, null before the first. */
  event: BihTraverseEvent | null;
  visit: BihVisit | null;
  stack: BihStackEntry[];
  hit: { item: number; t: number } | null;
  interval: [number, number] | null;
  /** Nodes visited or tested so far. */
  visited: Set<number>;
}

export function bihWalk(events: readonly BihTraverseEvent[], index: number): BihWalk {
  const w: BihWalk = { event: index > 0 ? events[index - 1] : null, visit: null, stack: [], hit: null, interval: null, visited: new Set() };
  for (const e of events.slice(0, index)) {
    if (e.step === 'visit') { w.visit = e; w.stack = e.stack; w.interval = [e.tNear, e.tFar]; }
    else if (e.step === 'push' || e.step === 'pop') w.stack = e.stack;
    else if (e.step === 'hit') w.hit = { item: e.item, t: e.t };
    if (e.step === 'leaf-test' || (e.step === 'pop' && !e.skipped)) w.interval = [e.tNear, e.tFar];
    if (e.step === 'visit' || e.step === 'leaf-test') w.visited.add(e.node);
  }
  return w;
}

/** Paths (L / R from the root) and parents of every node, read from the tree's child offsets. */
export function decodeBih(tree: BihTree): { parent: Int32Array; path: string[] } {
  const parent = new Int32Array(tree.nodeCount).fill(-1), path: string[] = new Array(tree.nodeCount).fill('');
  for (let n = 0; n < tree.nodeCount; n++) {
    if (tree.isLeaf(n)) continue;
    const l = tree.leftChild(n);
    parent[l] = parent[l + 1] = n;
    path[l] = path[n] + 'L';
    path[l + 1] = path[n] + 'R';
  }
  return { parent, path };
}

/** Numbers on the panels: four decimals, infinities spelled by String(). */
export function fmt4(x: number): string {
  return Number.isFinite(x) ? x.toFixed(4) : String(x);
}

/** Numbers in the captions: three decimals. */
export function fmt3(x: number): string {
  return Number.isFinite(x) ? x.toFixed(3) : String(x);
}

/**
 * Looking a key up in the search tree, on any layout of it: at an inner node
 * compare with the separator (smaller goes left), at the leaf compare with
 * its key. One node read a level: the path from the root to a leaf is all a
 * search touches, which is why the order of the levels in memory matters.
 */
import type { Tracer } from '../trace';
import { nodeAtAddress, type TreeLayout } from './layout';
import type { MemoryProbe } from './cache';
import { requireKind } from './check';

const INDEX_MASK = (1 << 29) - 1;

export const LAYOUT_BST_STEPS = ['compare', 'leaf'] as const;
export const layoutBstSource = 'src/core/layout/searchBst.ts';

export interface LayoutBstEvent {
  step: (typeof LAYOUT_BST_STEPS)[number];
  node: number;
  address: number;
  key: number;
  /** 'compare': which way the query goes; 'leaf': whether the leaf holds the query. */
  goesLeft: boolean;
  found: boolean;
}

/** The search tree's descent on a layout: the key's index in the tree's sorted keys, or -1. */
export function searchLayout(layout: TreeLayout, query: number, probe?: MemoryProbe, trace?: Tracer<LayoutBstEvent>): number {
  requireKind(layout, 'bst', 'searchLayout');
  const mem = layout.memory, bytes = layout.payloadBytes;
  let a = mem.root;
  for (;;) {
    probe?.touch(a, bytes);
    const key = mem.int(a, 0);
    if (mem.isLeaf(a)) {
      const found = key === query;
      trace?.({ step: 'leaf', node: nodeAtAddress(layout, a), address: a, key, goesLeft: false, found }); // @step leaf
      return found ? (mem.word(a) >>> 2) & INDEX_MASK : -1;
    }
    const goesLeft = query < key;
    trace?.({ step: 'compare', node: nodeAtAddress(layout, a), address: a, key, goesLeft, found: false }); // @step compare
    a = goesLeft ? mem.left(a) : mem.right(a);
  }
}

import { describe, expect, it } from 'vitest';
import {
  SearchTree, buildLayout, nodeAtAddress, nodeSize, searchLayout, LAYOUT_NAMES, type LayoutName, type TreeLayout,
} from '../../../src/core/layout';
import { BVH } from '../../../src/core/bvh';
import { KdTreeAccelerator } from '../../../src/core/kdtree';
import { randomSoup } from '../../../src/core/scenes/soup';
import { record } from '../../../src/core/trace';

const range = (n: number, from = 0) => Array.from({ length: n }, (_, i) => from + i);

describe('the search tree', () => {
  it('is built balanced by the median and numbered in pre-order', () => {
    const t = new SearchTree([7, 1, 5, 3]);
    // Root: separator 5 (keys 1, 3 left; 5, 7 right). Pre-order: 0 root, 1 its left, 2-3 leaves 1 and 3, 4 right, 5-6 leaves 5 and 7.
    expect([...t.left]).toEqual([1, 2, -1, -1, 5, -1, -1]);
    expect([...t.right]).toEqual([4, 3, -1, -1, 6, -1, -1]);
    expect([...t.key]).toEqual([5, 3, 1, 3, 7, 5, 7]);
    expect([1, 3, 5, 7, 0, 4, 8].map((k) => t.find(k))).toEqual([0, 1, 2, 3, -1, -1, -1]);
  });

  it('refuses no keys, repeated keys and keys that are not 32-bit integers', () => {
    expect(() => new SearchTree([])).toThrow(/at least one key/);
    expect(() => new SearchTree([1, 2, 2])).toThrow(/distinct, got 2 twice/);
    expect(() => new SearchTree([1, 2.5])).toThrow(/keys\[1\] must be a 32-bit integer, got 2.5/);
    expect(() => new SearchTree(5 as never)).toThrow(TypeError);
  });
});

describe('node formats: bytes a node, by tree and layout', () => {
  it('kd and the search tree: 8 bytes with one index, 12 with two, 24 in a 32-byte heap chunk with pointers', () => {
    for (const kind of ['kd', 'bst'] as const) {
      expect(nodeSize(kind, 'left-index')).toEqual({ nodeBytes: 8, payloadBytes: 8 });
      expect(nodeSize(kind, 'right-index')).toEqual({ nodeBytes: 8, payloadBytes: 8 });
      expect(nodeSize(kind, 'two-indices')).toEqual({ nodeBytes: 12, payloadBytes: 12 });
      // 4 + 4 + two 8-byte pointers = 24, plus the allocator's 8-byte header = 32, a multiple of 16.
      expect(nodeSize(kind, 'pointers')).toEqual({ nodeBytes: 32, payloadBytes: 24 });
    }
  });

  it('BVH: 32 bytes with one index or two (the second index takes the padding word), 48 in a 64-byte chunk with pointers', () => {
    expect(nodeSize('bvh', 'left-index')).toEqual({ nodeBytes: 32, payloadBytes: 32 });
    expect(nodeSize('bvh', 'two-indices')).toEqual({ nodeBytes: 32, payloadBytes: 32 });
    // 24 bytes of bounds + word + padding + two pointers = 48; + 8 header = 56, rounded up to 64.
    expect(nodeSize('bvh', 'pointers')).toEqual({ nodeBytes: 64, payloadBytes: 48 });
  });

  it('bytes of each layout of a 63-node search tree', () => {
    const t = new SearchTree(range(32));
    const bytes = Object.fromEntries(LAYOUT_NAMES.map((n) => [n, buildLayout(t, n).bytes]));
    expect(bytes).toEqual({
      pointer: 63 * 32, 'two-index': 63 * 12, 'depth-first': 63 * 8,
      // The pair layouts leave one slot empty after the root.
      sibling: 64 * 8, 'breadth-first': 64 * 8, veb: 64 * 8,
      // Treelets of four 16-byte pairs (one 64-byte line): 1 for the top, then 4 under it, ... 9 lines in all.
      treelet: 9 * 64,
    });
    // The heap spans twice the tree by default: the other chunks hold other objects.
    expect(buildLayout(t, 'pointer').spanBytes).toBe(2 * 63 * 32);
    expect(buildLayout(t, 'pointer', { heapSpread: 5 }).spanBytes).toBe(5 * 63 * 32);
  });
});

/** The slots of a layout of the 32-key search tree, expected from the tree's own child arrays. */
describe('orders of a 32-key search tree (63 nodes, 6 levels)', () => {
  const t = new SearchTree(range(32));
  const L = t.left, R = t.right;
  const pair = (n: number) => [L[n], R[n]];
  const a = L[0], b = R[0];
  const slots = (name: LayoutName) => [...buildLayout(t, name).slots];

  it('two-index and depth-first keep pre-order, the builder\'s own numbering', () => {
    expect(slots('two-index')).toEqual(range(63));
    expect(slots('depth-first')).toEqual(range(63));
  });

  it('sibling: the pairs depth first, the root alone in the first pair of slots', () => {
    // DFS over pairs: P(0), then everything under a's pair before b's pair.
    const dfs = (n: number): number[] => (L[n] < 0 ? [] : [...pair(n), ...dfs(L[n]), ...dfs(R[n])]);
    expect(slots('sibling')).toEqual([0, -1, ...dfs(0)]);
  });

  it('breadth-first: level by level, siblings side by side', () => {
    const levels: number[] = [0, -1];
    let level = [0];
    while (level.some((n) => L[n] >= 0)) {
      level = level.flatMap((n) => (L[n] >= 0 ? pair(n) : []));
      levels.push(...level);
    }
    expect(slots('breadth-first')).toEqual(levels);
  });

  it('van Emde Boas: the top three levels of pairs first, then each bottom subtree of three levels, recursively', () => {
    // The pairs form a tree of height 6: root unit, P(0), P(a) P(b), ... vEB cuts it at 3: the top is
    // [root, P(0), P(a), P(b)], then the four subtrees under P(a) and P(b), each laid out by vEB(3) =
    // its root pair, then for each child pair vEB(2): the pair and its two child pairs.
    const bottom = (x: number) => [...pair(x), ...pair(L[x]), ...pair(L[L[x]]), ...pair(R[L[x]]), ...pair(R[x]), ...pair(L[R[x]]), ...pair(R[R[x]])];
    expect(slots('veb')).toEqual([0, -1, ...pair(0), ...pair(a), ...pair(b), ...bottom(L[a]), ...bottom(R[a]), ...bottom(L[b]), ...bottom(R[b])]);
    // Not the same as depth first: P(b) comes fourth instead of after a's whole subtree.
    expect(slots('veb')).not.toEqual(slots('sibling'));
  });

  it('treelet: the first 64-byte line holds the top four pairs, and no pair ever crosses a line', () => {
    const layout = buildLayout(t, 'treelet');
    expect([...layout.slots.slice(0, 8)]).toEqual([0, -1, a, b, ...pair(a), ...pair(b)]);
    // Then the treelet under L[a]: its pair, the pairs below it breadth first, until four pairs.
    const x = L[a];
    expect([...layout.slots.slice(8, 16)]).toEqual([...pair(x), ...pair(L[x]), ...pair(R[x]), ...pair(L[L[x]])]);
    for (let n = 1; n < 63; n++) {
      if (L[n] < 0) continue;
      const line = (node: number) => Math.floor(layout.address[node] / 64);
      expect(line(L[n]), `children of ${n}`).toBe(line(R[n]));
    }
  });

  it('pointer: every node in a chunk of its own, seeded, somewhere in a heap twice the tree', () => {
    const layout = buildLayout(t, 'pointer', { seed: 7 });
    const placed = [...layout.slots].filter((n) => n >= 0).sort((x, y) => x - y);
    expect(placed).toEqual(range(63));
    expect(layout.slots.length).toBe(126);
    // The address points past the 8-byte header of the node's chunk.
    for (let n = 0; n < 63; n++) expect(layout.address[n] % 32).toBe(8);
    expect([...buildLayout(t, 'pointer', { seed: 7 }).slots]).toEqual([...layout.slots]);
    expect([...buildLayout(t, 'pointer', { seed: 8 }).slots]).not.toEqual([...layout.slots]);
  });
});

describe('the accessor finds the same children in every format', () => {
  const soup = randomSoup(300, 5);
  const kd = new KdTreeAccelerator(soup);
  const bvh = new BVH(soup);
  const trees: [string, () => TreeLayout[]][] = [
    ['kd-tree', () => LAYOUT_NAMES.map((n) => buildLayout(kd.tree, n))],
    ['BVH', () => LAYOUT_NAMES.map((n) => buildLayout(bvh, n))],
    ['search tree', () => LAYOUT_NAMES.map((n) => buildLayout(new SearchTree(range(100, -50)), n))],
  ];
  for (const [label, make] of trees) {
    it(`${label}: left, right and leafness decoded from the layout's bytes match the shape`, () => {
      const wrong: string[] = [];
      for (const layout of make()) {
        const { shape, memory, address } = layout;
        for (let n = 0; n < shape.nodeCount; n++) {
          const at = address[n];
          if (nodeAtAddress(layout, at) !== n) wrong.push(`${layout.name}: node at ${at}`);
          if (memory.isLeaf(at) !== shape.left[n] < 0) wrong.push(`${layout.name}: leafness of ${n}`);
          if (shape.left[n] < 0) continue;
          if (memory.left(at) !== address[shape.left[n]]) wrong.push(`${layout.name}: left of ${n}`);
          if (memory.right(at) !== address[shape.right[n]]) wrong.push(`${layout.name}: right of ${n}`);
        }
      }
      expect(wrong).toEqual([]);
    });
  }

  it('a search reads one node a level, in every layout', () => {
    const t = new SearchTree(range(64));
    for (const name of LAYOUT_NAMES) {
      const layout = buildLayout(t, name);
      const { result, events } = record((trace) => searchLayout(layout, 37, undefined, trace));
      expect(result).toBe(37);
      expect(events.length).toBe(7);
      expect(events[6]).toMatchObject({ step: 'leaf', key: 37, found: true });
    }
  });
});

describe('bad input to buildLayout', () => {
  const t = new SearchTree([1, 2, 3]);
  it('a layout name that does not exist, or is not a string', () => {
    expect(() => buildLayout(t, 'bfs' as never)).toThrow(RangeError);
    expect(() => buildLayout(t, 'bfs' as never)).toThrow(/layout must be one of 'pointer', 'two-index', 'depth-first', 'sibling', 'breadth-first', 'veb', 'treelet', got "bfs"/);
    expect(() => buildLayout(t, 3 as never)).toThrow(TypeError);
  });

  it('an empty tree', () => {
    const empty = new BVH({ positions: new Float32Array(0), indices: new Uint32Array(0) });
    expect(() => buildLayout(empty, 'sibling')).toThrow(RangeError);
    expect(() => buildLayout(empty, 'sibling')).toThrow(/BVH is empty \(0 nodes\)/);
  });

  it('something that is not a tree', () => {
    expect(() => buildLayout({} as never, 'sibling')).toThrow(/source must be a KdTree .* got object/);
    expect(() => buildLayout(null as never, 'sibling')).toThrow(TypeError);
  });

  it('float64 trees, whose nodes are not the formats encoded here', () => {
    const soup = randomSoup(20, 1);
    expect(() => buildLayout(new KdTreeAccelerator(soup, { precision: 'float64' }), 'sibling')).toThrow(/precision 'float32'/);
    expect(() => buildLayout(new BVH(soup, { precision: 'float64' }), 'sibling')).toThrow(/precision 'float32'/);
  });

  it('options: unknown, out of range, a treelet that is not a power of two', () => {
    expect(() => buildLayout(t, 'pointer', { heapSpred: 2 } as never)).toThrow(/Did you mean heapSpread/);
    expect(() => buildLayout(t, 'pointer', { heapSpread: 0 })).toThrow(RangeError);
    expect(() => buildLayout(t, 'treelet', { treeletBytes: 48 })).toThrow(/treeletBytes .* power of two .* got 48/);
  });
});

/**
 * Decodes a built kd-tree (the flat 8-byte nodes) into what the views draw:
 * each node's cell, split, path name and primitives. The view never keeps a
 * second tree: this is a read of the core's arrays, cached per tree.
 */
import type { AABB } from '../../core/types';
import { isLeaf, leftChild, leafPrimitives, splitAxis, splitPosition, type KdTree } from '../../core/kdtree';
import { t } from '../base/i18n';
import type { DiagramNode } from '../panels/tree-diagram';

export interface KdViewNode {
  index: number;
  parent: number;
  depth: number;
  path: string;
  cell: AABB;
  leaf: boolean;
  axis: number;
  split: number;
  primitives: number[];
}

const cache = new WeakMap<KdTree, KdViewNode[]>();

export function decodeKdTree(tree: KdTree): KdViewNode[] {
  const hit = cache.get(tree);
  if (hit) return hit;
  const nodes: KdViewNode[] = new Array(tree.nodeCount);
  // An explicit stack, like the traversals: (node, parent, depth, path, cell).
  const stack: [number, number, number, string, AABB][] = [[0, -1, 0, '', { min: [...tree.bounds.min], max: [...tree.bounds.max] }]];
  while (stack.length) {
    const [index, parent, depth, path, cell] = stack.pop()!;
    if (isLeaf(tree, index)) {
      nodes[index] = { index, parent, depth, path, cell, leaf: true, axis: -1, split: NaN, primitives: leafPrimitives(tree, index) };
      continue;
    }
    const axis = splitAxis(tree, index), split = splitPosition(tree, index), left = leftChild(tree, index);
    nodes[index] = { index, parent, depth, path, cell, leaf: false, axis, split, primitives: [] };
    const below: AABB = { min: [...cell.min], max: [...cell.max] };
    const above: AABB = { min: [...cell.min], max: [...cell.max] };
    below.max[axis] = split;
    above.min[axis] = split;
    stack.push([left + 1, index, depth + 1, path + 'B', above], [left, index, depth + 1, path + 'A', below]);
  }
  cache.set(tree, nodes);
  return nodes;
}

/** The tree for the diagram panel, labelled by path (root shown as "root"). */
export function diagramNodes(nodes: KdViewNode[]): DiagramNode[] {
  return nodes.map((n) => ({ id: n.index, parent: n.parent, label: n.path === '' ? t('root', 'корень') : n.path, leaf: n.leaf }));
}

/** Depth colours for split lines: the root's split is the boldest. */
export function depthColor(depth: number): string {
  const palette = ['#ffb454', '#5fb3ff', '#9be37a', '#f07178', '#c792ea', '#89ddff', '#ffcb6b', '#82aaff'];
  return palette[depth % palette.length];
}

/**
 * The 2D entry for the lab's 2D view: a BVH over boxes (Box2) or circles,
 * built by the SAME builders into the SAME node layout as the 3D tree, with
 * every box flat in z = 0. (The SAH then weighs a flat box by twice its area,
 * which ranks 2D splits exactly as the 2D area would.) The view draws the
 * nested node boxes straight from `nodes.bounds`, and, for the sphere tree,
 * one circle a node from `circles`:
 *
 *   const tree = buildBvh2D(randomBoxes2(40), { builder: 'binned' });
 *   for (let n = 0; n < tree.nodes.nodeCount; n++) draw(nodeBox2(tree, n), nodeCircle2(tree, n));
 *
 * A node circle is centred at the node box's centre and holds every item of
 * the subtree (a box by its farthest corner, a circle by centre distance + radius).
 */
import type { Vec2 } from '../types';
import type { Box2 } from '../scenes/scenes2d';
import type { Tracer } from '../trace';
import { describe } from '../errors';
import { buildBudget, buildNodes, resolveBuildOptions, roundedBoxes, type BvhBuildEvent, type BvhBuildOptions } from './build';
import { isLeaf, leafCount, leafFirst, skipLinkOf, type BvhNodes } from './layout';

export interface Circle2 {
  centre: Vec2;
  radius: number;
}

export interface Bvh2D {
  kind: 'boxes' | 'circles';
  nodes: BvhNodes;
  /** cx, cy, radius a node: the sphere tree on the same partition. */
  circles: Float64Array;
  /** The items as given, by index (nodes.triangles holds item indices in leaf order). */
  items: Box2[] | Circle2[];
}

/** Builds a 2D BVH over boxes or circles (all of one kind). Options as for the 3D BVH. */
export function buildBvh2D(items: Box2[] | Circle2[], options?: BvhBuildOptions | null, trace?: Tracer<BvhBuildEvent>): Bvh2D {
  if (!Array.isArray(items)) throw new TypeError(`items must be an array of boxes { min, max } or circles { centre, radius }, got ${describe(items)}`);
  const resolved = resolveBuildOptions(options);
  const budget = buildBudget(resolved);
  budget.take(6 * 8 * items.length * 2, `the boxes of ${items.length} items`);
  const kind = items.length > 0 && 'centre' in (items[0] as object) ? 'circles' : 'boxes';
  const boxes = new Float64Array(6 * items.length);
  items.forEach((item, i) => {
    if (item === null || typeof item !== 'object') throw new TypeError(`items[${i}] must be an object, got ${describe(item)}`);
    if (kind === 'circles') {
      const c = item as Circle2;
      const [x, y] = vec2(`items[${i}].centre`, c.centre);
      if (typeof c.radius !== 'number' || !(c.radius >= 0) || !Number.isFinite(c.radius)) {
        throw new RangeError(`items[${i}].radius must be a finite number >= 0, got ${describe(c.radius)}`);
      }
      boxes.set([x - c.radius, y - c.radius, 0, x + c.radius, y + c.radius, 0], 6 * i);
    } else {
      const b = item as Box2;
      const [x0, y0] = vec2(`items[${i}].min`, b.min), [x1, y1] = vec2(`items[${i}].max`, b.max);
      if (x0 > x1 || y0 > y1) throw new RangeError(`items[${i}]: min must not exceed max on either axis`);
      boxes.set([x0, y0, 0, x1, y1, 0], 6 * i);
    }
  });
  const nodes = buildNodes(roundedBoxes(boxes, resolved.precision), resolved, trace, budget);
  return { kind, nodes, circles: nodeCircles(nodes, items, kind), items };
}

export function nodeBox2(tree: Bvh2D, node: number): Box2 {
  const b = tree.nodes.bounds, f = node * tree.nodes.floatStride;
  return { min: [b[f], b[f + 1]], max: [b[f + 3], b[f + 4]] };
}

export function nodeCircle2(tree: Bvh2D, node: number): Circle2 {
  return { centre: [tree.circles[3 * node], tree.circles[3 * node + 1]], radius: tree.circles[3 * node + 2] };
}

/** One circle a node, each item updating its leaf and all ancestors (an explicit path stack, nodes in depth-first order). */
function nodeCircles(nodes: BvhNodes, items: Box2[] | Circle2[], kind: 'boxes' | 'circles'): Float64Array {
  const { nodeCount, bounds: b, floatStride } = nodes;
  const circles = new Float64Array(3 * nodeCount);
  for (let n = 0; n < nodeCount; n++) {
    const f = n * floatStride;
    circles[3 * n] = (b[f] + b[f + 3]) / 2;
    circles[3 * n + 1] = (b[f + 1] + b[f + 4]) / 2;
  }
  const path: number[] = [];
  for (let n = 0; n < nodeCount; n++) {
    while (path.length > 0 && skipLinkOf(nodes, path[path.length - 1]) <= n) path.pop();
    path.push(n);
    if (!isLeaf(nodes, n)) continue;
    const first = leafFirst(nodes, n);
    for (let i = first; i < first + leafCount(nodes, n); i++) {
      const item = items[nodes.triangles[i]];
      for (const a of path) {
        const cx = circles[3 * a], cy = circles[3 * a + 1];
        let r: number;
        if (kind === 'circles') {
          const c = item as Circle2;
          r = Math.hypot(c.centre[0] - cx, c.centre[1] - cy) + c.radius;
        } else {
          const bx = item as Box2;
          r = Math.hypot(Math.max(Math.abs(bx.min[0] - cx), Math.abs(bx.max[0] - cx)), Math.max(Math.abs(bx.min[1] - cy), Math.abs(bx.max[1] - cy)));
        }
        if (r > circles[3 * a + 2]) circles[3 * a + 2] = r;
      }
    }
  }
  return circles;
}

function vec2(name: string, v: unknown): Vec2 {
  if (!Array.isArray(v) || v.length !== 2) throw new TypeError(`${name} must be an array [x, y]`);
  for (let k = 0; k < 2; k++) {
    if (typeof v[k] !== 'number' || !Number.isFinite(v[k])) throw new RangeError(`${name}[${k}] must be a finite number, got ${describe(v[k])}`);
  }
  return v as Vec2;
}

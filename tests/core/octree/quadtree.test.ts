import { describe, expect, it } from 'vitest';
import { buildQuadtree, quadtreeCells } from '../../../src/core/octree/quadtree';
import {
  QUAD_END, quadExitTable, quadSubnodesCrossed, quadtreeFigureRays, QUADTREE_TRAVERSE_STEPS, quadtreeTraverseSource,
  traverseQuadtree, type QuadtreeTraversalEvent, type Ray2,
} from '../../../src/core/octree/quadtreeTraverse';
import { randomSegments2, type Segment2 } from '../../../src/core/scenes/scenes2d';
import { record } from '../../../src/core/trace';
import { mulberry32 } from '../../../src/core/random';
import { fileStepMarkerCounts as stepMarkerCounts } from '../../helpers/steps';

/** The squares (min, size) a ray crosses for a positive length, sorted by entry: independent slab tests. */
function crossed(squares: { id: number; min: [number, number]; size: number }[], ray: Ray2): number[] {
  const out: { id: number; t0: number }[] = [];
  for (const s of squares) {
    let t0 = ray.tMin ?? 0, t1 = Infinity;
    for (let a = 0; a < 2; a++) {
      const o = ray.origin[a], d = ray.direction[a], lo = s.min[a], hi = s.min[a] + s.size;
      if (d === 0) { if (o < lo || o > hi) t1 = -Infinity; continue; }
      const ta = (lo - o) / d, tb = (hi - o) / d;
      t0 = Math.max(t0, Math.min(ta, tb)); t1 = Math.min(t1, Math.max(ta, tb));
    }
    if (t0 < t1) out.push({ id: s.id, t0 });
  }
  return out.sort((p, q) => p.t0 - q.t0).map((e) => e.id);
}

const quadrants = [0, 1, 2, 3].map((c) => ({ id: c, min: [c & 2 ? 0.5 : 0, c & 1 ? 0.5 : 0] as [number, number], size: 0.5 }));

describe('quadtree traversal (the 2D case of Revelles et al. 2000)', () => {
  it('has the 2D exit table: x adds 2, y adds 1', () => {
    expect(QUAD_END).toBe(4);
    expect(quadExitTable).toEqual([[2, 1], [3, 4], [4, 3], [4, 4]]);
  });

  it('reproduces the two figures: the sub-nodes crossed when tx0 > ty0 and when ty0 > tx0', () => {
    for (const { figure, ray } of quadtreeFigureRays) {
      const [ox, oy] = ray.origin, [dx, dy] = ray.direction;
      const tx0 = (0 - ox) / dx, tx1 = (1 - ox) / dx, ty0 = (0 - oy) / dy, ty1 = (1 - oy) / dy;
      expect(figure === 2 ? tx0 > ty0 : ty0 > tx0).toBe(true);
      const expected = crossed(quadrants, ray);
      expect(quadSubnodesCrossed(tx0, ty0, tx1, ty1)).toEqual(expected);
      expect(expected).toHaveLength(3);
    }
    // The other sub-case of each figure: already past the middle line when entering.
    const enterHigh: Ray2 = { origin: [-1, 0.6], direction: [1, 0.1] }; // tx0 = 1 > tym = -1: first sub-node 1
    expect(quadSubnodesCrossed(1, -6, 2, 4)).toEqual(crossed(quadrants, enterHigh));
    expect(quadSubnodesCrossed(1, -6, 2, 4)[0]).toBe(1);
    const enterRight: Ray2 = { origin: [0.6, -1], direction: [0.1, 1] };
    expect(quadSubnodesCrossed(-6, 1, 4, 2)).toEqual(crossed(quadrants, enterRight));
    expect(quadSubnodesCrossed(-6, 1, 4, 2)[0]).toBe(2);
  });

  it('visits the leaves a ray crosses in ray order and finds the nearest segment', () => {
    const segments = randomSegments2(80, 3, 0.15);
    const tree = buildQuadtree(segments, { maxDepth: 5, leafSize: 2 });
    const leaves = quadtreeCells(tree).filter((c) => c.leaf).map((c) => ({ id: c.node, min: c.min, size: c.size }));
    const random = mulberry32(6);
    for (let k = 0; k < 200; k++) {
      const ray: Ray2 = { origin: [random() * 3 - 1, random() * 3 - 1], direction: [random() * 2 - 1, random() * 2 - 1] };
      if (k % 9 === 0) ray.direction[k % 2] = 0;
      const walk = traverseQuadtree(tree, ray);
      const nearest = nearestSegment(segments, ray);
      expect(walk.hit?.segment ?? -1).toBe(nearest.segment);
      // Up to the hit, the leaves are those the ray crosses (the walk stops at the leaf after which nothing nearer can come).
      const all = crossed(leaves, ray);
      expect(walk.leaves).toEqual(all.slice(0, walk.leaves.length));
      if (!walk.hit) expect(walk.leaves).toEqual(all);
    }
  });

  it('every step name appears exactly once as a // @step marker', () => {
    const counts = stepMarkerCounts(quadtreeTraverseSource);
    for (const name of QUADTREE_TRAVERSE_STEPS) expect(counts.get(name), name).toBe(1);
    expect([...counts.keys()].sort()).toEqual([...QUADTREE_TRAVERSE_STEPS].sort());
    const tree = buildQuadtree(randomSegments2(40, 1));
    const seen = new Set<string>();
    for (const ray of [{ origin: [-1, 0.3], direction: [1, 0.2] }, { origin: [5, 5], direction: [1, 0] }, { origin: [0.5, 0.5], direction: [-1, -0.3] }] as Ray2[]) {
      record<QuadtreeTraversalEvent, unknown>((trace) => traverseQuadtree(tree, ray, trace)).events.forEach((e) => seen.add(e.step));
    }
    for (const s of seen) expect(QUADTREE_TRAVERSE_STEPS as readonly string[]).toContain(s);
  });

  it('rejects bad rays', () => {
    const tree = buildQuadtree(randomSegments2(5, 1));
    expect(() => traverseQuadtree(tree, { origin: [0, 0], direction: [0, 0] })).toThrow(/zero vector/);
    expect(() => traverseQuadtree(tree, { origin: [NaN, 0], direction: [1, 0] })).toThrow(RangeError);
  });
});

/** Brute force over every segment (same tie rule: the lower index). */
function nearestSegment(segments: Segment2[], ray: Ray2): { segment: number; t: number } {
  let best = { segment: -1, t: Infinity };
  segments.forEach((s, i) => {
    const [ox, oy] = ray.origin, [dx, dy] = ray.direction;
    const ex = s.b[0] - s.a[0], ey = s.b[1] - s.a[1];
    const denom = dx * ey - dy * ex;
    if (denom === 0) return;
    const wx = s.a[0] - ox, wy = s.a[1] - oy;
    const t = (wx * ey - wy * ex) / denom, u = (wx * dy - wy * dx) / denom;
    if (u >= 0 && u <= 1 && t >= 0 && t < best.t) best = { segment: i, t };
  });
  return best;
}

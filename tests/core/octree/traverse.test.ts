import { describe, expect, it } from 'vitest';
import { Octree } from '../../../src/core/octree/octree';
import {
  END, exitPlane, exitTable, firstNode, OCTREE_TRAVERSE_STEPS, octreeTraverseSource, type OctreeTraversalEvent,
} from '../../../src/core/octree/traverse';
import { firstChild } from '../../../src/core/octree/build';
import { BruteForce } from '../../../src/core/brute/brute';
import { record } from '../../../src/core/trace';
import { mulberry32 } from '../../../src/core/random';
import { randomSoup } from '../../../src/core/scenes/soup';
import type { Ray, TriangleMesh, Vec3 } from '../../../src/core/types';
import { fileStepMarkerCounts as stepMarkerCounts } from '../../helpers/steps';

/** Eight tiny triangles, one near each corner of [0, 8]^3: the root splits once, each child holds one. */
function corners(): TriangleMesh {
  const positions: number[] = [];
  for (let c = 0; c < 8; c++) {
    const x = c & 4 ? 7.9 : 0, y = c & 2 ? 7.9 : 0, z = c & 1 ? 7.9 : 0;
    positions.push(x, y, z, x + 0.1, y, z, x, y + 0.1, z + 0.1);
  }
  return { positions: new Float32Array(positions), indices: Uint32Array.from({ length: 24 }, (_, i) => i) };
}

/** The children of the root the ray crosses for a positive length within [tMin, tMax], sorted by entry: per-box slab tests. */
function childrenCrossed(min: Vec3, max: Vec3, ray: Ray): number[] {
  const mid = [0, 1, 2].map((a) => (min[a] + max[a]) / 2);
  const out: { c: number; t0: number }[] = [];
  for (let c = 0; c < 8; c++) {
    const lo = [0, 1, 2].map((a) => (c & (4 >> a) ? mid[a] : min[a]));
    const hi = [0, 1, 2].map((a) => (c & (4 >> a) ? max[a] : mid[a]));
    let t0 = ray.tMin ?? 0, t1 = ray.tMax ?? Infinity;
    for (let a = 0; a < 3; a++) {
      const o = ray.origin[a], d = ray.direction[a];
      if (d === 0) { if (o < lo[a] || o > hi[a]) t1 = -Infinity; continue; }
      const ta = (lo[a] - o) / d, tb = (hi[a] - o) / d;
      t0 = Math.max(t0, Math.min(ta, tb)); t1 = Math.min(t1, Math.max(ta, tb));
    }
    if (t0 < t1) out.push({ c, t0 });
  }
  return out.sort((p, q) => p.t0 - q.t0).map((e) => e.c);
}

describe('octree parametric traversal (Revelles et al. 2000)', () => {
  it('uses the lecture\'s exit table: row = sub-node, column = exit plane YZ, XZ, XY; End = 8', () => {
    expect(END).toBe(8);
    expect(exitTable).toEqual([
      [4, 2, 1], [5, 3, 8], [6, 8, 3], [7, 8, 8], [8, 6, 5], [8, 7, 8], [8, 8, 7], [8, 8, 8],
    ]);
  });

  it('first-node: the entry plane, then the middle values behind the entry', () => {
    // tx0 is the largest: entry through YZ; tym < tx0 sets the y bit, tzm > tx0 leaves z.
    const t = [0.5, 0.2, 0.1, 0, 0, 0, 0.9, 0.4, 0.7];
    expect(firstNode(t, 0)).toBe(2 | (0 << 3));
    // ty0 largest: entry XZ; txm < ty0 sets x, tzm < ty0 sets z.
    expect(firstNode([0.2, 0.6, 0.1, 0, 0, 0, 0.3, 0.9, 0.5], 0)).toBe(5 | (1 << 3));
    // tz0 largest: entry XY; nothing behind.
    expect(firstNode([0.1, 0.2, 0.6, 0, 0, 0, 0.9, 0.8, 0.7], 0)).toBe(0 | (2 << 3));
  });

  it('exit plane: the smallest exit parameter, ties as the paper\'s new_node', () => {
    expect(exitPlane(1, 2, 3)).toBe(0);
    expect(exitPlane(2, 1, 3)).toBe(1);
    expect(exitPlane(3, 2, 1)).toBe(2);
    expect(exitPlane(1, 1, 2)).toBe(1);
    expect(exitPlane(1, 2, 1)).toBe(2);
  });

  it('enters exactly the children the ray crosses, in ray order, for every sign of the direction', () => {
    const mesh = corners();
    const tree = new Octree(mesh, { maxDepth: 1, leafSize: 1 });
    const brute = new BruteForce(mesh);
    const { min, max } = tree.data.bounds;
    const random = mulberry32(17);
    let checked = 0;
    for (let k = 0; k < 400; k++) {
      const inside = k % 3 === 0;
      const origin: Vec3 = inside ? [1 + random() * 6, 1 + random() * 6, 1 + random() * 6] : [random() * 30 - 11, random() * 30 - 11, random() * 30 - 11];
      const direction: Vec3 = [random() * 2 - 1, random() * 2 - 1, random() * 2 - 1];
      if (k % 7 === 0) direction[k % 3] = k % 2 ? 0 : -0;
      const ray: Ray = { origin, direction };
      if (brute.intersect(ray)) continue; // a hit would end the walk early
      const { events } = record<OctreeTraversalEvent, unknown>((trace) => tree.intersectTraced(ray, trace));
      const tested = events.filter((e) => e.step === 'leaf-test').map((e) => (e as { node: number }).node - firstChild(tree.data.nodes, 0));
      expect(tested).toEqual(childrenCrossed(min, max, ray));
      const mirror = events[0] as Extract<OctreeTraversalEvent, { step: 'mirror' }>;
      expect(mirror.a).toBe((direction[0] < 0 ? 4 : 0) | (direction[1] < 0 ? 2 : 0) | (direction[2] < 0 ? 1 : 0));
      // Each exit-table step reads the table.
      for (const e of events) if (e.step === 'exit-table') expect(e.next).toBe(exitTable[e.row][e.column]);
      checked++;
    }
    expect(checked).toBeGreaterThan(200);
  });

  it('-0 and +0 direction components give the same traversal', () => {
    const tree = new Octree(randomSoup(300, 2, 0.2), { leafSize: 2 });
    for (const origin of [[0.1, -2, 0.3], [0, -2, 0], [0.25, -2, -0.5]] as Vec3[]) {
      const plus = record<OctreeTraversalEvent, unknown>((trace) => tree.intersectTraced({ origin, direction: [0, 1, 0] }, trace));
      const minus = record<OctreeTraversalEvent, unknown>((trace) => tree.intersectTraced({ origin, direction: [-0, 1, -0] }, trace));
      expect(minus.result).toEqual(plus.result);
      expect(minus.events.filter((e) => e.step !== 'mirror')).toEqual(plus.events.filter((e) => e.step !== 'mirror'));
    }
  });

  it('every step name appears exactly once as a // @step marker, and only those steps are emitted', () => {
    const counts = stepMarkerCounts(octreeTraverseSource);
    for (const name of OCTREE_TRAVERSE_STEPS) expect(counts.get(name), name).toBe(1);
    expect([...counts.keys()].sort()).toEqual([...OCTREE_TRAVERSE_STEPS].sort());
    const tree = new Octree(randomSoup(300, 4, 0.2), { leafSize: 2 });
    const seen = new Set<string>();
    const random = mulberry32(3);
    for (let i = 0; i < 100; i++) {
      const ray: Ray = { origin: [random() * 4 - 2, random() * 4 - 2, random() * 4 - 2], direction: [random() - 0.5, random() - 0.5, random() - 0.5] };
      record<OctreeTraversalEvent, unknown>((trace) => tree.intersectTraced(ray, trace)).events.forEach((e) => seen.add(e.step));
      record<OctreeTraversalEvent, unknown>((trace) => tree.intersectTraced({ origin: [9, 9, 9], direction: [1, 0, 0] }, trace)).events.forEach((e) => seen.add(e.step));
    }
    for (const s of seen) expect(OCTREE_TRAVERSE_STEPS as readonly string[]).toContain(s);
    expect(seen.size).toBe(OCTREE_TRAVERSE_STEPS.length);
  });
});

/**
 * intersectTriangleFast (Möller-Trumbore) keeps intersectTriangle's contract
 * (same arguments, same hit convention, two-sided, [tMin, tMax]) and differs
 * from it only by rounding, except at shared edges, where it can leak.
 */
import { describe, expect, it } from 'vitest';
import { intersectTriangle, intersectTriangleFast, emptyTriangleHit } from '../../../src/core/geometry/triangle';
import { prepareRay } from '../../../src/core/geometry/ray';
import { mulberry32 } from '../../../src/core/random';
import { closedSphere } from '../../../src/core/measure/scenes';
import { edgeInfo, edgeRays } from '../../../src/core/measure/closed';
import { batchRay, emptyRay } from '../../../src/core/measure/rays';

describe('intersectTriangleFast', () => {
  it('agrees with the watertight test on random rays and triangles away from edges: t, u, v and the hit point', () => {
    const random = mulberry32(12);
    let hits = 0;
    for (let k = 0; k < 3000; k++) {
      const positions = new Float64Array(Array.from({ length: 9 }, () => random() * 2 - 1));
      const indices = new Uint32Array([0, 1, 2]);
      // Aimed at a random point of the triangle's plane near it (most rays hit, some miss).
      const u = random() * 1.4 - 0.2, v = random() * 1.4 - 0.2;
      const aim = [0, 1, 2].map((a) => (1 - u - v) * positions[a] + u * positions[3 + a] + v * positions[6 + a]);
      const origin: [number, number, number] = [random() * 6 - 3, random() * 6 - 3, random() * 6 - 3];
      const ray = { origin, direction: [aim[0] - origin[0], aim[1] - origin[1], aim[2] - origin[2]] as [number, number, number] };
      const r = prepareRay(ray);
      const a = emptyTriangleHit(), b = emptyTriangleHit();
      const slow = intersectTriangle(r, positions, indices, 0, 0, Infinity, a);
      const fast = intersectTriangleFast(r, positions, indices, 0, 0, Infinity, b);
      // Near an edge the two may round differently: compare only clear cases.
      const margin = Math.min(a.u, a.v, 1 - a.u - a.v);
      if (slow && margin < 1e-9) continue;
      expect(fast, `case ${k}`).toBe(slow);
      if (!slow) continue;
      hits++;
      expect(b.t).toBeCloseTo(a.t, 9);
      expect(b.u).toBeCloseTo(a.u, 9);
      expect(b.v).toBeCloseTo(a.v, 9);
      // point = (1-u-v) p0 + u p1 + v p2 = origin + t direction
      for (let axis = 0; axis < 3; axis++) {
        const onTriangle = (1 - b.u - b.v) * positions[axis] + b.u * positions[3 + axis] + b.v * positions[6 + axis];
        expect(onTriangle).toBeCloseTo(ray.origin[axis] + b.t * ray.direction[axis], 9);
      }
    }
    expect(hits).toBeGreaterThan(500);
  });

  it('is two-sided and keeps to [tMin, tMax]', () => {
    const positions = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices = new Uint32Array([0, 1, 2]);
    const out = emptyTriangleHit();
    const down = prepareRay({ origin: [0.2, 0.2, 1], direction: [0, 0, -1] });
    const up = prepareRay({ origin: [0.2, 0.2, -1], direction: [0, 0, 1] });
    expect(intersectTriangleFast(down, positions, indices, 0, 0, Infinity, out)).toBe(true);
    expect(out.t).toBe(1);
    expect(intersectTriangleFast(up, positions, indices, 0, 0, Infinity, out)).toBe(true);
    expect(intersectTriangleFast(down, positions, indices, 0, 0, 0.99, out)).toBe(false);
    expect(intersectTriangleFast(down, positions, indices, 0, 1.01, Infinity, out)).toBe(false);
    // Parallel to the plane, and a degenerate triangle: no hit (and no NaN taken for a hit).
    expect(intersectTriangleFast(prepareRay({ origin: [0.2, 0.2, 0], direction: [1, 0, 0] }), positions, indices, 0, -Infinity, Infinity, out)).toBe(false);
    const flat = new Float64Array([0, 0, 0, 1, 1, 1, 2, 2, 2]);
    expect(intersectTriangleFast(down, flat, indices, 0, 0, Infinity, out)).toBe(false);
  });

  it('leaks through the shared edges of a closed sphere where the watertight test never does', () => {
    const mesh = closedSphere(3);
    const rays = edgeRays(mesh, edgeInfo(mesh), 3000, 7);
    const ray = emptyRay(), scratch = emptyTriangleHit();
    const n = mesh.indices.length / 3;
    let slowMisses = 0, fastMisses = 0;
    for (let i = 0; i < rays.count; i++) {
      const r = prepareRay(batchRay(rays, i, ray));
      // The aimed point is at t = 1: does anything stop the ray by then (a hair past it)?
      let slow = false, fast = false;
      for (let tri = 0; tri < n; tri++) {
        slow ||= intersectTriangle(r, mesh.positions, mesh.indices, tri, 0, 1 + 1e-9, scratch);
        fast ||= intersectTriangleFast(r, mesh.positions, mesh.indices, tri, 0, 1 + 1e-9, scratch);
      }
      if (!slow) slowMisses++;
      if (!fast) fastMisses++;
    }
    expect(slowMisses).toBe(0);
    expect(fastMisses).toBeGreaterThan(0);
  });
});

/**
 * An oracle that is exact where float64 is not: every ray/triangle decision
 * made with BigInt arithmetic on the exact values of the float64 inputs
 * (src/core/measure/exact.ts, which the lab's reference uses too). The
 * brute-force oracle rounds like the structures do, so a fault they share
 * (products overflowing at 1e160, say) is invisible to it and visible here.
 *
 * Edges count as inside (u, v >= 0, u + v <= 1), a triangle parallel to the
 * ray (det = 0) is missed, ties at equal t go to the lower index.
 */
import type { Ray, TriangleMesh } from '../../src/core/types';
import { compareExact, exactToNumber, exactTriangleT, type ExactT } from '../../src/core/measure/exact';

/** Whether the ray meets triangle `tri`, and at which exact t, or null. */
export function exactTriangle(mesh: TriangleMesh, tri: number, ray: Ray): ExactT | null {
  return exactTriangleT(mesh.positions, mesh.indices, tri, ray.origin, ray.direction, ray.tMin ?? 0, ray.tMax ?? Infinity);
}

/** The exact nearest hit over the whole mesh (lowest index at equal t), or null. */
export function exactNearest(mesh: TriangleMesh, ray: Ray): { triangle: number; t: ExactT; tNumber: number } | null {
  let best: { triangle: number; t: ExactT } | null = null;
  for (let tri = 0; tri < mesh.indices.length / 3; tri++) {
    const t = exactTriangle(mesh, tri, ray);
    if (t !== null && (best === null || compareExact(t, best.t) < 0)) best = { triangle: tri, t };
  }
  return best && { ...best, tNumber: exactToNumber(best.t) };
}

/**
 * Every exact hit of the ray, nearest first (t rounded to the nearest double):
 * a test can see whether the two nearest are too close for float64 to order.
 */
export function exactHits(mesh: TriangleMesh, ray: Ray): { triangle: number; t: number }[] {
  const out: { triangle: number; t: number }[] = [];
  for (let tri = 0; tri < mesh.indices.length / 3; tri++) {
    const t = exactTriangle(mesh, tri, ray);
    if (t !== null) out.push({ triangle: tri, t: exactToNumber(t) });
  }
  return out.sort((x, y) => x.t - y.t || x.triangle - y.triangle);
}

/**
 * The documented tolerance of the BVH's precomputed triangles (docs/bvh.md,
 * options.triangles 'precomputed'), as a check the property and extremes
 * tests share: agreeWithin says why two answers differ, or null when they
 * agree within it.
 */
import type { Hit, Ray, TriangleMesh } from '../../../src/core/types';

/** t of the precomputed test is within this relative distance of the watertight one (docs/bvh.md). */
export const PRECOMPUTED_T_TOLERANCE = 1e-9;
/** Hits may differ only for rays within this relative barycentric margin of an edge (docs/bvh.md). */
export const EDGE_TOLERANCE = 1e-7;

/**
 * How close the ray comes to missing triangle `tri` (in float64, from the plane
 * intersection): the smallest barycentric, relative; also whether it grazes the plane.
 */
export function margin(mesh: TriangleMesh, tri: number, ray: Ray): { edge: number; t: number; grazing: boolean } {
  const p = mesh.positions, ix = mesh.indices;
  const v = (k: number) => [p[3 * ix[3 * tri + k]], p[3 * ix[3 * tri + k] + 1], p[3 * ix[3 * tri + k] + 2]];
  const [a, b, c] = [v(0), v(1), v(2)];
  const e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
  const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
  const d = ray.direction, o = ray.origin;
  const dn = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
  const nn = Math.hypot(n[0], n[1], n[2]), dl = Math.hypot(d[0], d[1], d[2]);
  const grazing = nn === 0 || Math.abs(dn) <= 1e-6 * nn * dl;
  const t = ((a[0] - o[0]) * n[0] + (a[1] - o[1]) * n[1] + (a[2] - o[2]) * n[2]) / dn;
  const q = [o[0] + t * d[0] - a[0], o[1] + t * d[1] - a[1], o[2] + t * d[2] - a[2]];
  // Barycentrics of q by the two sub-areas over the whole area.
  const cross = (x: number[], y: number[]) => [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]];
  const dot = (x: number[], y: number[]) => x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  const u = dot(cross(q, e2), n) / (nn * nn), w = dot(cross(e1, q), n) / (nn * nn);
  return { edge: Math.min(Math.abs(u), Math.abs(w), Math.abs(1 - u - w)), t, grazing };
}

/** Whether `got` (precomputed) and `want` (watertight brute force) agree within the documented tolerance. */
export function agreeWithin(mesh: TriangleMesh, ray: Ray, got: Hit | null, want: Hit | null): string | null {
  if (got === null && want === null) return null;
  const scale = (t: number) => Math.max(Math.abs(t), 1);
  const explained = (h: Hit) => {
    const m = margin(mesh, h.triangle, ray);
    const tMin = ray.tMin ?? 0, tMax = ray.tMax ?? Infinity;
    const atEnd = Math.abs(h.t - tMin) <= PRECOMPUTED_T_TOLERANCE * scale(h.t) || Math.abs(h.t - tMax) <= PRECOMPUTED_T_TOLERANCE * scale(h.t);
    return m.grazing || m.edge <= EDGE_TOLERANCE || atEnd;
  };
  if (got !== null && want !== null) {
    if (Math.abs(got.t - want.t) > PRECOMPUTED_T_TOLERANCE * scale(want.t)) {
      // A nearer hit that one of them missed: explained only by an edge, an end or a grazing ray.
      const nearer = got.t < want.t ? got : want;
      return explained(nearer) ? null : `t ${got.t} vs ${want.t}`;
    }
    if (got.triangle !== want.triangle) return null; // a tie within the tolerance: either is as right
    if (Math.abs(got.u - want.u) > 1e-6 || Math.abs(got.v - want.v) > 1e-6) {
      const m = margin(mesh, want.triangle, ray);
      if (!m.grazing) return `u, v ${got.u}, ${got.v} vs ${want.u}, ${want.v}`;
    }
    return null;
  }
  const only = (got ?? want)!;
  return explained(only) ? null : `${got ? 'only precomputed' : 'only brute force'} hits triangle ${only.triangle} at t ${only.t}`;
}


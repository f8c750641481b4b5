/**
 * The precomputed ray/triangle test (Baldwin & Weber 2016, "Fast Ray-Triangle
 * Intersections by Coordinate Transformation", JCGT 5(3)). Once a triangle, at
 * build time: the affine map that sends the triangle to the unit triangle,
 * p0 -> (0, 0, 0), p1 -> (1, 0, 0), p2 -> (0, 1, 0), and a free direction f ->
 * (0, 0, 1). At query time the RAY is mapped instead: o' = A (o - p0), d' = A d.
 * The triangle's plane is z' = 0, so t = -o'z / d'z (the one division), and
 * the hit's barycentrics are simply u = o'x + t d'x, v = o'y + t d'y.
 *
 * The free direction f is the axis of the normal's largest component: then
 * det [e1 e2 f] is that component, as far from zero as it can be (the paper's
 * choice, for accuracy).
 *
 * Twelve numbers a triangle: the 3x3 matrix A, row by row, then p0. The paper
 * folds p0 into a fourth column (-A p0); keeping p0 instead costs three
 * subtractions a test and makes the rounding error relative to the ray's
 * distance from the triangle, as in the watertight test, not to the size of
 * the coordinates (a scene far from the origin stays accurate). Stored in
 * float64: 96 bytes a triangle (float32, the paper's 48 bytes, would move t in
 * its 7th digit).
 *
 * Trade: cheaper than the watertight test (no axis permutation, no shear, and
 * the vertices are read from one run of memory, not through three indices),
 * but NOT watertight, like Möller-Trumbore: a ray within rounding of a shared
 * edge may pass between its two triangles. tests/properties/bvh-precomputed.test.ts
 * checks the tolerance documented in docs/bvh.md.
 */
import type { PreparedRay } from './ray';
import type { TriangleHit } from './triangle';

/** Numbers a triangle: a00 a01 a02 a10 a11 a12 a20 a21 a22 p0x p0y p0z. */
export const PRECOMPUTED_STRIDE = 12;
export const BYTES_PER_PRECOMPUTED_TRIANGLE = 8 * PRECOMPUTED_STRIDE;

/**
 * The transforms of triangles `order[0..n)` of (positions, indices), in that
 * order (a BVH passes its leaf order, so a leaf reads consecutive memory). A
 * degenerate triangle (zero area) gets NaN entries: every test misses it, as
 * the watertight test misses it.
 */
export function precomputeTriangles(positions: ArrayLike<number>, indices: ArrayLike<number>, order: ArrayLike<number>): Float64Array {
  const out = new Float64Array(PRECOMPUTED_STRIDE * order.length);
  for (let i = 0; i < order.length; i++) {
    const t = 3 * order[i];
    const a = 3 * indices[t], b = 3 * indices[t + 1], c = 3 * indices[t + 2];
    const p0x = positions[a], p0y = positions[a + 1], p0z = positions[a + 2];
    const e1x = positions[b] - p0x, e1y = positions[b + 1] - p0y, e1z = positions[b + 2] - p0z;
    const e2x = positions[c] - p0x, e2y = positions[c + 1] - p0y, e2z = positions[c + 2] - p0z;
    const nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
    // The columns e1, e2, f (f the axis of the largest |n|): A is their inverse.
    const ax = Math.abs(nx), ay = Math.abs(ny), az = Math.abs(nz);
    const fx = ax >= ay && ax >= az ? 1 : 0, fy = fx === 0 && ay >= az ? 1 : 0, fz = 1 - fx - fy;
    writeInverse(out, PRECOMPUTED_STRIDE * i, e1x, e2x, fx, e1y, e2y, fy, e1z, e2z, fz);
    const k = PRECOMPUTED_STRIDE * i + 9;
    out[k] = p0x; out[k + 1] = p0y; out[k + 2] = p0z;
  }
  return out;
}

/** The inverse of the 3x3 matrix [[m00 m01 m02] [m10 m11 m12] [m20 m21 m22]] by its adjugate, into out[k..k+8]; NaN when singular. */
function writeInverse(out: Float64Array, k: number,
  m00: number, m01: number, m02: number, m10: number, m11: number, m12: number, m20: number, m21: number, m22: number): void {
  const c00 = m11 * m22 - m12 * m21, c01 = m12 * m20 - m10 * m22, c02 = m10 * m21 - m11 * m20;
  const det = m00 * c00 + m01 * c01 + m02 * c02;
  const inv = det !== 0 && Number.isFinite(1 / det) ? 1 / det : NaN;
  out[k] = c00 * inv; out[k + 1] = (m02 * m21 - m01 * m22) * inv; out[k + 2] = (m01 * m12 - m02 * m11) * inv;
  out[k + 3] = c01 * inv; out[k + 4] = (m00 * m22 - m02 * m20) * inv; out[k + 5] = (m02 * m10 - m00 * m12) * inv;
  out[k + 6] = c02 * inv; out[k + 7] = (m01 * m20 - m00 * m21) * inv; out[k + 8] = (m00 * m11 - m01 * m10) * inv;
}

/**
 * Tests precomputed triangle `i` (the i-th transform of `transforms`) against
 * the ray for tMin <= t <= tMax; on a hit fills `out` as intersectTriangle
 * does and returns true. The signature is a TriangleTest's, so the traversals
 * call it in the same place: `indices` is not read.
 */
export function intersectPrecomputed(
  r: PreparedRay,
  transforms: ArrayLike<number>,
  _indices: ArrayLike<number>,
  i: number,
  tMin: number,
  tMax: number,
  out: TriangleHit,
): boolean {
  const k = PRECOMPUTED_STRIDE * i;
  // The ray's origin relative to p0, then the third row first: the plane z' = 0 gives t.
  const qx = r.ox - transforms[k + 9], qy = r.oy - transforms[k + 10], qz = r.oz - transforms[k + 11];
  const oz = transforms[k + 6] * qx + transforms[k + 7] * qy + transforms[k + 8] * qz;
  const dz = transforms[k + 6] * r.dx + transforms[k + 7] * r.dy + transforms[k + 8] * r.dz;
  const t = -oz / dz;
  // Written as "not inside", so NaN (a degenerate triangle, a ray in the plane: 0 / 0) is a miss.
  if (!(t >= tMin && t <= tMax && t < Infinity)) return false;
  // The hit point relative to p0, mapped by the first two rows: its barycentrics.
  const hx = qx + t * r.dx, hy = qy + t * r.dy, hz = qz + t * r.dz;
  const u = transforms[k] * hx + transforms[k + 1] * hy + transforms[k + 2] * hz;
  if (!(u >= 0 && u <= 1)) return false;
  const v = transforms[k + 3] * hx + transforms[k + 4] * hy + transforms[k + 5] * hz;
  if (!(v >= 0 && u + v <= 1)) return false;
  out.t = t;
  out.u = u;
  out.v = v;
  return true;
}

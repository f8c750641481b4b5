/**
 * Watertight ray/triangle intersection (Woop, Benthin, Wald 2013,
 * "Watertight Ray/Triangle Intersection"). The ray is sheared so that it runs
 * along +z of its own frame; then the test is three 2D edge functions whose
 * signs are exact enough that a ray through a shared edge or vertex of a closed
 * mesh hits at least one of the triangles around it. Triangles are two-sided.
 */
import type { PreparedRay } from './ray';

/** The result of the last successful `intersectTriangle`: scratch, reused. */
export interface TriangleHit {
  t: number;
  u: number;
  v: number;
}

export function emptyTriangleHit(): TriangleHit {
  return { t: Infinity, u: 0, v: 0 };
}

/**
 * Tests triangle `tri` of (positions, indices) against the ray for tMin <= t <= tMax.
 * On a hit fills `out` (t, and u, v so that point = (1-u-v)*p0 + u*p1 + v*p2) and returns true.
 */
export function intersectTriangle(
  r: PreparedRay,
  positions: ArrayLike<number>,
  indices: ArrayLike<number>,
  tri: number,
  tMin: number,
  tMax: number,
  out: TriangleHit,
): boolean {
  return intersectTriangleAt(r, positions, indices[3 * tri] * 3, indices[3 * tri + 1] * 3, indices[3 * tri + 2] * 3, tMin, tMax, out);
}

/**
 * The same test on the triangle whose vertices start at offsets i0, i1, i2 of
 * `positions` (x, y, z each). Structures that copy their triangles' vertices
 * into leaf order (the BVH: nine numbers a triangle) call this with
 * 9i, 9i + 3, 9i + 6, and read one contiguous run instead of an index and three
 * scattered vertices.
 */
export function intersectTriangleAt(
  r: PreparedRay,
  positions: ArrayLike<number>,
  i0: number, i1: number, i2: number,
  tMin: number,
  tMax: number,
  out: TriangleHit,
): boolean {
  const kx = r.kx, ky = r.ky, kz = r.kz, sx = r.sx, sy = r.sy, sz = r.sz;
  // Vertices relative to the origin, in the ray's axis order (the origin is stored in that order).
  const oX = r.okx, oY = r.oky, oZ = r.okz;
  const aX = positions[i0 + kx] - oX, aY = positions[i0 + ky] - oY, aZ = positions[i0 + kz] - oZ;
  const bX = positions[i1 + kx] - oX, bY = positions[i1 + ky] - oY, bZ = positions[i1 + kz] - oZ;
  const cX = positions[i2 + kx] - oX, cY = positions[i2 + ky] - oY, cZ = positions[i2 + kz] - oZ;
  // Shear so that the ray runs along z.
  const ax = aX - sx * aZ, ay = aY - sy * aZ;
  const bx = bX - sx * bZ, by = bY - sy * bZ;
  const cx = cX - sx * cZ, cy = cY - sy * cZ;
  // Scaled barycentrics: the edge functions.
  const U = cx * by - cy * bx;
  const V = ax * cy - ay * cx;
  const W = bx * ay - by * ax;
  if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0)) return false;
  const det = U + V + W;
  if (det === 0) return false; // the ray lies in the triangle's plane, or the triangle is degenerate
  // A ray lying in the triangle's plane has U = V = W = 0 exactly, but rounding can leave one of
  // them a few ulps from 0 with the others 0, which passes the sign test with a meaningless t
  // (e.g. t = 0 at an origin outside the triangle). When |det| is within the rounding bound of the
  // six products (gamma(2) each), the ray is coplanar to working precision: no hit.
  const bound = 4 * Number.EPSILON * (Math.abs(cx * by) + Math.abs(cy * bx) + Math.abs(ax * cy) + Math.abs(ay * cx) + Math.abs(bx * ay) + Math.abs(by * ax));
  if (Math.abs(det) <= bound) return false;
  const T = U * (sz * aZ) + V * (sz * bZ) + W * (sz * cZ);
  const t = T / det;
  // t < Infinity: with subnormal direction components the shear 1 / d overflows, and T / det is
  // Infinity (or NaN); a hit at infinity is no hit, even when tMax is Infinity.
  if (!(t >= tMin && t <= tMax && t < Infinity)) return false;
  out.t = t;
  out.u = V / det;
  out.v = W / det;
  return true;
}

/**
 * The fast test, for comparison: Möller & Trumbore 1997 ("Fast, minimum storage
 * ray/triangle intersection"). Same arguments, same hit convention and the same
 * two-sidedness as `intersectTriangle`, and cheaper (no shear, no axis
 * permutation, one division), but NOT watertight: u and v of the two triangles
 * around a shared edge are rounded independently, so a ray exactly through the
 * edge can find u + v a hair above 1 in one and u a hair below 0 in the other,
 * and pass through a closed mesh. The lab's `triangleTest: 'fast'` measures
 * what that costs in holes and what it buys in speed.
 */
export function intersectTriangleFast(
  r: PreparedRay,
  positions: ArrayLike<number>,
  indices: ArrayLike<number>,
  tri: number,
  tMin: number,
  tMax: number,
  out: TriangleHit,
): boolean {
  return intersectTriangleFastAt(r, positions, indices[3 * tri] * 3, indices[3 * tri + 1] * 3, indices[3 * tri + 2] * 3, tMin, tMax, out);
}

/** The fast test on the triangle whose vertices start at offsets i0, i1, i2 of `positions` (as intersectTriangleAt). */
export function intersectTriangleFastAt(
  r: PreparedRay,
  positions: ArrayLike<number>,
  i0: number, i1: number, i2: number,
  tMin: number,
  tMax: number,
  out: TriangleHit,
): boolean {
  const p0x = positions[i0], p0y = positions[i0 + 1], p0z = positions[i0 + 2];
  // The two edges from p0.
  const e1x = positions[i1] - p0x, e1y = positions[i1 + 1] - p0y, e1z = positions[i1 + 2] - p0z;
  const e2x = positions[i2] - p0x, e2y = positions[i2 + 1] - p0y, e2z = positions[i2 + 2] - p0z;
  // p = d x e2; det = e1 . p (zero: the ray is parallel to the plane, or the triangle is degenerate).
  const px = r.dy * e2z - r.dz * e2y, py = r.dz * e2x - r.dx * e2z, pz = r.dx * e2y - r.dy * e2x;
  const det = e1x * px + e1y * py + e1z * pz;
  if (det === 0) return false; // two-sided: no culling by the sign of det
  const inv = 1 / det;
  const sx = r.ox - p0x, sy = r.oy - p0y, sz = r.oz - p0z;
  const u = (sx * px + sy * py + sz * pz) * inv;
  // Written as "not inside" so that a NaN (an overflowing 1 / det) is a miss, not a hit.
  if (!(u >= 0 && u <= 1)) return false;
  const qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
  const v = (r.dx * qx + r.dy * qy + r.dz * qz) * inv;
  if (!(v >= 0 && u + v <= 1)) return false;
  const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
  if (!(t >= tMin && t <= tMax && t < Infinity)) return false;
  out.t = t;
  out.u = u;
  out.v = v;
  return true;
}

/** A ray/triangle test: the watertight one (the default) or the fast one; both have one signature. */
export type TriangleTest = typeof intersectTriangle;
export type TriangleTestName = 'watertight' | 'fast';

/** The test a structure's `triangleTest` option names ('watertight' when not given). */
export function triangleTestOf(name: unknown): TriangleTest {
  return name === 'fast' ? intersectTriangleFast : intersectTriangle;
}

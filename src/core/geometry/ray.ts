/**
 * A ray prepared once for many box and triangle tests: the reciprocal direction
 * for slab tests (t = (plane - o) * invDir: one subtraction and one multiplication,
 * as the lecture counts it) and the shear constants of the watertight triangle
 * test (Woop, Benthin, Wald 2013). Traversals reuse one PreparedRay, so a query
 * allocates nothing per node.
 */
import type { Ray } from '../types';
import { validateRay } from './validate';

export interface PreparedRay {
  ox: number; oy: number; oz: number;
  dx: number; dy: number; dz: number;
  /** 1 / direction; ±Infinity for a zero component (the sign of -0 is kept). */
  invDx: number; invDy: number; invDz: number;
  tMin: number; tMax: number;
  /** Watertight test: the dominant axis kz and the two others, and the shear. */
  kx: number; ky: number; kz: number;
  sx: number; sy: number; sz: number;
  /** The origin in that axis order: (o[kx], o[ky], o[kz]). */
  okx: number; oky: number; okz: number;
  /**
   * For boxes stored as six numbers (minX, minY, minZ, maxX, maxY, maxZ): the
   * offset of the plane the ray meets first on each axis (0 or 3, 1 or 4, 2 or 5,
   * by the sign of 1/d); the other plane is at near + 3 or near - 3.
   */
  nearX: number; nearY: number; nearZ: number;
}

export function emptyPreparedRay(): PreparedRay {
  return { ox: 0, oy: 0, oz: 0, dx: 0, dy: 0, dz: 1, invDx: Infinity, invDy: Infinity, invDz: 1, tMin: 0, tMax: Infinity, kx: 0, ky: 1, kz: 2, sx: 0, sy: 0, sz: 1, okx: 0, oky: 0, okz: 0, nearX: 0, nearY: 1, nearZ: 2 };
}

/** Validates `ray` and fills `out` (a fresh object if none is given). */
export function prepareRay(ray: Ray, out: PreparedRay = emptyPreparedRay()): PreparedRay {
  validateRay(ray);
  // Index reads, not destructuring (which runs the iterator protocol): prepareRay runs once a ray.
  const o = ray.origin, dir = ray.direction;
  const ox = o[0], oy = o[1], oz = o[2];
  const dx = dir[0], dy = dir[1], dz = dir[2];
  out.ox = ox; out.oy = oy; out.oz = oz;
  out.dx = dx; out.dy = dy; out.dz = dz;
  out.invDx = 1 / dx; out.invDy = 1 / dy; out.invDz = 1 / dz;
  out.tMin = ray.tMin ?? 0;
  out.tMax = ray.tMax ?? Infinity;
  // The axis where the direction is largest becomes "z" of the ray's own frame.
  const ax = Math.abs(dx), ay = Math.abs(dy), az = Math.abs(dz);
  const kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
  let kx = (kz + 1) % 3;
  let ky = (kx + 1) % 3;
  // Components picked by a select, not from a fresh array: no allocation a ray.
  const dkz = kz === 0 ? dx : kz === 1 ? dy : dz;
  // Keep the winding: if the dominant component is negative, swap x and y.
  if (dkz < 0) { const tmp = kx; kx = ky; ky = tmp; }
  out.kx = kx; out.ky = ky; out.kz = kz;
  out.sx = (kx === 0 ? dx : kx === 1 ? dy : dz) / dkz;
  out.sy = (ky === 0 ? dx : ky === 1 ? dy : dz) / dkz;
  out.sz = 1 / dkz;
  out.okx = kx === 0 ? ox : kx === 1 ? oy : oz;
  out.oky = ky === 0 ? ox : ky === 1 ? oy : oz;
  out.okz = kz === 0 ? ox : kz === 1 ? oy : oz;
  out.nearX = out.invDx >= 0 ? 0 : 3;
  out.nearY = out.invDy >= 0 ? 1 : 4;
  out.nearZ = out.invDz >= 0 ? 2 : 5;
  return out;
}

/**
 * Float64 rounding slack for slab tests: Ize 2013 ("Robust BVH ray traversal")
 * shows that scaling tFar by 1 + 2*gamma(3) keeps a box hit that rounding
 * would otherwise miss by one ulp.
 */
export const SLAB_FAR_SCALE = 1 + 2 * ((3 * Number.EPSILON / 2) / (1 - 3 * Number.EPSILON / 2));
/** The same slack for a far bound below zero (a ray with tMin < 0): widening moves it up, towards zero. */
export const SLAB_FAR_SHRINK = 2 - SLAB_FAR_SCALE;

/**
 * Widens a slab far bound by its rounding slack, away from the near bound: a
 * positive bound is scaled up, a negative one (behind the origin) scaled
 * towards zero. Scaling a negative bound up would shrink the interval and lose
 * the hits behind the origin that tMin < 0 asks for.
 */
export function widenFar(far: number): number {
  return far >= 0 ? far * SLAB_FAR_SCALE : far * SLAB_FAR_SHRINK;
}

/**
 * The slab test of a prepared ray against the box [minX..maxX] x ... on the
 * interval [tMin, tMax]. Returns the entry t, or Infinity on a miss (no allocation).
 *
 * The sign of 1/d says which plane of a slab the ray meets first (Williams et
 * al. 2005), so each axis costs two subtractions, two multiplications and two
 * comparisons, and no min/max of the pair. A zero direction component gives
 * invD = ±Infinity, and (plane - o) * invD is ±Infinity (the ray is inside or
 * outside that slab for all t) or, with the origin exactly ON a plane, NaN.
 * Every comparison is written `if (t > tMin) tMin = t`, which is false for NaN:
 * a ray running along a face keeps its interval, as it must for a closed box.
 */
export function slabEntry(
  r: PreparedRay,
  minX: number, minY: number, minZ: number,
  maxX: number, maxY: number, maxZ: number,
  tMin: number, tMax: number,
): number {
  let near = r.invDx >= 0 ? (minX - r.ox) * r.invDx : (maxX - r.ox) * r.invDx;
  let far = r.invDx >= 0 ? (maxX - r.ox) * r.invDx : (minX - r.ox) * r.invDx;
  if (near > tMin) tMin = near;
  far = widenFar(far);
  if (far < tMax) tMax = far;
  near = r.invDy >= 0 ? (minY - r.oy) * r.invDy : (maxY - r.oy) * r.invDy;
  far = r.invDy >= 0 ? (maxY - r.oy) * r.invDy : (minY - r.oy) * r.invDy;
  if (near > tMin) tMin = near;
  far = widenFar(far);
  if (far < tMax) tMax = far;
  near = r.invDz >= 0 ? (minZ - r.oz) * r.invDz : (maxZ - r.oz) * r.invDz;
  far = r.invDz >= 0 ? (maxZ - r.oz) * r.invDz : (minZ - r.oz) * r.invDz;
  if (near > tMin) tMin = near;
  far = widenFar(far);
  if (far < tMax) tMax = far;
  return tMin <= tMax ? tMin : Infinity;
}

/**
 * The exit t of the same slab test: the far end of the ray's interval inside
 * the box, clipped to [tMin, tMax] (the far bound inflated as in slabEntry),
 * or -Infinity on a miss. Traversals that walk cells front to back (kd-tree)
 * need both ends: slabEntry gives tNear, this gives tFar.
 */
export function slabExit(
  r: PreparedRay,
  minX: number, minY: number, minZ: number,
  maxX: number, maxY: number, maxZ: number,
  tMin: number, tMax: number,
): number {
  // The same six planes as slabEntry; it returns the other end of the interval.
  let near = r.invDx >= 0 ? (minX - r.ox) * r.invDx : (maxX - r.ox) * r.invDx;
  let far = r.invDx >= 0 ? (maxX - r.ox) * r.invDx : (minX - r.ox) * r.invDx;
  if (near > tMin) tMin = near;
  far = widenFar(far);
  if (far < tMax) tMax = far;
  near = r.invDy >= 0 ? (minY - r.oy) * r.invDy : (maxY - r.oy) * r.invDy;
  far = r.invDy >= 0 ? (maxY - r.oy) * r.invDy : (minY - r.oy) * r.invDy;
  if (near > tMin) tMin = near;
  far = widenFar(far);
  if (far < tMax) tMax = far;
  near = r.invDz >= 0 ? (minZ - r.oz) * r.invDz : (maxZ - r.oz) * r.invDz;
  far = r.invDz >= 0 ? (maxZ - r.oz) * r.invDz : (minZ - r.oz) * r.invDz;
  if (near > tMin) tMin = near;
  far = widenFar(far);
  if (far < tMax) tMax = far;
  return tMin <= tMax ? tMax : -Infinity;
}

/**
 * slabEntry for a box stored at bounds[f .. f + 5] (minX, minY, minZ, maxX,
 * maxY, maxZ), the node layout of the BVH, with the ray passed as plain
 * numbers (origin, 1/d, and the near-plane offsets of PreparedRay) that a
 * traversal keeps in locals for the whole walk. A box costs six loads, six
 * subtractions, six multiplications and a few comparisons, with no branch on
 * the data. Same NaN rule, same far-bound inflation, same result as slabEntry.
 */
export function boxEntry(
  bounds: ArrayLike<number>, f: number,
  ox: number, oy: number, oz: number, invDx: number, invDy: number, invDz: number,
  nearX: number, nearY: number, nearZ: number, tMin: number, tMax: number,
): number {
  let exit = Infinity;
  let near = (bounds[f + nearX] - ox) * invDx, far = (bounds[f + 3 - nearX] - ox) * invDx;
  if (near > tMin) tMin = near;
  if (far < exit) exit = far;
  near = (bounds[f + nearY] - oy) * invDy; far = (bounds[f + 5 - nearY] - oy) * invDy;
  if (near > tMin) tMin = near;
  if (far < exit) exit = far;
  near = (bounds[f + nearZ] - oz) * invDz; far = (bounds[f + 7 - nearZ] - oz) * invDz;
  if (near > tMin) tMin = near;
  if (far < exit) exit = far;
  // One widening instead of three: widening keeps the order of the fars.
  exit = exit >= 0 ? exit * SLAB_FAR_SCALE : exit * SLAB_FAR_SHRINK;
  if (tMax < exit) exit = tMax;
  return tMin <= exit ? tMin : Infinity;
}

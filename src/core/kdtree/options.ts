/**
 * Build options of the kd-tree and the cost formulas the builders minimise.
 * Every option, its default and its range is declared once, in schema.ts
 * (KDTREE_SCHEMA); here the defaults that depend on the scene are filled in:
 * leafSize (4 for centre and median, 0 for the cost-driven strategies, which
 * let the cost decide), maxDepth (pbrt's round(8 + 1.3 log2 N), at most 60),
 * dims (the scene's) and radius (2% of the largest root extent).
 *
 * The costs: 'full' C_trav + C_isect * (p_left*N_left + p_right*N_right)
 * (Wald & Havran 2006, K_T = 15, K_I = 20), 'lecture' Empty_Cost +
 * N_left*p(x) + N_right*(1 - p(x)), the slide's formula.
 *
 * p(x) is the conditional probability that a ray through the cell also meets
 * the child: SA(child) / SA(cell) in 3D (MacDonald & Booth 1990) and, for a
 * 2D tree (dims = 2), perimeter(child) / perimeter(cell): by Crofton's formula
 * a random line meets a convex 2D region in proportion to its perimeter.
 */
import type { AABB } from '../types';
import { resolveOptions } from '../options';
import { KDTREE_SCHEMA } from './schema';
import { boxArea } from '../geometry/mesh';
import type { KdPrecision } from './layout';

export type KdStrategy = 'centre' | 'median' | 'sah' | 'binned' | 'vvh';
export const KD_STRATEGIES: readonly KdStrategy[] = ['centre', 'median', 'sah', 'binned', 'vvh'];
export type KdCostModel = 'full' | 'lecture';

export interface KdBuildOptions {
  strategy?: KdStrategy;
  costModel?: KdCostModel;
  traversalCost?: number;
  intersectionCost?: number;
  emptyCost?: number;
  emptyBonus?: number;
  bins?: number;
  leafSize?: number;
  maxDepth?: number;
  precision?: KdPrecision;
  dims?: 2 | 3;
  radius?: number;
  maxBytes?: number;
}

export type ResolvedKdOptions = Required<KdBuildOptions>;

/**
 * Checks the options against KDTREE_SCHEMA (unknown keys, kinds and ranges:
 * one validator for every structure) and fills in the defaults that depend on
 * the scene of `count` primitives in `bounds`.
 */
export function resolveKdOptions(options: KdBuildOptions | Record<string, unknown> | null | undefined, count: number,
  sceneDims: 2 | 3, bounds: AABB): ResolvedKdOptions {
  const o = resolveOptions('kdtree', KDTREE_SCHEMA, options);
  const strategy = o.strategy as KdStrategy;
  const traversalCost = o.traversalCost as number, intersectionCost = o.intersectionCost as number;
  const emptyCost = (o.emptyCost as number | undefined) ?? traversalCost / intersectionCost;
  const leafSize = (o.leafSize as number | undefined) ?? (strategy === 'centre' || strategy === 'median' ? 4 : 0);
  const maxDepth = (o.maxDepth as number | undefined) ?? Math.min(60, Math.round(8 + 1.3 * Math.log2(Math.max(1, count))));
  let largest = 0;
  for (let k = 0; k < 3; k++) largest = Math.max(largest, bounds.max[k] - bounds.min[k]);
  // 2% of an extent that overflows is Infinity: such a scene gets R = the largest finite number instead.
  const radius = (o.radius as number | undefined) ?? (largest > 0 ? Math.min(0.02 * largest, Number.MAX_VALUE) : 1);
  return {
    strategy, costModel: o.costModel as KdCostModel, traversalCost, intersectionCost, emptyCost, emptyBonus: o.emptyBonus as number,
    bins: o.bins as number, leafSize, maxDepth, precision: o.precision as KdPrecision, dims: (o.dims as 2 | 3 | undefined) ?? sceneDims,
    radius, maxBytes: o.maxBytes as number,
  };
}

/**
 * The cost of splitting a cell of N primitives into children with nLeft and
 * nRight primitives, whose probabilities are pLeft and pRight.
 * 'lecture' is the slide's formula, where p_right is taken as 1 - p_left (for
 * boxes it is not: SA(left) + SA(right) > SA(cell), which is why the full form
 * differs); its units are "one intersection test".
 */
export function splitCost(o: ResolvedKdOptions, pLeft: number, pRight: number, nLeft: number, nRight: number): number {
  if (o.costModel === 'lecture') return o.emptyCost + nLeft * pLeft + nRight * (1 - pLeft);
  const cost = o.traversalCost + o.intersectionCost * (pLeft * nLeft + pRight * nRight);
  // Wald & Havran 2006, eq. 4: favour cutting off empty space (λ < 1 when one side is empty).
  return nLeft === 0 || nRight === 0 ? o.emptyBonus * cost : cost;
}

/** The cost of making the cell a leaf of n primitives, in the same units as splitCost. */
export function leafCost(o: ResolvedKdOptions, n: number): number {
  return o.costModel === 'lecture' ? n : o.intersectionCost * n;
}

/** The measure p(child) is proportional to: surface area in 3D, perimeter in 2D. `c` holds min xyz, max xyz. */
export function cellMeasure(dims: 2 | 3, minX: number, minY: number, minZ: number, maxX: number, maxY: number, maxZ: number): number {
  if (dims === 2) return 2 * (maxX - minX + (maxY - minY));
  return boxArea(minX, minY, minZ, maxX, maxY, maxZ);
}

/** SA(child) / SA(cell) for a child that is the cell with axis `axis` clipped to [lo, hi]; 1 for a cell of measure 0. */
export function childProbability(dims: 2 | 3, cell: ArrayLike<number>, axis: number, lo: number, hi: number, cellM: number): number {
  if (!(cellM > 0)) return 1;
  const mn0 = axis === 0 ? lo : cell[0], mn1 = axis === 1 ? lo : cell[1], mn2 = axis === 2 ? lo : cell[2];
  const mx0 = axis === 0 ? hi : cell[3], mx1 = axis === 1 ? hi : cell[4], mx2 = axis === 2 ? hi : cell[5];
  return cellMeasure(dims, mn0, mn1, mn2, mx0, mx1, mx2) / cellM;
}

/** Rounds a split to the storage precision. Classification then uses the stored value, so build and traversal agree. */
export function storeSplit(value: number, precision: KdPrecision): number {
  return precision === 'float32' ? Math.fround(value) : value;
}

/** splitCost of the plane `split` on `axis` of `cell` with nLeft / nRight primitives on each side. */
export function planeCost(o: ResolvedKdOptions, cell: ArrayLike<number>, axis: number, split: number, nLeft: number, nRight: number): number {
  const m = cellMeasure(o.dims, cell[0], cell[1], cell[2], cell[3], cell[4], cell[5]);
  const pLeft = childProbability(o.dims, cell, axis, cell[axis], split, m);
  const pRight = childProbability(o.dims, cell, axis, split, cell[3 + axis], m);
  return splitCost(o, pLeft, pRight, nLeft, nRight);
}

/**
 * The measure of `cell` with the extent along `axis` replaced by L is
 * c0 + c1 * L: surface area and perimeter are linear in any one extent. The
 * sweeps price thousands of planes a node with one multiply-add each. (A flat
 * axis gets c1 = 0; the sweeps never split one.)
 */
export function linearMeasure(dims: 2 | 3, cell: ArrayLike<number>, axis: number): [number, number] {
  const x0 = cell[0], y0 = cell[1], z0 = cell[2];
  const c0 = cellMeasure(dims, x0, y0, z0, axis === 0 ? x0 : cell[3], axis === 1 ? y0 : cell[4], axis === 2 ? z0 : cell[5]);
  const extent = cell[3 + axis] - cell[axis];
  const full = cellMeasure(dims, x0, y0, z0, cell[3], cell[4], cell[5]);
  return [c0, extent > 0 ? (full - c0) / extent : 0];
}

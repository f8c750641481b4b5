/**
 * One entry point for every build strategy: resolves the options (documented
 * in options.ts) and hands the primitives to the strategy's file.
 */
import type { Tracer } from '../trace';
import type { KdTree } from './layout';
import type { KdPrimitives } from './primitives';
import { resolveKdOptions, type KdBuildOptions, type KdStrategy, type ResolvedKdOptions } from './options';
import { boundsOf, cellToAABB, type KdBuildEvent } from './builder';
import { buildCentre, kdBuildCentreSource } from './buildCentre';
import { buildMedian, kdBuildMedianSource } from './buildMedian';
import { buildSah, kdBuildSahSource } from './buildSah';
import { buildBinned, kdBuildBinnedSource } from './buildBinned';
import { buildVvh, kdBuildVvhSource } from './buildVvh';

/** The source file of each strategy's build loop (for the code panel and the marker test). */
export const kdBuildSources: Record<KdStrategy, string> = {
  centre: kdBuildCentreSource,
  median: kdBuildMedianSource,
  sah: kdBuildSahSource,
  binned: kdBuildBinnedSource,
  vvh: kdBuildVvhSource,
};

export function buildKdTree(prims: KdPrimitives, options?: KdBuildOptions | Record<string, unknown> | null, trace?: Tracer<KdBuildEvent>): KdTree {
  const opts = resolveKdOptions(options, prims.count, prims.dims, cellToAABB(boundsOf(prims)));
  return buildWith(prims, opts, trace);
}

export function buildWith(prims: KdPrimitives, opts: ResolvedKdOptions, trace?: Tracer<KdBuildEvent>): KdTree {
  switch (opts.strategy) {
    case 'centre': return buildCentre(prims, opts, trace);
    case 'median': return buildMedian(prims, opts, trace);
    case 'sah': return buildSah(prims, opts, trace);
    case 'binned': return buildBinned(prims, opts, trace);
    case 'vvh': return buildVvh(prims, opts, trace);
  }
}

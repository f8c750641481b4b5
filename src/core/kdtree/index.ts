/** The kd-tree: the public API (see the files for the algorithms and their step names). */
export {
  KdTree, LEAF_FLAG, MAX_OFFSET, flagDimAndOffset, isLeaf, splitAxis, leftChild, splitPosition, leafIndex, leafFirst,
  leafSize, leafPrimitives, type KdPrecision,
} from './layout';
export {
  resolveKdOptions, splitCost, leafCost, cellMeasure, storeSplit, KD_STRATEGIES,
  type KdBuildOptions, type ResolvedKdOptions, type KdStrategy, type KdCostModel,
} from './options';
export {
  meshPrimitives, boxPrimitives2, segmentPrimitives2, pointPrimitives, toPointSet, type KdPrimitives, type KdPointSet,
} from './primitives';
export { KD_BUILD_STEPS, type KdBuildEvent, type KdLeafReason } from './builder';
export { buildKdTree, kdBuildSources } from './build';
export { buildCentre, kdBuildCentreSource } from './buildCentre';
export { buildMedian, kdBuildMedianSource } from './buildMedian';
export { buildSah, kdBuildSahSource } from './buildSah';
export { buildBinned, kdBuildBinnedSource } from './buildBinned';
export { buildVvh, kdBuildVvhSource } from './buildVvh';
export {
  traverseKd, KdTraversalScratch, emptyKdHit, KD_TRAVERSE_STEPS, kdTraverseSource,
  type KdTraversalEvent, type KdTraverseStep, type KdLeafTest, type KdHitRecord,
} from './traverse';
export { KdTreeAccelerator, KdScene2, type KdHit2 } from './accelerator';
export { buildKdPointTree, type KdPointTree } from './points';
export { kNearest, KD_KNN_STEPS, kdKnnSource, type KdKnnEvent, type KdKnnStep, type KnnResult } from './knn';
export { radiusSearch, KD_RADIUS_STEPS, kdRadiusSource, type KdRadiusEvent, type KdRadiusStep } from './radius';
export { kdLectureExample, type KdLectureExample } from './lectureExample';
export { KDTREE_SCHEMA } from './schema';

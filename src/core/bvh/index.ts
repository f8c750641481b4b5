/** The BVH's public API (re-exported from src/core/index.ts). */
export { BVH, buildBvh, type BvhOptions, type BvhTraversal, type BvhMeshData } from './bvh';
export { BVH_SCHEMA, BVH_BUILD_SCHEMA } from './schema';
export {
  buildNodes as buildBvhNodes, resolveBuildOptions as resolveBvhBuildOptions, releaseBuildScratch as releaseBvhBuildScratch, BVH_BUILD_STEPS, bvhBuildSource,
  type BvhBuilder, type BvhBuildOptions, type BvhBuildEvent,
} from './build';
export { BVH_MEDIAN_STEPS, bvhMedianSource, type MedianEvent as BvhMedianEvent } from './buildMedian';
export { BVH_BINNED_STEPS, bvhBinnedSource, type BinnedEvent as BvhBinnedEvent } from './buildBinned';
export { BVH_SWEEP_STEPS, bvhSweepSource, type SweepEvent as BvhSweepEvent } from './buildSweep';
export { BVH_LBVH_STEPS, bvhLbvhSource, type LbvhEvent as BvhLbvhEvent } from './buildLbvh';
export {
  BYTES_PER_NODE_F32 as BVH_NODE_BYTES, BYTES_PER_NODE_F64 as BVH_NODE_BYTES_F64, MAX_LEAF_SIZE as BVH_MAX_LEAF_SIZE,
  isLeaf as bvhIsLeaf, rightChild as bvhRightChild, skipLinkOf as bvhSkipLink, splitAxis as bvhSplitAxis,
  leafFirst as bvhLeafFirst, leafCount as bvhLeafCount, leafTriangles as bvhLeafTriangles, nodeBounds as bvhNodeBounds,
  sahCost as bvhSahCost, maxDepthOf as bvhMaxDepth, type BvhNodes, type BvhPrecision,
} from './layout';
export { traverseStack as traverseBvhStack, BVH_STACK_STEPS, bvhStackSource, type BvhStackEvent, type TraversalCounters as BvhTraversalCounters } from './traverseStack';
export { traverseSkip as traverseBvhSkip, BVH_SKIP_STEPS, bvhSkipSource, type BvhSkipEvent } from './traverseSkip';
export { traverseStackFast as traverseBvhStackFast } from './traverseFast';
export {
  buildSphereTree, traverseSphereTree, sphereEntry, sphereTreeTightness, SPHERE_STEPS as BVH_SPHERE_STEPS, sphereTreeSource,
  type SphereTree, type SphereEvent as BvhSphereEvent,
} from './sphereTree';
export {
  cullFrustum as cullBvhFrustum, frustumFromCamera, classifyBox as classifyBoxFrustum, packPlanes as packFrustumPlanes,
  FRUSTUM_STEPS as BVH_FRUSTUM_STEPS, frustumSource as bvhFrustumSource,
  type Plane as FrustumPlane, type FrustumCamera, type FrustumEvent as BvhFrustumEvent, type FrustumResult as BvhFrustumResult,
} from './frustum';
export { buildBvh2D, nodeBox2 as bvhNodeBox2, nodeCircle2 as bvhNodeCircle2, type Bvh2D, type Circle2 as BvhCircle2 } from './bvh2d';
export { type BvhWidth, type BvhTriangleStorage } from './bvh';
export {
  collapseToWide, traverseWide, BVH_WIDE_STEPS, bvhWideSource, WIDE_EMPTY, BYTES_PER_WIDE_NODE_F32, BYTES_PER_WIDE_NODE_F64,
  type WideNodes, type WideMeshData, type WideBuildEvent, type WideTraversalEvent,
} from './wide';
export { precomputeTriangles, intersectPrecomputed, BYTES_PER_PRECOMPUTED_TRIANGLE } from '../geometry/precomputed';

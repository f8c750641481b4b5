/** Cache-friendly tree layouts, the cache simulator and the Z-order image and matrix tasks (the lecture's section 9). */
export {
  CacheLevel, CacheSimulator, ReadCounter, CACHE_PRESETS, CACHE_PRESET_NAMES, CACHE_SCHEMA, resolveCacheGeometry,
  type CacheOptions, type CacheGeometry, type CacheLevelStats, type CachePreset, type LineOutcome, type MemoryProbe,
} from './cache';
export { SearchTree, kdShape, bvhShape, bstShape, type LayoutTreeKind, type TreeShape } from './tree';
export { preOrder, pairsDepthFirst, pairsBreadthFirst, pairsVanEmdeBoas, pairsTreelets, scatteredHeap } from './orders';
export {
  buildLayout, nodeAtAddress, nodeSize, requireLayoutName, layoutSourceOf, NodeMemory, LAYOUT_NAMES, LAYOUT_LINKS, LAYOUT_SCHEMA,
  HEAP_HEADER_BYTES, type LayoutName, type LayoutOptions, type LayoutSource, type LinkStyle, type TreeLayout,
} from './layout';
export { traverseKdLayout, KdLayoutScratch, LAYOUT_KD_STEPS, layoutKdSource, type LayoutKdEvent } from './traverseKd';
export { traverseBvhLayout, BvhLayoutScratch, LAYOUT_BVH_STEPS, layoutBvhSource, type LayoutBvhEvent, type BvhTriangles } from './traverseBvh';
export { searchLayout, LAYOUT_BST_STEPS, layoutBstSource, type LayoutBstEvent } from './searchBst';
export {
  KdLayoutRays, BvhLayoutRays, layoutCaster, simulateRays, withPlaneReads, dataBytes, type LayoutCaster, type LayoutRunStats, type SimulateOptions,
} from './measure';
export { planarLayout, planarIndex, requirePlanarLayout, PLANAR_LAYOUTS, type PlanarLayout, type PlanarLayoutName } from './planar';
export { StoredImage, readImage, requireImageWalk, IMAGE_WALKS, IMAGE_STEPS, imageSource, type ImageWalk, type ImageReadEvent } from './image';
export {
  StoredMatrix, multiply, placeMatrices, MULTIPLY_ORDERS, MATRIX_STEPS, RECURSIVE_LEAF, matrixSource, type MultiplyOrder, type MatrixEvent,
} from './matrix';

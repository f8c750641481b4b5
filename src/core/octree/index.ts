/** The octree: centre-split build, the parametric traversal (3D and 2D), the hierarchical Z-buffer, voxel cells. */
export {
  buildOctree, octreeBytes, octreeStats, rootCube, isLeaf as octreeIsLeaf, firstChild as octreeFirstChild,
  leafOffset as octreeLeafOffset, leafCount as octreeLeafCount, LEAF_FLAG as OCTREE_LEAF_FLAG, OCTREE_DEFAULTS,
  type OctreeData, type OctreeOptions,
} from './build';
export { OCTREE_SCHEMA, MAX_OCTREE_DEPTH } from './schema';
export {
  traverseOctree, createOctreeQuery, firstNode, exitPlane, exitTable, END, EXIT_PLANES, OCTREE_TRAVERSE_STEPS, octreeTraverseSource,
  type OctreeQuery, type OctreeTraversalEvent,
} from './traverse';
export { Octree } from './octree';
export { buildQuadtree, quadtreeCells, type QuadtreeData, type QuadtreeOptions, type QuadtreeCell } from './quadtree';
export {
  traverseQuadtree, quadSubnodesCrossed, quadtreeFigureRays, quadExitTable, QUAD_END, QUADTREE_TRAVERSE_STEPS, quadtreeTraverseSource,
  type Ray2, type QuadtreeTraversalEvent, type QuadtreeWalk,
} from './quadtreeTraverse';
export { hierarchicalZ, projectBox, eyePosition, HIZ_STEPS, hizSource, type HiZEvent, type HiZOptions, type HiZResult, type Rect } from './hiz';
export { octreeCells, type OctreeCells } from './voxels';

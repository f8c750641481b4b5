/** The regular grid: build, DDA traversal, voxelWalk and the precision study. */
export {
  buildGrid, cellOf, chooseResolution, gridBytes, gridBounds, requireExtent, GRID_DEFAULTS, MAX_GRID_AXIS, MAX_GRID_EXTENT, MIN_GRID_EXTENT,
  type GridData, type GridOptions,
} from './build';
export { GRID_SCHEMA } from './schema';
export { ddaStart, ddaStep, ddaExit, emptyDdaState, gridDdaSource, type DdaState } from './dda';
export { traverseGrid, createGridQuery, GRID_TRAVERSE_STEPS, gridTraverseSource, type GridQuery, type GridTraversalEvent } from './traverse';
export { UniformGrid } from './grid';
export { voxelWalk, VOXEL_WALK_SCHEMA, VOXEL_WALK_DEFAULT_CAP, type VoxelWalkOptions } from './voxelWalk';
export {
  latticeWalkFloat, latticeWalkInteger, latticeWalkExact, voxelWalkFixed, firstDivergence, measureWalkPrecision,
  type FloatPrecision, type WalkPrecisionOptions, type WalkPrecisionReport, type WalkPrecisionRow,
} from './precision';

/** The Bounding Interval Hierarchy (Wächter & Keller 2006): 12-byte two-plane nodes, the middle-of-candidate-box build, interval-stack traversal. */
export { BihTree, float32Up, float32Down, BIH_NODE_BYTES, type BihStats } from './tree';
export { buildBih, BIH_BUILD_STEPS, bihBuildSource, type BihBuildOptions, type BihBuildEvent } from './build';
export { traverseBih, BihStack, BIH_TRAVERSE_STEPS, bihTraverseSource, type BihTraverseEvent, type BihStackEntry, type BihItemTest, type BihHit } from './traverse';
export { Bih, Bih2, raySegment2, type BihOptions, type Hit2 } from './bih';
export { BIH_SCHEMA, BIH_MAX_LEAF_SIZE } from './schema';

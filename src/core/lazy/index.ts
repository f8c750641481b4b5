/** Structures built on demand: only the part of the tree the rays reach. */
export { OnDemandBvh, LAZY_NODE_BYTES, type OnDemandBvhOptions } from './onDemandBvh';
export { LAZY_BVH_SCHEMA, TRIANGLE_TEST_SPEC, LAZY_MAX_LEAF_SIZE } from './schema';

/**
 * The public API of the core: pure TypeScript, no DOM, no three.js. Runs in
 * Node (tests, benchmarks), in the page and in Web Workers.
 */
export type { AABB, AcceleratorFactory, Hit, QueryCounters, Ray, RayAccelerator, StructureStats, TriangleMesh, Vec2, Vec3 } from './types';
export type { TraceEvent, Tracer } from './trace';
export { record } from './trace';
export { requireFinite, requireInteger } from './errors';
export { mulberry32, randomInt, type Random } from './random';
export { validateMesh, validateRay } from './geometry/validate';
export { prepareRay, slabEntry, type PreparedRay } from './geometry/ray';
export { intersectTriangle, emptyTriangleHit, type TriangleHit } from './geometry/triangle';
export { boxArea, meshBounds, triangleBounds, triangleCentroids, triangleCount } from './geometry/mesh';
export { BruteForce } from './brute/brute';
export { accelerators, acceleratorEntries, acceleratorNames, acceleratorSchemas, type AcceleratorEntry, type AcceleratorName } from './accelerators';
export { resolveOptions, schemaRows, DEFAULT_MAX_BYTES, type OptionSchema, type OptionSpec, type ResolvedOptions } from './options';
export { Budget } from './budget';
export { RangeSafeAccelerator } from './rangeSafe';
export { RAW_EXPONENT_LIMIT, FLOAT32_EXPONENT_LIMIT, RESCALE_EXPONENT_LIMIT, exponentOf } from './geometry/range';
export { randomSoup, mergeMeshes, transformMesh } from './scenes/soup';
export { randomPoints2, clusteredPoints2, randomSegments2, randomBoxes2, type Segment2, type Box2 } from './scenes/scenes2d';
export { primaryRays, randomRays, rayAt, type RaySet } from './scenes/rays';
export * from './zorder';
export * from './grid';
export * from './bsp';
export * from './bih';
export * from './octree';
export * from './kdtree';
export { bruteKNearest, bruteRadius } from './brute/points';
export * from './bvh';
export * from './layout';

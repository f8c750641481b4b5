/**
 * The octree's options, declared once (see options.ts): the constructor checks
 * them with resolveOptions('octree', OCTREE_SCHEMA, options), and the UI's
 * pickers and docs/options.md are made from the same table.
 */
import { MAX_BYTES_SPEC, TRIANGLE_TEST_SPEC, type OptionSchema } from '../options';

/** The deepest octree there is: 2^20 cells an axis (and the traversal's stack is maxDepth + 2 frames). */
export const MAX_OCTREE_DEPTH = 20;

export const OCTREE_SCHEMA = {
  maxDepth: {
    type: 'integer', min: 0, max: MAX_OCTREE_DEPTH, default: 10,
    doc: 'the deepest level (the root is level 0): a node there stays a leaf however many triangles it holds',
    docRu: "самый глубокий уровень (корень — уровень 0): узел на нём остаётся листом, сколько бы в нём ни было треугольников",
  },
  leafSize: {
    type: 'integer', min: 1, max: 2 ** 30, default: 8,
    doc: 'a node with at most this many triangles stays a leaf; a larger one is cut into eight, unless the cut separates nothing',
    docRu: "узел не более чем со столькими треугольниками остаётся листом; больший режется на восемь, если разрез хоть что-то разделяет",
  },
  maxBytes: MAX_BYTES_SPEC,
  triangleTest: TRIANGLE_TEST_SPEC,
} as const satisfies OptionSchema;

/**
 * The options of the on-demand BVH (onDemandBvh.ts), declared once as every
 * structure's are (see ../options.ts): the constructor checks them with
 * resolveOptions('bvh-lazy', LAZY_BVH_SCHEMA, options), and the lab's pickers
 * are made from the same table.
 */
import { MAX_BYTES_SPEC, TRIANGLE_TEST_SPEC, type OptionSchema } from '../options';

/** The triangleTest option as every structure declares it (options.ts): re-exported for the lab. */
export { TRIANGLE_TEST_SPEC };

/** The largest leaf: the traversal tests a leaf's triangles one by one, so leaves stay small. */
export const LAZY_MAX_LEAF_SIZE = 64;

export const LAZY_BVH_SCHEMA = {
  leafSize: {
    type: 'integer', min: 1, max: LAZY_MAX_LEAF_SIZE, default: 4,
    doc: 'a node of at most this many triangles becomes a leaf when a ray first enters it',
    docRu: "узел не более чем из стольких треугольников становится листом, когда в него впервые входит луч",
  },
  bins: {
    type: 'integer', min: 2, max: 256, default: 16,
    doc: "bins an axis for the surface area heuristic that splits a node (as the BVH's builder 'binned')",
    docRu: "корзин на ось для эвристики площади поверхности, делящей узел (как у построителя 'binned' в BVH)",
  },
  eager: {
    type: 'boolean', default: false,
    doc: 'build every node at once (the full tree, to compare with): the same splits, made before the first ray',
    docRu: "построить все узлы сразу (полное дерево, для сравнения): те же разбиения, сделанные до первого луча",
  },
  triangleTest: TRIANGLE_TEST_SPEC,
  maxBytes: MAX_BYTES_SPEC,
} as const satisfies OptionSchema;

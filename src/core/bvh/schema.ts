/**
 * The BVH's options, declared once (see options.ts): the constructor checks
 * them with resolveOptions('bvh', BVH_SCHEMA, options), and the UI's pickers
 * and docs/options.md are made from the same table. The 2D entry (bvh2d.ts)
 * builds with the same builders and takes the build options only.
 */
import { MAX_BYTES_SPEC, PRECISION_SPEC, TRIANGLE_TEST_SPEC, type OptionSchema } from '../options';
import { MAX_LEAF_SIZE } from './layout';

/** The options of a build (every builder reads these): shared by the 3D BVH and the 2D entry. */
export const BVH_BUILD_SCHEMA = {
  builder: {
    type: 'enum', values: ['median', 'binned', 'sweep', 'lbvh'], default: 'binned',
    doc: "how a node's triangles are split in two: 'median' (half on each side of the middle centre), "
      + "'binned' (surface area heuristic on a few bins, Wald 2007), 'sweep' (the heuristic at every centre: best tree, slowest build) "
      + "or 'lbvh' (sorted by Morton code: fastest build, loosest tree)",
  },
  bins: {
    type: 'integer', min: 2, max: 256, default: 16,
    doc: "bins an axis for builder 'binned': more bins try more planes (a better tree, a slower build)",
  },
  binAxes: {
    type: 'enum', values: ['all', 'longest'], default: 'all',
    doc: "which axes builder 'binned' tries: 'all' three, or only the 'longest' of the centres' bounds (Wald 2007: a third of the work)",
  },
  leafSize: {
    type: 'integer', min: 1, max: MAX_LEAF_SIZE, default: 4,
    doc: 'a node of at most this many triangles becomes a leaf: larger leaves make fewer nodes and more triangle tests a ray',
  },
  precision: PRECISION_SPEC,
  maxBytes: MAX_BYTES_SPEC,
} as const satisfies OptionSchema;

/** Every option of `accelerators.bvh`: the build's, and how a ray walks the tree. */
export const BVH_SCHEMA = {
  ...BVH_BUILD_SCHEMA,
  traversal: {
    type: 'enum', values: ['stack', 'skip'], default: 'stack',
    doc: "how a ray walks the tree: 'stack' (nearer child first, farther one kept on a stack) "
      + "or 'skip' (no stack: left to right by skip links, Smits 1998)",
  },
  triangleTest: TRIANGLE_TEST_SPEC,
} as const satisfies OptionSchema;

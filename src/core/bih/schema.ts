/**
 * The BIH's options, declared once (see ../options.ts): buildBih checks them
 * with resolveOptions('bih', ...), and the UI's pickers and docs/options.md are
 * made from the same table. `maxLeafSize` is the name this code used first (and
 * the one in Wächter & Keller's pseudo-code); it stays, as an alias of leafSize,
 * so old links and scripts keep working.
 */
import { MAX_BYTES_SPEC, TRIANGLE_TEST_SPEC, type OptionSchema } from '../options';

/** The largest leaf the options allow (a BIH leaf stores its count in a full 32-bit word; this is a sane bound). */
export const BIH_MAX_LEAF_SIZE = 1 << 20;

export const BIH_SCHEMA = {
  leafSize: {
    type: 'integer', min: 1, max: BIH_MAX_LEAF_SIZE, default: 2,
    doc: 'a node of at most this many triangles becomes a leaf (more are kept only where the candidate box cannot be halved any more)',
    docRu: "узел не более чем из стольких треугольников становится листом (больше остаётся только там, где ящик-кандидат нельзя больше делить пополам)",
  },
  maxDepth: {
    type: 'integer', min: 0, max: 1000, default: 64,
    doc: 'no node deeper than this is split (64: a 2^-64 candidate box is below any float32 feature)',
    docRu: "узлы глубже этого не делятся (64: ящик-кандидат размером 2^-64 меньше любой детали во float32)",
  },
  emptySpaceRatio: {
    type: 'number', min: 0, max: Infinity, default: 0.25,
    doc: 'an empty-space cut is made when the empty slab beside the items is at least this fraction of the node (Infinity: never)',
    docRu: "отсечение пустоты делается, когда пустой слой рядом с объектами занимает не меньше этой доли узла (Infinity: никогда)",
  },
  maxBytes: MAX_BYTES_SPEC,
  triangleTest: TRIANGLE_TEST_SPEC,
  maxLeafSize: {
    type: 'alias', of: 'leafSize',
    doc: "the former name of leafSize (Wächter & Keller's maxLeafSize), kept as an alias: give one of the two",
    docRu: "прежнее имя leafSize (maxLeafSize у Wächter & Keller), оставлено как синоним: задайте одно из двух",
  },
} as const satisfies OptionSchema;

/** What buildBih takes besides: the split axes (2 for a scene in z = 0, the 2D views; not a user option). */
export const BIH_BUILD_SCHEMA = {
  ...BIH_SCHEMA,
  axes: {
    type: 'integer', min: 2, max: 3, default: 3,
    doc: '2: a scene in the plane z = 0, split on x and y only; 3: split on x, y and z',
    docRu: "2: сцена в плоскости z = 0, деление только по x и y; 3: деление по x, y и z",
  },
} as const satisfies OptionSchema;

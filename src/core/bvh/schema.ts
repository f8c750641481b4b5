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
    docRu: "как делятся надвое треугольники узла: 'median' (половина по каждую сторону от среднего центра), 'binned' (эвристика площади поверхности на нескольких корзинах, Wald 2007), 'sweep' (эвристика в каждом центре: лучшее дерево, самое медленное построение) или 'lbvh' (сортировка по коду Мортона: самое быстрое построение, самое рыхлое дерево)",
  },
  bins: {
    type: 'integer', min: 2, max: 256, default: 16,
    doc: "bins an axis for builder 'binned': more bins try more planes (a better tree, a slower build)",
    docRu: "корзин на ось для построителя 'binned': больше корзин — больше пробуемых плоскостей (лучше дерево, медленнее построение)",
  },
  binAxes: {
    type: 'enum', values: ['all', 'longest', 'adaptive'], default: 'longest',
    doc: "which axes builder 'binned' tries: only the 'longest' of the centres' bounds (Wald 2007: a third of the binning, an SAH cost 2-4% higher), "
      + "'all' three, or 'adaptive': the longest first, the other two only where its best plane is poor",
    docRu: "какие оси пробует построитель 'binned': только самую длинную ось границ центров ('longest'; Wald 2007: треть работы корзин, стоимость SAH выше на 2-4%), "
      + "все три ('all') или 'adaptive': сначала самую длинную, две другие — только там, где её лучшая плоскость плоха",
  },
  leafSize: {
    type: 'integer', min: 1, max: MAX_LEAF_SIZE, default: 4,
    doc: 'a node of at most this many triangles becomes a leaf: larger leaves make fewer nodes and more triangle tests a ray',
    docRu: "узел не более чем из стольких треугольников становится листом: крупнее листья — меньше узлов и больше тестов треугольников на луч",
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
    docRu: "как луч обходит дерево: 'stack' (сначала ближний потомок, дальний — в стек) или 'skip' (без стека: слева направо по ссылкам пропуска, Smits 1998)",
  },
  triangleTest: TRIANGLE_TEST_SPEC,
  width: {
    type: 'integer', min: 2, max: 4, values: [2, 4], default: 2,
    doc: 'children a node: 2 (the binary tree the lessons step through) or 4 (the binary tree collapsed into a BVH4, '
      + 'Dammertz et al. 2008: about half the steps a ray, four boxes a step, and its own ordered walk, so traversal applies to width 2 only)',
    docRu: 'потомков у узла: 2 (двоичное дерево, по которому идут уроки) или 4 (двоичное дерево, свёрнутое в BVH4, '
      + 'Dammertz и др. 2008: примерно вдвое меньше шагов на луч, четыре коробки за шаг и свой упорядоченный обход, поэтому traversal действует только при ширине 2)',
  },
  triangles: {
    type: 'enum', values: ['indexed', 'precomputed'], default: 'indexed',
    doc: "what a leaf's triangle test reads: 'indexed' (three vertex indices, then the vertices: no extra memory, the triangleTest option) "
      + "or 'precomputed' (Baldwin & Weber 2016: a 3x4 affine transform a triangle, 96 bytes in float64, one division a test; "
      + 'not watertight, t within a relative 1e-9 of the exact one; replaces triangleTest)',
    docRu: "что читает тест треугольника в листе: 'indexed' (три индекса вершин, затем вершины: без лишней памяти, опция triangleTest) "
      + "или 'precomputed' (Baldwin & Weber 2016: аффинное преобразование 3x4 на треугольник, 96 байт во float64, одно деление на тест; "
      + 'не водонепроницаем, t в пределах относительной 1e-9 от точного; заменяет triangleTest)',
  },
} as const satisfies OptionSchema;

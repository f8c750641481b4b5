/**
 * The kd-tree's options, declared once (see ../options.ts): resolveKdOptions
 * checks them with resolveOptions('kdtree', KDTREE_SCHEMA, options) and then
 * fills in the defaults that depend on the scene (leafSize by strategy,
 * maxDepth by pbrt's rule, dims and radius from the scene). The UI's pickers
 * and docs/options.md are made from the same table.
 */
import { MAX_BYTES_SPEC, TRIANGLE_TEST_SPEC, PRECISION_SPEC, type OptionSchema } from '../options';

/** The largest cost constant accepted (costs are relative: only their ratio matters). */
const MAX_COST = 1e6;

export const KDTREE_SCHEMA = {
  strategy: {
    type: 'enum', values: ['centre', 'median', 'sah', 'binned', 'vvh'], default: 'sah',
    doc: "where a cell is split: 'centre' (the middle of its longest axis), 'median' (the median primitive centre), "
      + "'sah' (the cheapest plane by the surface area heuristic, exact event sweep, Wald & Havran 2006), "
      + "'binned' (the same on a few evenly spaced planes) or 'vvh' (the voxel volume heuristic for photon maps)",
    docRu: "где делится ячейка: 'centre' (середина её самой длинной оси), 'median' (медиана центров примитивов), 'sah' (самая дешёвая плоскость по эвристике площади поверхности, точный проход по событиям, Wald & Havran 2006), 'binned' (то же на нескольких равноотстоящих плоскостях) или 'vvh' (эвристика объёма вокселей для фотонных карт)",
  },
  costModel: {
    type: 'enum', values: ['full', 'lecture'], default: 'full',
    doc: "the split cost the heuristics minimise: 'full' C_trav + C_isect (p_left N_left + p_right N_right), "
      + "or the slide's 'lecture' Empty_Cost + N_left p(x) + N_right (1 - p(x))",
    docRu: "стоимость разбиения, которую минимизируют эвристики: 'full' C_trav + C_isect (p_left N_left + p_right N_right) или 'lecture' со слайда: Empty_Cost + N_left p(x) + N_right (1 - p(x))",
  },
  traversalCost: {
    type: 'number', min: 0, max: MAX_COST, default: 15,
    doc: 'C_trav: the cost of one traversal step, in the units of intersectionCost (Wald & Havran use 15)',
    docRu: "C_trav: стоимость одного шага обхода в единицах intersectionCost (у Wald & Havran 15)",
  },
  intersectionCost: {
    type: 'number', min: 0, minExclusive: true, max: MAX_COST, default: 20,
    doc: 'C_isect: the cost of one primitive test (Wald & Havran use 20)',
    docRu: "C_isect: стоимость одного теста примитива (у Wald & Havran 20)",
  },
  emptyCost: {
    type: 'number', min: 0, max: MAX_COST, default: undefined, defaultText: 'traversalCost / intersectionCost', defaultTextRu: 'traversalCost / intersectionCost',
    doc: "costModel 'lecture' only: the slide's Empty_Cost, in units of one intersection test",
    docRu: "только для costModel 'lecture': Empty_Cost со слайда в единицах одного теста пересечения",
  },
  emptyBonus: {
    type: 'number', min: 0, minExclusive: true, max: 1, default: 0.8,
    doc: "costModel 'full' only: the factor on the cost of a split with an empty side (Wald & Havran's lambda), so empty space is cut off",
    docRu: "только для costModel 'full': множитель стоимости разбиения с пустой стороной (lambda у Wald & Havran), чтобы отсекалась пустота",
  },
  bins: {
    type: 'integer', min: 2, max: 1024, default: 32,
    doc: "strategy 'binned' only: the planes tried an axis are the borders of this many equal bins",
    docRu: "только для strategy 'binned': пробуемые по оси плоскости — границы стольких равных корзин",
  },
  leafSize: {
    type: 'integer', min: 0, max: 1 << 20, default: undefined, defaultText: "4 for 'centre' and 'median'; 0 (the cost decides) for the others",
    defaultTextRu: "4 для 'centre' и 'median'; 0 (решает стоимость) для остальных",
    doc: 'a cell of at most this many primitives becomes a leaf',
    docRu: "ячейка не более чем из стольких примитивов становится листом",
  },
  maxDepth: {
    type: 'integer', min: 0, max: 60, default: undefined, defaultText: 'round(8 + 1.3 log2 N), at most 60 (pbrt)', defaultTextRu: 'round(8 + 1.3 log2 N), не более 60 (pbrt)',
    doc: 'no cell deeper than this is split',
    docRu: "ячейки глубже этой не делятся",
  },
  precision: {
    ...PRECISION_SPEC,
    doc: "storage of the split planes: 'float32' (the lecture's 8-byte node) or 'float64' (16 bytes a node)",
    docRu: "хранение плоскостей разбиения: 'float32' (8-байтовый узел лекции) или 'float64' (16 байт на узел)",
  },
  dims: {
    type: 'integer', min: 2, max: 3, default: undefined, defaultText: "the scene's: 3 for a mesh, 2 for a scene in the plane z = 0",
    defaultTextRu: "по сцене: 3 для сетки, 2 для сцены в плоскости z = 0",
    doc: 'only axes 0 .. dims - 1 are split',
    docRu: "делятся только оси 0 .. dims - 1",
  },
  radius: {
    type: 'number', min: 0, minExclusive: true, max: Number.MAX_VALUE, default: undefined, defaultText: '2% of the largest extent of the scene',
    defaultTextRu: '2% наибольшего размера сцены',
    doc: "strategy 'vvh' only: the radius R of the photon queries the tree is tuned for",
    docRu: "только для strategy 'vvh': радиус R фотонных запросов, под который настроено дерево",
  },
  maxBytes: MAX_BYTES_SPEC,
  triangleTest: TRIANGLE_TEST_SPEC,
} as const satisfies OptionSchema;

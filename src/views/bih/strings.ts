/**
 * The words of the BIH traversal widget, English and Russian side by side.
 * Each entry is read when shown (t() picks the current language), so a value in
 * a sentence is an argument: `S.push('LR', '0.125', '0.500')`.
 */
import { t } from '../base/i18n';

export const S = {
  title: { en: 'Traversal: two planes a node, gaps and overlaps', ru: 'Обход: две плоскости в узле, зазоры и перекрытия' },
  lead3d: () => t(
    'Click the model to shoot a ray from the eye through that point; drag to orbit. '
    + 'Blue: the left child\'s max (clipL); red: the right child\'s min (clipR).',
    'Щёлкните по модели, чтобы пустить луч из глаза; тяните — вращение. '
    + 'Синяя: максимум левого потомка (clipL); красная: минимум правого (clipR).'),
  lead2d: () => t(
    'Drag the red dot (the origin) or the ring (the direction). '
    + 'Blue line: clipL, the left child\'s max; red line: clipR, the right child\'s min.',
    'Тяните красную точку (начало луча) или кольцо (направление). '
    + 'Синяя линия: clipL, максимум левого потомка; красная: clipR, минимум правого.'),
  picture3d: () => t('The mesh, the current node and its two planes', 'Модель, текущий узел и две его плоскости'),
  picture2d: () => t('The boxes, the two planes and the ray', 'Коробки, две плоскости и луч'),
  stack: () => t('Interval stack (top first)', 'Стек интервалов (вершина сверху)'),
  empty: () => t('empty', 'пуст'),
  tree: () => t('The tree (L = left, R = right)', 'Дерево (L — левый, R — правый)'),
  mesh: () => t('mesh', 'модель'),
  boxes: () => t('boxes', 'коробок'),
  wholeUpTo: (label: string, max: number) => t(`${label}: a whole number up to ${max}`, `${label}: целое число до ${max}`),
  legend: {
    clipL: () => t('clipL (left child ends)', 'clipL (конец левого)'),
    clipR: () => t('clipR (right child starts)', 'clipR (начало правого)'),
    gap: () => t('gap: empty space', 'зазор: пустота'),
    overlap: () => t('overlap', 'перекрытие'),
  },
  /** The words drawn on the slab between the planes. */
  gap: () => t('gap', 'зазор'),
  overlap: () => t('overlap', 'перекрытие'),
  row: {
    step: () => t('step', 'шаг'),
    start: () => t('(start)', '(начало)'),
    node: () => t('node', 'узел'),
    axis: () => t('axis', 'ось'),
    between: () => t('between them', 'между ними'),
    bestHit: () => t('best hit', 'лучшее попадание'),
    emptyCut: () => t('empty-space cut', 'отсечение пустоты'),
    gap: (x: string) => t(`gap ${x}`, `зазор ${x}`),
    overlap: (x: string) => t(`overlap ${x}`, `перекрытие ${x}`),
    touching: () => t('touching (a kd split)', 'касаются (как в kd)'),
  },
  caption: {
    start: () => t('Press → to clip the ray to the scene box and visit the root.',
      'Нажмите →, чтобы обрезать луч по коробке сцены и зайти в корень.'),
    emptyCut: () => t('One child is empty: this node cuts off empty space.', 'Один потомок пуст: узел отсекает пустое пространство.'),
    gap: (x: string) => t(
      `A gap of ${x} between them holds nothing: a ray there visits neither child.`,
      `Зазор ${x} между ними пуст: луч там не заходит ни в одного потомка.`),
    overlap: (x: string) => t(
      `They overlap by ${x}: a ray there may visit both children.`,
      `Они перекрываются на ${x}: луч там может зайти в обоих потомков.`),
    coincide: () => t('They coincide: an ordinary kd split.', 'Они совпадают: обычное kd-разбиение.'),
    visit: (node: string, axis: string, clipL: string, clipR: string, between: string, near: string, far: string) => t(
      `Node ${node}, axis ${axis}: the left child ends at clipL = ${clipL}, the right child starts at clipR = ${clipR}. `
      + `${between} Interval [${near}, ${far}].`,
      `Узел ${node}, ось ${axis}: левый потомок кончается на clipL = ${clipL}, правый начинается на clipR = ${clipR}. `
      + `${between} Интервал [${near}, ${far}].`),
    push: (node: string, near: string, far: string) => t(
      `Both children are live: push the far one, ${node}, with its interval [${near}, ${far}]; go on into the near one.`,
      `Оба потомка живы: кладём дальнего, ${node}, с интервалом [${near}, ${far}]; идём в ближнего.`),
    popSkipped: (node: string, near: string) => t(
      `Pop ${node}: its interval starts at ${near}, past the best hit. Skip it.`,
      `Снимаем ${node}: его интервал начинается с ${near}, дальше лучшего попадания. Пропускаем.`),
    pop: (node: string, near: string, far: string) => t(
      `Pop ${node} and continue there on [${near}, ${far}].`,
      `Снимаем ${node} и продолжаем там на [${near}, ${far}].`),
    leaf: (node: string, count: number, near: string, far: string) => t(
      `Leaf ${node}: test its ${count} item(s) on [${near}, ${far}].`,
      `Лист ${node}: проверяем элементов: ${count} на [${near}, ${far}].`),
    hit: (item: number, at: string) => t(
      `A nearer hit: item ${item} at t = ${at}. Intervals starting beyond it will be skipped.`,
      `Более близкое попадание: элемент ${item} при t = ${at}. Интервалы дальше него будут пропущены.`),
    done: (item: number | null, at: string, point: string) => (item === null
      ? t('Result: the stack is empty and the ray hits nothing.', 'Итог: стек пуст, луч ни во что не попал.')
      : t(`Result: the stack is empty; the nearest hit is item ${item} at t = ${at}, at the point ${point}.`,
        `Итог: стек пуст; ближайшее попадание — элемент ${item} при t = ${at}, в точке ${point}.`)),
  },
  /** The exercise (exercise=1): which children of a node the ray's interval meets. */
  exercise: {
    prompt: (node: string, near: string, far: string) => t(
      `Node ${node}, the ray on [${near}, ${far}]: its two planes clipL and clipR are drawn. Which children does the interval reach?`,
      `Узел ${node}, луч на [${near}, ${far}]: нарисованы его плоскости clipL и clipR. В каких потомков попадает интервал?`),
    both: () => t('both: go to the near one, push the far one', 'в оба: идём в ближнего, дальнего — в стек'),
    one: () => t('one only: go there, push nothing', 'только в одного: идём в него, в стек ничего'),
    none: () => t('neither (the ray passes between the planes, or beyond the best hit): pop', 'ни в одного (луч проходит между плоскостями или дальше лучшего попадания): снимаем со стека'),
  },
};

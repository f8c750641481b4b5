/**
 * The words of the octree traversal widget, English and Russian side by side.
 * Each entry is read when shown (t() picks the current language); values in a
 * sentence are its arguments.
 */
import { t } from '../base/i18n';

export const S = {
  title: { en: 'The parametric traversal and the exit table', ru: 'Параметрический обход и таблица выхода' },
  lead3d: () => t(
    'No box is intersected twice: a child\'s parameters are its parent\'s and the middle values tm = (t0 + t1) / 2. '
    + 'Click the model to aim a ray from the eye.',
    'Ни один куб не пересекается дважды: параметры потомка — это параметры родителя и средние tm = (t0 + t1) / 2. '
    + 'Щёлкните по модели, чтобы пустить луч из глаза.'),
  lead2d: () => t(
    'The paper\'s algorithm in the plane: a node is its t parameters, its children follow from tm = (t0 + t1) / 2 '
    + 'and the exit table. Drag the red dot or the ring.',
    'Алгоритм статьи на плоскости: узел — это его параметры t, потомки следуют из tm = (t0 + t1) / 2 и таблицы выхода. '
    + 'Тяните красную точку или кольцо.'),
  picture3d: () => t('Nested cubes of the octree and the ray', 'Вложенные кубы октодерева и луч'),
  picture2d: () => t('The quadtree, the segments and the ray', 'Квадродерево, отрезки и луч'),
  table3d: () => t('Exit table (lecture): next sub-node', 'Таблица выхода (лекция): следующий подузел'),
  tableNote3d: () => t(
    'Row: the current sub-node (bits x 4, y 2, z 1, in mirrored space). Column: the exit plane, the smallest of tx1, ty1, tz1.',
    'Строка — текущий подузел (биты x 4, y 2, z 1, в отражённом пространстве). Столбец — плоскость выхода, наименьшее из tx1, ty1, tz1.'),
  table2d: () => t('Exit table (2D): next sub-node', 'Таблица выхода (2D): следующий подузел'),
  tableNote2d: () => t(
    'Row: the current sub-node (bits x 2, y 1, in mirrored space). Column: the exit line, the smaller of tx1, ty1.',
    'Строка — текущий подузел (биты x 2, y 1, в отражённом пространстве). Столбец — линия выхода, меньшее из tx1, ty1.'),
  depth: () => t('depth', 'глубина'),
  maxDepth: () => t('max depth', 'макс. глубина'),
  badDepth: (text: string) => t(`depth must be a whole number from 1 to 6, got "${text}"`,
    `глубина — целое число от 1 до 6, а не «${text}»`),
  mesh: () => t('mesh', 'модель'),
  bits: {
    title: () => t('Mirroring bits a', 'Биты отражения a'),
    on: (n: string) => t(`d${n} < 0: ${n} mirrored`, `d${n} < 0: ${n} отражён`),
    off: (n: string) => t(`d${n} ≥ 0`, `d${n} ≥ 0`),
    note: () => t(
      'A negative direction component is mirrored about the root\'s centre; the real child is c XOR a.',
      'Отрицательная компонента направления отражается относительно центра корня; настоящий потомок — c XOR a.'),
  },
  row: {
    step: () => t('step', 'шаг'),
    start: () => t('(start)', '(начало)'),
    node: () => t('current node', 'текущий узел'),
    parent: () => t('parent node', 'родитель'),
    childEntry: () => t('child entry t', 'вход в потомка t'),
    exitTable: () => t('exit table', 'таблица выхода'),
    hit: () => t('hit', 'попадание'),
  },
  caption: {
    start: () => t(
      'Press → to mirror the ray into the positive octant and compute the root\'s parameters.',
      'Нажмите →, чтобы отразить луч в положительный октант и вычислить параметры корня.'),
    mirrored: (a: string) => t(
      `Negative direction components are mirrored: a = ${a}. The table then works as if every component were positive.`,
      `Отрицательные компоненты направления отражены: a = ${a}. Дальше таблица работает, как будто все компоненты положительны.`),
    notMirrored: () => t('Every direction component is positive: no mirroring, a = 0.',
      'Все компоненты направления положительны: отражения нет, a = 0.'),
    missRoot: () => t('max(t0) > min(t1): the ray misses the root.', 'max(t0) > min(t1): луч проходит мимо корня.'),
    enterLeaf: (node: number, depth: number, at: string) => t(
      `Enter leaf #${node} (depth ${depth}), entry t = ${at}.`, `Входим в лист #${node} (глубина ${depth}), вход при t = ${at}.`),
    enterNode: (node: number, depth: number, t0: string, t1: string) => t(
      `Enter node #${node} (depth ${depth}): t0 = (${t0}), t1 = (${t1}).`,
      `Входим в узел #${node} (глубина ${depth}): t0 = (${t0}), t1 = (${t1}).`),
    skipNode: (node: number) => t(`Node #${node} lies before the ray's start: skip it.`, `Узел #${node} лежит до начала луча: пропускаем.`),
    stop: (node: number, entry: string, at: string) => t(
      `Node #${node} starts at t = ${entry}, beyond the hit t = ${at}: every later node does too. Stop.`,
      `Узел #${node} начинается при t = ${entry}, дальше попадания t = ${at}: и все следующие тоже. Стоп.`),
    leafSegments: (node: number, count: number) => t(
      `Leaf #${node}: test its ${count} segment(s).`, `Лист #${node}: проверяем его отрезки (${count}).`),
    leafTriangles: (node: number, count: number) => t(
      `Leaf #${node}: test its ${count} triangle(s).`, `Лист #${node}: проверяем его треугольники (${count}).`),
    mailboxSkip: (tri: number) => t(
      `Triangle #${tri} was tested in an earlier leaf: skipped by its mailbox.`,
      `Треугольник #${tri} уже проверен в прежнем листе: пропущен по mailbox.`),
    testHit: (tri: number, at: string) => t(`Triangle #${tri}: hit at t = ${at}.`, `Треугольник #${tri}: попадание при t = ${at}.`),
    testMiss: (tri: number) => t(`Triangle #${tri}: no hit.`, `Треугольник #${tri}: мимо.`),
    hit: (at: string) => t(`The nearest hit so far: t = ${at}.`, `Ближайшее пока попадание: t = ${at}.`),
    lineX: () => t('the line x = x0', 'линия x = x0'),
    lineY: () => t('the line y = y0', 'линия y = y0'),
    firstNode: (plane: string, child: number, bits: string, real: number) => t(
      `first_node: the largest t0 says the ray enters through ${plane}; comparing the middle values with it gives sub-node `
      + `${child} (${bits}), the real child ${real} = ${child} XOR a.`,
      `first_node: наибольшее t0 говорит, что луч входит через ${plane}; сравнение средних значений с ним даёт подузел `
      + `${child} (${bits}), настоящий потомок ${real} = ${child} XOR a.`),
    exitTable: (row: number, col: string, next: string, leaves: boolean) => t(
      `Sub-node ${row} is left through ${col} (its smallest t1): the table's row ${row}, column ${col} gives ${next}`
      + `${leaves ? ': after this child the ray leaves the node' : ' as the next sub-node'}.`,
      `Подузел ${row} покидается через ${col} (наименьшее t1): строка ${row}, столбец ${col} таблицы дают ${next}`
      + `${leaves ? ': после этого потомка луч выходит из узла' : ' как следующий подузел'}.`),
    enterChild: (child: number, real: number, node: number, at: string) => t(
      `Descend into sub-node ${child} (real child ${real}, node #${node}), entered at t = ${at}.`,
      `Спускаемся в подузел ${child} (настоящий потомок ${real}, узел #${node}), вход при t = ${at}.`),
    exitNode: (node: number) => t(
      `The next sub-node is End: leave node #${node} and go back to its parent.`,
      `Следующий подузел — End: выходим из узла #${node} к родителю.`),
    done: (what: string | null, at: string, point: string) => (what === null
      ? t('Result: the ray has left the root and hits nothing.', 'Итог: луч вышел из корня и ни во что не попал.')
      : t(`Result: the ray hits ${what} at t = ${at}, at the point ${point}.`, `Итог: луч попадает в ${what} при t = ${at}, в точке ${point}.`)),
    segment: (id: number) => t(`wall ${id}`, `стену ${id}`),
    triangle: (id: number) => t(`triangle #${id}`, `треугольник #${id}`),
  },
  /** The exercise (exercise=1): which entry of the exit table the walk takes. */
  exercise: {
    prompt: (row: number) => t(
      `Sub-node ${row} is the next one the ray crosses. Where does it leave it (the smallest t1 names the exit plane), and so which entry of row ${row} of the exit table is the sub-node after it?`,
      `Следующий подузел на пути луча — ${row}. Где луч из него выйдет (наименьшее t1 даёт плоскость выхода) и, значит, какая запись строки ${row} таблицы выхода — подузел после него?`),
    subNode: (n: number) => t(`sub-node ${n}`, `подузел ${n}`),
  },
};

/**
 * The words of the kd-tree traversal widget, English and Russian side by side.
 * Each entry is read when shown (t() picks the current language); values in a
 * sentence are its arguments. The stack is written as the lecture does: (B), (BB), ().
 */
import { t } from '../base/i18n';

export const S = {
  title: { en: 'Traversal: three cases and the stack', ru: 'Обход: три случая и стек' },
  lead3d: () => t(
    'Click the model to shoot a ray from the eye through that point; drag to orbit.',
    'Щёлкните по модели, чтобы пустить луч из глаза через эту точку; тяните — вращение.'),
  lead2d: () => t(
    'Drag the red dot (the origin) or the ring (the direction) and the traversal records again.',
    'Тяните красную точку (начало луча) или кольцо (направление) — обход запишется заново.'),
  picture3d: () => t('The mesh, the current cell and its split plane', 'Модель, текущая ячейка и её плоскость разбиения'),
  picture2d: () => t('The scene, the splits and the ray', 'Сцена, разбиения и луч'),
  stack: () => t('Stack (top first)', 'Стек (вершина сверху)'),
  empty: () => t('empty: ()', 'пуст: ()'),
  tree: () => t('The tree (nodes named by path)', 'Дерево (узлы названы по пути)'),
  mesh: () => t('mesh', 'модель'),
  scene: () => t('scene', 'сцена'),
  build: () => t('build', 'построение'),
  row: {
    step: () => t('step', 'шаг'),
    start: () => t('(start)', '(начало)'),
    node: () => t('node', 'узел'),
    stack: () => t('stack', 'стек'),
    bestHit: () => t('best hit t', 'лучшее попадание t'),
  },
  caption: {
    start: () => t('Press → to clip the ray to the root cell.', 'Нажмите →, чтобы обрезать луч по корневой ячейке.'),
    enter: (near: string, far: string) => t(
      `The ray enters the root cell at tNear = ${near} and leaves it at tFar = ${far}.`,
      `Луч входит в корневую ячейку при tNear = ${near} и выходит при tFar = ${far}.`),
    pushFar: (node: string, near: string | undefined, stack: string) => t(
      `At ${node}: tNear < tSplit < tFar, the ray crosses the plane inside the cell. `
      + `Go to the near child ${near}, push the far one: stack ${stack}.`,
      `В ${node}: tNear < tSplit < tFar, луч пересекает плоскость внутри ячейки. `
      + `Идём в ближнего потомка ${near}, дальнего кладём в стек: ${stack}.`),
    nearOnly: (node: string, near: string | undefined) => t(
      `At ${node}: tNear < tFar < tSplit, the ray leaves the cell before the plane. Near child ${near} only; the far child is skipped.`,
      `В ${node}: tNear < tFar < tSplit, луч выходит из ячейки раньше плоскости. Только ближний потомок ${near}; дальний пропускаем.`),
    farOnly: (node: string) => t(
      `At ${node}: tSplit < tNear, the ray is already past the plane. Far child only.`,
      `В ${node}: tSplit < tNear, луч уже за плоскостью. Только дальний потомок.`),
    leafHit: (node: string, count: number, at: string) => t(
      `Leaf ${node}: ${count} primitive(s) tested; a hit at t = ${at}, inside this cell.`,
      `Лист ${node}: проверено примитивов: ${count}; попадание при t = ${at} внутри этой ячейки.`),
    leafMiss: (node: string, count: number) => t(
      `Leaf ${node}: ${count} primitive(s) tested, no hit inside this cell.`,
      `Лист ${node}: проверено примитивов: ${count}, попаданий в этой ячейке нет.`),
    pop: (node: string, near: string, far: string, stack: string) => t(
      `Pop ${node} from the stack and continue there, on [${near}, ${far}]. Stack ${stack}.`,
      `Снимаем ${node} со стека и продолжаем там, на [${near}, ${far}]. Стек ${stack}.`),
    hit: (at: string, primitive: number) => t(
      `The hit lies in the current cell, so nothing on the stack can be nearer: stop. t = ${at}, primitive ${primitive}.`,
      `Попадание лежит в текущей ячейке, ничто в стеке не может быть ближе: стоп. t = ${at}, примитив ${primitive}.`),
    miss: () => t('The stack is empty: the ray hits nothing.', 'Стек пуст: луч ни во что не попал.'),
  },
  /** The exercise (exercise=1): at an inner node, which of the three cases comes, and what is pushed. */
  exercise: {
    prompt: (node: string, near: string, far: string) => t(
      `The ray is at inner node ${node} (tNear = ${near}, tFar = ${far}). Look where it meets the split plane: which case comes next, and what goes on the stack?`,
      `Луч в узле ${node} (tNear = ${near}, tFar = ${far}). Посмотрите, где он пересекает плоскость разбиения: какой случай дальше и что кладётся в стек?`),
    nearOnly: () => t('near child only, nothing pushed', 'только ближний потомок, в стек ничего'),
    farOnly: () => t('far child only, nothing pushed', 'только дальний потомок, в стек ничего'),
    pushFar: () => t('both: go to the near child, push the far one', 'оба: идём в ближний, дальний — в стек'),
  },
};

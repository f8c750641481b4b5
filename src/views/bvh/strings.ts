/**
 * The words of the BVH traversal widget (and of the walks' captions in
 * tracks.ts), English and Russian side by side. Each entry is read when shown
 * (t() picks the current language); values in a sentence are its arguments.
 */
import { t } from '../base/i18n';

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

export const S = {
  title: { en: 'Traversal: with a stack, or by skip links', ru: 'Обход: со стеком или по skip-ссылкам' },
  lead3dBoth: () => t(
    'Both walks in step, the skip-link walk\'s box orange, the stack walk\'s blue. ',
    'Оба обхода в ногу: бокс обхода по skip-ссылкам оранжевый, обхода со стеком — синий. '),
  lead3d: () => t(
    'Click the model to shoot a ray from the eye; the depth slider shows the boxes down to that level.',
    'Щёлкните по модели, чтобы пустить луч из глаза; ползунок глубины показывает боксы до этого уровня.'),
  lead2dBoth: () => t(
    'The same tree, the same ray, both walks in step: each → is one event of each. '
    + 'Drag the red dot (origin) or the ring (direction) in either picture.',
    'Одно дерево, один луч, оба обхода в ногу: каждое → — одно событие каждого. '
    + 'Тяните красную точку (начало) или кольцо (направление) на любой картинке.'),
  lead2d: () => t(
    'Drag the red dot (origin) or the ring (direction). Switch between the stack and the skip links: the hits are the same.',
    'Тяните красную точку (начало) или кольцо (направление). Переключайте стек и skip-ссылки: попадания одни и те же.'),
  picture3d: () => t('The mesh, its boxes and the ray', 'Модель, её боксы и луч'),
  picture2d: (kind: 'stack' | 'skip') => (kind === 'stack'
    ? t('Walls, nested boxes and the ray: the stack walk', 'Стены, вложенные боксы и луч: обход со стеком')
    : t('Walls, nested boxes and the ray: the skip-link walk', 'Стены, вложенные боксы и луч: обход по skip-ссылкам')),
  strip: () => t('The node array, depth first, with skip links', 'Массив узлов в глубину со skip-ссылками'),
  tree: () => t('The tree (skip links dashed)', 'Дерево (skip-ссылки пунктиром)'),
  traversal: () => t('traversal', 'обход'),
  build: () => t('build', 'построение'),
  mesh: () => t('mesh', 'модель'),
  boxDepth: () => t('box depth', 'глубина боксов'),
  boxesToDepth: (depth: number) => `${t('boxes to depth', 'боксы до глубины')} ${depth}`,
  key: {
    skip: () => t('▲ skip-link walk', '▲ обход по skip-ссылкам'),
    stack: () => t('▲ stack walk', '▲ обход со стеком'),
    bars: () => t('bars: boxes tested (solid: hit, hollow: miss)', 'полоски: проверенные боксы (сплошная — задет, контур — мимо)'),
  },
  column: (kind: 'stack' | 'skip') => (kind === 'stack'
    ? t('With a stack: the nearer child first', 'Со стеком: сначала ближний потомок')
    : t('No stack: along the array by skip links', 'Без стека: по массиву и skip-ссылкам')),
  /** The state panel's title: of one walk side by side, or just 'State' alone. */
  state: (kind: 'stack' | 'skip' | null) => (kind === null ? t('State', 'Состояние') : kind === 'stack'
    ? t('State of the stack walk', 'Состояние обхода со стеком') : t('State of the skip-link walk', 'Состояние обхода по skip-ссылкам')),
  stack: () => t('Stack (top first)', 'Стек (вершина сверху)'),
  empty: () => t('empty', 'пуст'),
  hit: () => t('hit', 'попадание'),
  doneAt: (n: number) => t(`done at step ${n}`, `закончил на шаге ${n}`),
  eventOf: (i: number, n: number) => t(`event ${i} / ${n}`, `событие ${i} / ${n}`),
  row: {
    step: () => t('step', 'шаг'),
    start: () => t('(start)', '(начало)'),
    node: () => t('node', 'узел'),
    next: () => t('next node', 'следующий узел'),
    end: () => t('end', 'конец'),
    entry: () => t('entry t left / right', 'вход t слева / справа'),
    visited: () => t('nodes visited', 'посещено узлов'),
    boxes: () => t('boxes tested', 'проверено боксов'),
    triangles: () => t('triangles tested', 'проверено треугольников'),
    closest: () => t('closest hit', 'ближайшее попадание'),
  },
  /** A number on the walks' captions, or "∞ (miss)". */
  miss: () => t('∞ (miss)', '∞ (мимо)'),
  /** The primitive a triangle index names: a wall in 2D (two triangles each), a triangle in 3D. */
  primitive: (triangle: number, is3d: boolean) => (is3d
    ? t(`triangle ${triangle}`, `треугольник ${triangle}`) : t(`wall ${triangle >> 1}`, `стена ${triangle >> 1}`)),
  caption: {
    start: () => t('Press → to test the root box.', 'Нажмите →, чтобы проверить бокс корня.'),
    rootHit: (at: string) => t(`The ray meets the root box at t = ${at}.`, `Луч входит в бокс корня при t = ${at}.`),
    rootMiss: () => t('The ray misses the root box: nothing to do.', 'Луч не задевает бокс корня: делать нечего.'),
    visit: (node: number, left: number, tLeft: string, right: number, tRight: string) => t(
      `Node ${node}: test both children's boxes: left ${left} at t = ${tLeft}, right ${right} at t = ${tRight}.`,
      `Узел ${node}: проверяем боксы обоих потомков: левый ${left} при t = ${tLeft}, правый ${right} при t = ${tRight}.`),
    push: (near: number, far: number, at: string) => t(
      `Both are hit: go on to the nearer ${near}, push the farther ${far} with its entry t = ${at}.`,
      `Задеты оба: идём в ближний ${near}, дальний ${far} кладём в стек с t входа = ${at}.`),
    popCulled: (node: number) => t(
      `Pop ${node}: its box starts beyond the closest hit, so drop it untested.`,
      `Снимаем ${node}: его бокс начинается дальше ближайшего попадания, отбрасываем без проверки.`),
    pop: (node: number) => t(`Pop ${node} and go on there.`, `Снимаем ${node} и продолжаем с него.`),
    testHit: (wall: string, at: string) => t(`Test ${wall}: hit at t = ${at}.`, `Проверяем ${wall}: попадание при t = ${at}.`),
    testMiss: (wall: string) => t(`Test ${wall}: missed.`, `Проверяем ${wall}: мимо.`),
    hit: (wall: string, at: string) => t(`New closest hit: ${wall} at t = ${at}.`, `Новое ближайшее попадание: ${wall} при t = ${at}.`),
    leafHit: (node: number, next: number, end: boolean) => t(
      `Leaf ${node}'s box is hit: test its primitives, then follow its skip link to ${end ? 'the end' : next}.`,
      `Бокс листа ${node} задет: проверяем его примитивы, затем по skip-ссылке в ${end ? 'конец' : next}.`),
    nodeHit: (node: number, next: number) => t(
      `Node ${node}'s box is hit: go on to the next node in the array, ${next} (its left child).`,
      `Бокс узла ${node} задет: идём в следующий узел массива, ${next} (левый потомок).`),
    boxMiss: (node: number, next: number, end: boolean) => t(
      `Node ${node}'s box is missed: skip its whole subtree by its skip link to ${end ? 'the end' : next}.`,
      `Бокс узла ${node} не задет: пропускаем всё поддерево по skip-ссылке в ${end ? 'конец' : next}.`),
    doneHit: (wall: string, at: string) => t(
      `Done: the closest hit is ${wall} at t = ${at}.`, `Готово: ближайшее попадание — ${wall} при t = ${at}.`),
    doneMiss: () => t('Done: the ray hits nothing.', 'Готово: луч ни во что не попал.'),
  },
  compare: {
    /** "9 nodes visited, 17 box tests, 4 triangle tests" of one walk. */
    work: (nodes: number, boxes: number, triangles: number) => t(
      `${plural(nodes, 'node')} visited, ${plural(boxes, 'box test')}, ${plural(triangles, 'triangle test')}`,
      `посещено узлов ${nodes}, проверено боксов ${boxes}, треугольников ${triangles}`),
    both: (skip: string, stack: string) => `${t('Skip links', 'skip-ссылки')}: ${skip}; ${t('stack', 'стек')}: ${stack}`,
    start: () => t(
      'Press → to step both walks together: each step is the next event of each.',
      'Нажмите →, чтобы шагать обоими обходами вместе: каждый шаг — следующее событие каждого.'),
    skipDone: () => t(' (skip links done)', ' (skip-ссылки закончили)'),
    stackDone: () => t(' (stack done)', ' (стек закончил)'),
    soFar: (work: string, note: string) => `${t('So far', 'Пока')} — ${work}${note}.`,
    hitAt: (primitive: string, at: string) => t(`${primitive} at t = ${at}`, `${primitive} при t = ${at}`),
    nothing: () => t('nothing', 'ничего'),
    same: (hit: string) => t(`Both done, the same hit: ${hit}.`, `Оба закончили, попадание одно: ${hit}.`),
    noneHit: () => t('Both done: neither walk hits anything.', 'Оба закончили: луч ни во что не попал.'),
    differ: (hit: string, stack: string | null) => t(
      `Both done, but the hits differ: skip links ${hit}, stack ${stack ?? 'nothing'}.`,
      `Оба закончили, но попадания разные: skip-ссылки — ${hit}, стек — ${stack ?? 'ничего'}.`),
  },
  /** The exercise (exercise=1, on the stack walk): which child the walk goes into next. */
  exercise: {
    prompt: (node: number, left: number, right: number) => t(
      `Node ${node}: the ray is tested against the boxes of its children ${left} and ${right}. Which one does the walk go into next (the nearer entry, if both are hit)?`,
      `Узел ${node}: луч проверяется по боксам его потомков ${left} и ${right}. В какой из них обход пойдёт дальше (если задеты оба — в тот, куда вход ближе)?`),
    left: (n: number) => t(`the left child ${n}`, `левый потомок ${n}`),
    right: (n: number) => t(`the right child ${n}`, `правый потомок ${n}`),
    none: () => t('neither: both boxes are missed, pop', 'никакой: оба бокса мимо, снимаем со стека'),
  },
};

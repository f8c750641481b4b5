/**
 * The words of the grid DDA widget, English and Russian side by side. Each
 * entry is read when shown (t() picks the current language); values in a
 * sentence are its arguments.
 */
import { t } from '../base/i18n';

export const S = {
  title: { en: 'The 3D DDA: cell by cell along the ray', ru: 'Трёхмерный DDA: от ячейки к ячейке вдоль луча' },
  lead3d: () => t(
    'Each step of the walk is one comparison of tMax values and one addition. Click the model to shoot a ray from the eye; drag to orbit.',
    'Каждый шаг обхода — одно сравнение значений tMax и одно сложение. Щёлкните по модели, чтобы пустить луч из глаза; тяните — вращение.'),
  lead2d: () => t(
    'Each step of the walk is one comparison of tMax.x with tMax.y and one addition of tDelta. '
    + 'Drag the red dot (origin) or the ring (direction).',
    'Каждый шаг обхода — одно сравнение tMax.x с tMax.y и одно сложение tDelta. Тяните красную точку (начало) или кольцо (направление).'),
  picture3d: () => t('The mesh, the grid and the voxels the ray has walked', 'Модель, сетка и вокселы, пройденные лучом'),
  picture2d: () => t('The grid, the walls and the ray', 'Сетка, стены и луч'),
  resolution: () => t('resolution', 'разрешение'),
  cellsPerAxis: () => t('cells per axis', 'ячеек по оси'),
  badResolution: (text: string) => t(
    `resolution must be a whole number from 1 to 64, got "${text}"`, `разрешение — целое число от 1 до 64, а не «${text}»`),
  mesh: () => t('mesh', 'модель'),
  hover: (i: number, j: number, tris: string) => t(`cell (${i}, ${j}): ${tris || 'empty'}`, `ячейка (${i}, ${j}): ${tris || 'пусто'}`),
  /** A wall's label in the picture; a mailbox skip says so. */
  wall: (i: number) => `wall ${i}`.replace('wall', t('wall', 'стена')),
  wallSkipped: (i: number) => t(`wall ${i}: mailbox skip`, `стена ${i}: пропуск`),
  /** A triangle in a caption: in 2D also its wall (two triangles a wall). */
  triangle: (tri: number, is3d: boolean) => (is3d ? `#${tri}` : t(`#${tri} (wall ${tri >> 1})`, `#${tri} (стена ${tri >> 1})`)),
  row: {
    step: () => t('step', 'шаг'),
    start: () => t('(start)', '(начало)'),
    cell: () => t('cell', 'ячейка'),
    cellsVisited: () => t('cells visited', 'ячеек пройдено'),
    axisStepped: () => t('axis stepped', 'шаг по оси'),
    testedHere: () => t('tested here', 'проверено здесь'),
    mailboxSkips: () => t('mailbox skips', 'пропуски по mailbox'),
    here: () => t('here', 'здесь'),
    triangleTests: () => t('triangle tests', 'проверок треугольников'),
    bestHit: () => t('best hit t', 'лучшее попадание t'),
  },
  caption: {
    start: () => t('Press → to clip the ray to the grid and find its first cell.',
      'Нажмите →, чтобы обрезать луч по сетке и найти первую ячейку.'),
    missGrid: () => t('The ray misses the grid box: nothing to walk.', 'Луч не попадает в коробку сетки: обходить нечего.'),
    enterGrid: (tEnter: string, cell: string) => t(
      `Set-up: the ray enters the grid at t = ${tEnter} in cell ${cell}. `
      + 'tMax = where it crosses the next face on each axis; tDelta = the t between two faces.',
      `Подготовка: луч входит в сетку при t = ${tEnter} в ячейке ${cell}. `
      + 'tMax — где он пересечёт следующую грань по каждой оси; tDelta — t между двумя гранями.'),
    visitCell: (cell: string, count: number, tEnter: string, tExit: string) => t(
      `Cell ${cell} holds ${count} triangle(s); the ray is inside it for t in [${tEnter}, ${tExit}].`,
      `В ячейке ${cell} треугольников: ${count}; луч в ней при t из [${tEnter}, ${tExit}].`),
    emptyCell: (cell: string) => t(`Cell ${cell} is empty: go on.`, `Ячейка ${cell} пуста: идём дальше.`),
    mailboxSkip: (tri: string) => t(
      `Triangle ${tri} was already tested against this ray in an earlier cell: its mailbox holds this ray's id, so it is skipped.`,
      `Треугольник ${tri} уже проверялся с этим лучом в прежней ячейке: в его «почтовом ящике» номер этого луча, пропускаем.`),
    testHit: (tri: string, at: string) => t(`Test ${tri}: hit at t = ${at}.`, `Проверка ${tri}: попадание при t = ${at}.`),
    testMiss: (tri: string) => t(`Test ${tri}: no hit.`, `Проверка ${tri}: мимо.`),
    hitBeyond: (at: string, exit: string) => t(
      `The nearest hit so far, t = ${at}, lies beyond this cell (exit ${exit}): a nearer one may still come in the next cells.`,
      `Ближайшее пока попадание, t = ${at}, лежит за этой ячейкой (выход ${exit}): в следующих ячейках может найтись ближе.`),
    hit: (at: string, tri: string) => t(
      `The nearest hit so far: t = ${at}, triangle ${tri}.`, `Ближайшее пока попадание: t = ${at}, треугольник ${tri}.`),
    stop: (at: string, exit: string) => t(
      `The hit t = ${at} lies before this cell's exit ${exit}: no later cell can hold a nearer one. Stop.`,
      `Попадание t = ${at} раньше выхода из ячейки ${exit}: ни одна следующая ячейка не даст ближе. Стоп.`),
    step: (a: string, other: string, cell: string, tMax: string) => t(
      `tMax.${a} was the smallest (vs ${other}): step along ${a} to cell ${cell}, and tMax.${a} += tDelta.${a} = ${tMax}.`,
      `tMax.${a} меньше всех (против ${other}): шаг по ${a} в ячейку ${cell}, и tMax.${a} += tDelta.${a} = ${tMax}.`),
    leaveGrid: (cell: string, nearer: boolean) => t(
      `The next step leaves the grid from ${cell}: the ray hits nothing${nearer ? ' nearer' : ''}.`,
      `Следующий шаг выводит из сетки из ${cell}: луч ни во что не попал.`),
    done: (tri: string | null, at: string, point: string) => (tri === null
      ? t('Result: the walk is over and the ray hits nothing in the grid.', 'Итог: обход закончен, луч ни во что в сетке не попал.')
      : t(`Result: the ray hits triangle ${tri} at t = ${at}, at the point ${point}.`, `Итог: луч попадает в треугольник ${tri} при t = ${at}, в точке ${point}.`)),
  },
  /** The exercise (exercise=1): which cell the DDA enters next. */
  exercise: {
    prompt: (cell: string) => t(
      `The walk is done with cell ${cell}. Which cell does the DDA enter next? Compare tMax per axis (click the cell, or choose).`,
      `Ячейка ${cell} пройдена. В какую ячейку DDA войдёт дальше? Сравните tMax по осям (щёлкните ячейку или выберите).`),
    along: (axis: string, cell: string) => t(`along ${axis}: ${cell}`, `по ${axis}: ${cell}`),
  },
};

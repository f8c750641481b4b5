/**
 * The names of the choices in the widgets' drop-downs. A choice's value is the
 * word of the link (`build=median`) and stays the same in every language; what
 * the list shows is its name here, in Russian when the interface is Russian.
 * A value missing from the table is shown as it is (a number, or an identifier
 * such as `ijk`); tests/app/ru-strings.test.ts checks that every enum value of
 * every widget is either here or such an identifier.
 */
import { t } from './i18n';

export const CHOICE_NAMES: Record<string, { en?: string; ru: string }> = {
  // scenes and meshes
  lecture: { ru: 'как в лекции' }, boxes: { ru: 'прямоугольники' }, segments: { ru: 'отрезки' },
  floor: { ru: 'план этажа' }, rooms: { ru: 'комнаты' }, random: { ru: 'случайно' },
  torus: { ru: 'тор' }, teapot: { ru: 'чайник' }, bunny: { ru: 'кролик' },
  // builds
  centre: { ru: 'центр' }, median: { ru: 'медиана' }, sah: { ru: 'SAH' }, binned: { ru: 'SAH по корзинам' },
  sweep: { ru: 'SAH перебором' }, lbvh: { ru: 'LBVH' }, vvh: { ru: 'VVH' },
  full: { ru: 'полная' }, first: { ru: 'первый' }, best: { ru: 'лучший' },
  // walks and orders
  both: { ru: 'оба' }, stack: { ru: 'стек' }, skip: { ru: 'skip-ссылки' },
  'far-to-near': { ru: 'от дальнего к ближнему' }, 'near-to-far': { ru: 'от ближнего к дальнему' },
  farthest: { ru: 'самый дальний' }, average: { ru: 'средний' }, recursive: { ru: 'рекурсивно' },
  knn: { ru: 'kNN' }, radius: { ru: 'радиус' },
  morton: { ru: 'Мортон' }, hilbert: { ru: 'Гильберт' },
  // layouts and tasks
  pointer: { ru: 'указатели' }, 'two-index': { ru: 'два индекса' }, 'depth-first': { ru: 'в глубину' },
  sibling: { ru: 'братья рядом' }, 'breadth-first': { ru: 'в ширину' }, veb: { ru: 'ван Эмде Боас' },
  treelet: { ru: 'блоки-поддеревья' }, 'row-major': { ru: 'по строкам' }, 'z-order': { ru: 'Z-порядок' }, tiled: { ru: 'плитками' },
  rows: { ru: 'строки' }, columns: { ru: 'столбцы' }, blocks: { ru: 'блоки' },
  image: { ru: 'изображение' }, matrix: { ru: 'матрица' },
  kd: { ru: 'kd-дерево' }, bvh: { ru: 'BVH' }, bst: { ru: 'дерево поиска' },
};

/** What a drop-down shows for `value`: its name in the current language (the value itself in English). */
export function choiceName(value: string): string {
  const name = CHOICE_NAMES[value];
  return name ? t(name.en ?? value, name.ru) : value;
}

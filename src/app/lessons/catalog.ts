/**
 * Every lesson file, bundled at build time (Vite's import.meta.glob), and the
 * lecture's sections in order, so the deck can show which are written yet.
 */
import { parseLesson, type Lesson } from './slides';

const files = import.meta.glob('/lessons/*/*.md', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

export const LECTURE_SECTIONS: { id: string; en: string; ru: string }[] = [
  { id: '00-applications', en: 'Applications', ru: 'Применения' },
  { id: '01-kinds', en: 'The kinds of structures', ru: 'Виды структур' },
  { id: '02-bsp', en: 'Classic BSP', ru: 'Классическое BSP-дерево' },
  { id: '03-kdtree', en: 'kd-tree', ru: 'kd-дерево' },
  { id: '04-bvh', en: 'BVH', ru: 'BVH' },
  { id: '05-bih', en: 'BIH', ru: 'BIH' },
  { id: '06-grid', en: 'Regular grid', ru: 'Регулярная сетка' },
  { id: '07-octree', en: 'Octree and the hierarchical Z-buffer', ru: 'Октодерево и иерархический Z-буфер' },
  { id: '08-zorder', en: 'Z-ordering (UB-tree)', ru: 'Z-упорядочивание (UB-дерево)' },
  { id: '09-layouts', en: 'Trees laid out for the cache', ru: 'Деревья, уложенные для кэша' },
];

const lessons = new Map<string, Lesson>();
for (const [path, text] of Object.entries(files)) {
  const match = /\/lessons\/(\w+)\/([\w-]+)\.md$/.exec(path);
  if (!match) continue;
  lessons.set(`${match[1]}/${match[2]}`, parseLesson(match[1], match[2], text));
}

export function lesson(lang: string, id: string): Lesson | undefined {
  return lessons.get(`${lang}/${id}`);
}
